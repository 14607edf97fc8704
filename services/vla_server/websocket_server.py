"""The openpi policy server wire protocol over websockets, so unmodified openpi clients can call us.

Exchange (what ``openpi_client.websocket_client_policy.WebsocketClientPolicy`` expects):

1. The client connects to ``ws://host:port`` (no compression). With an API key configured, the
   handshake needs the header ``Authorization: Api-Key <key>`` (else HTTP 401); a server that listens
   beyond loopback must have one (:class:`InsecureWebsocket` otherwise). A frame over
   :data:`MAX_FRAME_BYTES` (16 MiB; an observation with two 224² images is ~0.3 MiB) closes the
   connection with 1009 (MESSAGE_TOO_BIG) before it is buffered whole.
2. The server sends one binary frame: the policy metadata (openpi msgpack, :mod:`.wire`).
3. Per request the client sends one binary frame, an observation dict; the server answers one
   binary frame: the policy's result dict (``actions`` (chunk, action_dim) and any extras) plus
   ``server_timing: {infer_ms, prev_total_ms}`` (``prev_total_ms`` from the second request on:
   the previous request's receive-to-sent time).
4. If inference raises, the server sends the traceback as a *text* frame and closes the
   connection with code 1011 (INTERNAL_ERROR); openpi clients raise on a text frame.

``GET /healthz`` answers 200 ``OK`` (no key needed). The server runs on its own threads (one per
connection); the policy is called under a lock (:class:`~.policy.LockedPolicy`).
"""

from __future__ import annotations

import hmac
import http
import logging
import threading
import time
import traceback
from typing import Any

import websockets
from websockets.frames import CloseCode
from websockets.sync.server import Server, ServerConnection, serve

from pigey.security import is_loopback

from . import wire
from .errors import VlaError
from .policy import Policy, check_actions, metadata_dict

log = logging.getLogger("pigey.vla_server.websocket")

HEALTH_PATH = "/healthz"
MAX_FRAME_BYTES = 16 * 1024 * 1024


class InsecureWebsocket(VlaError):
    """The websocket would listen beyond loopback without an API key."""


class PolicyWebsocketServer:
    """Serves ``policy`` on ``host:port`` (``port=0``: the OS picks; see :attr:`port`).

    ``api_key``: when set, connections must send ``Authorization: Api-Key <api_key>``; required when
    ``host`` is not loopback. ``max_frame_bytes``: larger frames close the connection with 1009.
    """

    def __init__(
        self,
        policy: Policy,
        host: str = "127.0.0.1",
        port: int = 8000,
        *,
        api_key: str | None = None,
        max_frame_bytes: int = MAX_FRAME_BYTES,
    ):
        if not api_key and not is_loopback(host):
            raise InsecureWebsocket(
                f"refusing to serve the openpi websocket on {host!r} without an API key: anyone who reaches it "
                "could drive the policy. Set PIGEY_VLA_API_KEY (clients send 'Authorization: Api-Key <key>') "
                "or bind 127.0.0.1 (PIGEY_VLA_WS_HOST)."
            )
        self.policy = policy
        self.host = host
        self.api_key = api_key or None
        self._server: Server = serve(
            self._handle,
            host,
            port,
            compression=None,
            max_size=max_frame_bytes,
            process_request=self._process_request,
            server_header="pigey-vla-server",
        )
        self.port: int = self._server.socket.getsockname()[1]
        self._thread: threading.Thread | None = None

    # -- lifecycle -----------------------------------------------------------------------------

    def start(self) -> PolicyWebsocketServer:
        """Serve on a background thread; returns self."""
        self._thread = threading.Thread(target=self._server.serve_forever, name="vla-websocket", daemon=True)
        self._thread.start()
        log.info("openpi websocket server on ws://%s:%d", self.host, self.port)
        return self

    def stop(self) -> None:
        """Stop accepting connections and close the open ones (idempotent)."""
        self._server.shutdown()
        if self._thread is not None:
            self._thread.join(timeout=5)
            self._thread = None

    def address(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def __enter__(self) -> PolicyWebsocketServer:
        return self.start()

    def __exit__(self, *exc: Any) -> None:
        self.stop()

    # -- HTTP: health and authentication -------------------------------------------------------

    def _process_request(self, connection: ServerConnection, request: Any) -> Any:
        if request.path == HEALTH_PATH:
            return connection.respond(http.HTTPStatus.OK, "OK\n")
        if self.api_key is not None:
            given = request.headers.get("Authorization", "")
            expected = f"Api-Key {self.api_key}"
            if not hmac.compare_digest(given.encode(), expected.encode()):
                log.warning("refused a connection from %s: missing or wrong API key", connection.remote_address)
                return connection.respond(
                    http.HTTPStatus.UNAUTHORIZED, "send the header 'Authorization: Api-Key <key>'\n"
                )
        return None

    # -- one connection ------------------------------------------------------------------------

    def _handle(self, connection: ServerConnection) -> None:
        peer = connection.remote_address  # unavailable once the socket is closed
        log.info("connection from %s opened", peer)
        metadata = self.policy.metadata
        try:
            connection.send(wire.packb(metadata_dict(metadata)))
        except websockets.ConnectionClosed:
            return
        prev_total_ms: float | None = None
        while True:
            try:
                frame = connection.recv()
            except websockets.ConnectionClosed:
                log.info("connection from %s closed", peer)
                return
            started = time.monotonic()
            try:
                if isinstance(frame, str):
                    raise TypeError("observations must be binary msgpack frames, not text")
                obs = wire.unpackb(frame)
                if not isinstance(obs, dict):
                    raise TypeError(f"an observation must be a msgpack map; got {type(obs).__name__}")
                infer_started = time.monotonic()
                result = dict(self.policy.infer(obs))
                infer_ms = (time.monotonic() - infer_started) * 1e3
                result["actions"] = check_actions(result, metadata)
                timing = {"infer_ms": infer_ms}
                if prev_total_ms is not None:
                    timing["prev_total_ms"] = prev_total_ms
                result["server_timing"] = timing
                connection.send(wire.packb(result))
            except websockets.ConnectionClosed:
                log.info("connection from %s closed", peer)
                return
            except Exception:
                log.exception("inference failed for %s", peer)
                try:
                    connection.send(traceback.format_exc())
                    connection.close(
                        code=CloseCode.INTERNAL_ERROR,
                        reason="Internal server error. Traceback included in previous frame.",
                    )
                except websockets.ConnectionClosed:
                    pass
                return
            prev_total_ms = (time.monotonic() - started) * 1e3
