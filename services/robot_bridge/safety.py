"""Limit checks applied to every command before any backend moves (whoever sent the command).

A violation raises :class:`~pigey_protocol.errors.Refused` naming the limit, the value and
what to do. Checked:

* joint positions of every waypoint within the joint range;
* joint velocities between consecutive waypoints (linear interpolation) within the maximum;
* the tool centre point of every waypoint (and of points between them) inside the workspace box;
* trajectories start at the arm's current joint positions (no jump) and have increasing times;
* step actions: finite, velocities in [-1, 1], gripper in [0, 1], and the target one control
  period ahead (joint actions: joints and TCP; cartesian actions: TCP) inside the joint range and
  the workspace box, using the backend's meaning of a full-scale action (``RobotLimits``).

Named poses (home, capture, look_away) are vetted configurations: moves between them are
checked for joint and velocity limits and for the TCP staying above the table, but not for the
workspace box (look_away turns the wrist away from the table, outside the box by design).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from pigey_protocol.errors import Refused

from .robot import RobotLimits

START_TOLERANCE_RAD = 0.05
VELOCITY_TOLERANCE = 1.02  # 2 % for numerical noise in client-side time parameterisation
MAX_TRAJECTORY_S = 120.0
TABLE_CLEARANCE_M = -0.005  # the TCP may touch the table top, not go through it
INTERPOLATION_STEP_RAD = 0.05


class SafetyGuard:
    """Checks commands against ``limits``; ``tcp_position(q)`` is the backend's forward kinematics."""

    def __init__(self, limits: RobotLimits, tcp_position: Callable[[np.ndarray], np.ndarray]) -> None:
        self.limits = limits
        self.tcp_position = tcp_position

    # -- trajectories --------------------------------------------------------------------------

    def check_trajectory(
        self, times_s: np.ndarray, positions_rad: np.ndarray, current_q: np.ndarray, *, workspace: bool = True
    ) -> None:
        times = np.asarray(times_s, dtype=np.float64)
        q = np.asarray(positions_rad, dtype=np.float64)
        if len(times) == 0:
            raise Refused("the trajectory is empty; send at least one waypoint")
        if not np.all(np.isfinite(times)) or not np.all(np.isfinite(q)):
            raise Refused("the trajectory contains NaN or infinite values")
        if times[0] < 0 or np.any(np.diff(times) <= 0):
            raise Refused("trajectory times must start at >= 0 s and strictly increase")
        if times[-1] - times[0] > MAX_TRAJECTORY_S:
            raise Refused(f"the trajectory lasts {times[-1] - times[0]:.1f} s; split it (max {MAX_TRAJECTORY_S:.0f} s)")
        jump = np.abs(q[0] - current_q)
        if np.max(jump) > START_TOLERANCE_RAD:
            j = int(np.argmax(jump))
            raise Refused(
                f"the trajectory starts {jump[j]:.3f} rad away from the current position of joint{j + 1} "
                f"(tolerance {START_TOLERANCE_RAD} rad); start it at the current joint positions"
            )
        for i, waypoint in enumerate(q):
            self._check_joints(waypoint, f"waypoint {i}")
        if len(q) > 1:
            velocity = np.abs(np.diff(q, axis=0)) / np.diff(times)[:, None]
            vmax = self.limits.joint_velocity_max_rad_s * VELOCITY_TOLERANCE
            over = velocity > vmax
            if np.any(over):
                i, j = np.argwhere(over)[0]
                raise Refused(
                    f"joint{j + 1} would move at {velocity[i, j]:.2f} rad/s between waypoints {i} and {i + 1}; "
                    f"the limit is {self.limits.joint_velocity_max_rad_s[j]:.2f} rad/s: slow the trajectory down"
                )
        for i, point in enumerate(_densify(q)):
            self._check_tcp(point, f"point {i} of the trajectory", workspace=workspace)

    # -- step actions --------------------------------------------------------------------------

    def check_step_action(self, action: np.ndarray, action_space: str, current_q: np.ndarray) -> None:
        action = np.asarray(action, dtype=np.float64)
        if not np.all(np.isfinite(action)):
            raise Refused("the action contains NaN or infinite values")
        if np.any(np.abs(action[:7]) > 1.0 + 1e-9):
            raise Refused(f"velocity actions must lie in [-1, 1]; got max |v| = {np.max(np.abs(action[:7])):.3f}")
        if not 0.0 <= action[7] <= 1.0:
            raise Refused(f"the gripper position must lie in [0, 1]; got {action[7]:.3f}")
        dt = 1.0 / self.limits.control_hz
        if action_space == "joint_velocity":
            scale = self.limits.joint_step_rad_s
            target = current_q + action[:7] * (self.limits.joint_velocity_max_rad_s if scale is None else scale) * dt
            self._check_joints(target, "the joint target of this action")
            self._check_tcp(target, "the TCP target of this action", workspace=True)
        else:
            tcp = self.tcp_position(current_q) + action[:3] * self.limits.cartesian_step_m_s * dt
            self._check_point(tcp, "the TCP target of this action", workspace=True)

    # -- pieces --------------------------------------------------------------------------------

    def _check_joints(self, q: np.ndarray, where: str) -> None:
        lower, upper = self.limits.joint_lower_rad, self.limits.joint_upper_rad
        bad = np.nonzero((q < lower - 1e-9) | (q > upper + 1e-9))[0]
        if len(bad):
            j = int(bad[0])
            raise Refused(
                f"{where}: joint{j + 1} = {q[j]:.3f} rad is outside its range [{lower[j]:.3f}, {upper[j]:.3f}]"
            )

    def _check_tcp(self, q: np.ndarray, where: str, *, workspace: bool) -> None:
        self._check_point(self.tcp_position(q), where, workspace=workspace)

    def _check_point(self, p: np.ndarray, where: str, *, workspace: bool) -> None:
        if p[2] < TABLE_CLEARANCE_M:
            raise Refused(f"{where}: the TCP would be at z = {p[2]:.3f} m, below the table top; stay above z = 0")
        if not workspace:
            return
        lo, hi = np.array(self.limits.workspace_min_m), np.array(self.limits.workspace_max_m)
        if np.any(p < lo) or np.any(p > hi):
            raise Refused(
                f"{where}: the TCP would be at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m, outside the workspace box "
                f"x [{lo[0]}, {hi[0]}], y [{lo[1]}, {hi[1]}], z [{lo[2]}, {hi[2]}] m"
            )


def _densify(q: np.ndarray) -> np.ndarray:
    """Waypoints plus interpolated points no more than INTERPOLATION_STEP_RAD apart in any joint."""
    points = [q[0]]
    for a, b in zip(q[:-1], q[1:], strict=True):
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / INTERPOLATION_STEP_RAD)))
        points.extend(a + (b - a) * k / n for k in range(1, n + 1))
    return np.array(points)
