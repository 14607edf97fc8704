"""pigey_protocol: typed messages, one codec, and two transports for the Pigey services.

Small and dependency-light (msgspec, numpy, eclipse-zenoh), so any program can talk to a
Pigey stack without installing the services::

    from pigey_protocol import ServiceClient, services, transport
    from pigey_protocol.messages.tamp import PickRequest

    session = transport.open_session(transport.ZenohConfig(connect=("tcp/127.0.0.1:7447",)))
    tamp = ServiceClient(services.tamp.SPEC, transport.ZenohClientTransport(session, "default"))
    result = tamp.call(services.tamp.PICK, PickRequest(label="cup"))
"""

from . import codec, errors, keys, messages, services, transport
from .client import ServiceClient
from .codec import JSON, MSGPACK
from .errors import (
    BadRequest,
    Busy,
    Cancelled,
    CodecError,
    ErrorCode,
    ErrorReply,
    Internal,
    NotFound,
    PigeyProtocolError,
    Refused,
    RpcError,
    RpcTimeout,
    TooLarge,
    Unavailable,
)
from .message import Array, ArraySpec, Message
from .server import VERSION, ServiceServer
from .services import SERVICES, MethodSpec, ServiceSpec, service_spec

__version__ = VERSION

__all__ = [
    "JSON",
    "MSGPACK",
    "SERVICES",
    "Array",
    "ArraySpec",
    "BadRequest",
    "Busy",
    "Cancelled",
    "CodecError",
    "ErrorCode",
    "ErrorReply",
    "Internal",
    "Message",
    "MethodSpec",
    "NotFound",
    "PigeyProtocolError",
    "Refused",
    "RpcError",
    "RpcTimeout",
    "ServiceClient",
    "ServiceServer",
    "ServiceSpec",
    "TooLarge",
    "Unavailable",
    "codec",
    "errors",
    "keys",
    "messages",
    "service_spec",
    "services",
    "transport",
]
