"""Factory the runtime calls to build the robot bridge core, with one registry of backends.

Environment: ``PIGEY_ROBOT_BACKEND`` (``mujoco`` default, or ``droid``), ``PIGEY_ROBOT_SCENE``
(the scene the simulator starts with, default ``tabletop``), ``PIGEY_DROID_ADDRESS`` (the DROID
NUC's zerorpc address, default ``tcp://127.0.0.1:4242``).
"""

from __future__ import annotations

import os
from collections.abc import Callable

import yaml
from pigey_protocol.errors import BadRequest
from pigey_protocol.messages.robot_bridge import ResetRequest

from pigey.errors import ConfigError
from pigey.runtime.registry import ServiceContext

from .core import RobotBridgeCore, SimulatedBridgeCore


def _build_mujoco(context: ServiceContext) -> RobotBridgeCore:
    from .sim.mujoco_robot import MujocoRobot
    from .sim.scene import SceneError, load_scene, load_task, place
    from .sim.world import build_world

    def placements_for(request: ResetRequest):
        try:
            if request.scene is not None:
                scene = load_scene(request.scene)
            else:
                parsed = yaml.safe_load(request.scene_yaml or "")
                scene = (
                    load_task(parsed).scene if isinstance(parsed, dict) and "scene" in parsed else load_scene(parsed)
                )
            return scene, place(scene, request.seed)
        except (SceneError, yaml.YAMLError) as exc:
            raise BadRequest(f"invalid scene: {exc}") from None

    initial = os.environ.get("PIGEY_ROBOT_SCENE", "tabletop")
    scene, placements = placements_for(ResetRequest(scene=initial))
    robot = MujocoRobot(build_world(placements), placements)

    def load(request: ResetRequest) -> tuple[str, int]:
        scene, placements = placements_for(request)
        robot.replace_world(build_world(placements), placements)
        return scene.name, len(placements)

    return SimulatedBridgeCore(robot, scene_loader=load)


def _build_droid(context: ServiceContext) -> RobotBridgeCore:
    from .droid import DroidRobot

    return RobotBridgeCore(DroidRobot(os.environ.get("PIGEY_DROID_ADDRESS", "tcp://127.0.0.1:4242")))


BACKENDS: dict[str, Callable[[ServiceContext], RobotBridgeCore]] = {
    "mujoco": _build_mujoco,
    "droid": _build_droid,
}


def build(context: ServiceContext) -> RobotBridgeCore:
    backend = context.options.get("backend") or os.environ.get("PIGEY_ROBOT_BACKEND", "mujoco")
    try:
        factory = BACKENDS[backend]
    except KeyError:
        raise ConfigError(f"unknown robot backend {backend!r}; use one of {', '.join(BACKENDS)}") from None
    return factory(context)
