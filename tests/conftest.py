"""Shared fixtures: a private zenoh router on a free loopback port, and served cores per transport.

``serve(spec, core)`` starts the core on a private namespace over the transport the test is
parametrised with (``transport`` fixture: zenoh and jsonl), and returns a client.

The test files run longest first (``LONGEST_FIRST``), so that ``make test``'s two xdist workers
(``--dist loadfile --no-loadscope-reorder``: whole files, in this order) end close together instead
of one running a long integration file alone at the end.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from pigey_protocol import ServiceClient
from pigey_protocol.services import ServiceSpec
from pigey_protocol.testing import TRANSPORT_KINDS, local_router, served_service

# measured on 2 cores (the not-slow suite on 2 xdist workers, load ~3, 2026-12-21: seconds per file, setup + call +
# teardown); the files above ~20 s, longest first; every other file follows in collection order. Only the order
# changes, never what runs. The two LIBERO files are skipped without .venv-libero: their figures are a clean clone's.
LONGEST_FIRST = (
    "tests/test_paraphrases.py",  # ~125 (~6,800 parse cases)
    "tests/test_fault_tolerance.py",  # ~95
    "tests/test_libero.py",  # ~75 (clean clone, with .venv-libero)
    "tests/test_eval.py",  # ~70
    "tests/test_heldout_tasks.py",  # ~65
    "tests/test_libero_vla.py",  # ~60 (clean clone)
    "tests/test_bringup.py",  # ~50
    "tests/test_lerobot_vla_backend.py",  # ~50
    "tests/test_orchestrator_http.py",  # ~48
    "tests/test_orchestrator_reasoners.py",  # ~43
    "tests/test_vla_rollout.py",  # ~42
    "tests/test_rerun_recording.py",  # ~40
    "tests/test_orchestrator_sim.py",  # ~39
    "tests/test_robot_bridge.py",  # ~36
    "tests/test_pigey_run.py",  # ~36
    "tests/test_lerobot_export.py",  # ~36
    "tests/test_tamp_core.py",  # ~35
    "tests/test_motion_faults.py",  # ~34
    "tests/test_split_deployment.py",  # ~29
    "tests/test_perception.py",  # ~26
    "tests/test_http_fuzz.py",  # ~21
    "tests/test_rpc_fuzz.py",  # ~21
)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    rank = {path: i for i, path in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::", 1)[0], len(rank)))  # stable: ties keep their order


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
