"""Zenoh transport: one queryable per service at ``pigey/<ns>/<service>/*``, msgpack payloads.

Sessions use explicit endpoints with multicast scouting off, so traffic stays where it is
configured (loopback by default). Each served service declares a liveliness token at
``pigey/<ns>/<service>`` for discovery. A query that matches no queryable finishes at once
with no reply, which the client reports as ``unavailable``; one that outlives its timeout gets
zenoh's own ``Timeout`` error reply, reported as ``timeout``.
"""

from __future__ import annotations

import dataclasses
import json
import re
import threading
import time
from typing import Literal

import zenoh

from .. import keys
from ..codec import MSGPACK
from ..errors import PigeyProtocolError, RpcTimeout, TooLarge, Unavailable
from .base import DEFAULT_MAX_PAYLOAD_BYTES, ClientTransport, IncomingCall, OnCall, ServerTransport

Mode = Literal["peer", "client", "router"]
_ENDPOINT = re.compile(r"^(tcp|udp|tls|quic|ws|unixsock-stream)/\S+$")
_TIMEOUT_PARAM = "timeout_ms"


class ZenohConfigError(PigeyProtocolError, ValueError):
    """The zenoh settings are invalid or the session cannot be opened with them."""


@dataclasses.dataclass(frozen=True)
class ZenohConfig:
    """How to open a zenoh session.

    ``connect``/``listen`` are zenoh endpoints such as ``tcp/127.0.0.1:7447``. ``config_file``
    is a full zenoh JSON5 configuration (TLS, access control) that the fields here override.
    In ``client`` mode all traffic goes through the router(s) in ``connect``; ``peer`` mode
    also opens direct links between peers that ``listen``.
    """

    mode: Mode = "client"
    connect: tuple[str, ...] = ("tcp/127.0.0.1:7447",)
    listen: tuple[str, ...] = ()
    multicast_scouting: bool = False
    config_file: str | None = None

    def __post_init__(self) -> None:
        if self.mode not in ("peer", "client", "router"):
            raise ZenohConfigError(f"zenoh mode {self.mode!r} unknown; use peer, client or router")
        for endpoint in (*self.connect, *self.listen):
            if not _ENDPOINT.match(endpoint):
                raise ZenohConfigError(
                    f"zenoh endpoint {endpoint!r} is not of the form PROTOCOL/ADDRESS, e.g. tcp/127.0.0.1:7447"
                )
        if self.mode == "client" and not self.connect:
            raise ZenohConfigError("zenoh client mode needs at least one connect endpoint (a router)")

    def to_zenoh(self) -> zenoh.Config:
        cfg = zenoh.Config.from_file(self.config_file) if self.config_file else zenoh.Config()
        cfg.insert_json5("mode", json.dumps(self.mode))
        cfg.insert_json5("connect/endpoints", json.dumps(list(self.connect)))
        cfg.insert_json5("listen/endpoints", json.dumps(list(self.listen)))
        cfg.insert_json5("scouting/multicast/enabled", json.dumps(self.multicast_scouting))
        return cfg


def open_session(config: ZenohConfig, *, attempts: int = 1, retry_delay_s: float = 0.5) -> zenoh.Session:
    """Open a session; retries ``attempts`` times (a router may still be starting)."""
    last: Exception | None = None
    for attempt in range(max(1, attempts)):
        try:
            return zenoh.open(config.to_zenoh())
        except zenoh.ZError as exc:
            last = exc
            if attempt + 1 < attempts:
                time.sleep(retry_delay_s)
    where = ", ".join(config.connect) or "(no connect endpoints)"
    raise ZenohConfigError(
        f"cannot open a zenoh {config.mode} session connecting to {where}: {last}. "
        "Is the router running (`pigey up` starts one) and are PIGEY_ZENOH_CONNECT/LISTEN right?"
    )


class _ZenohCall(IncomingCall):
    def __init__(self, query: zenoh.Query, method: str, payload: bytes, timeout_s: float | None) -> None:
        super().__init__(method, payload, timeout_s, MSGPACK)
        self._query = query
        self._lock = threading.Lock()
        self._answered = False

    def _send(self, payload: bytes, ok: bool) -> None:
        with self._lock:
            if self._answered:
                return
            self._answered = True
            try:
                if ok:
                    self._query.reply(self._query.key_expr, payload)
                else:
                    self._query.reply_err(payload)
            finally:
                self._query.drop()

    def reply_ok(self, payload: bytes) -> None:
        self._send(payload, True)

    def reply_error(self, payload: bytes) -> None:
        self._send(payload, False)


