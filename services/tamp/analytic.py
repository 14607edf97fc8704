"""The ``analytic`` TAMP backend: Pick and DropAbove as closed-loop cartesian servoing, no motion planner.

This is the paper's LIBERO-PRO "analytic grasp controller" (Grasp / Place): straight-line moves of
the tool centre point, fed back from the robot state every control step, through the bridge's
``step_action`` in ``cartesian_velocity`` — so it needs no kinematic model of the arm and works on
any backend whose controller takes cartesian velocities (the LIBERO Panda's OSC, the simulated
FR3, DROID). It plans no collision-free path: it approaches from above, so it suits tabletop
scenes with open space over the objects (LIBERO's), not cluttered shelves.

Pick ``label``: above the object's top, open, descend to the grasp height, close, lift. Objects
wider than the gripper opens that are low and hollow (bowls, plates, baskets) are taken by the rim:
one finger inside, one outside. DropAbove ``target``: carry above the target's top (a container's
rim), lower until the held object's bottom clears it by :data:`DROP_CLEARANCE_M`, open, rise.
Geometry comes only from perception's detections (base frame, metres), never from the simulator.
Go home, look away and back, release and cancel are the base core's.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pigey_protocol.errors import Refused
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import FailureCode
from pigey_protocol.messages.perception import Detection
from pigey_protocol.messages.tamp import DropAboveRequest, PickRequest
from pigey_protocol.services import robot_bridge as bridge_spec

from .core import TampCore, _Failed, _Run

APPROACH_ABOVE_M = 0.08  # hover this far above an object's top before descending
LIFT_M = 0.15  # lift the grasped object's bottom this far above where it stood
CARRY_ABOVE_M = 0.12  # carry the held object's bottom this far above the drop target's top
DROP_CLEARANCE_M = 0.02  # open when the held object's bottom is this far above the target surface
GRASP_DEPTH_M = 0.035  # grasp this far below an object's top (at most half its height)
RIM_INSET_M = 0.012  # a rim grasp puts the fingers this far inside the rim
GRIPPER_OPENING_M = 0.075  # widest object the fingers close around (with margin)
HOLLOW_MAX_HEIGHT_M = 0.08  # wide objects lower than this are taken by the rim
POSITION_TOLERANCE_M = 0.008
SERVO_GAIN = 0.6  # fraction of the remaining error commanded per control step
SERVO_MAX_STEP_S = 8.0  # give up a straight-line move after this much robot time
GRIPPER_STEPS = 15
STALL_STEPS, STALL_M = 6, 0.002  # under 2 mm in 6 control steps: the TCP has stopped
STALL_NEAR_M = 0.03  # stopped this close to the target (a load the controller holds short): arrived


@dataclasses.dataclass(frozen=True)
class _Held:
    label: str
    bottom_below_tcp_m: float  # the held object's bottom, this far below the TCP
    centre_from_tcp_xy_m: tuple[float, float] = (0.0, 0.0)  # its centre, this far from the TCP (a rim grasp)


class AnalyticTampCore(TampCore):
    """TampCore with Pick / DropAbove by cartesian servoing (see the module docstring)."""

    backend_name = "analytic"

    def __init__(self, robot_bridge, perception=None, **kwargs) -> None:
        super().__init__(robot_bridge, perception, **kwargs)
        self._held_analytic: _Held | None = None
        self._step_scale_m: float | None = None  # TCP metres per second at an action of 1.0

    # -- pieces the base core would plan with its kinematic model ---------------------------------

    def _limits_reply(self) -> rb.LimitsReply:
        if self._limits is None:
            self._limits = self.bridge.call(bridge_spec.LIMITS)
        return self._limits

    def _tcp_in_workspace(self, state) -> bool:
        limits = self._limits_reply()
        p = np.asarray(state.ee_pose.position)
        return bool(np.all(p >= limits.workspace_min_m) and np.all(p <= limits.workspace_max_m))

    def _rise_clear(self, run: _Run) -> None:
        if run.state.named_pose is not None or not self._tcp_in_workspace(run.state):
            return
        tcp = np.asarray(run.state.ee_pose.position)
        self._servo(run, tcp + [0.0, 0.0, 0.1], closed=run.state.gripper_closed, what="rise")

    # -- actions -------------------------------------------------------------------------------

    def _pick(self, request: PickRequest, run: _Run) -> str:
        if run.state.is_grasped:
            raise Refused("the gripper already holds an object; DropAbove or Release it before the next Pick")
        self._face_the_table(run)
        detections = self._detections(request.detections)
        self._require_label(request.label, detections)
        target = _largest(request.label, detections)
        centre, extents = np.asarray(target.centroid_m), np.asarray(target.extents_m)
        top, bottom = centre[2] + extents[2] / 2, centre[2] - extents[2] / 2
        width = float(min(extents[0], extents[1]))
        grasp_xy = centre[:2].copy()
        kind = "top-down"
        if width > GRIPPER_OPENING_M and extents[2] < HOLLOW_MAX_HEIGHT_M:
            # fingers close along the base y axis at the LIBERO/DROID home orientation: take the rim nearest y-
            grasp_xy[1] -= extents[1] / 2 - RIM_INSET_M
            grasp_z = top - min(GRASP_DEPTH_M, extents[2] / 2) + 0.01
            kind = "rim"
        else:
            grasp_z = max(top - GRASP_DEPTH_M, centre[2], bottom + 0.01)
        self._gripper(run, closed=False)
        self._servo(run, [*grasp_xy, top + APPROACH_ABOVE_M], closed=False, what="approach")
        self._servo(run, [*grasp_xy, grasp_z], closed=False, what="descend")
        self._gripper(run, closed=True)
        tcp_z = float(run.state.ee_pose.position[2])
        self._servo(run, [*grasp_xy, tcp_z + LIFT_M], closed=True, what="lift")
        if not run.state.is_grasped:
            raise _Failed(
                FailureCode.GRASP_EMPTY,
                f"the fingers closed on nothing (gap {run.state.gripper_aperture_m * 1000:.1f} mm); "
                f"{request.label!r} may have moved or slipped: Perceive and retry",
            )
        offset = centre[:2] - grasp_xy
        self._held_analytic = _Held(request.label, tcp_z - bottom, (float(offset[0]), float(offset[1])))
        return f"holding {request.label!r} ({kind} grasp, {run.state.gripper_aperture_m * 1000:.0f} mm)"

    def _drop_above(self, request: DropAboveRequest, run: _Run) -> str:
        if not run.state.is_grasped:
            raise _Failed(FailureCode.NOT_HOLDING, "the gripper sensor says nothing is held; Pick something first")
        self._face_the_table(run)
        held = self._held_analytic or _Held("the held object", 0.05)
        tcp = np.asarray(run.state.ee_pose.position)
        if request.absolute:
            drop = np.array([request.abs_x, request.abs_y], dtype=float)
            surface = float(request.abs_z)
            where = f"at ({request.abs_x:.2f}, {request.abs_y:.2f}, {request.abs_z:.2f})"
        else:
            detections = [d for d in self._detections(request.detections) if d.label != held.label]
            assert request.target_label is not None
            self._require_label(request.target_label, detections)
            target = _largest(request.target_label, detections)
            centre, extents = np.asarray(target.centroid_m), np.asarray(target.extents_m)
            drop = centre[:2] + np.array([request.dx_m, request.dy_m])
            surface = float(centre[2] + extents[2] / 2)
            where = f"over {request.target_label!r}"
        drop = drop - np.asarray(held.centre_from_tcp_xy_m)  # the held object's centre over the drop point
        carry_z = max(surface + CARRY_ABOVE_M + held.bottom_below_tcp_m, float(tcp[2]))
        self._servo(run, [tcp[0], tcp[1], carry_z], closed=True, what="lift")
        self._servo(run, [*drop, carry_z], closed=True, what="carry")
        lowest = surface + DROP_CLEARANCE_M + held.bottom_below_tcp_m
        self._servo(run, [*drop, lowest], closed=True, what="lower", until_contact=True)
        self._gripper(run, closed=False)
        self._servo(run, [*drop, carry_z], closed=False, what="retreat")
        self._held_analytic = None
        return f"released {held.label!r} {where}"

    # -- control -------------------------------------------------------------------------------

    def _step(self, run: _Run, linear: np.ndarray, closed: bool) -> None:
        action = np.zeros(8)
        action[:3] = np.clip(linear, -1.0, 1.0)
        action[7] = 1.0 if closed else 0.0
        reply = self.bridge.call(
            bridge_spec.STEP_ACTION,
            rb.StepActionRequest(action=action, action_space="cartesian_velocity", lease_id=run.lease_id),
        )
        run.state = reply.state

    def _servo(self, run: _Run, target, *, closed: bool, what: str, until_contact: bool = False) -> None:
        """Move the TCP in a straight line to ``target`` (base frame, m), the fingers held open or closed.

        ``until_contact``: a move that stalls (the held object has come to rest on the surface below)
        has arrived, rather than failed."""
        limits = self._limits_reply()
        target = np.asarray(target, dtype=float)
        lo, hi = np.asarray(limits.workspace_min_m) + 0.005, np.asarray(limits.workspace_max_m) - 0.005
        target = np.clip(target, lo, hi)
        speed = self._speed_at_one(limits)
        recent: list[np.ndarray] = []
        for _ in range(int(SERVO_MAX_STEP_S * limits.control_hz)):
            self._check_cancel()
            position = np.asarray(run.state.ee_pose.position)
            error = target - position
            if np.linalg.norm(error) < POSITION_TOLERANCE_M:
                return
            recent = [*recent[-(STALL_STEPS - 1) :], position]
            stalled = len(recent) == STALL_STEPS and np.linalg.norm(recent[-1] - recent[0]) < STALL_M
            if stalled and (until_contact or np.linalg.norm(error) < STALL_NEAR_M):
                return  # resting on the surface, or as close as the controller gets under the load
            # command the velocity that would cover SERVO_GAIN of the error in one control period
            self._step(run, SERVO_GAIN * error * limits.control_hz / speed, closed)
        raise _Failed(
            FailureCode.COLLISION,
            f"the {what} move stopped {np.linalg.norm(error) * 100:.1f} cm short of its target (blocked?)",
        )

    def _speed_at_one(self, limits: rb.LimitsReply) -> float:
        """TCP speed (m/s) the bridge reads from a linear action of 1.0."""
        return float(limits.cartesian_step_m_s)

    def _gripper(self, run: _Run, *, closed: bool) -> None:
        for _ in range(GRIPPER_STEPS):
            self._check_cancel()
            self._step(run, np.zeros(3), closed)


def _largest(label: str, detections: list[Detection]) -> Detection:
    """The detection labelled ``label`` (the most visible one when several share the label)."""
    matching = [d for d in detections if d.label == label]
    return max(matching, key=lambda d: (d.visible_fraction, d.score))
