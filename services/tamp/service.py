"""Factory the runtime calls to build the TAMP core; backends are entry points (``pigey.tamp_backends``).

The core talks to ``robot_bridge`` and ``perception`` through the process's service connections
(zenoh or JSON lines, from configuration). Environment: ``PIGEY_TAMP_BACKEND`` (``ompl``, the
default and only one: pinocchio IK + OMPL RRTConnect + a MuJoCo collision model of the robot
and the perceived objects); ``PIGEY_TAMP_TABLE_Z`` (height of the table top in the robot base
frame, metres, default 0: the simulator's; set it for a real robot mounted above or below its
table). The same planner serves the simulator and a real robot.
"""

from __future__ import annotations

import os

from pigey_protocol.services import perception, robot_bridge

from pigey.errors import ConfigError
from pigey.runtime.registry import TAMP_BACKENDS, ServiceContext, build_backend

from .collision import TableModel
from .core import TampCore, TampSettings


def _settings() -> TampSettings:
    raw = os.environ.get("PIGEY_TAMP_TABLE_Z", "0")
    try:
        table_z = float(raw)
    except ValueError:
        raise ConfigError(f"PIGEY_TAMP_TABLE_Z={raw!r} is not a number; give the table height in metres") from None
    return TampSettings(table=TableModel(top_z=table_z))


def build_ompl(context: ServiceContext) -> TampCore:
    return TampCore(
        context.connections.client(robot_bridge.SPEC),
        context.connections.client(perception.SPEC),
        settings=_settings(),
    )


def build(context: ServiceContext) -> TampCore:
    return build_backend(context, TAMP_BACKENDS, os.environ.get("PIGEY_TAMP_BACKEND", "ompl"), "TAMP backend")
