"""``ArmKinematics``: pinocchio model of the FR3 with the 2F-85's tool centre point.

Units: metres, radians, seconds; frames: the robot base frame (x forward, y left, z up);
quaternions (w, x, y, z). Not thread-safe: each instance owns one pinocchio ``Data``; use one
instance per thread (construction costs a few milliseconds after the first, cached load).
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Any

import numpy as np
import pinocchio as pin

from .assets import FLANGE_SITE, flange_to_tcp, fr3_xml
from .errors import KinematicsError

TCP_FRAME = "tcp"
DOF = 7


@dataclasses.dataclass(frozen=True)
class Transform:
    """A rigid pose: ``position`` (3,) metres and ``rotation`` (3, 3), both in the base frame."""

    position: np.ndarray  # (3,)
    rotation: np.ndarray  # (3, 3), columns are the frame's axes

    @classmethod
    def from_quaternion(cls, position, quaternion_wxyz) -> Transform:
        w, x, y, z = (float(v) for v in quaternion_wxyz)
        quat = pin.Quaternion(w, x, y, z)
        quat.normalize()
        return cls(np.asarray(position, dtype=np.float64).copy(), quat.toRotationMatrix())

    @classmethod
    def from_pose(cls, pose: Any) -> Transform:
        """From anything with ``position`` and ``quaternion_wxyz`` (e.g. ``pigey_protocol`` ``Pose``)."""
        return cls.from_quaternion(pose.position, pose.quaternion_wxyz)

    @classmethod
    def from_matrix(cls, matrix: np.ndarray) -> Transform:
        matrix = np.asarray(matrix, dtype=np.float64)
        return cls(matrix[:3, 3].copy(), matrix[:3, :3].copy())

    @property
    def quaternion_wxyz(self) -> tuple[float, float, float, float]:
        q = pin.Quaternion(self.rotation)
        q.normalize()
        if q.w < 0:
            return (-q.w, -q.x, -q.y, -q.z)
        return (q.w, q.x, q.y, q.z)

    @property
    def matrix(self) -> np.ndarray:
        out = np.eye(4)
        out[:3, :3] = self.rotation
        out[:3, 3] = self.position
        return out

    def se3(self) -> pin.SE3:
        return pin.SE3(self.rotation, self.position)


@dataclasses.dataclass(frozen=True)
class IkResult:
    """Outcome of :meth:`ArmKinematics.solve_ik`.

    ``q`` is the best configuration found (within the joint limits) even when ``success`` is
    False; ``position_error_m`` / ``rotation_error_rad`` are its residuals.
    """

    q: np.ndarray  # (7,) radians
    success: bool
    position_error_m: float
    rotation_error_rad: float
    iterations: int


@functools.cache
def _base_model() -> pin.Model:
    model = pin.buildModelFromMJCF(str(fr3_xml()))
    if model.nq != DOF:
        raise KinematicsError(f"{fr3_xml()} has {model.nq} joints; expected the 7-DoF FR3 arm")
    position, rotation = flange_to_tcp()
    flange = model.getFrameId(FLANGE_SITE, pin.FrameType.BODY)
    parent = model.frames[flange]
    placement = parent.placement * pin.SE3(rotation, position)
    model.addFrame(pin.Frame(TCP_FRAME, parent.parentJoint, flange, placement, pin.FrameType.OP_FRAME))
    return model


class ArmKinematics:
    """Forward kinematics, Jacobian and inverse kinematics of the FR3 + 2F-85 TCP.

    Attributes: ``lower`` / ``upper`` (7,) joint limits in radians (from fr3.xml, the same the
    simulator enforces).
    """

    def __init__(self) -> None:
        self.model = _base_model().copy()
        self.data = self.model.createData()
        self.tcp_frame = self.model.getFrameId(TCP_FRAME, pin.FrameType.OP_FRAME)
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()

    # -- queries -------------------------------------------------------------------------------

    def _q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64).reshape(-1)
        if q.shape != (DOF,):
            raise KinematicsError(f"joint positions must have shape (7,), got {q.shape}")
        return q

    def fk(self, q) -> Transform:
        """TCP pose at joint positions ``q`` (7,) — the simulator's ``ee_pose``."""
        q = self._q(q)
        pin.framesForwardKinematics(self.model, self.data, q)
        placement = self.data.oMf[self.tcp_frame]
        return Transform(placement.translation.copy(), placement.rotation.copy())

    def frame_pose(self, q, frame: str) -> Transform:
        """Pose of a named body frame of the arm (``link1`` ... ``link7``, ``flange``) at ``q``."""
        q = self._q(q)
        if not self.model.existFrame(frame, pin.FrameType.BODY):
            names = sorted({f.name for f in self.model.frames if f.type == pin.FrameType.BODY})
            raise KinematicsError(f"unknown frame {frame!r}; body frames: {', '.join(names)}")
        pin.framesForwardKinematics(self.model, self.data, q)
        placement = self.data.oMf[self.model.getFrameId(frame, pin.FrameType.BODY)]
        return Transform(placement.translation.copy(), placement.rotation.copy())

    def frame_positions(self, q, frames: tuple[str, ...]) -> np.ndarray:
        """(k, 3) origins of the named body frames at ``q``, metres, base frame (one FK pass)."""
        q = self._q(q)
        ids = []
        for frame in frames:
            if not self.model.existFrame(frame, pin.FrameType.BODY):
                names = sorted({f.name for f in self.model.frames if f.type == pin.FrameType.BODY})
                raise KinematicsError(f"unknown frame {frame!r}; body frames: {', '.join(names)}")
            ids.append(self.model.getFrameId(frame, pin.FrameType.BODY))
        pin.framesForwardKinematics(self.model, self.data, q)
        return np.array([self.data.oMf[i].translation for i in ids])

    def jacobian(self, q) -> np.ndarray:
        """(6, 7) TCP Jacobian in the base frame: rows 0-2 linear velocity (m/s), 3-5 angular (rad/s)."""
        q = self._q(q)
        pin.computeJointJacobians(self.model, self.data, q)
        pin.framesForwardKinematics(self.model, self.data, q)
        return pin.getFrameJacobian(self.model, self.data, self.tcp_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)

    def twist_to_joint_velocity(self, q, twist, *, damping: float = 1e-3) -> np.ndarray:
        """Joint velocities (7,) realising a TCP ``twist`` (6,): linear m/s, angular rad/s, base frame.

        Damped least squares: ``J^T (J J^T + damping I)^-1 twist``.
        """
        jac = self.jacobian(q)
        twist = np.asarray(twist, dtype=np.float64).reshape(6)
        return jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), twist)

    def within_limits(self, q, margin_rad: float = 0.0) -> bool:
        q = self._q(q)
        return bool(np.all(q >= self.lower + margin_rad) and np.all(q <= self.upper - margin_rad))

    # -- inverse kinematics --------------------------------------------------------------------

    def solve_ik(
        self,
        target: Transform | Any,
        q_init,
        *,
        position_tolerance_m: float = 1e-3,
        rotation_tolerance_rad: float = 1e-2,
        max_iterations: int = 150,
        damping: float = 1e-4,
        step_max_rad: float = 0.3,
        rotation_weight: float = 1.0,
        limit_margin_rad: float = 0.01,
        posture_gain: float = 0.0,
    ) -> IkResult:
        """Joint positions putting the TCP at ``target``, starting from ``q_init`` (7,).

        ``target`` is a :class:`Transform`, a 4x4 matrix, or anything with ``position`` and
        ``quaternion_wxyz``. Damped least squares on the pose error (expressed in the TCP frame),
        each step clipped to ``step_max_rad`` and projected into the joint limits shrunk by
        ``limit_margin_rad``. ``rotation_weight`` 0 solves for position only. ``posture_gain`` > 0
        pulls redundant motion (the null space) back towards ``q_init``. Never raises for an
        unreachable target: it returns ``success=False`` with the best configuration found.
        """
        goal = _as_transform(target).se3()
        q0 = np.clip(self._q(q_init), self.lower + limit_margin_rad, self.upper - limit_margin_rad)
        q = q0.copy()
        lower, upper = self.lower + limit_margin_rad, self.upper - limit_margin_rad
        weights = np.array([1.0, 1.0, 1.0, rotation_weight, rotation_weight, rotation_weight])
        best = (np.inf, q.copy(), np.inf, np.inf)
        iterations = 0
        for iterations in range(1, max_iterations + 1):
            pin.framesForwardKinematics(self.model, self.data, q)
            current = self.data.oMf[self.tcp_frame]
            error_local = pin.log6(current.actInv(goal)).vector  # (6,) in the TCP frame
            pos_err = float(np.linalg.norm(current.rotation @ error_local[:3]))
            rot_err = float(np.linalg.norm(error_local[3:]))
            cost = pos_err + 0.1 * rot_err * rotation_weight
            if cost < best[0]:
                best = (cost, q.copy(), pos_err, rot_err)
            if pos_err < position_tolerance_m and (rotation_weight == 0 or rot_err < rotation_tolerance_rad):
                return IkResult(q.copy(), True, pos_err, rot_err, iterations)
            pin.computeJointJacobians(self.model, self.data, q)
            jac = pin.getFrameJacobian(self.model, self.data, self.tcp_frame, pin.ReferenceFrame.LOCAL)
            jac_w = weights[:, None] * jac
            err_w = weights * error_local
            jjt = jac_w @ jac_w.T + damping * np.eye(6)
            dq = jac_w.T @ np.linalg.solve(jjt, err_w)
            if posture_gain > 0:
                null = np.eye(DOF) - jac_w.T @ np.linalg.solve(jjt, jac_w)
                dq += posture_gain * null @ (q0 - q)
            scale = np.max(np.abs(dq)) / step_max_rad
            if scale > 1:
                dq /= scale
            q = np.clip(q + dq, lower, upper)
        _, q_best, pos_err, rot_err = best
        ok = pos_err < position_tolerance_m and (rotation_weight == 0 or rot_err < rotation_tolerance_rad)
        return IkResult(q_best, ok, pos_err, rot_err, iterations)


def _as_transform(target: Any) -> Transform:
    if isinstance(target, Transform):
        return target
    if isinstance(target, np.ndarray) and target.shape == (4, 4):
        return Transform.from_matrix(target)
    if hasattr(target, "position") and hasattr(target, "quaternion_wxyz"):
        return Transform.from_pose(target)
    raise KinematicsError(
        f"cannot read a target pose from {type(target).__name__}; pass a Transform, a 4x4 matrix or a Pose"
    )
