"""Shared fixtures: a private zenoh router on a free loopback port, and served cores per transport.

``serve(spec, core)`` starts the core on a private namespace over the transport the test is
parametrised with (``transport`` fixture: zenoh and jsonl), and returns a client.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from pigey_protocol import ServiceClient
from pigey_protocol.services import ServiceSpec
from pigey_protocol.testing import TRANSPORT_KINDS, local_router, served_service


@pytest.fixture(scope="session")
def router_endpoint() -> Iterator[str]:
    with local_router() as endpoint:
        yield endpoint


@pytest.fixture(params=TRANSPORT_KINDS)
def transport(request) -> str:
    return request.param


@pytest.fixture
def serve(transport: str, router_endpoint: str) -> Iterator[Callable[..., ServiceClient]]:
    with contextlib.ExitStack() as stack:

        def start(spec: ServiceSpec, core: Any, **kwargs: Any) -> ServiceClient:
            return stack.enter_context(
                served_service(spec, core, transport, router_endpoint=router_endpoint, **kwargs)  # type: ignore[arg-type]
            )

        yield start
