"""Pick and place as sequences of planned, collision-checked joint-space segments.

A pick is: transit (OMPL) to a pre-grasp 10 cm back along the approach, a straight approach to
the grasp, close, a straight lift of 12 cm. A place is: transit with the held object attached
to a pose above the drop point, a straight descent until the held object's bottom is just above
the drop height, open, a straight retreat upwards. Straight segments are solved by IK every
centimetre so the TCP really moves along a line.

Failures raise :class:`PlanFailure` carrying the :class:`FailureCode` to report:
``unreachable`` (outside the arm's reach or the workspace box), ``no_grasp_found``, ``ik_failed``
(no candidate has an IK solution), ``collision`` (solutions exist but all collide, or the robot
starts in collision), ``plan_failed`` (no collision-free path to any valid candidate).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Literal

import numpy as np
from pigey_protocol.messages.common import FailureCode

from pigey.kinematics import ArmKinematics, Transform

from .collision import CollisionChecker, Margins
from .errors import TampError
from .grasps import Grasp, GraspSettings, synthesize
from .model import ObjectModel, SceneModel
from .planner import MotionPlanner, PlanningFailed

# The DROID reset configuration (the bridge's "home"): a second IK seed that is always sensible.
READY_Q = np.array([0.0, -np.pi / 5, 0.0, -4 * np.pi / 5, 0.0, 3 * np.pi / 5, 0.0])
REACH_M = 0.855  # FR3 reach from the shoulder axis, metres
SHOULDER_Z_M = 0.333
PREGRASP_M = 0.10
LIFT_M = 0.12
PREDROP_M = 0.08
RETREAT_M = 0.10
LINE_STEP_M = 0.01
DROP_CLEARANCE_M = 0.015  # the held object's bottom is released this far above the drop height
TRANSIT_MARGINS = Margins(objects=0.015, table=0.01, held=0.01)
CONTACT_MARGINS = Margins(objects=0.004, table=0.0, held=0.004)
ESCAPE_MARGINS = Margins(objects=0.0, table=0.0, held=0.0)
PLACE_YAWS = (0.0, np.pi / 6, -np.pi / 6, np.pi / 3, -np.pi / 3, np.pi / 2, -np.pi / 2, np.pi)

Gripper = Literal["open", "close"] | None


class PlanFailure(TampError):
    """Planning did not produce a plan; ``code`` is the typed failure to report."""

    def __init__(self, code: FailureCode, message: str) -> None:
        super().__init__(message)
        self.code = code


@dataclasses.dataclass(frozen=True)
class Segment:
    """One motion: an (N, 7) joint path, a speed (fraction of the velocity limits), a gripper command after."""

    name: str
    path: np.ndarray
    speed_fraction: float
    gripper: Gripper = None


@dataclasses.dataclass(frozen=True)
class HeldObject:
    """What the gripper carries, in the TCP frame (metres)."""

    label: str
    half_extents: np.ndarray  # (3,)
    centre_in_tcp: np.ndarray  # (3,)
    rotation_in_tcp: np.ndarray  # (3, 3)
    hang_m: float  # how far the object's bottom is below the TCP (along -z of the base) when upright
    width_m: float | None = None  # the pad gap closed on it (None: unknown, fingers modelled open)


@dataclasses.dataclass(frozen=True)
class Plan:
    segments: list[Segment]
    planning_ms: float
    grasp: Grasp | None = None
    held: HeldObject | None = None  # for a pick: the object once grasped
    candidates_tried: int = 0


@dataclasses.dataclass(frozen=True)
class TaskSettings:
    transit_speed: float = 0.45  # fraction of each joint's velocity limit
    contact_speed: float = 0.12  # approach, descent
    lift_speed: float = 0.25
    max_grasp_candidates: int = 12
    planning_budget_s: float = 8.0  # over all candidates of one action


class TaskPlanner:
    """Plans picks and places for one robot; owns nothing but its collaborators (not thread-safe)."""

    def __init__(
        self,
        kinematics: ArmKinematics,
        checker: CollisionChecker,
        planner: MotionPlanner,
        settings: TaskSettings | None = None,
    ) -> None:
        self.kin = kinematics
        self.checker = checker
        self.planner = planner
        self.settings = settings or TaskSettings()

    # -- pick ----------------------------------------------------------------------------------

    def plan_pick(self, scene: SceneModel, label: str, q_start: np.ndarray) -> Plan:
        t0 = time.perf_counter()
        target = scene.objects[label]
        self._check_reachable(target.centre, f"{label!r}")
        grasps = synthesize(target, scene.others(label), GraspSettings(table_z=scene.table_z))
        if not grasps:
            raise PlanFailure(
                FailureCode.NO_GRASP_FOUND,
                f"no grasp fits {label!r} (extents {np.round(2 * target.half_extents, 3).tolist()} m): "
                "too wide for the 85 mm jaws with no rim, or crowded by neighbours; try VLARollout",
            )
        self.checker.detach()
        self.checker.set_obstacles(scene.obstacles())
        start_segments, q_from = self._escape_if_needed(q_start)
        counts = {"ik": 0, "collision": 0, "plan": 0}
        deadline = t0 + self.settings.planning_budget_s
        tried = 0
        for grasp in grasps[: self.settings.max_grasp_candidates]:
            if time.perf_counter() > deadline:
                break
            tried += 1
            result = self._try_grasp(grasp, target, q_from, counts)
            if result is None:
                continue
            segments, held = result
            ms = (time.perf_counter() - t0) * 1e3
            return Plan(start_segments + segments, ms, grasp, held, tried)
        raise self._grasp_failure(label, counts, tried)

    def _grasp_failure(self, label: str, counts: dict[str, int], tried: int) -> PlanFailure:
        if counts["plan"]:
            return PlanFailure(
                FailureCode.PLAN_FAILED,
                f"{tried} grasps of {label!r} are reachable but no collision-free path leads to any; "
                "clear the way or try VLARollout",
            )
        if counts["collision"]:
            return PlanFailure(
                FailureCode.COLLISION,
                f"every reachable grasp of {label!r} ({counts['collision']}) collides with the scene or the table; "
                "move neighbours away or try VLARollout",
            )
        return PlanFailure(
            FailureCode.IK_FAILED,
            f"no inverse-kinematics solution for any of {tried} grasps of {label!r}; it may be too far or too "
            "low for the wrist; push it closer or try VLARollout",
        )

    def _try_grasp(
        self, grasp: Grasp, target: ObjectModel, q_from: np.ndarray, counts: dict[str, int]
    ) -> tuple[list[Segment], HeldObject] | None:
        flipped = grasp.rotation @ np.diag([-1.0, -1.0, 1.0])  # the same grasp turned half a turn
        options = []
        for rotation in (grasp.rotation, flipped):
            pre = Transform(grasp.position - PREGRASP_M * rotation[:, 2], rotation)
            q_pre = self._ik(pre, (q_from, READY_Q))
            if q_pre is None:
                continue
            options.append((float(np.max(np.abs(q_pre - q_from))), rotation, q_pre))
        if not options:
            counts["ik"] += 1
            return None
        options.sort(key=lambda o: o[0])
        for _, rotation, q_pre in options:
            at = Transform(grasp.position, rotation)
            pre = Transform(grasp.position - PREGRASP_M * rotation[:, 2], rotation)
            approach = self._line(q_pre, pre, at)
            if approach is None:
                counts["ik"] += 1
                continue
            q_grasp = approach[-1]
            lifted = Transform(grasp.position + np.array([0.0, 0.0, LIFT_M]), rotation)
            lift = self._line(q_grasp, at, lifted)
            if lift is None:
                counts["ik"] += 1
                continue
            with self.checker.margins_set(TRANSIT_MARGINS):
                pre_ok = self.planner.valid(q_pre)
            with self.checker.margins_set(CONTACT_MARGINS), self.checker.ignoring([target.label]):
                contact_ok = self.planner.path_valid(approach) and self.planner.path_valid(lift)
            if not (pre_ok and contact_ok):
                counts["collision"] += 1
                continue
            try:
                with self.checker.margins_set(TRANSIT_MARGINS):
                    transit = self.planner.plan(q_from, q_pre)
            except PlanningFailed as exc:
                if exc.reason == "start_invalid":
                    raise PlanFailure(FailureCode.COLLISION, f"the arm starts in collision: {exc}") from None
                counts["plan"] += 1
                continue
            s = self.settings
            segments = [
                Segment("transit", transit, s.transit_speed, "open"),
                Segment("approach", approach, s.contact_speed, "close"),
                Segment("lift", lift, s.lift_speed),
            ]
            return segments, self._held(target, at)
        return None

    def _held(self, target: ObjectModel, tcp: Transform) -> HeldObject:
        box = target.obstacle(target.bottom_z)  # the object's own box (not extended to the table)
        rot_t = tcp.rotation.T
        return HeldObject(
            label=target.label,
            half_extents=np.asarray(box.half_extents, dtype=float),
            centre_in_tcp=rot_t @ (box.centre - tcp.position),
            rotation_in_tcp=rot_t @ box.rotation,
            hang_m=float(tcp.position[2] - target.bottom_z),
        )

    # -- place ---------------------------------------------------------------------------------

    def plan_place(
        self,
        scene: SceneModel,
        held: HeldObject,
        drop_xy: np.ndarray,
        bottoms: list[float],
        clear_z: float,
        q_start: np.ndarray,
    ) -> Plan:
        """Carry ``held`` so its centre is over ``drop_xy`` (2,) and release it just above a height in ``bottoms``.

        ``bottoms`` are release heights for the held object's bottom, preferred (lowest) first: a
        container's floor, its middle, its rim. ``clear_z`` is what the held object must pass over
        on the way down (the receptacle's top): the straight descent starts above it.
        """
        t0 = time.perf_counter()
        drop_xy = np.asarray(drop_xy, dtype=float)
        highest = max(bottoms) + DROP_CLEARANCE_M + held.hang_m
        self._check_reachable(np.array([drop_xy[0], drop_xy[1], highest]), "the drop point")
        self.checker.set_obstacles(scene.obstacles())
        self.checker.attach(held.half_extents, held.centre_in_tcp, held.rotation_in_tcp, held.width_m)
        above_z = max(highest + PREDROP_M, clear_z + DROP_CLEARANCE_M + held.hang_m + 0.04)
        try:
            start_segments, q_from = self._escape_if_needed(q_start)
            current = self.kin.fk(q_from).rotation
            counts = {"ik": 0, "collision": 0, "plan": 0}
            for bottom_z, yaw in [(b, y) for b in bottoms for y in PLACE_YAWS]:
                tcp_z = bottom_z + DROP_CLEARANCE_M + held.hang_m
                c, s_ = np.cos(yaw), np.sin(yaw)
                rotation = np.array([[c, -s_, 0], [s_, c, 0], [0, 0, 1]]) @ current
                offset = rotation @ held.centre_in_tcp  # the object's centre lands on drop_xy, not the TCP
                at = Transform(np.array([drop_xy[0] - offset[0], drop_xy[1] - offset[1], tcp_z]), rotation)
                above = Transform(np.array([at.position[0], at.position[1], above_z]), rotation)
                q_above = self._ik(above, (q_from, READY_Q))
                if q_above is None:
                    counts["ik"] += 1
                    continue
                descent = self._line(q_above, above, at)
                if descent is None:
                    counts["ik"] += 1
                    continue
                up = Transform(np.array([at.position[0], at.position[1], max(above_z, tcp_z + RETREAT_M)]), rotation)
                retreat = self._line(descent[-1], at, up)
                with self.checker.margins_set(TRANSIT_MARGINS):
                    above_ok = self.planner.valid(q_above)
                with self.checker.margins_set(CONTACT_MARGINS):
                    descent_ok = self.planner.path_valid(descent)
                if retreat is not None:
                    self.checker.detach()
                    with self.checker.margins_set(CONTACT_MARGINS):
                        retreat_ok = self.planner.path_valid(retreat)
                    self.checker.attach(held.half_extents, held.centre_in_tcp, held.rotation_in_tcp, held.width_m)
                else:
                    retreat_ok = True  # staying at the release pose is acceptable
                if not (above_ok and descent_ok and retreat_ok):
                    counts["collision"] += 1
                    continue
                try:
                    with self.checker.margins_set(TRANSIT_MARGINS):
                        transit = self.planner.plan(q_from, q_above)
                except PlanningFailed as exc:
                    if exc.reason == "start_invalid":
                        raise PlanFailure(FailureCode.COLLISION, f"the arm starts in collision: {exc}") from None
                    counts["plan"] += 1
                    continue
                st = self.settings
                segments = [
                    Segment("transit", transit, st.transit_speed),
                    Segment("descent", descent, st.contact_speed, "open"),
                ]
                if retreat is not None:
                    segments.append(Segment("retreat", retreat, st.lift_speed))
                return Plan(start_segments + segments, (time.perf_counter() - t0) * 1e3)
        finally:
            self.checker.detach()
        if counts["plan"]:
            raise PlanFailure(FailureCode.PLAN_FAILED, "no collision-free path to above the drop point")
        if counts["collision"]:
            raise PlanFailure(
                FailureCode.COLLISION,
                "the held object would collide at the drop point (the target is too tall or crowded); "
                "drop somewhere clear or higher",
            )
        raise PlanFailure(FailureCode.IK_FAILED, "no inverse-kinematics solution above the drop point")

    # -- moves ---------------------------------------------------------------------------------

    def plan_lift_clear(self, q_start: np.ndarray, min_z: float) -> list[Segment]:
        """A straight move up until the TCP is at least ``min_z`` (empty when it already is)."""
        pose = self.kin.fk(q_start)
        if pose.position[2] >= min_z:
            return []
        line = self._line(q_start, pose, Transform(pose.position + [0, 0, min_z - pose.position[2]], pose.rotation))
        return [] if line is None else [Segment("lift_clear", line, self.settings.lift_speed)]

    # -- pieces --------------------------------------------------------------------------------

    def _check_reachable(self, point: np.ndarray, what: str) -> None:
        lo, hi = self.checker.workspace_min, self.checker.workspace_max
        if lo is not None and hi is not None and (np.any(point[:2] < lo[:2]) or np.any(point[:2] > hi[:2])):
            raise PlanFailure(
                FailureCode.UNREACHABLE,
                f"{what} at ({point[0]:.2f}, {point[1]:.2f}) m is outside the workspace "
                f"x [{lo[0]:.2f}, {hi[0]:.2f}], y [{lo[1]:.2f}, {hi[1]:.2f}] m",
            )
        distance = float(np.linalg.norm([point[0], point[1], point[2] - SHOULDER_Z_M]))
        if distance > REACH_M:
            raise PlanFailure(
                FailureCode.UNREACHABLE,
                f"{what} is {distance:.2f} m from the shoulder; the arm reaches {REACH_M:.2f} m",
            )

    def _ik(self, pose: Transform, seeds: tuple[np.ndarray, ...]) -> np.ndarray | None:
        for seed in seeds:
            result = self.kin.solve_ik(pose, seed, posture_gain=0.05)
            if result.success:
                return result.q
        return None

    def _line(self, q_from: np.ndarray, start: Transform, end: Transform) -> np.ndarray | None:
        """Joint path (N, 7) moving the TCP straight from ``start`` to ``end`` (orientation fixed to ``end``)."""
        distance = float(np.linalg.norm(end.position - start.position))
        steps = max(1, int(np.ceil(distance / LINE_STEP_M)))
        path = [np.asarray(q_from, dtype=float)]
        for k in range(1, steps + 1):
            pose = Transform(start.position + (end.position - start.position) * (k / steps), end.rotation)
            result = self.kin.solve_ik(pose, path[-1], posture_gain=0.0)
            if not result.success or np.max(np.abs(result.q - path[-1])) > 0.25:
                return None
            path.append(result.q)
        return np.array(path)

    def _escape_if_needed(self, q_start: np.ndarray) -> tuple[list[Segment], np.ndarray]:
        """When the start violates the transit margins (resting close to something), back off straight up."""
        with self.checker.margins_set(TRANSIT_MARGINS):
            if self.planner.valid(q_start):
                return [], q_start
        with self.checker.margins_set(ESCAPE_MARGINS):
            if not self.planner.valid(q_start):
                raise PlanFailure(
                    FailureCode.COLLISION,
                    f"the arm starts in collision ({self.planner.why(q_start)}); move it clear (GoHome) first",
                )
            pose = self.kin.fk(q_start)
            for rise in (0.03, 0.06, 0.1):
                line = self._line(q_start, pose, Transform(pose.position + [0, 0, rise], pose.rotation))
                if line is None or not self.planner.path_valid(line):
                    continue
                with self.checker.margins_set(TRANSIT_MARGINS):
                    if self.planner.valid(line[-1]):
                        return [Segment("escape", line, self.settings.lift_speed)], line[-1]
        return [], q_start  # let the planner report what is wrong
