"""Typed errors: what goes on the wire when a call fails, and the exceptions clients raise.

Every reply is either the method's declared reply type or an :class:`ErrorReply`
``{code, message, retryable}``. Client code sees an :class:`RpcError` subclass chosen by
the code, so ``except Unavailable:`` reads as what it means.
"""

from __future__ import annotations

import enum

import msgspec


class ErrorCode(enum.StrEnum):
    """Why a call failed. The string values are the wire form."""

    BAD_REQUEST = "bad_request"  # the payload does not decode or validate; fix the request
    NOT_FOUND = "not_found"  # unknown method (or a named thing the service does not have)
    UNAVAILABLE = "unavailable"  # nobody serves this, or the method is not built yet
    TIMEOUT = "timeout"  # no reply within the caller's deadline; the call may have run
    INTERNAL = "internal"  # the handler failed; a bug or a broken backend
    REFUSED = "refused"  # understood but refused: a safety limit or a precondition
    CANCELLED = "cancelled"  # stopped by a cancel/stop request while running
    TOO_LARGE = "too_large"  # the payload exceeds the transport's size limit
    BUSY = "busy"  # the service's queue is full; try again later


# Codes for which repeating the same call is safe and may succeed.
_RETRYABLE_BY_DEFAULT = {ErrorCode.UNAVAILABLE, ErrorCode.BUSY}


class ErrorReply(msgspec.Struct, kw_only=True, forbid_unknown_fields=True):
    """The wire form of a failed call."""

    code: ErrorCode
    message: str
    retryable: bool = False


class PigeyProtocolError(Exception):
    """Root of every exception raised by ``pigey_protocol``."""


class CodecError(PigeyProtocolError, ValueError):
    """A value cannot be encoded, or bytes cannot be decoded into the expected type."""


class RpcError(PigeyProtocolError):
    """A call failed with a typed error. Subclasses exist for each :class:`ErrorCode`.

    Raise one from a handler to answer with that code; clients receive the same type.
    """

    code: ErrorCode = ErrorCode.INTERNAL

    def __init__(self, message: str, *, retryable: bool | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.retryable = (self.code in _RETRYABLE_BY_DEFAULT) if retryable is None else retryable

    def to_reply(self) -> ErrorReply:
        return ErrorReply(code=self.code, message=self.message, retryable=self.retryable)

    @staticmethod
    def from_reply(reply: ErrorReply) -> RpcError:
        cls = _ERROR_CLASSES.get(reply.code, Internal)
        return cls(reply.message, retryable=reply.retryable)

    def __str__(self) -> str:
        return f"{self.code.value}: {self.message}"

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.message!r}, retryable={self.retryable})"


class BadRequest(RpcError):
    code = ErrorCode.BAD_REQUEST


class NotFound(RpcError):
    code = ErrorCode.NOT_FOUND


class Unavailable(RpcError):
    code = ErrorCode.UNAVAILABLE


class RpcTimeout(RpcError):
    code = ErrorCode.TIMEOUT


class Internal(RpcError):
    code = ErrorCode.INTERNAL


class Refused(RpcError):
    code = ErrorCode.REFUSED


class Cancelled(RpcError):
    code = ErrorCode.CANCELLED


class TooLarge(RpcError):
    code = ErrorCode.TOO_LARGE


class Busy(RpcError):
    code = ErrorCode.BUSY


_ERROR_CLASSES: dict[ErrorCode, type[RpcError]] = {
    cls.code: cls
    for cls in (BadRequest, NotFound, Unavailable, RpcTimeout, Internal, Refused, Cancelled, TooLarge, Busy)
}
