"""The full simulated backend (robot bridge, perception, TAMP, VLA server) on a private namespace and
its own router, for tests that need the real services."""

from __future__ import annotations

import contextlib
import dataclasses
from collections.abc import Iterator

from pigey_protocol.testing import free_port, private_namespace

from apps.run import BACKEND_SERVICES
from apps.up import LocalStack
from pigey.runtime.config import load_config


@contextlib.contextmanager
def backend_stack(name: str, log_level: str = "warning", **config_fields) -> Iterator[LocalStack]:
    """Started and live (every service answering health), stopped on exit; ``config_fields`` override
    :class:`~pigey.runtime.config.RuntimeConfig` fields (e.g. ``max_payload_bytes``)."""
    config = dataclasses.replace(
        load_config(None), namespace=private_namespace(name), log_level=log_level, **config_fields
    )
    with LocalStack(config, BACKEND_SERVICES, router_listen=f"tcp/127.0.0.1:{free_port()}") as stack:
        stack.wait_live(180.0)
        yield stack
