"""Factory the runtime calls to build the TAMP core, with one registry of backends.

The core talks to ``robot_bridge`` and ``perception`` through the process's service connections
(zenoh or JSON lines, from configuration). Environment: ``PIGEY_TAMP_BACKEND`` (``ompl``, the
default and only one: pinocchio IK + OMPL RRTConnect + a MuJoCo collision model of the robot
and the perceived objects). The same planner serves the simulator and a real robot.
"""

from __future__ import annotations

import os
from collections.abc import Callable

from pigey_protocol.services import perception, robot_bridge

from pigey.errors import ConfigError
from pigey.runtime.registry import ServiceContext

from .core import TampCore


def _build_ompl(context: ServiceContext) -> TampCore:
    return TampCore(
        context.connections.client(robot_bridge.SPEC),
        context.connections.client(perception.SPEC),
    )


BACKENDS: dict[str, Callable[[ServiceContext], TampCore]] = {
    "ompl": _build_ompl,
}


def build(context: ServiceContext) -> TampCore:
    backend = context.options.get("backend") or os.environ.get("PIGEY_TAMP_BACKEND", "ompl")
    try:
        factory = BACKENDS[backend]
    except KeyError:
        raise ConfigError(f"unknown TAMP backend {backend!r}; use one of {', '.join(BACKENDS)}") from None
    return factory(context)
