"""JSON lines over TCP: one JSON object per line, for clients that cannot run zenoh.

Request::  {"id": 7, "method": "pick", "params": {"label": "cup"}, "timeout_ms": 30000, "service": "tamp", "token": "…"}
Reply::    {"id": 7, "result": {...}}   or   {"id": 7, "error": {"code": "...", "message": "...", "retryable": false}}

``params`` defaults to ``{}``; ``service`` and ``timeout_ms`` are optional. Several requests
may be in flight on one connection; replies carry the request's ``id`` and may come in any
order. A line that is not a valid envelope is answered with ``"id": null`` and ``bad_request``;
a line over the size limit is answered with ``too_large`` and the connection is closed (the
stream cannot be resynchronised). Arrays travel as ``{"__ndarray__": true, "dtype", "shape",
"data": base64}``.

Resources and access: a server with a shared secret (``token``) answers only requests whose
``token`` matches (others get ``refused``; the connection is closed after
:data:`MAX_AUTH_FAILURES`), and refuses to listen beyond loopback without one. At most
``max_connections`` clients are served at once (one more gets ``busy`` and is closed), and a
connection with nothing in flight that sends no complete line for ``idle_timeout_s`` seconds is
closed.
"""

from __future__ import annotations

import hmac
import ipaddress
import itertools
import logging
import socket
import threading
import time
from typing import Any

import msgspec

from ..codec import JSON
from ..errors import (
    BadRequest,
    Busy,
    NotFound,
    PigeyProtocolError,
    Refused,
    RpcError,
    RpcTimeout,
    TooLarge,
    Unavailable,
)
from .base import DEFAULT_MAX_PAYLOAD_BYTES, ClientTransport, IncomingCall, OnCall, ServerTransport

log = logging.getLogger(__name__)

DEFAULT_MAX_CONNECTIONS = 64
DEFAULT_IDLE_TIMEOUT_S = 300.0
MAX_AUTH_FAILURES = 3


