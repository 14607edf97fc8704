"""A Gymnasium environment over the MuJoCo world and the task files, for learning and for policies.

``make(task_file)`` (a path, or a suite id such as ``"PP3"``), or, once this module is imported,
``gymnasium.make("pigey/PP3-v0")`` (one id per suite task); ``gymnasium.make("apps.envs:pigey/PP3-v0")``
imports it for you. The simulator runs in this process (no router, no services): the same world,
placement, perturbations and predicates as ``pigey run`` and ``pigey eval``.

- **Observations** use DROID's keys (the openpi client's, REFERENCES.md), so an observation can go to a
  DROID policy as it is: ``observation/exterior_image_1_left`` and ``observation/wrist_image_left``
  (``(H, W, 3)`` uint8, the sim's ``exterior_1`` and ``wrist`` cameras), ``observation/joint_position``
  (7, rad), ``observation/gripper_position`` (1; 0 open ... 1 closed) and ``prompt`` (the task's
  instruction).
- **Actions**: DROID's joint-velocity space, ``(8,)`` float32: 7 joint velocities as fractions of the
  FR3's limits in [-1, 1] and the gripper position in [0, 1] (>= 0.5 closes), one 15 Hz control step
  each (:data:`CONTROL_HZ`).
- **Reward**: the task's success predicate, sparse and terminal: 1.0 on the step where it first holds
  (``terminated``), else 0.0; ``truncated`` after ``max_episode_steps`` control steps. ``info``:
  ``success`` (the predicate now), ``sim_time_s``, ``seed``.
- **Seeding**: ``reset(seed=s)`` places the scene's objects and fires its perturbations with seed ``s``
  (the trial seed of ``pigey eval``); without a seed one is drawn from the env's generator.

Perturbations fire as in ``pigey run``, on the same triggers. A demonstration (the LM tasks) advances one
move per observation, as it does per Perceive there; since every step observes, it plays over the first
few steps. The predicate is ground truth: fine for a learning signal, never shown to the orchestrator.
"""

from __future__ import annotations

import string
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from apps.run import find_task, read_task_file, task_files
from pigey.errors import ConfigError
from pigey.task import place
from pigey.task.predicates import parse
from services.robot_bridge.sim.mujoco_robot import CONTROL_HZ, MujocoRobot
from services.robot_bridge.sim.world import build_world

EXTERIOR_CAMERA, WRIST_CAMERA = "exterior_1", "wrist"
IMAGE_KEYS = {"observation/exterior_image_1_left": EXTERIOR_CAMERA, "observation/wrist_image_left": WRIST_CAMERA}
GRIPPER_OPEN_M = 0.0851  # the 2F-85's pad gap fully open
JOINT_MARGIN_RAD = 0.2  # the observation space's joint bounds: the FR3's limits widened by this
DEFAULT_MAX_STEPS = 300  # the paper's K for a VLA rollout: 20 s at 15 Hz
ENV_ID = "pigey/{task}-v0"
PROMPT_CHARSET = string.printable


