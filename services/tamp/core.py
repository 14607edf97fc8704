"""The TAMP core: Pick / DropAbove / Release / GoHome / LookAway / LookBack, executed on robot_bridge.

Pure (no zenoh): it receives a robot-bridge client and (optionally) a perception client in its
constructor — anything with ``call(method_spec, request)`` like
:class:`~pigey_protocol.ServiceClient`, or :class:`~services.tamp.local.InProcessClient` around
a core. Geometry comes only from detections (the request's, or a fresh ``perceive``); the
simulator's state is never read.

Every action answers an :class:`ActionResult`: success, the gripper sensor (``is_grasped``) and
width after the action, elapsed wall time, images before and after, the executed trajectory,
and a typed :class:`FailureCode` when it failed. Pick reports ``grasp_empty`` when the fingers
closed on nothing even though every motion succeeded; DropAbove refuses with ``not_holding``
without moving when the gripper sensor says empty. Pick while already holding is refused with
a ``refused`` RPC error (drop or release first). Pick and DropAbove called while turned away
(the TCP outside the workspace, e.g. at ``look_away``) first return to the capture pose, from
where the table can be seen and planned over.
"""

from __future__ import annotations

import dataclasses
import difflib
import threading
import time
from typing import Any

import numpy as np
from pigey_protocol.errors import BadRequest, Cancelled, Refused, RpcTimeout
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import (
    CancelReply,
    Empty,
    FailureCode,
    Observation,
    RecordRequest,
    RobotState,
    StepLog,
    Trajectory,
)
from pigey_protocol.messages.perception import Detection, PerceiveRequest
from pigey_protocol.messages.tamp import (
    ActionResult,
    DropAboveRequest,
    LookAwayRequest,
    LookBackRequest,
    MotionRequest,
    PickRequest,
)
from pigey_protocol.services import perception as perception_spec
from pigey_protocol.services import robot_bridge as bridge_spec

from pigey.kinematics import ArmKinematics

from .collision import CollisionChecker, TableModel
from .model import SceneModel
from .planner import MotionPlanner, PlannerSettings
from .plans import DROP_CLEARANCE_M, HeldObject, Plan, PlanFailure, Segment, TaskPlanner, TaskSettings
from .timing import time_parameterize

WRIST_CAMERA = "wrist"
LOOK_AWAY = "look_away"
CAPTURE = "capture"
WORKSPACE_INSET_M = 0.01  # plan inside the bridge's workspace box by this much
CLEAR_HEIGHT_M = 0.15  # GoHome / LookAway first rise straight up to this TCP height
HELD_NEAR_TCP_M = 0.07  # a detection this close to the TCP while holding is the held object
JOIN_TOLERANCE_RAD = 0.03
ALL_CAMERAS: list[str] = []  # sentinel: every camera, even while turned away (LookBack verify)


@dataclasses.dataclass(frozen=True)
class TampSettings:
    """Tunables of the TAMP core (units: metres, seconds, fractions of velocity limits)."""

    table: TableModel = TableModel()
    planner: PlannerSettings = PlannerSettings()
    tasks: TaskSettings = TaskSettings()
    images: bool = True  # observe images before and after each action


class _Failed(Exception):
    def __init__(self, code: FailureCode, message: str) -> None:
        super().__init__(message)
        self.code = code


class _Run:
    """Bookkeeping of one action: the executed trajectory, the recorded steps and the latest robot state."""

    def __init__(self, state: RobotState, lease_id: str | None = None, record: RecordRequest | None = None) -> None:
        self.state = state
        self.lease_id = lease_id  # robot_bridge's motion lease, passed with every motion
        self.record = record  # passed with every motion: each reply's steps are kept, in order
        self.logs: list[StepLog] = []
        self.times: list[np.ndarray] = []
        self.positions: list[np.ndarray] = []
        self._t = 0.0

    def record_trajectory(self, times: np.ndarray, positions: np.ndarray, elapsed_s: float) -> None:
        self.times.append(times + self._t)
        self.positions.append(positions)
        self._t += max(float(times[-1]), elapsed_s) + 1e-3

    def keep(self, steps: StepLog | None) -> None:
        if steps is not None:
            self.logs.append(steps)

    def recorded(self) -> StepLog | None:
        return StepLog.concatenate(self.logs) if self.record is not None else None

    def trajectory(self) -> Trajectory | None:
        if not self.times:
            return None
        return Trajectory(times_s=np.concatenate(self.times), positions_rad=np.concatenate(self.positions))