class InsecureBind(PigeyProtocolError):
    """A JSON-lines server was asked to listen beyond loopback without a shared secret."""


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback addresses; a host name counts as exposed (it may resolve anywhere)."""
    bare = host.strip("[]").lower()
    if bare == "localhost":
        return True
    try:
        return ipaddress.ip_address(bare).is_loopback
    except ValueError:
        return False


class _RequestEnvelope(msgspec.Struct, forbid_unknown_fields=True):
    id: int | str
    method: str
    params: msgspec.Raw = msgspec.Raw(b"{}")
    timeout_ms: int | None = None
    service: str | None = None
    token: str | None = None


_ABSENT = msgspec.Raw(b"")


class _ReplyEnvelope(msgspec.Struct):
    id: int | str | None
    result: msgspec.Raw = _ABSENT  # empty when absent
    error: msgspec.Raw = _ABSENT


_decode_request = msgspec.json.Decoder(_RequestEnvelope).decode
_decode_reply = msgspec.json.Decoder(_ReplyEnvelope).decode
_encode_json = msgspec.json.encode


def _reply_line(request_id: Any, field: bytes, body: bytes) -> bytes:
    return b'{"id":' + _encode_json(request_id) + b',"' + field + b'":' + body + b"}\n"


class _Connection:
    """One accepted client socket: reads lines, writes replies under a lock."""

    def __init__(self, sock: socket.socket, server: JsonLinesServerTransport) -> None:
        self.sock = sock
        self.server = server
        self.write_lock = threading.Lock()
        self.closed = False
        self.in_flight = 0  # calls dispatched and not yet answered
        self.last_active = time.monotonic()
        self.auth_failures = 0

    def send(self, data: bytes) -> None:
        with self.write_lock:
            if self.closed:
                return
            try:
                self.sock.sendall(data)
            except OSError:
                self.closed = True

    def error(self, request_id: Any, err: RpcError) -> None:
        self.send(_reply_line(request_id, b"error", JSON.encode(err.to_reply())))

    def serve(self) -> None:
        """Read lines until EOF, an oversize line, too many bad tokens, or the idle timeout."""
        server = self.server
        limit, idle = server.max_payload_bytes, server.idle_timeout_s
        buf, scanned = bytearray(), 0
        self.sock.settimeout(idle)
        try:
            while not server.stopping and not self.closed:
                newline = buf.find(b"\n", scanned)
                if newline >= 0:
                    line = bytes(buf[: newline + 1])
                    del buf[: newline + 1]
                    scanned = 0
                    if len(line) > limit + 1:
                        self.error(None, TooLarge(f"line exceeds the {limit}-byte limit; closing the connection"))
                        break
                    self.last_active = time.monotonic()
                    if line.strip() and not self._handle(line):
                        break
                    continue
                scanned = len(buf)
                if len(buf) > limit:
                    self.error(None, TooLarge(f"line exceeds the {limit}-byte limit; closing the connection"))
                    break
                try:
                    chunk = self.sock.recv(1 << 16)
                except TimeoutError:
                    chunk = None
                if chunk == b"":
                    if buf.strip():
                        self._handle(bytes(buf))
                    break
                if chunk:
                    buf += chunk
                if idle is not None and self.idle_for() > idle:
                    log.info("closing an idle JSON-lines connection to %s", server.service)
                    break
        except OSError:
            pass
        finally:
            self.close()

    def idle_for(self) -> float:
        """Seconds since the last complete line or reply, 0 while a call is in flight."""
        with self.write_lock:
            return 0.0 if self.in_flight else time.monotonic() - self.last_active

    def _handle(self, line: bytes) -> bool:
        """Dispatch one line; False when the connection must close (too many bad tokens)."""
        try:
            env = _decode_request(line)
        except (msgspec.ValidationError, msgspec.DecodeError) as exc:
            self.error(_guess_id(line), BadRequest(f"invalid JSON-lines request: {exc}"))
            return True
        expected = self.server.token
        if expected is not None and not hmac.compare_digest((env.token or "").encode(), expected.encode()):
            self.auth_failures += 1
            self.error(env.id, Refused('missing or wrong token: send the server\'s shared secret as "token"'))
            return self.auth_failures < MAX_AUTH_FAILURES
        self.auth_failures = 0  # counted in a row
        if env.service is not None and env.service != self.server.service:
            self.error(env.id, NotFound(f"this endpoint serves {self.server.service!r}, not {env.service!r}"))
            return True
        timeout_s = env.timeout_ms / 1000.0 if env.timeout_ms is not None and env.timeout_ms >= 0 else None
        assert self.server.on_call is not None
        with self.write_lock:
            self.in_flight += 1
        self.server.on_call(_JsonlCall(self, env.id, env.method, bytes(env.params), timeout_s))
        return True

    def answered(self, data: bytes) -> None:
        """Send one call's reply and count it done."""
        with self.write_lock:
            self.in_flight -= 1
            self.last_active = time.monotonic()
        self.send(data)

    def close(self) -> None:
        with self.write_lock:
            self.closed = True
        try:
            self.sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self.sock.close()
        self.server.forget(self)


def _guess_id(line: bytes) -> Any:
    try:
        obj = msgspec.json.decode(line)
    except (msgspec.DecodeError, ValueError):
        return None
    request_id = obj.get("id") if isinstance(obj, dict) else None
    return request_id if isinstance(request_id, (int, str)) and not isinstance(request_id, bool) else None


class _JsonlCall(IncomingCall):
    def __init__(self, conn: _Connection, request_id: Any, method: str, payload: bytes, timeout_s: float | None):
        super().__init__(method, payload, timeout_s, JSON)
        self._conn = conn
        self._id = request_id

    def reply_ok(self, payload: bytes) -> None:
        self._conn.answered(_reply_line(self._id, b"result", payload))

    def reply_error(self, payload: bytes) -> None:
        self._conn.answered(_reply_line(self._id, b"error", payload))