class PigeyEnv(gymnasium.Env):
    """One task file's world as a Gymnasium env (see the module docstring for the spaces).

    ``image_size``: (width, height) of both cameras (default the simulator's 320x240);
    ``render_mode="rgb_array"``: :meth:`render` returns the exterior and wrist views side by side.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": CONTROL_HZ}

    def __init__(
        self,
        task_file: str | Path,
        *,
        max_episode_steps: int = DEFAULT_MAX_STEPS,
        image_size: tuple[int, int] | None = None,
        render_mode: str | None = None,
    ) -> None:
        path = Path(task_file) if Path(task_file).suffix in (".yaml", ".yml") else find_task(str(task_file))
        self.task = read_task_file(path)
        if not self.task.success:
            raise ConfigError(f"task file {path} has no success predicate: the env's reward needs one")
        if max_episode_steps < 1:
            raise ConfigError(f"max_episode_steps must be at least 1, got {max_episode_steps}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ConfigError(f"render_mode {render_mode!r} is not supported; use 'rgb_array' or None")
        self.task_file = path
        self.instruction = self.task.instruction
        self.predicate = parse(self.task.success)
        self.max_episode_steps = max_episode_steps
        self.render_mode = render_mode
        width, height = image_size or (None, None)
        self._robot = MujocoRobot(build_world([]), [], width=width, height=height)  # the task's world at reset
        limits = self._robot.limits()
        w, h = (
            (width or self._robot.intrinsics(EXTERIOR_CAMERA).width),
            (height or self._robot.intrinsics(EXTERIOR_CAMERA).height),
        )
        wrist = self._robot.intrinsics(WRIST_CAMERA)
        wrist_w, wrist_h = (width or wrist.width), (height or wrist.height)
        charset = "".join(sorted(set(PROMPT_CHARSET) | set(self.instruction)))
        self.observation_space = spaces.Dict(
            {
                "observation/exterior_image_1_left": spaces.Box(0, 255, (h, w, 3), np.uint8),
                "observation/wrist_image_left": spaces.Box(0, 255, (wrist_h, wrist_w, 3), np.uint8),
                "observation/joint_position": spaces.Box(
                    (limits.joint_lower_rad - JOINT_MARGIN_RAD).astype(np.float32),
                    (limits.joint_upper_rad + JOINT_MARGIN_RAD).astype(np.float32),
                    (7,),
                    np.float32,
                ),
                "observation/gripper_position": spaces.Box(0.0, 1.0, (1,), np.float32),
                "prompt": spaces.Text(max_length=max(1, len(self.instruction)), min_length=0, charset=charset),
            }
        )
        self.action_space = spaces.Box(
            np.array([-1.0] * 7 + [0.0], np.float32), np.array([1.0] * 8, np.float32), (8,), np.float32
        )
        self._steps = 0
        self._seed = 0

    # -- gymnasium API -------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self._seed = int(seed) if seed is not None else int(self.np_random.integers(2**31 - 1))
        placements = place(self.task.scene, self._seed)
        self._robot.replace_world(build_world(placements), placements, self.task.perturbations, self._seed)
        self._steps = 0
        obs = self._observation()
        return obs, self._info(self._holds())

    def step(self, action):
        action = np.asarray(action, dtype=np.float64).reshape(8)
        self._robot.step_action(action, "joint_velocity")
        self._steps += 1
        obs = self._observation()  # first: an observation may advance the episode (a demonstration's move)
        holds = self._holds()
        truncated = not holds and self._steps >= self.max_episode_steps
        return obs, 1.0 if holds else 0.0, holds, truncated, self._info(holds)

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        views = [self._robot.render(EXTERIOR_CAMERA), self._robot.render(WRIST_CAMERA)]
        height = min(v.shape[0] for v in views)
        return np.concatenate([v[:height] for v in views], axis=1)

    def close(self) -> None:
        self._robot.close()

    # -- helpers -------------------------------------------------------------------------------

    def _observation(self) -> dict[str, Any]:
        obs = self._robot.observe([EXTERIOR_CAMERA, WRIST_CAMERA], depth=False)
        state = obs.robot
        gripper = np.clip(1.0 - state.gripper_aperture_m / GRIPPER_OPEN_M, 0.0, 1.0)
        return {
            "observation/exterior_image_1_left": obs.cameras[EXTERIOR_CAMERA].rgb,
            "observation/wrist_image_left": obs.cameras[WRIST_CAMERA].rgb,
            "observation/joint_position": np.asarray(state.joint_positions, np.float32),
            "observation/gripper_position": np.array([gripper], np.float32),
            "prompt": self.instruction,
        }

    def _holds(self) -> bool:
        return bool(self.predicate.evaluate(self._robot.episode.record(self._robot)))

    def _info(self, holds: bool) -> dict[str, Any]:
        return {"success": holds, "sim_time_s": float(self._robot.world.data.time), "seed": self._seed}


def make(task_file: str | Path, **kwargs: Any) -> PigeyEnv:
    """A :class:`PigeyEnv` for ``task_file`` (a path, or a suite id such as ``"PP3"``, case-insensitive);
    ``kwargs`` go to the env (``max_episode_steps``, ``image_size``, ``render_mode``)."""
    return PigeyEnv(task_file, **kwargs)


def register_envs() -> list[str]:
    """Register ``pigey/<ID>-v0`` for every suite task (idempotent); returns the ids."""
    ids = []
    for task_id, path in task_files().items():
        env_id = ENV_ID.format(task=task_id)
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point=PigeyEnv, kwargs={"task_file": str(path)})
        ids.append(env_id)
    return ids


register_envs()
