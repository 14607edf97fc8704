"""Transports: zenoh (default, msgpack) and JSON lines over TCP. Same client/server API."""

from .base import ClientTransport, IncomingCall, ServerTransport
from .jsonl import InsecureBind, JsonLinesClientTransport, JsonLinesServerTransport, is_loopback
from .zenoh import (
    ZenohClientTransport,
    ZenohConfig,
    ZenohConfigError,
    ZenohServerTransport,
    live_services,
    open_session,
)

__all__ = [
    "ClientTransport",
    "IncomingCall",
    "InsecureBind",
    "JsonLinesClientTransport",
    "JsonLinesServerTransport",
    "ServerTransport",
    "ZenohClientTransport",
    "ZenohConfig",
    "ZenohConfigError",
    "ZenohServerTransport",
    "is_loopback",
    "live_services",
    "open_session",
]