class JsonLinesServerTransport(ServerTransport):
    """Listens on ``host:port`` (port 0 picks a free one; see :meth:`port`).

    ``token``: the shared secret every request must carry (required off loopback; :class:`InsecureBind`
    otherwise); ``max_connections``: clients served at once; ``idle_timeout_s``: a connection with
    nothing in flight is closed after this many seconds without a complete line (None: never).
    """

    codec = JSON
    kind = "jsonl"

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 0,
        *,
        max_payload_bytes: int = DEFAULT_MAX_PAYLOAD_BYTES,
        token: str | None = None,
        max_connections: int = DEFAULT_MAX_CONNECTIONS,
        idle_timeout_s: float | None = DEFAULT_IDLE_TIMEOUT_S,
    ):
        if not token and not is_loopback(host):
            raise InsecureBind(
                f"refusing to serve JSON lines on {host!r} without a shared secret: anyone who reaches it could "
                'call the service. Set PIGEY_JSONL_TOKEN (clients send it as "token") or bind 127.0.0.1.'
            )
        if max_connections < 1:
            raise ValueError("max_connections must be at least 1")
        self.host = host
        self.requested_port = port
        self.max_payload_bytes = max_payload_bytes
        self.token = token or None
        self.max_connections = max_connections
        self.idle_timeout_s = idle_timeout_s
        self.service = ""
        self.on_call: OnCall | None = None
        self.stopping = False
        self._listener: socket.socket | None = None
        self._conns: set[_Connection] = set()
        self._lock = threading.Lock()

    @property
    def port(self) -> int:
        if self._listener is None:
            raise RuntimeError("the JSON-lines transport is not started")
        return self._listener.getsockname()[1]

    def start(self, namespace: str, service: str, on_call: OnCall) -> None:
        self.service = service
        self.on_call = on_call
        listener = socket.create_server((self.host, self.requested_port), reuse_port=False)
        listener.settimeout(0.5)
        self._listener = listener
        threading.Thread(target=self._accept_loop, name=f"jsonl-accept-{service}", daemon=True).start()

    def _accept_loop(self) -> None:
        assert self._listener is not None
        listener = self._listener
        while not self.stopping:
            try:
                sock, _ = listener.accept()
            except TimeoutError:
                continue
            except OSError:
                break
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            conn = _Connection(sock, self)
            with self._lock:
                full = len(self._conns) >= self.max_connections
                if not full:
                    self._conns.add(conn)
            if full:
                log.warning(
                    "refused a JSON-lines connection to %s: %d already open", self.service, self.max_connections
                )
                sock.settimeout(1.0)
                conn.error(None, Busy(f"{self.max_connections} connections are open (the limit); try again later"))
                conn.close()
                continue
            threading.Thread(target=conn.serve, name=f"jsonl-conn-{self.service}", daemon=True).start()

    def forget(self, conn: _Connection) -> None:
        with self._lock:
            self._conns.discard(conn)

    def stop(self) -> None:
        self.stopping = True
        if self._listener is not None:
            self._listener.close()
        with self._lock:
            conns = list(self._conns)
        for conn in conns:
            conn.close()

    def address(self) -> str:
        return f"jsonl:{self.host}:{self.port if self._listener else self.requested_port}"


class _Pending:
    __slots__ = ("body", "event", "ok")

    def __init__(self) -> None:
        self.event = threading.Event()
        self.ok = False
        self.body: bytes | None = None


