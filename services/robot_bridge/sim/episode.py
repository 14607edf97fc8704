"""One simulated episode: the event log, world snapshots for predicates, and perturbations.

The simulator calls :meth:`SimEpisode.monitor` every few physics steps and
:meth:`SimEpisode.on_observe` before each observation. Perturbations fire from simulator
conditions, once each, and are logged as events (``perturbation`` with the kind as detail):

* ``relocate``: while the gripper is open and its tool centre point comes within
  :data:`APPROACH_XY_M` (xy) and :data:`APPROACH_Z_M` above the object, the object jumps
  ``distance_m`` along the table in a seeded direction ("relocated mid-reach").
* ``remove_on_contact``: at the first gripper contact with the object (``any``: with any object),
  the object leaves the scene (parked far off the table; predicates skip it).
* ``drop_onto``: while the gripper holds something within :data:`PLACING_XY_M` (xy) of ``target``,
  ``object`` is dropped onto ``target`` from 5 cm above its top, on the side of the top away from the
  gripper (not into the gripper or what it holds).
* ``displace_after_release``: at the first release, ``object`` (the receptacle) jumps
  ``distance_m`` in a seeded direction, before the released object lands.
* ``shuffle_while_blind``: when the arm reaches the look-away pose, panels cover the exterior
  cameras, the objects move to new seeded positions, and after :data:`SHUFFLE_S` of simulated
  time the panels go (the "hands-free frame"). Time passes with motion or ``hold``.
* ``demonstrate``: from the first observation after the reset, each observation shows one more
  demonstrated move (a hand beside the moved object), then the scene reset to its start (hand
  still there), then the hands-free frame. Events ``demo_move`` (objects: the moved one and its
  destination id, or detail "x,y"), ``demo_reset`` and ``hands_free`` record it.

Other events: ``contact`` (the gripper starts touching an object), ``grasp`` and ``release``
(the finger sensor's verdict changes). World snapshots (for ``sequence``) are recorded after the
scene settles, at every grasp (the world just before the pick), when a released object comes to
rest, and whenever a predicate is evaluated.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from pigey_protocol.messages.robot_bridge import SimEvent

from pigey.task import (
    ANY_OBJECT,
    Demonstrate,
    DisplaceAfterRelease,
    DropOnto,
    Perturbation,
    Placement,
    Relocate,
    RemoveOnContact,
    ShuffleWhileBlind,
)
from pigey.task.objects import object_kind
from pigey.task.predicates import BodySnapshot, EpisodeRecord, Event, WorldSnapshot

if TYPE_CHECKING:
    from .mujoco_robot import MujocoRobot

APPROACH_XY_M = 0.10
APPROACH_Z_M = 0.15
PLACING_XY_M = 0.15
SHUFFLE_S = 2.0
SHUFFLE_MIN_MOVE_M = 0.08
LOOK_AWAY_TOLERANCE_RAD = 0.1
REACHABLE_X = (0.28, 0.72)  # where perturbations put objects: on the table and within reach
REACHABLE_Y = (-0.4, 0.4)
CLEARANCE_M = 0.01
RESTING_Z_M = 0.02
REST_SPEED_M_S = 0.01  # a released object at rest: a snapshot is taken
SETTLE_MIN_S = 0.2
SETTLE_MAX_S = 1.5  # an object whose bottom is lower than this rests on the table


class SimEpisode:
    """Per-reset state of the simulated world beyond physics."""

    def __init__(self, placements: list[Placement], perturbations: tuple[Perturbation, ...] = (), seed: int = 0):
        self.placements = {p.id: p for p in placements}
        self.pending: list[Perturbation] = list(perturbations)
        self.rng = np.random.default_rng([seed, 0x5EED])
        self.events: list[SimEvent] = []
        self.snapshots: list[WorldSnapshot] = []
        self.initial: WorldSnapshot | None = None
        self.removed: set[str] = set()
        self._touching: set[str] = set()
        self._grasped: str | None = None
        self._shuffle_ends: float | None = None
        self._settling: tuple[str, float] | None = None  # released object, release time
        self._demo: Demonstrate | None = next((p for p in self.pending if isinstance(p, Demonstrate)), None)
        self._demo_stage = 0
        self._demo_start: dict[str, tuple[float, float, float, float]] = {}

    # -- lifecycle -----------------------------------------------------------------------------

    def start(self, robot: MujocoRobot) -> None:
        """After the scene has settled: record the initial state."""
        self.initial = self.snapshot(robot)
        if self._demo is not None:
            self._demo_start = {oid: robot.object_pose(oid) for oid in self.placements}

    def log(self, robot: MujocoRobot, kind: str, objects: tuple[str, ...] = (), detail: str = "") -> None:
        self.events.append(
            SimEvent(time_s=float(robot.world.data.time), kind=kind, objects=list(objects), detail=detail)
        )

    # -- snapshots -----------------------------------------------------------------------------

    def snapshot(self, robot: MujocoRobot) -> WorldSnapshot:
        w, d = robot.world, robot.world.data
        bodies = {}
        for oid, p in self.placements.items():
            if oid in self.removed:
                continue
            kind = object_kind(p.kind)
            lo, hi = robot.object_aabb(oid)
            _, _, _, yaw = robot.object_pose(oid)
            body = w.object_bodies[oid]
            bodies[oid] = BodySnapshot(oid, p.kind, d.xpos[body].copy(), yaw, lo, hi, kind.container, kind.flat)
        contacts = set()
        for i in range(d.ncon):
            c = d.contact[i]
            a, b = robot.geom_owner(c.geom1), robot.geom_owner(c.geom2)
            if a and b and a != b and a not in self.removed and b not in self.removed:
                contacts.add(frozenset((a, b)))
        return WorldSnapshot(float(d.time), bodies, frozenset(contacts), robot.grasped_object())

    def record(self, robot: MujocoRobot) -> EpisodeRecord:
        """Initial state, the snapshots so far plus the current state, and the events."""
        assert self.initial is not None
        events = [Event(e.time_s, e.kind, tuple(e.objects)) for e in self.events]
        return EpisodeRecord(self.initial, [*self.snapshots, self.snapshot(robot)], events)

    # -- monitoring ----------------------------------------------------------------------------

    def monitor(self, robot: MujocoRobot) -> None:
        touching = robot.gripper_contacts() - self.removed
        for oid in sorted(touching - self._touching):
            self.log(robot, "contact", (oid,))
            self._fire_remove(robot, oid)
        self._touching = touching
        grasped = robot.grasped_object()
        now = float(robot.world.data.time)
        if grasped != self._grasped:
            if self._grasped is not None:
                self.log(robot, "release", (self._grasped,))
                self._settling = (self._grasped, now)
                self._fire_displace(robot)
            if grasped is not None:
                self.snapshots.append(self.snapshot(robot))  # the world as it was just before this pick
                self.log(robot, "grasp", (grasped,))
            self._grasped = grasped
        if self._settling is not None:
            oid, since = self._settling
            at_rest = oid in self.removed or robot.object_speed(oid) < REST_SPEED_M_S
            if (at_rest and now - since > SETTLE_MIN_S) or now - since > SETTLE_MAX_S:
                self.snapshots.append(self.snapshot(robot))  # where the released object came to rest
                self._settling = None
        self._fire_relocate(robot)
        self._fire_drop_onto(robot)
        self._run_shuffle(robot)

    def _take(self, kind: type, predicate=lambda p: True):
        for p in self.pending:
            if isinstance(p, kind) and predicate(p):
                self.pending.remove(p)
                return p
        return None

    def _fire_remove(self, robot: MujocoRobot, oid: str) -> None:
        p = self._take(RemoveOnContact, lambda p: p.object in (oid, ANY_OBJECT))
        if p is None:
            return
        robot.park(oid)
        self.removed.add(oid)
        self._touching.discard(oid)
        self.log(robot, "perturbation", (oid,), "remove_on_contact")

    def _fire_relocate(self, robot: MujocoRobot) -> None:
        if robot.gripper_closed:
            return
        tcp = robot.tcp_now()
        for p in [p for p in self.pending if isinstance(p, Relocate)]:
            if p.object in self.removed:
                continue
            x, y, z, yaw = robot.object_pose(p.object)
            top = robot.object_aabb(p.object)[1][2]
            if math.hypot(tcp[0] - x, tcp[1] - y) < APPROACH_XY_M and tcp[2] < top + APPROACH_Z_M:
                self.pending.remove(p)
                spot = self._free_spot(robot, p.object, around=(x, y), distance=p.distance_m)
                robot.teleport(p.object, spot[0], spot[1], z, yaw)
                self.log(robot, "perturbation", (p.object,), "relocate")

    def _fire_drop_onto(self, robot: MujocoRobot) -> None:
        held = robot.grasped_object()
        if held is None:
            return
        tcp = robot.tcp_now()
        for p in [p for p in self.pending if isinstance(p, DropOnto)]:
            if held == p.object or p.target in self.removed:
                continue
            tx, ty, _, _ = robot.object_pose(p.target)
            if math.hypot(tcp[0] - tx, tcp[1] - ty) < PLACING_XY_M:
                self.pending.remove(p)
                top = robot.object_aabb(p.target)[1][2]
                _, _, _, yaw = robot.object_pose(p.object)
                x, y = self._drop_spot(robot, p.object, p.target, (float(tcp[0]), float(tcp[1])))
                robot.teleport(p.object, x, y, top + 0.05, yaw)
                self.log(robot, "perturbation", (p.object, p.target), "drop_onto")

    @staticmethod
    def _drop_spot(robot: MujocoRobot, obj: str, target: str, tcp: tuple[float, float]) -> tuple[float, float]:
        """Where on ``target`` the dropped ``obj`` lands (x, y, metres): on its top, on the side away from the
        gripper, so the object appears on the target without being put inside the gripper or the object it
        is placing (a teleport into occupied space makes MuJoCo push the bodies apart, shoving the target)."""
        tx, ty, _, _ = robot.object_pose(target)
        lo, hi = robot.object_aabb(target)
        olo, ohi = robot.object_aabb(obj)
        room = max(0.0, min(hi[0] - lo[0], hi[1] - lo[1]) / 2 - max(ohi[0] - olo[0], ohi[1] - olo[1]) / 2 - 0.01)
        dx, dy = tx - tcp[0], ty - tcp[1]
        norm = math.hypot(dx, dy)
        if norm < 1e-3:
            dx, dy, norm = 1.0, 0.0, 1.0
        return tx + dx / norm * room, ty + dy / norm * room

    def _fire_displace(self, robot: MujocoRobot) -> None:
        p = self._take(DisplaceAfterRelease, lambda p: p.object not in self.removed)
        if p is None:
            return
        x, y, z, yaw = robot.object_pose(p.object)
        spot = self._free_spot(robot, p.object, around=(x, y), distance=p.distance_m)
        robot.teleport(p.object, spot[0], spot[1], z, yaw)
        self.log(robot, "perturbation", (p.object,), "displace_after_release")

    def _run_shuffle(self, robot: MujocoRobot) -> None:
        now = float(robot.world.data.time)
        if self._shuffle_ends is not None:
            if now >= self._shuffle_ends:
                robot.place_prop("occluder", None)
                self._shuffle_ends = None
                self.log(robot, "hands_free", (), "shuffle done; the view is clear")
            return
        if not robot.at_named_pose("look_away", LOOK_AWAY_TOLERANCE_RAD):
            return
        p = self._take(ShuffleWhileBlind)
        if p is None:
            return
        robot.place_prop("occluder", (0.0, 0.0, 0.0))
        ids = [o for o in (self.placements if p.objects == "all" else p.objects) if o not in self.removed]
        starts = {oid: robot.object_pose(oid) for oid in ids}
        for oid in ids:
            robot.park(oid)  # lift everything off the table first so new spots only avoid settled ones
        for oid in ids:
            x, y, z, yaw = starts[oid]
            spot = self._free_spot(robot, oid, around=(x, y), distance=None, min_move=SHUFFLE_MIN_MOVE_M)
            robot.teleport(oid, spot[0], spot[1], z, float(self.rng.uniform(-math.pi, math.pi)))
        self._shuffle_ends = now + SHUFFLE_S
        self.log(robot, "perturbation", tuple(ids), "shuffle_while_blind")

    # -- demonstration -------------------------------------------------------------------------

    def on_observe(self, robot: MujocoRobot) -> None:
        demo = self._demo
        if demo is None:
            return
        stage = self._demo_stage
        moves = demo.moves
        if stage < len(moves):
            move = moves[stage]
            if isinstance(move.to, str):
                tx, ty, _, _ = robot.object_pose(move.to)
                z = robot.object_aabb(move.to)[1][2] + 0.01
                where, detail = (move.object, move.to), ""
            else:
                (tx, ty), z = move.to, 0.0
                where, detail = (move.object,), f"{tx:.3f},{ty:.3f}"
            _, _, _, yaw = robot.object_pose(move.object)
            robot.teleport(move.object, tx, ty, z, yaw)
            robot.place_prop("hand", (tx, ty - 0.12, 0.1))
            robot.settle_objects()
            self.log(robot, "demo_move", where, detail)
        elif stage == len(moves):
            for oid, (x, y, z, yaw) in self._demo_start.items():
                if oid not in self.removed:
                    robot.teleport(oid, x, y, z, yaw)
            robot.settle_objects()
            self.log(robot, "demo_reset", tuple(self._demo_start))
        elif stage == len(moves) + 1:
            robot.place_prop("hand", None)
            self.pending = [p for p in self.pending if p is not demo]
            self._demo = None
            self.log(robot, "hands_free", (), "demonstration over")
        self._demo_stage += 1

    # -- placement -----------------------------------------------------------------------------

    def _free_spot(
        self,
        robot: MujocoRobot,
        oid: str,
        *,
        around: tuple[float, float],
        distance: float | None,
        min_move: float = 0.0,
        tries: int = 400,
    ) -> tuple[float, float]:
        """A reachable table point where ``oid`` overlaps nothing; at ``distance`` from ``around``
        when given (the closest feasible distance otherwise), anywhere at least ``min_move`` away."""
        p = self.placements[oid]
        radius = object_kind(p.kind).footprint_radius_m(p.size)
        # Obstacles: objects resting on the table (not parked, held or in the air).
        others = [
            (robot.object_pose(o)[:2], object_kind(q.kind).footprint_radius_m(q.size))
            for o, q in self.placements.items()
            if o != oid
            and o not in self.removed
            and not robot.is_parked(o)
            and robot.object_aabb(o)[0][2] < RESTING_Z_M
        ]
        best, best_err = None, math.inf
        for _ in range(tries):
            if distance is None:
                x, y = self.rng.uniform(*REACHABLE_X), self.rng.uniform(*REACHABLE_Y)
            else:
                angle = self.rng.uniform(0, 2 * math.pi)
                r = distance * self.rng.uniform(0.9, 1.1)
                x, y = around[0] + r * math.cos(angle), around[1] + r * math.sin(angle)
            if not (REACHABLE_X[0] <= x <= REACHABLE_X[1] and REACHABLE_Y[0] <= y <= REACHABLE_Y[1]):
                continue
            if math.hypot(x - around[0], y - around[1]) < min_move:
                continue
            if any(math.hypot(x - ox, y - oy) < radius + orad + CLEARANCE_M for (ox, oy), orad in others):
                continue
            err = 0.0 if distance is None else abs(math.hypot(x - around[0], y - around[1]) - distance)
            if err < best_err:
                best, best_err = (x, y), err
                if err < 0.01:
                    break
        if best is None:
            raise RuntimeError(f"no free spot on the table for {oid!r}; the scene is too crowded for this perturbation")
        return best
