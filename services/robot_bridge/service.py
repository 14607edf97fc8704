"""Factory the runtime calls to build the robot bridge core; backends are entry points.

Backends: group ``pigey.robot_backends`` in ``pyproject.toml`` (``mujoco``, ``droid``).

Settings: :class:`pigey.settings.RobotBridgeSettings` (``PIGEY_ROBOT_BACKEND``, ``PIGEY_ROBOT_SCENE``,
``PIGEY_DROID_ADDRESS``, ``PIGEY_ROBOT_LEASE``, ``PIGEY_ROBOT_LEASE_TTL_S``,
``PIGEY_ROBOT_REALTIME_FACTOR``; ``pigey config`` lists them).
"""

from __future__ import annotations

import yaml
from pigey_protocol.errors import BadRequest
from pigey_protocol.messages.robot_bridge import ResetRequest

from pigey.runtime.registry import ROBOT_BACKENDS, ServiceContext, build_backend
from pigey.task import SceneError, load_scene, load_task, place

from .core import RobotBridgeCore, SimulatedBridgeCore


def core_options(context: ServiceContext) -> dict:
    """The lease and pacing options of :class:`RobotBridgeCore` from the settings."""
    settings = context.settings.robot_bridge
    required = {"auto": None, "required": True, "optional": False}[settings.lease]
    return {
        "lease_ttl_s": settings.lease_ttl_s,
        "lease_required": required,
        "realtime_factor": settings.realtime_factor,
    }


def build_mujoco(context: ServiceContext) -> RobotBridgeCore:
    # Imported here, not at the top: MuJoCo and its assets cost start-up time a DROID bridge never needs.
    from .sim.mujoco_robot import MujocoRobot
    from .sim.world import build_world

    def task_for(request: ResetRequest):
        """(scene, placements, perturbations) for a reset request."""
        try:
            if request.scene is not None:
                scene, perturbations = load_scene(request.scene), ()
            else:
                parsed = yaml.safe_load(request.scene_yaml or "")
                if isinstance(parsed, dict) and "scene" in parsed:
                    task = load_task(parsed)
                    scene, perturbations = task.scene, task.perturbations
                else:
                    scene, perturbations = load_scene(parsed), ()
            return scene, place(scene, request.seed), perturbations
        except (SceneError, yaml.YAMLError) as exc:
            raise BadRequest(f"invalid scene: {exc}") from None

    initial = context.settings.robot_bridge.scene
    _, placements, _ = task_for(ResetRequest(scene=initial))
    robot = MujocoRobot(build_world(placements), placements)

    def load(request: ResetRequest) -> tuple[str, int]:
        scene, placements, perturbations = task_for(request)
        robot.replace_world(build_world(placements), placements, perturbations, request.seed)
        return scene.name, len(placements)

    return SimulatedBridgeCore(robot, scene_loader=load, **core_options(context))


def build_droid(context: ServiceContext) -> RobotBridgeCore:
    # Imported here: zerorpc/gevent are needed only with a real robot.
    from .droid import DroidRobot

    return RobotBridgeCore(DroidRobot(context.settings.robot_bridge.droid_address), **core_options(context))


def build(context: ServiceContext) -> RobotBridgeCore:
    return build_backend(context, ROBOT_BACKENDS, context.settings.robot_bridge.backend, "robot backend")