class TampCore:
    """Serves the ``tamp`` methods.

    ``robot_bridge`` and ``perception`` are client-like objects (``call(method, request)``);
    ``perception`` may be None when every Pick/DropAbove request carries its detections.
    ``limits`` (a ``LimitsReply``) is fetched from the bridge on first use when not given.
    """

    backend_name = "pinocchio-ompl"

    def __init__(
        self,
        robot_bridge: Any,
        perception: Any | None = None,
        *,
        limits: rb.LimitsReply | None = None,
        settings: TampSettings | None = None,
    ) -> None:
        self.bridge = robot_bridge
        self.perception = perception
        self.settings = settings or TampSettings()
        self.kin = ArmKinematics()
        self._limits = limits
        self._tasks: TaskPlanner | None = None
        self._held: HeldObject | None = None
        self._cancel = threading.Event()
        self._busy = threading.Event()
        self.last_plan: Plan | None = None
        if limits is not None:
            self._build_planner(limits)

    # -- setup ---------------------------------------------------------------------------------

    def _build_planner(self, limits: rb.LimitsReply) -> TaskPlanner:
        inset = np.full(3, WORKSPACE_INSET_M)
        checker = CollisionChecker(
            table=self.settings.table,
            workspace_min=tuple(np.asarray(limits.workspace_min_m) + inset),
            workspace_max=tuple(np.asarray(limits.workspace_max_m) - inset),
        )
        lower = np.maximum(self.kin.lower, np.asarray(limits.joint_lower_rad))
        upper = np.minimum(self.kin.upper, np.asarray(limits.joint_upper_rad))
        self.kin.lower, self.kin.upper = lower, upper  # IK respects the limits the bridge enforces
        planner = MotionPlanner(checker, lower, upper, self.settings.planner)
        self._limits = limits
        self._tasks = TaskPlanner(self.kin, checker, planner, self.settings.tasks)
        return self._tasks

    @property
    def tasks(self) -> TaskPlanner:
        if self._tasks is None:
            return self._build_planner(self.bridge.call(bridge_spec.LIMITS))
        return self._tasks

    @property
    def velocity_max(self) -> np.ndarray:
        _ = self.tasks
        assert self._limits is not None
        return np.asarray(self._limits.joint_velocity_max_rad_s, dtype=float)

    # -- RPC methods ---------------------------------------------------------------------------

    def pick(self, request: PickRequest) -> ActionResult:
        return self._action(lambda run: self._pick(request, run), lease_id=request.lease_id, record=request.record)

    def drop_above(self, request: DropAboveRequest) -> ActionResult:
        return self._action(
            lambda run: self._drop_above(request, run), lease_id=request.lease_id, record=request.record
        )

    def release(self, request: MotionRequest) -> ActionResult:
        def body(run: _Run) -> str:
            reply = self.bridge.call(
                bridge_spec.GRIPPER, rb.GripperRequest(position=0.0, lease_id=run.lease_id, record=run.record)
            )
            run.state = reply.state
            run.keep(reply.recorded)
            self._held = None
            return "gripper opened"

        return self._action(body, lease_id=request.lease_id, record=request.record)

    def go_home(self, request: MotionRequest) -> ActionResult:
        def body(run: _Run) -> str:
            self._rise_clear(run)
            self._move_named("home", run)
            return "at home"

        return self._action(body, lease_id=request.lease_id, record=request.record)

    def look_away(self, request: LookAwayRequest) -> ActionResult:
        def body(run: _Run) -> str:
            self._rise_clear(run)
            self._move_named(LOOK_AWAY, run)
            if request.wait_s > 0:
                self._hold(request.wait_s, run)
            return f"looking away (held {request.wait_s:.1f} s)"

        return self._action(body, after_cameras=[WRIST_CAMERA], lease_id=request.lease_id, record=request.record)

    def look_back(self, request: LookBackRequest) -> ActionResult:
        def body(run: _Run) -> str:
            if request.wait_s > 0:
                self._hold(request.wait_s, run)
            if request.verify_only:
                return f"waited {request.wait_s:.1f} s; exterior view attached, still turned away"
            self._move_named(CAPTURE, run)
            return "back at the capture pose"

        return self._action(
            body,
            before_cameras=[WRIST_CAMERA],
            after_cameras=ALL_CAMERAS,
            lease_id=request.lease_id,
            record=request.record,
        )

    def cancel(self, request: Empty) -> CancelReply:
        """Concurrent: abort the running action at its next step and stop the arm now."""
        was_running = self._busy.is_set()
        self._cancel.set()
        if was_running:
            self.bridge.call(bridge_spec.STOP)
        return CancelReply(was_running=was_running)

    def interrupt(self) -> None:
        self._cancel.set()

    # -- actions -------------------------------------------------------------------------------

    def _pick(self, request: PickRequest, run: _Run) -> str:
        if run.state.is_grasped:
            raise Refused("the gripper already holds an object; DropAbove or Release it before the next Pick")
        self._face_the_table(run)
        detections = self._detections(request.detections)
        self._require_label(request.label, detections)
        scene = SceneModel.from_detections(detections, self.settings.table.top_z)
        plan = self._plan(lambda: self.tasks.plan_pick(scene, request.label, run.state.joint_positions))
        self._execute(plan.segments, run)
        if not run.state.is_grasped:
            raise _Failed(
                FailureCode.GRASP_EMPTY,
                f"the fingers closed on nothing (gap {run.state.gripper_aperture_m * 1000:.1f} mm); "
                f"{request.label!r} may have moved or slipped: Perceive and retry",
            )
        assert plan.held is not None
        self._held = dataclasses.replace(plan.held, width_m=run.state.gripper_aperture_m)
        grasp = plan.grasp
        assert grasp is not None
        return (
            f"holding {request.label!r} ({grasp.kind} grasp, {run.state.gripper_aperture_m * 1000:.0f} mm; "
            f"planned in {plan.planning_ms:.0f} ms)"
        )

    def _drop_above(self, request: DropAboveRequest, run: _Run) -> str:
        if not run.state.is_grasped:
            raise _Failed(FailureCode.NOT_HOLDING, "the gripper sensor says nothing is held; Pick something first")
        self._face_the_table(run)
        detections = self._detections(request.detections)
        held = self._held or _unknown_held()
        tcp = self.kin.fk(run.state.joint_positions).position
        kept = [d for d in detections if d.label == request.target_label or not _is_held(d, held, tcp)]
        scene = SceneModel.from_detections(kept, self.settings.table.top_z)
        table_z = self.settings.table.top_z
        if request.absolute:
            drop_xy = np.array([request.abs_x, request.abs_y], dtype=float)
            bottoms = [max(float(request.abs_z), table_z)]
            clear_z = _surface_under(scene, drop_xy, held, table_z)[0]
            where = f"at ({request.abs_x:.2f}, {request.abs_y:.2f}, {request.abs_z:.2f})"
        else:
            assert request.target_label is not None
            if request.target_label not in scene.objects:
                self._require_label(request.target_label, kept)
            target = scene.objects[request.target_label]
            centre = target.rim_centre() if target.looks_hollow() else target.centre[:2]
            drop_xy = centre + np.array([request.dx_m, request.dy_m])
            clear_z, bottoms = _surface_under(scene, drop_xy, held, table_z)
            offset = f" offset by ({request.dx_m:+.2f}, {request.dy_m:+.2f}) m" if request.dx_m or request.dy_m else ""
            where = f"over {request.target_label!r}{offset}"
        q = run.state.joint_positions
        plan = self._plan(lambda: self.tasks.plan_place(scene, held, drop_xy, bottoms, clear_z, q))
        self._execute(plan.segments, run)
        self._held = None
        return f"released {held.label!r} {where}, {DROP_CLEARANCE_M * 100:.1f} cm above the surface"

    # -- pieces --------------------------------------------------------------------------------

    def _action(
        self,
        body,
        *,
        before_cameras: list[str] | None = None,
        after_cameras: list[str] | None = None,
        lease_id: str | None = None,
        record: RecordRequest | None = None,
    ):
        """Run ``body(run) -> message`` under ``lease_id`` and turn its outcome into an ActionResult.

        A motion the bridge refuses because the lease lapsed (the caller stopped renewing it) ends
        the action at once with ``cancelled``: no further segment is sent. With ``record``, every
        motion records its steps and the result carries them, joined in order (``recorded``).

        Images: ``before_cameras`` (None = all), ``after_cameras`` (None = all but only the wrist
        while turned away, :data:`ALL_CAMERAS` = all, even then).
        """
        self._cancel.clear()
        self._busy.set()
        t0 = time.perf_counter()
        try:
            observation = self._observe(before_cameras)
            run = _Run(observation.robot, lease_id, record)
            images_before = _images(observation) if self.settings.images else {}
            try:
                message = body(run)
                failure = None
            except _Failed as exc:
                failure, message = exc.code, str(exc)
            except PlanFailure as exc:
                failure, message = exc.code, str(exc)
            except RpcTimeout as exc:
                failure, message = FailureCode.TIMEOUT, f"robot_bridge did not answer in time: {exc.message}"
            except Cancelled as exc:
                failure, message = FailureCode.CANCELLED, exc.message
            except Refused as exc:
                if "already holds" in exc.message:
                    raise
                if "lease" in exc.message:
                    failure, message = FailureCode.CANCELLED, f"robot_bridge stopped the action: {exc.message}"
                else:
                    failure, message = FailureCode.LIMIT_VIOLATION, f"robot_bridge refused a motion: {exc.message}"
            if after_cameras is None:
                after_cameras = self._default_cameras(run.state)
            after = self._observe(None if after_cameras is ALL_CAMERAS else after_cameras)
            return ActionResult(
                success=failure is None,
                failure=failure,
                message=message,
                is_grasped=after.robot.is_grasped,
                gripper_width_m=after.robot.gripper_aperture_m,
                elapsed_s=time.perf_counter() - t0,
                images_before=images_before,
                images_after=_images(after) if self.settings.images else {},
                trajectory=run.trajectory(),
                recorded=run.recorded(),
            )
        finally:
            self._busy.clear()

    def _default_cameras(self, state: RobotState) -> list[str] | None:
        """While turned away, only the wrist camera (the agent must stay blind to the table)."""
        return [WRIST_CAMERA] if state.named_pose == LOOK_AWAY else None

    def _observe(self, cameras: list[str] | None) -> Observation:
        if not self.settings.images:
            cameras = [WRIST_CAMERA]
        return self.bridge.call(bridge_spec.OBSERVE, rb.ObserveRequest(cameras=cameras, depth=False))

    def _detections(self, given: list[Detection] | None) -> list[Detection]:
        if given is not None:
            return given
        if self.perception is None:
            raise BadRequest("this TAMP service has no perception client: pass `detections` in the request")
        return self.perception.call(perception_spec.PERCEIVE, PerceiveRequest()).detections

    def _require_label(self, label: str, detections: list[Detection]) -> None:
        labels = [d.label for d in detections]
        if label in labels:
            return
        close = difflib.get_close_matches(label, labels, n=1)
        hint = f" Did you mean {close[0]!r}?" if close else ""
        known = ", ".join(sorted(labels)) or "none"
        raise _Failed(
            FailureCode.UNKNOWN_LABEL,
            f"no detected object is labelled {label!r}.{hint} Labels from the latest Perceive: {known}",
        )

    def _plan(self, make: Any) -> Plan:
        plan = make()
        self.last_plan = plan
        return plan

    def _tcp_in_workspace(self, state: RobotState) -> bool:
        return self.tasks.checker.in_workspace(np.asarray(state.ee_pose.position))

    def _check_cancel(self) -> None:
        if self._cancel.is_set():
            raise _Failed(FailureCode.CANCELLED, "cancelled")

    def _execute(self, segments: list[Segment], run: _Run) -> None:
        for segment in segments:
            self._check_cancel()
            q_now = np.asarray(run.state.joint_positions, dtype=float)
            path = np.array(segment.path, dtype=float)
            if np.max(np.abs(path[0] - q_now)) > JOIN_TOLERANCE_RAD:
                path = np.vstack([q_now, path])
            else:
                path[0] = q_now
            times, positions = time_parameterize(
                path,
                self.velocity_max,
                speed_fraction=segment.speed_fraction,
                acceleration_max=self._limits.joint_acceleration_max_rad_s2,
                jerk_max=self._limits.joint_jerk_max_rad_s3,
            )
            reply = self.bridge.call(
                bridge_spec.EXECUTE_TRAJECTORY,
                rb.ExecuteTrajectoryRequest(
                    trajectory=Trajectory(times_s=times, positions_rad=positions),
                    gripper=segment.gripper,
                    lease_id=run.lease_id,
                    record=run.record,
                ),
            )
            run.record_trajectory(times, positions, reply.elapsed_s)
            run.keep(reply.recorded)
            run.state = reply.state
            if not reply.completed:
                self._check_cancel()
                raise _Failed(
                    FailureCode.COLLISION,
                    f"the {segment.name} motion was halted ({reply.stopped_reason or 'unknown reason'})",
                )

    def _move_named(self, pose: str, run: _Run) -> None:
        self._check_cancel()
        reply = self.bridge.call(
            bridge_spec.MOVE_TO_NAMED, rb.MoveToNamedRequest(pose=pose, lease_id=run.lease_id, record=run.record)
        )
        run.state = reply.state
        run.keep(reply.recorded)
        if not reply.completed:
            self._check_cancel()
            raise _Failed(FailureCode.COLLISION, f"the move to {pose} was halted ({reply.stopped_reason})")

    def _hold(self, seconds: float, run: _Run) -> None:
        reply = self.bridge.call(
            bridge_spec.HOLD,
            rb.HoldRequest(seconds=seconds, lease_id=run.lease_id, record=run.record),
            timeout_s=seconds + 30.0,
        )
        run.state = reply.state
        run.keep(reply.recorded)
        if not reply.completed:
            self._check_cancel()

    def _face_the_table(self, run: _Run) -> None:
        """Turned away (or anywhere outside the workspace): go to the capture pose, which sees the table."""
        if not self._tcp_in_workspace(run.state):
            self._move_named(CAPTURE, run)

    def _rise_clear(self, run: _Run) -> None:
        """Low over the table (after a grasp or a place), first rise straight up before a named move."""
        if run.state.named_pose is not None or not self._tcp_in_workspace(run.state):
            return
        self._execute(self.tasks.plan_lift_clear(run.state.joint_positions, CLEAR_HEIGHT_M), run)


