"""The JSON-lines wire format as a non-Python client sees it: raw lines over a TCP socket."""

from __future__ import annotations

import json
import socket

import pytest
from pigey_protocol.server import ServiceServer
from pigey_protocol.services import tamp
from pigey_protocol.testing import serve_in_thread
from pigey_protocol.transport import JsonLinesServerTransport
from test_rpc_contract import TampCore


@pytest.fixture
def jsonl_server():
    transport = JsonLinesServerTransport("127.0.0.1", 0, max_payload_bytes=64 * 1024)
    server = ServiceServer(tamp.SPEC, TampCore(), [transport], namespace="wire")
    with serve_in_thread(server):
        yield transport.port


class LineClient:
    def __init__(self, port: int):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=5)
        self.reader = self.sock.makefile("rb")

    def send(self, raw: bytes) -> None:
        self.sock.sendall(raw)

    def recv(self) -> dict:
        line = self.reader.readline()
        assert line.endswith(b"\n"), line
        return json.loads(line)

    def close(self):
        self.sock.close()


def test_documented_request_and_reply_shapes(jsonl_server):
    c = LineClient(jsonl_server)
    c.send(b'{"id": 7, "method": "pick", "params": {"label": "cup"}}\n')
    reply = c.recv()
    assert reply["id"] == 7 and reply["result"]["success"] is True and reply["result"]["failure"] is None
    c.send(b'{"id": "health-1", "method": "health"}\n')  # params default to {}
    assert c.recv()["result"]["service"] == "tamp"
    c.close()


@pytest.mark.parametrize(
    "line, fragment",
    [
        (b"this is not json\n", "invalid JSON-lines request"),
        (b"[1, 2, 3]\n", "invalid JSON-lines request"),
        (b'{"method": "pick"}\n', "missing required field `id`"),
        (b'{"id": 1, "method": "pick", "params": {"label": 3}}\n', "$.label"),
        (b'{"id": 1, "method": "pick", "extra": true}\n', "unknown field `extra`"),
        (b'{"id": 1, "method": "pick", "params": {"label": "cup"}, "service": "perception"}\n', "serves 'tamp'"),
    ],
)
def test_garbage_lines_get_typed_errors_and_the_connection_keeps_working(jsonl_server, line, fragment):
    c = LineClient(jsonl_server)
    c.send(line)
    reply = c.recv()
    assert reply["error"]["code"] in {"bad_request", "not_found"}
    assert fragment in reply["error"]["message"]
    c.send(b'{"id": 2, "method": "pick", "params": {"label": "cup"}}\n')
    reply = c.recv()
    assert reply["id"] == 2 and reply["result"]["success"] is True
    c.close()


def test_several_requests_in_flight_are_answered_by_id(jsonl_server):
    c = LineClient(jsonl_server)
    c.send(b"".join(b'{"id": %d, "method": "pick", "params": {"label": "cup"}}\n' % i for i in range(1, 21)))
    ids = {c.recv()["id"] for _ in range(20)}
    assert ids == set(range(1, 21))
    c.close()


def test_an_over_long_line_is_refused_and_the_server_survives(jsonl_server):
    c = LineClient(jsonl_server)
    c.send(b'{"id": 1, "method": "pick", "params": {"label": "' + b"x" * 100_000 + b'"}}\n')
    reply = c.recv()
    assert reply["id"] is None and reply["error"]["code"] == "too_large"
    c.close()
    fresh = LineClient(jsonl_server)
    fresh.send(b'{"id": 3, "method": "pick", "params": {"label": "cup"}}\n')
    assert fresh.recv()["result"]["success"] is True
    fresh.close()


def test_client_disconnecting_mid_call_does_not_hurt_the_server(jsonl_server):
    c = LineClient(jsonl_server)
    c.send(b'{"id": 1, "method": "pick", "params": {"label": "sleep:0.3"}}\n')
    c.close()
    fresh = LineClient(jsonl_server)
    fresh.send(b'{"id": 2, "method": "pick", "params": {"label": "cup"}}\n')
    assert fresh.recv()["result"]["success"] is True
    fresh.close()
