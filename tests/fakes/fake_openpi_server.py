"""A fake openpi policy server: openpi's ``WebsocketPolicyServer`` exchange over a real websocket.

It follows ``openpi/src/openpi/serving/websocket_policy_server.py``: metadata frame on connect,
one msgpack observation in, one msgpack dict out with ``actions`` and ``server_timing``, the
traceback as a text frame and close code 1011 when the policy raises, ``GET /healthz`` -> 200,
optional ``Authorization: Api-Key`` check. Encoding is ``openpi_client.msgpack_numpy`` (the
real package), so our server and proxy are checked against openpi's codec, not against
themselves.

The policy is a stand-in, not a model: actions are (chunk, action_dim) with every row equal to
``[joint_position..., gripper_position]`` (padded or cut to ``action_dim``) plus 0.01 x the row
index, so a test can tell its answer came from this observation. A prompt containing ``fail``
makes it raise. Every received observation is kept in ``observations``. Test-only.
"""

from __future__ import annotations

import http
import threading
import time
import traceback
from typing import Any

import numpy as np
import websockets
from openpi_client import msgpack_numpy
from websockets.frames import CloseCode
from websockets.sync.server import serve


class FakeOpenpiServer:
    def __init__(
        self,
        *,
        chunk: int = 15,
        action_dim: int = 8,
        metadata: dict[str, Any] | None = None,
        api_key: str | None = None,
    ) -> None:
        self.chunk = chunk
        self.action_dim = action_dim
        self.metadata = metadata if metadata is not None else {"policy": "fake-pi05-droid", "action_horizon": chunk}
        self.api_key = api_key
        self.observations: list[dict[str, Any]] = []
        self._server = serve(
            self._handler, "127.0.0.1", 0, compression=None, max_size=None, process_request=self._process_request
        )
        self.port = self._server.socket.getsockname()[1]
        self.url = f"ws://127.0.0.1:{self.port}"
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    def __enter__(self) -> FakeOpenpiServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._server.shutdown()
        self._thread.join(timeout=5)

    def _process_request(self, connection, request):
        if request.path == "/healthz":
            return connection.respond(http.HTTPStatus.OK, "OK\n")
        if self.api_key is not None and request.headers.get("Authorization") != f"Api-Key {self.api_key}":
            return connection.respond(http.HTTPStatus.UNAUTHORIZED, "bad key\n")
        return None

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        if "fail" in str(obs.get("prompt", "")):
            raise ValueError("the fake policy was asked to fail")
        state = np.concatenate(
            [np.asarray(obs["observation/joint_position"]), np.asarray(obs["observation/gripper_position"])]
        )
        row = np.zeros(self.action_dim)
        row[: min(len(state), self.action_dim)] = state[: self.action_dim]
        actions = np.tile(row, (self.chunk, 1)) + 0.01 * np.arange(self.chunk)[:, None]
        return {"actions": actions.astype(np.float32)}

    def _handler(self, websocket) -> None:
        packer = msgpack_numpy.Packer()
        websocket.send(packer.pack(self.metadata))
        prev_total_time = None
        while True:
            try:
                start_time = time.monotonic()
                obs = msgpack_numpy.unpackb(websocket.recv())
                self.observations.append(obs)
                infer_time = time.monotonic()
                action = self.infer(obs)
                infer_time = time.monotonic() - infer_time
                action["server_timing"] = {"infer_ms": infer_time * 1000}
                if prev_total_time is not None:
                    action["server_timing"]["prev_total_ms"] = prev_total_time * 1000
                websocket.send(packer.pack(action))
                prev_total_time = time.monotonic() - start_time
            except websockets.ConnectionClosed:
                break
            except Exception:
                websocket.send(traceback.format_exc())
                websocket.close(
                    code=CloseCode.INTERNAL_ERROR,
                    reason="Internal server error. Traceback included in previous frame.",
                )
                break
