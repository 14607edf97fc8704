"""The robot bridge core: protocol requests in, checked commands to a :class:`Robot` out.

Every motion command passes :class:`SafetyGuard` before the backend sees it. ``stop`` is a
concurrent method: it is answered at once, even while a trajectory runs, and ends it.
Simulator-only methods (``sim_*``) exist only when the backend is simulated.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np
from pigey_protocol.errors import BadRequest, NotFound
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import CancelReply, Empty, Observation

from pigey.task.predicates import PredicateError, check_ids, parse

from .robot import MotionOutcome, Robot
from .safety import SafetyGuard

NAMED_MOVE_SPEED_RAD_S = 0.9  # peak joint speed of moves between named poses
NAMED_MOVE_HZ = 50.0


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

    def __init__(self, robot: Robot):
        self.robot = robot
        self.backend_name = robot.backend_name
        self.guard = SafetyGuard(robot.limits(), robot.tcp_position)
        self._moving = threading.Event()
        self._stop_requested = threading.Event()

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
        return _message(rb.LimitsReply, self.robot.limits())

    # -- motion --------------------------------------------------------------------------------

    def _run_motion(self, times: np.ndarray, positions: np.ndarray) -> MotionOutcome:
        self._stop_requested.clear()
        self._moving.set()
        try:
            return self.robot.execute_trajectory(times, positions, self._stop_requested.is_set)
        finally:
            self._moving.clear()

    def _reply(self, outcome: MotionOutcome) -> rb.MotionReply:
        return _message(rb.MotionReply, outcome, state=self.robot.state())

    def execute_trajectory(self, request: rb.ExecuteTrajectoryRequest) -> rb.MotionReply:
        traj = request.trajectory
        self.guard.check_trajectory(traj.times_s, traj.positions_rad, self.robot.state().joint_positions)
        outcome = self._run_motion(traj.times_s, traj.positions_rad)
        if outcome.completed and request.gripper is not None:
            self.robot.set_gripper(1.0 if request.gripper == "close" else 0.0, wait=True)
        return self._reply(outcome)

    def move_to_named(self, request: rb.MoveToNamedRequest) -> rb.MotionReply:
        current = self.robot.state().joint_positions
        times, positions = eased_joint_path(current, self.robot.named_pose(request.pose), NAMED_MOVE_SPEED_RAD_S)
        positions[0] = current
        self.guard.check_trajectory(times, positions, current, workspace=False)
        return self._reply(self._run_motion(times, positions))

    def hold(self, request: rb.HoldRequest) -> rb.MotionReply:
        self._stop_requested.clear()
        self._moving.set()
        try:
            return self._reply(self.robot.hold(request.seconds, self._stop_requested.is_set))
        finally:
            self._moving.clear()

    def step_action(self, request: rb.StepActionRequest) -> rb.StepActionReply:
        self.guard.check_step_action(request.action, request.action_space, self.robot.state().joint_positions)
        applied = self.robot.step_action(np.asarray(request.action, dtype=np.float64), request.action_space)
        observation = self.observe(rb.ObserveRequest(cameras=request.cameras)) if request.observe else None
        return rb.StepActionReply(applied_action=applied, state=self.robot.state(), observation=observation)

    def gripper(self, request: rb.GripperRequest) -> rb.GripperReply:
        self.robot.set_gripper(request.position, request.wait)
        return rb.GripperReply(state=self.robot.state())

    def stop(self, request: Empty) -> CancelReply:
        """Concurrent: ends a running motion at its next control step; the arm holds position."""
        was_running = self._moving.is_set()
        self._stop_requested.set()
        self.robot.request_stop()
        return CancelReply(was_running=was_running)

    def interrupt(self) -> None:
        """Called by the runtime on SIGTERM: stop the arm before the service exits."""
        self._stop_requested.set()
        self.robot.request_stop()


class SimulatedBridgeCore(RobotBridgeCore):
    """Adds the simulator-only methods: scene reset, segmentation and ground truth.

    ``scene_loader(request)`` rebuilds the world for a reset and returns (scene name, object count).
    """

    def __init__(self, robot: Robot, scene_loader: Callable[[rb.ResetRequest], tuple[str, int]]):
        if not robot.simulated:
            raise TypeError(f"{robot.backend_name} is not a simulator; serve it with RobotBridgeCore")
        super().__init__(robot)
        self._scene_loader = scene_loader

    def reset(self, request: rb.ResetRequest) -> rb.ResetReply:
        name, count = self._scene_loader(request)
        self.guard = SafetyGuard(self.robot.limits(), self.robot.tcp_position)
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