class ZenohServerTransport(ServerTransport):
    """Serves one service on an open session (the session is not owned: close it yourself)."""

    codec = MSGPACK
    kind = "zenoh"

    def __init__(self, session: zenoh.Session, *, max_payload_bytes: int = DEFAULT_MAX_PAYLOAD_BYTES) -> None:
        self._session = session
        self._max_payload = max_payload_bytes
        self._queryable: zenoh.Queryable | None = None
        self._token: zenoh.LivelinessToken | None = None
        self._key = ""
        self._on_call: OnCall | None = None

    def start(self, namespace: str, service: str, on_call: OnCall) -> None:
        keys.check_chunk(namespace, "namespace")
        keys.check_chunk(service, "service name")
        self._on_call = on_call
        self._key = keys.service_queryable_key(namespace, service)
        self._queryable = self._session.declare_queryable(self._key, self._receive)
        self._token = self._session.liveliness().declare_token(keys.liveliness_key(namespace, service))

    def _receive(self, query: zenoh.Query) -> None:
        # Runs on a zenoh thread: only decode the envelope and hand over.
        method = str(query.key_expr).rsplit("/", 1)[-1]
        payload = query.payload.to_bytes() if query.payload is not None else b""
        timeout_s = None
        raw_timeout = query.parameters.get(_TIMEOUT_PARAM)
        if raw_timeout:
            try:
                timeout_s = max(0.0, float(raw_timeout) / 1000.0)
            except ValueError:
                timeout_s = None
        call = _ZenohCall(query, method, payload, timeout_s)
        if len(payload) > self._max_payload:
            call.reply_error(
                MSGPACK.encode(
                    TooLarge(f"payload of {len(payload)} bytes exceeds the {self._max_payload}-byte limit").to_reply()
                )
            )
            return
        assert self._on_call is not None
        self._on_call(call)

    def stop(self) -> None:
        if self._token is not None:
            self._token.undeclare()
            self._token = None
        if self._queryable is not None:
            self._queryable.undeclare()
            self._queryable = None

    def address(self) -> str:
        return f"zenoh:{self._key}"


class ZenohClientTransport(ClientTransport):
    """Calls services in one namespace over an open session (not owned)."""

    codec = MSGPACK
    kind = "zenoh"

    def __init__(
        self, session: zenoh.Session, namespace: str, *, max_payload_bytes: int = DEFAULT_MAX_PAYLOAD_BYTES
    ) -> None:
        self._session = session
        self._namespace = keys.check_chunk(namespace, "namespace")
        self._max_payload = max_payload_bytes

    def call(self, service: str, method: str, payload: bytes, timeout_s: float) -> tuple[bool, bytes]:
        if len(payload) > self._max_payload:
            raise TooLarge(f"request of {len(payload)} bytes exceeds the {self._max_payload}-byte limit")
        key = keys.method_key(self._namespace, service, method)
        selector = f"{key}?{_TIMEOUT_PARAM}={int(timeout_s * 1000)}"
        started = time.monotonic()
        try:
            replies = self._session.get(selector, payload=payload, timeout=timeout_s)
        except zenoh.ZError as exc:
            raise Unavailable(f"zenoh cannot send to {key}: {exc}") from exc
        for reply in replies:
            if reply.ok is not None:
                return True, reply.ok.payload.to_bytes()
            data = reply.err.payload.to_bytes()
            if _is_zenoh_timeout(data):
                raise RpcTimeout(f"{service}.{method} did not answer within {timeout_s:.1f} s (the call may have run)")
            return False, data
        elapsed = time.monotonic() - started
        if elapsed >= timeout_s * 0.95:
            raise RpcTimeout(f"{service}.{method} did not answer within {timeout_s:.1f} s (the call may have run)")
        raise Unavailable(
            f"no {service} service answers at {key}; start it (`pigey up` or `pigey serve {service}`) "
            f"and check PIGEY_NAMESPACE={self._namespace} and the zenoh endpoints",
            retryable=True,
        )


def _is_zenoh_timeout(data: bytes) -> bool:
    return data.strip().lower() == b"timeout"


def live_services(session: zenoh.Session, namespace: str, timeout_s: float = 1.0) -> set[str]:
    """Names of the services whose liveliness tokens are present in ``namespace``."""
    found = set()
    for reply in session.liveliness().get(keys.liveliness_pattern(namespace), timeout=timeout_s):
        if reply.ok is not None:
            found.add(str(reply.ok.key_expr).rsplit("/", 1)[-1])
    return found