def _images(observation: Observation) -> dict[str, np.ndarray]:
    return {name: frame.rgb for name, frame in observation.cameras.items()}


def _unknown_held() -> HeldObject:
    """Something grasped by another backend (e.g. the VLA): assume a 6 cm object hanging 3 cm below the TCP."""
    return HeldObject(
        label="held object",
        half_extents=np.array([0.03, 0.03, 0.03]),
        centre_in_tcp=np.zeros(3),
        rotation_in_tcp=np.eye(3),
        hang_m=0.03,
    )


def _is_held(detection: Detection, held: HeldObject, tcp: np.ndarray) -> bool:
    if detection.label == held.label:
        return True
    return bool(np.linalg.norm(np.asarray(detection.centroid_m) - tcp) < HELD_NEAR_TCP_M)


def _surface_under(
    scene: SceneModel, drop_xy: np.ndarray, held: HeldObject, table_z: float
) -> tuple[float, list[float]]:
    """(top to clear, release heights lowest first) for the held object's bottom at ``drop_xy``.

    An object counts when its box footprint, grown by the held object's radius, contains the
    point (the inside of a deep cup is rarely seen, so its rim decides, not its visible points).
    Over an open container whose rim surrounds the point, the object may go down inside: the
    floor and half-way up are tried before the rim; the planner keeps the lowest that is free.
    """
    radius = float(np.hypot(held.half_extents[0], held.half_extents[1])) * 0.7
    top, container = table_z, None
    for obj in scene.objects.values():
        box = obj.obstacle(table_z)
        local = box.rotation.T @ (np.array([drop_xy[0], drop_xy[1], box.centre[2]]) - box.centre)
        if np.all(np.abs(local[:2]) <= box.half_extents[:2] + radius) and obj.top_z > top:
            top, container = obj.top_z, obj
    if container is None or not container.looks_hollow():
        return top, [top]
    floor = container.floor_z(table_z)
    return top, [floor, (floor + top) / 2, top]