class JsonLinesClientTransport(ClientTransport):
    """Calls the one service listening at ``host:port``. Thread-safe; calls are multiplexed."""

    codec = JSON
    kind = "jsonl"

    def __init__(
        self,
        host: str,
        port: int,
        *,
        connect_timeout_s: float = 2.0,
        max_payload_bytes: int = DEFAULT_MAX_PAYLOAD_BYTES,
        token: str | None = None,
    ) -> None:
        self.host = host
        self.port = port
        self._token = b',"token":' + _encode_json(token) if token else b""
        self._connect_timeout = connect_timeout_s
        self._max_payload = max_payload_bytes
        self._ids = itertools.count(1)
        self._lock = threading.Lock()
        self._write_lock = threading.Lock()
        self._sock: socket.socket | None = None
        self._pending: dict[int, _Pending] = {}

    def _connect(self, timeout_s: float) -> socket.socket:
        with self._lock:
            if self._sock is not None:
                return self._sock
            try:
                sock = socket.create_connection((self.host, self.port), timeout=min(timeout_s, self._connect_timeout))
            except OSError as exc:
                raise Unavailable(
                    f"nothing answers at {self.host}:{self.port} ({exc.strerror or exc}); is the service running?",
                    retryable=True,
                ) from None
            sock.settimeout(None)
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self._sock = sock
            threading.Thread(target=self._read_loop, args=(sock,), name="jsonl-client-reader", daemon=True).start()
            return sock

    def _read_loop(self, sock: socket.socket) -> None:
        reader = sock.makefile("rb", buffering=1 << 16)
        try:
            while True:
                line = reader.readline(self._max_payload + 1)
                if not line or not line.endswith(b"\n"):
                    break
                try:
                    env = _decode_reply(line)
                except (msgspec.ValidationError, msgspec.DecodeError):
                    log.warning("ignoring an undecodable reply line from %s:%s", self.host, self.port)
                    continue
                with self._lock:
                    pending = self._pending.pop(env.id, None) if isinstance(env.id, int) else None
                if pending is None:
                    if len(env.error):
                        log.warning("error reply without a matching request: %s", bytes(env.error)[:500])
                    continue
                pending.ok = len(env.result) > 0
                pending.body = bytes(env.result) if pending.ok else bytes(env.error)
                pending.event.set()
        except OSError:
            pass
        finally:
            self._drop_connection(sock)

    def _drop_connection(self, sock: socket.socket) -> None:
        with self._lock:
            if self._sock is sock:
                self._sock = None
            orphans = list(self._pending.values())
            self._pending.clear()
        try:
            sock.close()
        except OSError:
            pass
        for pending in orphans:
            pending.event.set()  # body stays None: the connection was lost

    def call(self, service: str, method: str, payload: bytes, timeout_s: float) -> tuple[bool, bytes]:
        if len(payload) > self._max_payload:
            raise TooLarge(f"request of {len(payload)} bytes exceeds the {self._max_payload}-byte limit")
        sock = self._connect(timeout_s)
        request_id = next(self._ids)
        pending = _Pending()
        with self._lock:
            self._pending[request_id] = pending
        line = (
            b'{"id":%d,"service":%s,"method":%s,"timeout_ms":%d%s,"params":'
            % (request_id, _encode_json(service), _encode_json(method), int(timeout_s * 1000), self._token)
            + payload
            + b"}\n"
        )
        try:
            with self._write_lock:
                sock.sendall(line)
        except OSError as exc:
            with self._lock:
                self._pending.pop(request_id, None)
            self._drop_connection(sock)
            raise Unavailable(f"connection to {self.host}:{self.port} failed while sending: {exc}") from None
        if not pending.event.wait(timeout_s):
            with self._lock:
                self._pending.pop(request_id, None)
            raise RpcTimeout(f"{service}.{method} did not answer within {timeout_s:.1f} s (the call may have run)")
        if pending.body is None:
            raise Unavailable(
                f"connection to {self.host}:{self.port} closed before {service}.{method} answered "
                "(the call may have run)",
                retryable=False,
            )
        return pending.ok, pending.body

    def close(self) -> None:
        with self._lock:
            sock = self._sock
        if sock is not None:
            try:
                sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            self._drop_connection(sock)


__all__ = ["InsecureBind", "JsonLinesClientTransport", "JsonLinesServerTransport", "is_loopback"]
