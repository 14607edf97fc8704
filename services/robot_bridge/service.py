"""Factory the runtime calls to build the robot bridge core; backends are entry points.

Backends: group ``pigey.robot_backends`` in ``pyproject.toml`` (``mujoco``, ``droid``, and ``libero``,
which runs only from ``.venv-libero``).

Settings: :class:`pigey.settings.RobotBridgeSettings` (``PIGEY_ROBOT_BACKEND``, ``PIGEY_ROBOT_SCENE``,
``PIGEY_SCENE_DIRS``, ``PIGEY_DROID_ADDRESS``, ``PIGEY_CAMERA_CONFIG``, ``PIGEY_ROBOT_LEASE``,
``PIGEY_ROBOT_LEASE_TTL_S``, ``PIGEY_ROBOT_REALTIME_FACTOR``; ``pigey config`` lists them).

A reset's ``scene`` is a *name*: a built-in scene or a task file under ``PIGEY_SCENE_DIRS``
(:func:`pigey.task.resolve_scene_name`); a path anywhere else is "unknown scene", never read.
"""

from __future__ import annotations

from pathlib import Path

import yaml
from pigey_protocol.errors import BadRequest
from pigey_protocol.messages.robot_bridge import ResetRequest

from pigey.errors import ConfigError
from pigey.runtime.registry import ROBOT_BACKENDS, ServiceContext, build_backend
from pigey.settings import use_headless_gl
from pigey.task import TASKS_DIR, SceneError, load_scene, load_task, place, resolve_scene_name

from .core import RobotBridgeCore, SimulatedBridgeCore


def scene_folders(setting: str | None) -> tuple[Path, ...]:
    """The folders of ``PIGEY_SCENE_DIRS`` (unset or empty: the suite's ``tasks/``)."""
    folders = tuple(Path(p.strip()).expanduser() for p in (setting or "").split(",") if p.strip())
    return folders or (TASKS_DIR,)


def task_for(request: ResetRequest, folders: tuple[Path, ...] = (TASKS_DIR,)):
    """(scene, placements, perturbations) for a reset request; BadRequest for an unknown or invalid scene."""
    try:
        if request.scene is not None:
            scene, perturbations = load_scene(resolve_scene_name(request.scene, folders)), ()
        else:
            parsed = yaml.safe_load(request.scene_yaml or "")
            if isinstance(parsed, dict) and "scene" in parsed:
                task = load_task(parsed)
                scene, perturbations = task.scene, task.perturbations
            elif isinstance(parsed, dict):
                scene, perturbations = load_scene(parsed), ()
            else:  # a bare string would be read as a path: scene_yaml carries YAML text only
                raise SceneError(f"scene_yaml must be a YAML mapping (a task or scene), not {type(parsed).__name__}")
        return scene, place(scene, request.seed), perturbations
    except (SceneError, yaml.YAMLError) as exc:
        raise BadRequest(f"invalid scene: {exc}") from None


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

    folders = scene_folders(context.settings.robot_bridge.scene_dirs)

    initial = context.settings.robot_bridge.scene
    _, placements, _ = task_for(ResetRequest(scene=initial), folders)
    robot = MujocoRobot(build_world(placements), placements)

    def load(request: ResetRequest) -> tuple[str, int]:
        scene, placements, perturbations = task_for(request, folders)
        robot.replace_world(build_world(placements), placements, perturbations, request.seed)
        return scene.name, len(placements)

    return SimulatedBridgeCore(robot, scene_loader=load, **core_options(context))


def build_droid(context: ServiceContext) -> RobotBridgeCore:
    # Imported here: zerorpc/gevent are needed only with a real robot.
    from .droid import DroidRobot

    settings = context.settings.robot_bridge
    cameras = None
    if settings.camera_config:
        from .cameras import CameraRig, load_camera_config

        cameras = CameraRig.from_config(load_camera_config(settings.camera_config))
    try:
        robot = DroidRobot(settings.droid_address, cameras=cameras)
    except BaseException:
        if cameras is not None:
            cameras.close()
        raise
    return RobotBridgeCore(robot, **core_options(context))


def build_libero(context: ServiceContext) -> RobotBridgeCore:
    # Imported here: LIBERO, robosuite and MuJoCo 3 exist only in .venv-libero (scripts/setup.sh --libero).
    use_headless_gl()
    try:
        from .libero.core import LiberoBridgeCore
        from .libero.robot import LiberoRobot
    except ImportError as exc:
        raise ConfigError(
            f"the libero backend needs the LIBERO-PRO environment ({exc}); run scripts/setup.sh --libero "
            "and serve it with .venv-libero/bin/pigey serve robot_bridge (make libero-bridge)"
        ) from None
    settings = context.settings.robot_bridge
    size = settings.libero_image_size
    robot = LiberoRobot(settings.libero_scene, width=size, height=size, render=settings.libero_render)
    return LiberoBridgeCore(robot, **core_options(context))


def build(context: ServiceContext) -> RobotBridgeCore:
    return build_backend(context, ROBOT_BACKENDS, context.settings.robot_bridge.backend, "robot backend")
