"""The JSON-lines wire format as a non-Python client sees it: raw lines over a TCP socket."""

from __future__ import annotations

import json
import socket

import pytest
from pigey_protocol.server import ServiceServer
from pigey_protocol.services import tamp
from pigey_protocol.testing import serve_in_thread
from pigey_protocol.transport import InsecureBind, JsonLinesClientTransport, JsonLinesServerTransport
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


def _serve(**kw):
    transport = JsonLinesServerTransport("127.0.0.1", 0, max_payload_bytes=64 * 1024, **kw)
    return transport, serve_in_thread(ServiceServer(tamp.SPEC, TampCore(), [transport], namespace="wire"))


def test_a_non_loopback_bind_without_a_shared_secret_is_refused():
    with pytest.raises(InsecureBind, match="PIGEY_JSONL_TOKEN"):
        JsonLinesServerTransport("0.0.0.0", 0)
    JsonLinesServerTransport("0.0.0.0", 0, token="a-long-shared-secret")  # with one it may


def test_with_a_token_only_requests_that_carry_it_are_answered():
    transport, serving = _serve(token="a-long-shared-secret")
    with serving:
        c = LineClient(transport.port)
        c.send(b'{"id": 1, "method": "health"}\n')
        reply = c.recv()
        assert reply["error"]["code"] == "refused" and "token" in reply["error"]["message"]
        c.send(b'{"id": 2, "method": "health", "token": "a-long-shared-secret"}\n')
        assert c.recv()["result"]["service"] == "tamp"
        for i in range(3):  # MAX_AUTH_FAILURES wrong tokens in a row: the connection is closed
            c.send(b'{"id": %d, "method": "health", "token": "wrong"}\n' % (10 + i))
            assert c.recv()["error"]["code"] == "refused"
        assert c.reader.readline() == b""
        c.close()
        client = JsonLinesClientTransport("127.0.0.1", transport.port, token="a-long-shared-secret")
        ok, _ = client.call("tamp", "health", b"{}", 5.0)
        client.close()
        assert ok


def test_connections_beyond_the_cap_get_busy_and_idle_ones_are_closed():
    transport, serving = _serve(max_connections=3, idle_timeout_s=1.0)
    with serving:
        held = [LineClient(transport.port) for _ in range(3)]
        for i, c in enumerate(held):  # each one served
            c.send(b'{"id": %d, "method": "health"}\n' % i)
            assert c.recv()["result"]["service"] == "tamp"
        extra = LineClient(transport.port)
        assert extra.recv()["error"]["code"] == "busy" and extra.reader.readline() == b""
        extra.close()
        for c in held:  # idle past 1 s: closed by the server (the read ends), generously bounded
            c.sock.settimeout(20)
            assert c.reader.readline() == b""
            c.close()
        after = LineClient(transport.port)  # the slots are free again
        after.send(b'{"id": 9, "method": "health"}\n')
        assert after.recv()["result"]["service"] == "tamp"
        after.close()
