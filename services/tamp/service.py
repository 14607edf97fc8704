"""Factory the runtime calls to build the TAMP core; backends are entry points (``pigey.tamp_backends``).

The core talks to ``robot_bridge`` and ``perception`` through the process's service connections
(zenoh or JSON lines, from configuration). Settings: :class:`pigey.settings.TampServiceSettings`:
``PIGEY_TAMP_BACKEND`` (``ompl``, the default: pinocchio IK + OMPL RRTConnect + a MuJoCo collision
model of the robot and the perceived objects; or ``analytic``: closed-loop cartesian servoing from
above, no arm model, the paper's LIBERO-PRO grasp controller, :mod:`services.tamp.analytic`) and
``PIGEY_TAMP_TABLE_Z`` (the table top's height in the base frame, metres; set it for a real robot
mounted above or below it). The same planner serves the simulator and a real robot.
"""

from __future__ import annotations

from pigey_protocol.services import perception, robot_bridge

from pigey.runtime.registry import TAMP_BACKENDS, ServiceContext, build_backend

from .collision import TableModel
from .core import TampCore, TampSettings


def _settings(context: ServiceContext) -> TampSettings:
    return TampSettings(table=TableModel(top_z=context.settings.tamp.table_z))


def build_ompl(context: ServiceContext) -> TampCore:
    return TampCore(
        context.connections.client(robot_bridge.SPEC),
        context.connections.client(perception.SPEC),
        settings=_settings(context),
    )


def build_analytic(context: ServiceContext) -> TampCore:
    from .analytic import AnalyticTampCore

    return AnalyticTampCore(
        context.connections.client(robot_bridge.SPEC),
        context.connections.client(perception.SPEC),
        settings=_settings(context),
    )


def build(context: ServiceContext) -> TampCore:
    return build_backend(context, TAMP_BACKENDS, context.settings.tamp.backend, "TAMP backend")
