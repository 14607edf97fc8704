"""Typed client: ``ServiceClient(spec, transport).call(METHOD, request) -> reply``.

The same client works over zenoh and JSON lines; the transport names its codec. Failures
raise :class:`~pigey_protocol.errors.RpcError` subclasses. Only errors marked ``retryable``
are retried, at most ``retries`` times with exponential backoff.
"""

from __future__ import annotations

import time
from typing import TypeVar, overload

from .codec import CodecError
from .errors import BadRequest, ErrorReply, Internal, RpcError
from .message import Message
from .messages.common import Empty, HealthReply
from .services import HEALTH, MethodSpec, ServiceSpec
from .transport.base import ClientTransport

Req = TypeVar("Req", bound=Message)
Rep = TypeVar("Rep", bound=Message)


class ServiceClient:
    """Calls one service. Thread-safe if the transport is (both built-in transports are)."""

    def __init__(
        self,
        spec: ServiceSpec,
        transport: ClientTransport,
        *,
        timeout_s: float | None = None,
        retries: int = 0,
        backoff_s: float = 0.2,
    ) -> None:
        self.spec = spec
        self.transport = transport
        self.timeout_s = timeout_s  # overrides each method's default deadline when set
        self.retries = retries
        self.backoff_s = backoff_s

    @overload
    def call(
        self, method: MethodSpec[Req, Rep], request: Req | None = None, *, timeout_s: float | None = None
    ) -> Rep: ...

    @overload
    def call(self, method: str, request: Message | None = None, *, timeout_s: float | None = None) -> Message: ...

    def call(self, method, request=None, *, timeout_s=None):
        """Call ``method`` with ``request`` (omit it for methods taking :class:`Empty`)."""
        spec = self.spec.method(method) if isinstance(method, str) else method
        if not self.spec.has(spec.name):
            raise BadRequest(f"method {spec.name!r} is not part of service {self.spec.name}")
        if request is None:
            request = spec.request()
        if not isinstance(request, spec.request):
            raise TypeError(f"{self.spec.name}.{spec.name} takes {spec.request.__name__}, got {type(request).__name__}")
        codec = self.transport.codec
        payload = codec.encode(request)
        deadline_s = timeout_s if timeout_s is not None else (self.timeout_s or spec.timeout_s)
        attempt = 0
        while True:
            try:
                return self._call_once(spec, payload, deadline_s)
            except RpcError as err:
                if not err.retryable or attempt >= self.retries:
                    raise
                time.sleep(self.backoff_s * (2**attempt))
                attempt += 1

    def _call_once(self, spec: MethodSpec, payload: bytes, timeout_s: float) -> Message:
        codec = self.transport.codec
        ok, data = self.transport.call(self.spec.name, spec.name, payload, timeout_s)
        if ok:
            try:
                return codec.decode(data, spec.reply)
            except CodecError as exc:
                raise Internal(f"{self.spec.name}.{spec.name} sent a reply that does not decode: {exc}") from exc
        try:
            error = codec.decode(data, ErrorReply)
        except CodecError as exc:
            raise Internal(f"{self.spec.name}.{spec.name} sent an error that does not decode: {exc}") from exc
        raise RpcError.from_reply(error)

    def health(self, timeout_s: float = 5.0) -> tuple[HealthReply, float]:
        """The service's health and the round-trip time in seconds."""
        started = time.perf_counter()
        reply = self.call(HEALTH, Empty(), timeout_s=timeout_s)
        return reply, time.perf_counter() - started

    def close(self) -> None:
        self.transport.close()
