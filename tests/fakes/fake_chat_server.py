"""What the fake Anthropic and OpenAI servers share: a loopback HTTP server that records requests and
answers each with the model reply a policy chooses (or a scripted HTTP error first).

A policy sees the tool calls the conversation holds so far (``[(name, args), ...]``, oldest first,
extracted from the request by the API-specific subclass) and the raw request body, and returns the
next :class:`Reply`. ``errors`` is a queue of HTTP statuses answered, in order, before any policy
reply (``[429]``: one rate limit, then normal answers); ``stalls`` a queue of seconds to wait before
answering the next requests (to make a client time out).
"""

from __future__ import annotations

import contextlib
import dataclasses
import itertools
import json
import threading
import time
from collections.abc import Callable, Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

History = list[tuple[str, dict[str, Any]]]


@dataclasses.dataclass
class Reply:
    """A model turn: some text and zero or more tool calls (``args`` may be a raw string, sent as is)."""

    text: str = ""
    calls: list[tuple[str, dict[str, Any] | str]] = dataclasses.field(default_factory=list)


Policy = Callable[[History, dict[str, Any]], Reply]


def pick_and_place(obj: str = "cup", target: str = "basket") -> Policy:
    """Perceive, Pick obj, DropAbove target, Perceive, Done: decided from the calls made so far."""
    plan = [
        ("Perceive", {}),
        ("Pick", {"label": obj}),
        ("DropAbove", {"target_label": target}),
        ("Perceive", {}),
        ("Done", {}),
    ]

    def policy(history: History, body: dict[str, Any]) -> Reply:
        name, args = plan[min(len(history), len(plan) - 1)]
        return Reply(f"step {len(history) + 1}: {name}", [(name, args)])

    return policy


class FakeChatServer:
    path = "/"  # the endpoint the subclass serves

    def __init__(
        self, policy: Policy | None = None, *, errors: list[int] | None = None, stalls: list[float] | None = None
    ) -> None:
        self.policy = policy or pick_and_place()
        self.errors = list(errors or [])
        self.stalls = list(stalls or [])
        self.requests: list[dict[str, Any]] = []  # {"path", "headers", "body"}
        self.answered: list[int] = []  # the HTTP status of each answer
        self._ids = itertools.count(1)
        self._lock = threading.Lock()

    # -- what a subclass provides -------------------------------------------------------------------

    def history(self, body: dict[str, Any]) -> History:
        raise NotImplementedError

    def response(self, body: dict[str, Any], reply: Reply) -> dict[str, Any]:
        raise NotImplementedError

    def error(self, status: int) -> dict[str, Any]:
        raise NotImplementedError

    # -- serving ------------------------------------------------------------------------------------

    def next_id(self, prefix: str) -> str:
        return f"{prefix}{next(self._ids):04d}"

    def answer(self, path: str, body: dict[str, Any]) -> tuple[int, dict[str, Any]]:
        with self._lock:
            if path != self.path:
                return 404, self.error(404)
            if self.errors:
                status = self.errors.pop(0)
                return status, self.error(status)
            return 200, self.response(body, self.policy(self.history(body), body))

    @property
    def bodies(self) -> list[dict[str, Any]]:
        return [r["body"] for r in self.requests]

    @contextlib.contextmanager
    def serve(self) -> Iterator[str]:
        """Serve on a free loopback port; yields the base URL (``http://127.0.0.1:PORT``)."""
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 - http.server's naming
                length = int(self.headers.get("Content-Length", "0"))
                body = json.loads(self.rfile.read(length) or b"{}")
                headers = {k.lower(): v for k, v in self.headers.items()}
                fake.requests.append({"path": self.path, "headers": headers, "body": body})
                if fake.stalls:
                    time.sleep(fake.stalls.pop(0))
                status, payload = fake.answer(self.path.split("?")[0], body)
                fake.answered.append(status)
                data = json.dumps(payload).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args: Any) -> None:
                pass

        server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        thread = threading.Thread(target=server.serve_forever, daemon=True)
        thread.start()
        try:
            yield f"http://127.0.0.1:{server.server_address[1]}"
        finally:
            server.shutdown()
            server.server_close()
