"""Helpers for contract tests of services: a private router, a served core, message equality.

Everything binds to loopback on ports chosen at run time; namespaces are random, so tests can
run side by side on one router.
"""

from __future__ import annotations

import contextlib
import socket
import threading
import time
import uuid
from collections.abc import Iterator
from typing import Any, Literal

import numpy as np
import zenoh

from .client import ServiceClient
from .errors import Unavailable
from .message import Message
from .server import ServiceServer
from .services import ServiceSpec
from .transport.base import ClientTransport, ServerTransport
from .transport.jsonl import JsonLinesClientTransport, JsonLinesServerTransport
from .transport.zenoh import ZenohClientTransport, ZenohConfig, ZenohServerTransport, open_session

TransportKind = Literal["zenoh", "jsonl"]
TRANSPORT_KINDS: tuple[TransportKind, ...] = ("zenoh", "jsonl")


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port that was free a moment ago (the OS picks it)."""
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def private_namespace(prefix: str = "test") -> str:
    return f"{prefix}-{uuid.uuid4().hex[:10]}"


@contextlib.contextmanager
def local_router(attempts: int = 5) -> Iterator[str]:
    """Open a zenoh router on a free loopback port; yields its endpoint ``tcp/127.0.0.1:PORT``."""
    last: Exception | None = None
    for _ in range(attempts):
        endpoint = f"tcp/127.0.0.1:{free_port()}"
        try:
            router = open_session(ZenohConfig(mode="router", connect=(), listen=(endpoint,)))
        except Exception as exc:  # noqa: BLE001 - port taken in the meantime; try another
            last = exc
            continue
        try:
            yield endpoint
        finally:
            router.close()
        return
    raise RuntimeError(f"could not open a local zenoh router: {last}")


def client_session(router_endpoint: str) -> zenoh.Session:
    return open_session(ZenohConfig(mode="client", connect=(router_endpoint,)), attempts=5)


@contextlib.contextmanager
def serve_in_thread(server: ServiceServer) -> Iterator[ServiceServer]:
    """Start ``server`` and run its worker loop on a background thread until the block exits."""
    server.start()
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_s": 0.05}, daemon=True)
    thread.start()
    try:
        yield server
    finally:
        server.request_stop()
        thread.join(timeout=10)


@contextlib.contextmanager
def served_service(
    spec: ServiceSpec,
    core: Any,
    kind: TransportKind,
    *,
    router_endpoint: str | None = None,
    namespace: str | None = None,
    backend: str | None = None,
    max_queue: int = 64,
    max_payload_bytes: int | None = None,
) -> Iterator[ServiceClient]:
    """Serve ``core`` for ``spec`` over one transport on a private namespace; yield a client.

    ``zenoh`` needs ``router_endpoint`` (see :func:`local_router`); the server and the client each
    get their own session, as separate processes would.
    """
    namespace = namespace or private_namespace()
    limit = {} if max_payload_bytes is None else {"max_payload_bytes": max_payload_bytes}
    sessions: list[zenoh.Session] = []
    server_transport: ServerTransport
    client_transport: ClientTransport
    try:
        if kind == "zenoh":
            if router_endpoint is None:
                raise ValueError("the zenoh transport needs a router endpoint")
            server_session = client_session(router_endpoint)
            sessions.append(server_session)
            server_transport = ZenohServerTransport(server_session, **limit)
        elif kind == "jsonl":
            server_transport = JsonLinesServerTransport("127.0.0.1", 0, **limit)
        else:
            raise ValueError(f"unknown transport {kind!r}; use one of {TRANSPORT_KINDS}")
        server = ServiceServer(
            spec, core, [server_transport], namespace=namespace, backend=backend, max_queue=max_queue
        )
        with serve_in_thread(server):
            if kind == "zenoh":
                session = client_session(router_endpoint)  # type: ignore[arg-type]
                sessions.append(session)
                client_transport = ZenohClientTransport(session, namespace, **limit)
            else:
                assert isinstance(server_transport, JsonLinesServerTransport)
                client_transport = JsonLinesClientTransport("127.0.0.1", server_transport.port, **limit)
            client = ServiceClient(spec, client_transport)
            try:
                _wait_until_it_answers(client)
                yield client
            finally:
                client.close()
    finally:
        for session in sessions:
            session.close()


def _wait_until_it_answers(client: ServiceClient, within_s: float = 15.0) -> None:
    """Block until the service answers ``health`` (at most ``within_s`` seconds). A zenoh queryable declared
    through the router reaches a client session that has just opened a moment later; a first call made
    before that finds no service at all (``Unavailable``), where a test means to talk to a running one."""
    deadline = time.monotonic() + within_s
    while True:
        try:
            client.health(timeout_s=2.0)
            return
        except Unavailable:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


def messages_equal(a: Any, b: Any) -> bool:
    """Deep equality of messages, containers and numpy arrays (dtype, shape and values)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (
            isinstance(a, np.ndarray)
            and isinstance(b, np.ndarray)
            and a.dtype == b.dtype
            and a.shape == b.shape
            and bool(np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"))
        )
    if isinstance(a, Message) or isinstance(b, Message):
        return type(a) is type(b) and all(messages_equal(getattr(a, f), getattr(b, f)) for f in a.__struct_fields__)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(messages_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(messages_equal(x, y) for x, y in zip(a, b, strict=True))
    return type(a) is type(b) and a == b
