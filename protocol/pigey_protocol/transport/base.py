"""What a transport provides, seen from a server and from a client.

A transport moves opaque bytes; the codec it names turns them into messages. Servers get
:class:`IncomingCall` objects on the transport's own thread and answer each exactly once.
"""

from __future__ import annotations

import abc
import time
from collections.abc import Callable

from ..codec import Codec

DEFAULT_MAX_PAYLOAD_BYTES = 64 * 1024 * 1024


class IncomingCall(abc.ABC):
    """One request received by a server transport. Answer with exactly one ``reply_*``."""

    def __init__(self, method: str, payload: bytes, timeout_s: float | None, codec: Codec) -> None:
        self.method = method
        self.codec = codec  # how payloads on this call are encoded
        self.payload = payload
        self.received_at = time.monotonic()
        self.deadline = self.received_at + timeout_s if timeout_s is not None else None

    def expired(self) -> bool:
        return self.deadline is not None and time.monotonic() > self.deadline

    @abc.abstractmethod
    def reply_ok(self, payload: bytes) -> None: ...

    @abc.abstractmethod
    def reply_error(self, payload: bytes) -> None: ...


OnCall = Callable[[IncomingCall], None]


class ServerTransport(abc.ABC):
    """Receives calls for one service and hands them to ``on_call``."""

    codec: Codec
    kind: str

    @abc.abstractmethod
    def start(self, namespace: str, service: str, on_call: OnCall) -> None:
        """Begin accepting calls (and announce the service where the transport can)."""

    @abc.abstractmethod
    def stop(self) -> None:
        """Stop accepting calls; idempotent."""

    @abc.abstractmethod
    def address(self) -> str:
        """Where it listens, for humans: ``zenoh:pigey/ns/svc/*`` or ``jsonl:127.0.0.1:7611``."""


class ClientTransport(abc.ABC):
    """Sends one call and waits for its answer."""

    codec: Codec
    kind: str

    @abc.abstractmethod
    def call(self, service: str, method: str, payload: bytes, timeout_s: float) -> tuple[bool, bytes]:
        """Return ``(True, reply bytes)`` or ``(False, error bytes)`` from the service.

        Raises :class:`~pigey_protocol.errors.Unavailable` when nobody answers,
        :class:`~pigey_protocol.errors.RpcTimeout` past ``timeout_s`` (seconds), and
        :class:`~pigey_protocol.errors.TooLarge` for payloads over the transport's limit.
        """

    def close(self) -> None:  # noqa: B027 - optional for transports that hold nothing
        """Release connections; idempotent."""
