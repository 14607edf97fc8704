"""The robot bridge core: protocol requests in, checked commands to a :class:`Robot` out.

Every motion command passes the motion lease (:mod:`.lease`) and :class:`SafetyGuard` before the
backend sees it. ``stop``, the lease methods and ``status`` are concurrent: answered at once,
even while a trajectory runs. A watchdog thread stops the arm when the lease lapses; a running
motion also polls the lease at every control step. Simulator-only methods (``sim_*``) exist
only when the backend is simulated.

``realtime_factor`` > 0 paces a simulator to that multiple of real time (1 = a real arm's pace;
0 = as fast as it steps), so faults can be tested while the arm moves as a real one would.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

import msgspec
import numpy as np
from pigey_protocol.errors import BadRequest, NotFound
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import CancelReply, Empty, Observation

from pigey.task.predicates import PredicateError, check_ids, parse

from .lease import LeaseTable
from .recorder import StepRecorder
from .robot import MotionOutcome, Robot
from .safety import LINK_FRAMES, SafetyGuard

log = logging.getLogger("pigey.robot_bridge")

NAMED_MOVE_SPEED_RAD_S = 0.9  # peak joint speed of moves between named poses
NAMED_MOVE_HZ = 50.0
LEASE_TTL_S = 0.5
WATCHDOG_PERIOD_S = 0.02


def eased_joint_path(q_from: np.ndarray, q_to: np.ndarray, speed_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
    """(times, positions) of a cosine-eased joint-space move whose peak speed is ``speed_rad_s``."""
    distance = float(np.max(np.abs(q_to - q_from)))
    duration = max(0.2, distance * np.pi / 2 / speed_rad_s)  # cosine easing peaks at pi/2 x the mean speed
    times = np.linspace(0.0, duration, max(2, int(duration * NAMED_MOVE_HZ)))
    s = (1 - np.cos(np.pi * times / duration)) / 2
    return times, q_from + s[:, None] * (q_to - q_from)


M = TypeVar("M")


def _message(cls: type[M], source: Any, **extra: Any) -> M:
    """A ``cls`` reply filled from ``source``'s attributes of the same names, plus ``extra``: one
    conversion for every reply that mirrors a backend value (the field list is the message's)."""
    fields = {name: getattr(source, name) for name in cls.__struct_fields__ if name not in extra}
    return cls(**fields, **extra)


class RobotBridgeCore:
    """Serves the robot_bridge methods every robot has (real or simulated).

    It has no ``reset`` or ``sim_*`` methods, so on a real robot the server answers those
    ``unavailable``; :class:`SimulatedBridgeCore` adds them.
    """

    def __init__(
        self,
        robot: Robot,
        *,
        lease_ttl_s: float = LEASE_TTL_S,
        lease_required: bool | None = None,
        realtime_factor: float = 0.0,
    ):
        self.robot = robot
        self.backend_name = robot.backend_name
        self._kinematics: Any = None  # FR3 model of the links and tool rotation the guard checks (lazy)
        self.guard = self._make_guard()
        self.leases = LeaseTable(
            lease_ttl_s, required=(not robot.simulated) if lease_required is None else lease_required
        )
        self.realtime_factor = realtime_factor
        self._moving = threading.Event()
        self._stop_requested = threading.Event()
        self._motion_lease: str | None = None
        self._recorder: StepRecorder | None = None  # the running motion's, when its request asked to record
        self._pace_start: tuple[float, float] | None = None  # (wall, robot) clock at the motion's start
        self._last_q = np.zeros(7)  # joint positions as of the last control poll (status)
        self.stops_received = 0
        self.last_stop_unix_s: float | None = None
        self._closed = threading.Event()
        self._watchdog = threading.Thread(target=self._watch_leases, name="lease-watchdog", daemon=True)
        self._watchdog.start()

    def _make_guard(self) -> SafetyGuard:
        """The guard with the FR3's links and tool rotation (pinocchio, imported on first use: a backend
        with its own arm model, such as LIBERO's Panda, overrides this and needs no pinocchio)."""
        if self._kinematics is None:
            from pigey.kinematics import ArmKinematics

            self._kinematics = ArmKinematics()
        kin = self._kinematics
        return SafetyGuard(
            self.robot.limits(),
            self.robot.tcp_position,
            link_positions=lambda q: kin.frame_positions(q, LINK_FRAMES),
            tcp_rotation=lambda q: kin.fk(q).rotation,
        )

    # -- observation ---------------------------------------------------------------------------

    def observe(self, request: rb.ObserveRequest) -> Observation:
        try:
            return self.robot.observe(request.cameras, request.depth, request.segmentation)
        except ValueError as exc:  # unknown camera name, or no segmentation channel
            raise BadRequest(str(exc)) from None

    def camera_info(self, request: Empty) -> rb.CameraInfoReply:
        intrinsics, extrinsics = self.robot.camera_info()
        return rb.CameraInfoReply(intrinsics=intrinsics, camera_to_base=extrinsics)

    def limits(self, request: Empty) -> rb.LimitsReply:
        """The limits enforced: the backend's, less the guard's safety margins."""
        return _message(
            rb.LimitsReply,
            self.robot.limits(),
            joint_lower_rad=self.guard.lower.copy(),
            joint_upper_rad=self.guard.upper.copy(),
            joint_velocity_max_rad_s=self.guard.velocity_max.copy(),
        )

    # -- lease ---------------------------------------------------------------------------------

    def acquire_lease(self, request: rb.AcquireLeaseRequest) -> rb.LeaseReply:
        return self._lease_reply(self.leases.acquire(request.holder))

    def renew_lease(self, request: rb.LeaseRequest) -> rb.LeaseReply:
        return self._lease_reply(self.leases.renew(request.lease_id))

    def release_lease(self, request: rb.LeaseRequest) -> Empty:
        self.leases.release(request.lease_id)
        return Empty()

    def _lease_reply(self, lease) -> rb.LeaseReply:
        return rb.LeaseReply(
            lease_id=lease.lease_id,
            holder=lease.holder,
            ttl_s=self.leases.ttl_s,
            remaining_s=max(0.0, lease.expires_at - time.monotonic()),
        )

    def status(self, request: Empty) -> rb.RobotStatusReply:
        lease, remaining = self.leases.current()
        return rb.RobotStatusReply(
            moving=self._moving.is_set(),
            joint_positions=self._last_q.copy(),
            lease_holder=lease.holder if lease else None,
            lease_remaining_s=remaining,
            lease_required=self.leases.required,
            lease_lapses=self.leases.lapses,
            stops_received=self.stops_received,
            last_stop_unix_s=self.last_stop_unix_s,
        )

    def stats(self) -> dict[str, float]:
        """Counters for the health reply."""
        return {
            "stops_received": float(self.stops_received),
            "last_stop_unix_s": float(self.last_stop_unix_s or 0.0),
            "lease_lapses": float(self.leases.lapses),
        }

    def _watch_leases(self) -> None:
        """Stop the arm as soon as a lease lapses (the holder stopped renewing)."""
        while not self._closed.wait(WATCHDOG_PERIOD_S):
            lapsed = self.leases.expire()
            if lapsed is not None:
                log.warning(
                    "motion lease of %s lapsed (no renewal within %.2f s): stopping the arm",
                    lapsed.holder,
                    self.leases.ttl_s,
                )
                self._stop_requested.set()
                try:
                    self.robot.hold_position()
                except Exception:  # noqa: BLE001 - the running motion's own poll still stops it
                    log.exception("holding position after the lease lapsed failed")

    # -- motion --------------------------------------------------------------------------------

    def _begin(self, lease_id: str | None) -> None:
        """Raise unless motion under ``lease_id`` may start; then mark it running."""
        self.leases.authorize(lease_id)
        self._stop_requested.clear()
        self._motion_lease = lease_id
        self._moving.set()

    def _end(self) -> None:
        self._moving.clear()

    def _state(self):
        """The robot's state now, remembered for ``status``."""
        state = self.robot.state()
        self._last_q = np.asarray(state.joint_positions, dtype=np.float64)
        return state

    def _should_stop(self) -> bool:
        """Polled by the backend during a motion: a stop, or a lapsed lease, ends it."""
        if self.realtime_factor > 0 or self.robot.simulated:
            state = self.robot.state()
            self._last_q = np.asarray(state.joint_positions, dtype=np.float64)
            if self.realtime_factor > 0:
                self._pace(state.time_s)
        stop = self._stop_requested.is_set() or not self.leases.valid(self._motion_lease)
        if self._recorder is not None and not stop:
            self._recorder.poll()
        return stop

    def _pace(self, robot_time_s: float) -> None:
        """Sleep until wall time has caught up with robot time (``realtime_factor``)."""
        start = self._pace_start
        if start is None:
            self._pace_start = (time.monotonic(), robot_time_s)
            return
        wall0, robot0 = start
        delay = wall0 + (robot_time_s - robot0) / self.realtime_factor - time.monotonic()
        if delay > 0:
            time.sleep(min(delay, 0.5))

    def _run_motion(
        self, times: np.ndarray, positions: np.ndarray, lease_id: str | None, recorder: StepRecorder | None = None
    ) -> MotionOutcome:
        self._begin(lease_id)
        self._pace_start = None
        self._recorder = recorder
        try:
            return self.robot.execute_trajectory(times, positions, self._should_stop)
        finally:
            self._recorder = None
            self._end()

    def _reply(self, outcome: MotionOutcome, recorder: StepRecorder | None = None) -> rb.MotionReply:
        steps = recorder.log() if recorder is not None else None
        return _message(rb.MotionReply, outcome, state=self._state(), recorded=steps)

    def execute_trajectory(self, request: rb.ExecuteTrajectoryRequest) -> rb.MotionReply:
        """Follow the trajectory, then command the gripper if asked. With ``record``, the steps are
        sampled during the motion, and one more row (the gripper command) ends them when the gripper moves."""
        traj = request.trajectory
        self.leases.authorize(request.lease_id)
        self.guard.check_trajectory(traj.times_s, traj.positions_rad, self.robot.state().joint_positions)
        recorder = self._recorder_for(request.record, traj.times_s, traj.positions_rad)
        outcome = self._run_motion(traj.times_s, traj.positions_rad, request.lease_id, recorder)
        if outcome.completed and request.gripper is not None:
            position = 1.0 if request.gripper == "close" else 0.0
            if recorder is not None:
                recorder.sample(gripper=position)
            self._gripper(position, True, request.lease_id)
        return self._reply(outcome, recorder)

    def move_to_named(self, request: rb.MoveToNamedRequest) -> rb.MotionReply:
        self.leases.authorize(request.lease_id)
        current = self.robot.state().joint_positions
        target = self.robot.named_pose(request.pose)
        times, positions = eased_joint_path(current, target, NAMED_MOVE_SPEED_RAD_S)
        positions[0] = current
        self.guard.check_trajectory(times, positions, current, workspace=False, vetted=target)
        recorder = self._recorder_for(request.record, times, positions)
        return self._reply(self._run_motion(times, positions, request.lease_id, recorder), recorder)

    def hold(self, request: rb.HoldRequest) -> rb.MotionReply:
        self._begin(request.lease_id)
        self._pace_start = None
        recorder = self._recorder = self._recorder_for(request.record)
        try:
            return self._reply(self.robot.hold(request.seconds, self._should_stop), recorder)
        finally:
            self._recorder = None
            self._end()

    def _recorder_for(
        self, record: rb.RecordRequest | None, times: np.ndarray | None = None, positions: np.ndarray | None = None
    ) -> StepRecorder | None:
        """A recorder for a motion that asked for one, of the asked cameras this robot has (a real arm
        may have none: its rows then carry states and commands only)."""
        if record is None:
            return None
        if record.cameras is not None:
            known = set(self.robot.camera_info()[0])
            record = msgspec.structs.replace(record, cameras=[c for c in record.cameras if c in known])
        return StepRecorder(self.robot, record, times, positions)

    def step_action(self, request: rb.StepActionRequest) -> rb.StepActionReply:
        self.leases.authorize(request.lease_id)
        self.guard.check_step_action(request.action, request.action_space, self.robot.state().joint_positions)
        started = time.monotonic()
        self._begin(request.lease_id)
        try:
            applied = self.robot.step_action(np.asarray(request.action, dtype=np.float64), request.action_space)
        finally:
            self._end()
        if self.realtime_factor > 0:
            delay = started + 1.0 / (self.robot.limits().control_hz * self.realtime_factor) - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        observe = rb.ObserveRequest(cameras=request.cameras, depth=request.depth)
        observation = self.observe(observe) if request.observe else None
        return rb.StepActionReply(applied_action=applied, state=self._state(), observation=observation)

    def gripper(self, request: rb.GripperRequest) -> rb.GripperReply:
        """Command the gripper. With ``record``: one row, the state before and the command."""
        recorder = self._recorder_for(request.record)
        if recorder is not None:
            self.leases.authorize(request.lease_id)
            recorder.sample(gripper=float(request.position))
        self._gripper(request.position, request.wait, request.lease_id)
        return rb.GripperReply(state=self._state(), recorded=recorder.log() if recorder is not None else None)

    def _gripper(self, position: float, wait: bool, lease_id: str | None) -> None:
        self._begin(lease_id)
        try:
            self.robot.set_gripper(position, wait)
        finally:
            self._end()

    def stop(self, request: Empty) -> CancelReply:
        """Concurrent: ends a running motion at its next control step; the arm holds position.

        Counted (``status``, health ``stats``) with its wall-clock time, so a caller can verify it arrived.
        """
        was_running = self._moving.is_set()
        self._stop_requested.set()
        self.robot.request_stop()
        self.stops_received += 1
        self.last_stop_unix_s = time.time()
        log.info("stop received (a motion was %s)", "running" if was_running else "not running")
        return CancelReply(was_running=was_running)

    def interrupt(self) -> None:
        """Called by the runtime on SIGTERM: stop the arm before the service exits."""
        self._stop_requested.set()
        self.robot.request_stop()

    def close(self) -> None:
        """Stop the lease watchdog (idempotent); the backend is the runtime's to release."""
        self._closed.set()


class SimulatedBridgeCore(RobotBridgeCore):
    """Adds the simulator-only methods: scene reset, segmentation and ground truth.

    ``scene_loader(request)`` rebuilds the world for a reset and returns (scene name, object count).
    """

    def __init__(
        self, robot: Robot, scene_loader: Callable[[rb.ResetRequest], tuple[str, int]], **options: Any
    ) -> None:
        if not robot.simulated:
            raise TypeError(f"{robot.backend_name} is not a simulator; serve it with RobotBridgeCore")
        super().__init__(robot, **options)
        self._scene_loader = scene_loader

    def reset(self, request: rb.ResetRequest) -> rb.ResetReply:
        self.leases.authorize(request.lease_id)
        name, count = self._scene_loader(request)
        self._state()
        self.guard = self._make_guard()
        return rb.ResetReply(
            scene=name, seed=request.seed, object_count=count, observation=self.robot.capture(None, True)
        )

    def sim_segmentation(self, request: rb.SegmentationRequest) -> rb.SegmentationReply:
        sim: Any = self.robot
        names = request.cameras or sim.camera_names()
        unknown = [n for n in names if n not in sim.camera_names()]
        if unknown:
            raise NotFound(f"unknown camera {unknown[0]!r}; cameras: {', '.join(sim.camera_names())}")
        masks = {name: sim.segmentation(name) for name in names}
        objects = [
            rb.SegmentedObject(segment_id=i, object_id=oid, label=sim.labels.get(oid, oid))
            for i, oid in enumerate(sim.world.object_ids)
        ]
        return rb.SegmentationReply(masks=masks, objects=objects)

    def sim_state(self, request: Empty) -> rb.SimStateReply:
        sim: Any = self.robot
        return sim.ground_truth()

    def sim_evaluate(self, request: rb.EvaluateRequest) -> rb.EvaluateReply:
        sim: Any = self.robot
        try:
            predicate = parse(request.predicate)
            check_ids(predicate, list(sim.placements))
        except PredicateError as exc:
            raise BadRequest(f"invalid predicate: {exc}") from None
        record = sim.episode.record(sim)
        return rb.EvaluateReply(holds=bool(predicate.evaluate(record)), snapshots=len(record.snapshots) + 1)
