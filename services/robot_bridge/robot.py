"""The ``Robot`` interface: what the bridge needs from a simulator or a real arm.

Two implementations: ``MujocoRobot`` (the simulated FR3 + Robotiq 2F-85) and ``DroidRobot`` (a
real Franka behind the DROID NUC's zerorpc server). Backends do not check limits: the bridge
core checks every command against :class:`RobotLimits` (joints, velocities, workspace) before a
backend sees it, whoever sent it.

Units: radians, metres, seconds, robot base frame. Gripper position 0 = open ... 1 = closed.
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Callable
from typing import Literal

import numpy as np
from pigey_protocol.messages.common import CameraIntrinsics, Observation, Pose, RobotState

NamedPose = Literal["home", "capture", "look_away"]
ActionSpace = Literal["joint_velocity", "cartesian_velocity"]
StopCheck = Callable[[], bool]

# FR3 datasheet limits beyond position and velocity (rad/s^2, rad/s^3).
FR3_ACCELERATION_MAX_RAD_S2 = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
FR3_JERK_MAX_RAD_S3 = np.array([7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0])

# DROID's reset joints, used as "home" by both backends.
HOME_Q = np.array([0.0, -np.pi / 5, 0.0, -4 * np.pi / 5, 0.0, 3 * np.pi / 5, 0.0])


@dataclasses.dataclass(frozen=True)
class RobotLimits:
    """The limits the bridge enforces on every command."""

    joint_lower_rad: np.ndarray  # (7,)
    joint_upper_rad: np.ndarray  # (7,)
    joint_velocity_max_rad_s: np.ndarray  # (7,)
    workspace_min_m: tuple[float, float, float]  # tool centre point box, base frame
    workspace_max_m: tuple[float, float, float]
    control_hz: float = 15.0
    # What a step action of 1.0 means on this backend (the safety check predicts the target with it):
    joint_step_rad_s: np.ndarray | None = None  # (7,) joint speed at 1.0; None = joint_velocity_max_rad_s
    cartesian_step_m_s: float = 0.2  # TCP speed at a linear cartesian action of 1.0
    cartesian_angular_step_rad_s: float = 0.6  # tool rotation speed at an angular cartesian action of 1.0
    cartesian_norm_clipped: bool = False  # the backend scales the angular part down to norm 1 (DROID)
    joint_acceleration_max_rad_s2: np.ndarray = dataclasses.field(default_factory=FR3_ACCELERATION_MAX_RAD_S2.copy)
    joint_jerk_max_rad_s3: np.ndarray = dataclasses.field(default_factory=FR3_JERK_MAX_RAD_S3.copy)


@dataclasses.dataclass(frozen=True)
class MotionOutcome:
    completed: bool  # False when stopped early
    stopped_reason: str | None
    elapsed_s: float  # robot time the motion took


def downscale_rgb(rgb: np.ndarray, factor: int) -> np.ndarray:
    """(H // factor, W // factor, 3) uint8: the mean of each ``factor`` x ``factor`` block of ``rgb``."""
    if factor <= 1:
        return rgb
    h, w = rgb.shape[0] // factor * factor, rgb.shape[1] // factor * factor
    # the block sums as factor**2 strided adds in integers: the same means (rounded half to even) as a float mean
    # over a reshaped view, 3-6x faster (it runs for every recorded frame of a motion, on the bridge's worker)
    total = np.zeros((h // factor, w // factor, rgb.shape[2]), dtype=np.uint32)
    for i in range(factor):
        for j in range(factor):
            total += rgb[i:h:factor, j:w:factor]
    return np.rint(total / (factor * factor)).astype(np.uint8)


class Robot(abc.ABC):
    """A 7-DoF arm with a parallel gripper and cameras.

    Calls come from one thread (the service's worker), except :meth:`request_stop`, which may
    come from any thread while a motion runs and must make it end promptly.
    """

    backend_name: str
    simulated: bool

    @abc.abstractmethod
    def limits(self) -> RobotLimits: ...

    @abc.abstractmethod
    def state(self) -> RobotState:
        """Current proprioception (joints, gripper, ``is_grasped``, TCP pose)."""

    @abc.abstractmethod
    def observe(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        """Camera frames (all cameras when ``cameras`` is None) and robot state at one instant.

        ``segmentation`` asks for the simulator's instance-segmentation channel; a robot without
        one raises ``ValueError`` saying so.
        """

    def record_frame(self, cameras: list[str] | None, downscale: int) -> tuple[RobotState, dict[str, np.ndarray]]:
        """The state and RGB images (``1 / downscale`` of each camera's resolution) for a recorded step.

        Called mid-motion at up to the control rate, so it should be cheap. The default observes
        (without depth) and averages ``downscale`` x ``downscale`` pixel blocks; a simulator
        overrides it to render small and to leave its observation-driven events alone.
        """
        observation = self.observe(cameras, depth=False)
        return observation.robot, {name: downscale_rgb(f.rgb, downscale) for name, f in observation.cameras.items()}

    @abc.abstractmethod
    def camera_info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        """Intrinsics of every camera, and extrinsics (camera in base frame) of the fixed ones."""

    @abc.abstractmethod
    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        """Forward kinematics: the tool centre point (m, base frame) at joint positions ``q``."""

    @abc.abstractmethod
    def named_pose(self, name: NamedPose) -> np.ndarray:
        """Joint positions (7,) of a named pose."""

    @abc.abstractmethod
    def execute_trajectory(
        self, times_s: np.ndarray, positions_rad: np.ndarray, should_stop: StopCheck
    ) -> MotionOutcome:
        """Follow (N,) times and (N, 7) joint positions, interpolating linearly; poll ``should_stop``."""

    @abc.abstractmethod
    def step_action(self, action: np.ndarray, action_space: ActionSpace) -> np.ndarray:
        """Apply one control-period action: 7 (or 6 + pad) velocities in [-1, 1] and a gripper position.

        Returns the action actually applied (8,).
        """

    @abc.abstractmethod
    def set_gripper(self, position: float, wait: bool) -> None:
        """Command the gripper (0 open ... 1 closed); with ``wait``, return once the fingers settle."""

    @abc.abstractmethod
    def hold(self, seconds: float, should_stop: StopCheck) -> MotionOutcome:
        """Keep the current pose for ``seconds`` (the world goes on); poll ``should_stop``."""

    @abc.abstractmethod
    def request_stop(self) -> None:
        """Stop any motion now (thread-safe). The arm holds its current position."""

    def hold_position(self) -> None:
        """Hold the measured position now, whatever was commanded last (any thread): the deadman's hold.

        The default stops a running motion; a backend whose controller keeps chasing the last target
        between commands (streamed step actions on DROID) overrides it with an explicit hold.
        """
        self.request_stop()

    def reset(self, scene_yaml: str | None, scene_name: str | None, seed: int) -> tuple[str, int]:
        """Reset the world to a scene; returns (scene name, number of objects).

        A real robot cannot rearrange its table: the default refuses anything but moving home.
        """
        raise NotImplementedError(f"{self.backend_name} cannot reset a scene")

    def close(self) -> None:  # noqa: B027 - optional: backends holding nothing need not override
        """Release the backend (idempotent)."""
