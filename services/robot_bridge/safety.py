"""Limit checks applied to every command before any backend moves (whoever sent the command).

A violation raises :class:`~pigey_protocol.errors.Refused` naming the limit, the value and
what to do. The limits are the backend's hard limits (``RobotLimits``) minus polymetis-style
safety margins, so a command that merely *approaches* a hard limit is refused before the arm's own
controller would fault:

* joint positions of every waypoint at least ``JOINT_MARGIN_RAD`` (0.1 rad) inside the joint range;
* joint velocities between consecutive waypoints at most the maximum minus
  ``VELOCITY_MARGIN_RAD_S`` (0.1 rad/s);
* joint accelerations and jerks (finite differences over the waypoints) within
  ``RobotLimits.joint_acceleration_max_rad_s2`` / ``joint_jerk_max_rad_s3`` (FR3 datasheet);
* the tool centre point of every waypoint (and of points between them) inside the workspace box;
  the elbow and wrist links (``LINK_FRAMES``) at least ``LINK_TABLE_CLEARANCE_M`` above the table;
* trajectories start at the arm's current joint positions (no jump) and have increasing times;
* step actions: finite, velocities in [-1, 1], gripper in [0, 1], and the target one control
  period ahead (joint actions: joints, TCP and links; cartesian actions: TCP, the rotation step
  and the tool's tilt from pointing down) inside the limits above, using the backend's meaning
  of a full-scale action (``RobotLimits``). A step action's speed is bounded by that meaning (the
  backend clips to [-1, 1]), not by the velocity margin: the margin applies to trajectories.

A position already inside a margin (the arm was put there by hand, or a vetted named pose sits
there) does not trap the arm: the margin is widened to the current position, so motion that
stays no deeper, or leaves, is allowed. The same holds for the tool's tilt.

Named poses (home, capture, look_away) are vetted configurations: their own joint values may
sit inside a margin (the move approaches them monotonically). Moves between them get every check
above except the workspace box; in its place their TCP must stay inside the *sweep envelope*: the
box's height range and the vertical cylinder around the base that contains the box (look_away
turns the wrist away from the table, outside the box by design, but never below, above or
beyond it).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from pigey_protocol.errors import Refused

from pigey.trajectory import finite_differences

from .robot import RobotLimits

START_TOLERANCE_RAD = 0.05
JOINT_MARGIN_RAD = 0.1  # polymetis: joint position limits shrunk by this on each side
VELOCITY_MARGIN_RAD_S = 0.1  # polymetis: joint velocity limits reduced by this
NUMERIC_TOLERANCE = 1e-6
MAX_TRAJECTORY_S = 120.0
TABLE_CLEARANCE_M = -0.005  # the TCP may touch the table top, not go through it
LINK_TABLE_CLEARANCE_M = 0.02  # elbow and wrist link origins stay this far above the table top
LINK_FRAMES = ("link4", "link6", "link7", "flange")  # elbow, wrist, flange
MAX_ROTATION_STEP_RAD = 0.15  # a cartesian action rotates the tool at most this much per control period
MAX_TILT_RAD = np.deg2rad(100.0)  # the tool's approach axis at most this far from pointing straight down
INTERPOLATION_STEP_RAD = 0.05

Positions = Callable[[np.ndarray], np.ndarray]


class SafetyGuard:
    """Checks commands against ``limits`` (with the margins above).

    ``tcp_position(q)`` is the backend's forward kinematics (3,); ``link_positions(q)`` the origins
    (k, 3) of the links checked against the table; ``tcp_rotation(q)`` the TCP's (3, 3) rotation
    (columns: axes in the base frame). Without the last two, those checks are skipped.
    """

    def __init__(
        self,
        limits: RobotLimits,
        tcp_position: Positions,
        *,
        link_positions: Positions | None = None,
        tcp_rotation: Positions | None = None,
    ) -> None:
        self.limits = limits
        self.tcp_position = tcp_position
        self.link_positions = link_positions
        self.tcp_rotation = tcp_rotation
        self.lower = np.asarray(limits.joint_lower_rad, dtype=np.float64) + JOINT_MARGIN_RAD
        self.upper = np.asarray(limits.joint_upper_rad, dtype=np.float64) - JOINT_MARGIN_RAD
        self.velocity_max = np.asarray(limits.joint_velocity_max_rad_s, dtype=np.float64) - VELOCITY_MARGIN_RAD_S
        if np.any(self.lower >= self.upper) or np.any(self.velocity_max <= 0):
            raise ValueError("the safety margins leave no room inside these robot limits")

    # -- trajectories --------------------------------------------------------------------------

    def check_trajectory(
        self,
        times_s: np.ndarray,
        positions_rad: np.ndarray,
        current_q: np.ndarray,
        *,
        workspace: bool = True,
        vetted: np.ndarray | None = None,
    ) -> None:
        """Refuse the trajectory unless every check passes.

        ``workspace=False`` (named-pose moves) replaces the box by the sweep envelope;
        ``vetted`` is a configuration (the named pose) allowed to sit inside a joint margin.
        """
        times = np.asarray(times_s, dtype=np.float64)
        q = np.asarray(positions_rad, dtype=np.float64)
        current_q = np.asarray(current_q, dtype=np.float64)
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
        allowed = [current_q] if vetted is None else [current_q, np.asarray(vetted, dtype=np.float64)]
        self._check_joints(q, "waypoint", allowed)
        if len(q) > 1:
            self._check_derivatives(times, q)
        for i, point in enumerate(_densify(q)):
            self._check_tcp(point, f"point {i} of the trajectory", workspace=workspace)
            self._check_links(point, f"point {i} of the trajectory")

    def _check_derivatives(self, times: np.ndarray, q: np.ndarray) -> None:
        velocity = finite_differences(times, q, 1)  # (N-1, 7)
        over = np.abs(velocity) > self.velocity_max * (1 + NUMERIC_TOLERANCE)
        if np.any(over):
            i, j = np.argwhere(over)[0]
            raise Refused(
                f"joint{j + 1} would move at {abs(velocity[i, j]):.2f} rad/s between waypoints {i} and {i + 1}; "
                f"the limit is {self.velocity_max[j]:.2f} rad/s ({self.limits.joint_velocity_max_rad_s[j]:.2f} "
                f"less a {VELOCITY_MARGIN_RAD_S} rad/s margin): slow the trajectory down"
            )
        acceleration = finite_differences(times, q, 2)  # (N-2, 7)
        self._check_limit(acceleration, self.limits.joint_acceleration_max_rad_s2, "accelerate", "rad/s^2", 1)
        jerk = finite_differences(times, q, 3)  # (N-3, 7)
        self._check_limit(jerk, self.limits.joint_jerk_max_rad_s3, "change its acceleration", "rad/s^3", 1)

    @staticmethod
    def _check_limit(values: np.ndarray, limit: np.ndarray, verb: str, unit: str, offset: int) -> None:
        over = np.abs(values) > np.asarray(limit) * (1 + NUMERIC_TOLERANCE)
        if np.any(over):
            i, j = np.argwhere(over)[0]
            raise Refused(
                f"joint{j + 1} would {verb} at {abs(values[i, j]):.1f} {unit} around waypoint {i + offset}; "
                f"the limit is {limit[j]:.1f} {unit}: smooth the trajectory (more waypoints, gentler timing)"
            )

    # -- step actions --------------------------------------------------------------------------

    def check_step_action(self, action: np.ndarray, action_space: str, current_q: np.ndarray) -> None:
        action = np.asarray(action, dtype=np.float64)
        current_q = np.asarray(current_q, dtype=np.float64)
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
            self._check_joints(target, "the joint target of this action", [current_q])
            self._check_tcp(target, "the TCP target of this action", workspace=True)
            self._check_links(target, "the joint target of this action")
        else:
            tcp = self.tcp_position(current_q) + action[:3] * self.limits.cartesian_step_m_s * dt
            self._check_point(tcp, "the TCP target of this action", workspace=True)
            angular = action[3:6].copy()
            if self.limits.cartesian_norm_clipped and np.linalg.norm(angular) > 1.0:
                angular /= np.linalg.norm(angular)
            self._check_rotation(angular * self.limits.cartesian_angular_step_rad_s * dt, current_q)

    def _check_rotation(self, rotation_vector: np.ndarray, current_q: np.ndarray) -> None:
        angle = float(np.linalg.norm(rotation_vector))
        if angle > MAX_ROTATION_STEP_RAD + 1e-9:
            raise Refused(
                f"this action would rotate the tool {angle:.3f} rad in one control period; "
                f"the limit is {MAX_ROTATION_STEP_RAD} rad: send a smaller angular velocity"
            )
        if self.tcp_rotation is None or angle == 0.0:
            return
        rotation = np.asarray(self.tcp_rotation(current_q))
        now = _tilt(rotation[:, 2])
        after = _tilt(_rotate(rotation_vector) @ rotation[:, 2])
        if after > MAX_TILT_RAD and after > now + 1e-9:
            raise Refused(
                f"this action would tilt the tool {np.rad2deg(after):.0f} deg from pointing down "
                f"(limit {np.rad2deg(MAX_TILT_RAD):.0f} deg): rotate it back towards the table"
            )

    # -- pieces --------------------------------------------------------------------------------

    def _check_joints(self, q: np.ndarray, where: str, allowed: list[np.ndarray]) -> None:
        """``q``: (7,) or (N, 7); ``allowed``: configurations the margin widens to include."""
        hard_lower = np.asarray(self.limits.joint_lower_rad)
        hard_upper = np.asarray(self.limits.joint_upper_rad)
        lower = np.maximum(np.minimum(self.lower, np.min(allowed, axis=0)), hard_lower)
        upper = np.minimum(np.maximum(self.upper, np.max(allowed, axis=0)), hard_upper)
        rows = np.atleast_2d(q)
        bad = np.argwhere((rows < lower - 1e-9) | (rows > upper + 1e-9))
        if len(bad):
            i, j = (int(v) for v in bad[0])
            label = f"{where} {i}" if np.ndim(q) == 2 else where
            raise Refused(
                f"{label}: joint{j + 1} = {rows[i, j]:.3f} rad is outside its range [{hard_lower[j]:.3f}, "
                f"{hard_upper[j]:.3f}] less the {JOINT_MARGIN_RAD} rad safety margin "
                f"([{self.lower[j]:.3f}, {self.upper[j]:.3f}]): keep it inside"
            )

    def _check_tcp(self, q: np.ndarray, where: str, *, workspace: bool) -> None:
        self._check_point(self.tcp_position(q), where, workspace=workspace)

    def _check_links(self, q: np.ndarray, where: str) -> None:
        if self.link_positions is None:
            return
        heights = np.asarray(self.link_positions(q))[:, 2]
        low = int(np.argmin(heights))
        if heights[low] < LINK_TABLE_CLEARANCE_M:
            raise Refused(
                f"{where}: the {LINK_FRAMES[low]} link would be at z = {heights[low]:.3f} m, within "
                f"{LINK_TABLE_CLEARANCE_M} m of the table top: approach from higher up"
            )

    def _check_point(self, p: np.ndarray, where: str, *, workspace: bool) -> None:
        if p[2] < TABLE_CLEARANCE_M:
            raise Refused(f"{where}: the TCP would be at z = {p[2]:.3f} m, below the table top; stay above z = 0")
        lo, hi = np.array(self.limits.workspace_min_m), np.array(self.limits.workspace_max_m)
        if not workspace:  # named-pose moves: the sweep envelope (the box's heights, a cylinder around it)
            radius = float(np.max(np.hypot([lo[0], hi[0]], [[lo[1]], [hi[1]]])))
            if p[2] < lo[2] or p[2] > hi[2] or float(np.hypot(p[0], p[1])) > radius:
                raise Refused(
                    f"{where}: the TCP would be at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m, outside the named-move "
                    f"envelope (z [{lo[2]}, {hi[2]}] m, within {radius:.2f} m of the base axis): fix the named pose"
                )
            return
        if np.any(p < lo) or np.any(p > hi):
            raise Refused(
                f"{where}: the TCP would be at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m, outside the workspace box "
                f"x [{lo[0]}, {hi[0]}], y [{lo[1]}, {hi[1]}], z [{lo[2]}, {hi[2]}] m"
            )


def _tilt(axis: np.ndarray) -> float:
    """Angle (rad) between a tool axis and straight down."""
    return float(np.arccos(np.clip(-axis[2] / max(np.linalg.norm(axis), 1e-12), -1.0, 1.0)))


def _rotate(rotation_vector: np.ndarray) -> np.ndarray:
    """Rodrigues: the (3, 3) rotation of a rotation vector (axis * angle, rad)."""
    angle = float(np.linalg.norm(rotation_vector))
    if angle < 1e-12:
        return np.eye(3)
    k = rotation_vector / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


def _densify(q: np.ndarray) -> np.ndarray:
    """Points along the path no more than INTERPOLATION_STEP_RAD apart in any joint (vectorised).

    The first and last waypoints; of dense waypoints, one per half-step of path length (the
    L-infinity joint distance travelled); across segments longer than a step, interpolated points.
    """
    if len(q) == 1:
        return q.copy()
    step = INTERPOLATION_STEP_RAD
    d = np.max(np.abs(np.diff(q, axis=0)), axis=1)  # (N-1,) segment lengths
    s = np.concatenate([[0.0], np.cumsum(d)])  # (N,) path length at each waypoint
    bucket = np.floor(s / (step / 2))
    keep = np.zeros(len(q), dtype=bool)
    keep[0] = keep[-1] = True
    keep[1:] |= np.diff(bucket) > 0
    parts = [q[keep]]
    for i in np.flatnonzero(d > step):  # long segments: interpolate
        n = int(np.ceil(d[i] / step))
        k = np.arange(1, n)[:, None] / n
        parts.append(q[i] + (q[i + 1] - q[i]) * k)
    return np.concatenate(parts)
