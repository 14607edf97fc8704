"""``pigey bench tamp``: TAMP planning time and simulated pick-and-place success.

* ``plan_median_ms`` / ``plan_p90_ms``: wall time of grasp synthesis + IK + collision-free
  planning of one Pick (execution excluded), over ``plan_picks`` (50) picks cycling through every
  graspable kind of the object library, each among two distractors, from the home pose;
  ``plan_cpu_median_ms`` the same in this thread's CPU time (what it costs without contention).
* ``pick_place_success_rate`` over ``pick_place_trials`` (100) seeded trials: a random graspable
  object and a receptacle it fits (cup, bowl, basket: ``in``; plate: ``on``),
  sometimes a distractor; Pick then DropAbove(receptacle) through the real TAMP, perception and
  simulated robot-bridge cores in one process; success is the simulator's ``in``/``on``
  predicate after the object came to rest.

Geometry for planning comes from perception (the simulator's RGB-D and segmentation), never
from the simulator's state; the state is read only to judge the outcome.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from pigey_protocol.messages.perception import PerceiveRequest
from pigey_protocol.messages.tamp import DropAboveRequest, PickRequest
from pigey_protocol.services import perception, robot_bridge

from pigey.task import Placement
from pigey.task.objects import OBJECT_KINDS, object_kind
from pigey.task.predicates import evaluate
from services.perception.core import PerceptionCore
from services.perception.sim_detector import SimDetector
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import make_robot
from services.tamp.core import TampCore, TampSettings
from services.tamp.local import InProcessClient
from services.tamp.model import SceneModel
from services.tamp.plans import PlanFailure

GRASPABLE = tuple(sorted(k for k, v in OBJECT_KINDS.items() if v.graspable))
# Receptacle kind -> (relation, usable opening in metres: inner width for "in", top size for "on")
RECEPTACLES: dict[str, tuple[str, float]] = {
    "cup": ("in", 0.07),
    "bowl": ("in", 0.14),
    "basket": ("in", 0.16),
    "plate": ("on", 0.22),
}
# Not a receptacle: "container" is a cover (upside down; nothing goes in it, a knob tops it).
SETTLE_S = 1.5


@dataclasses.dataclass(frozen=True)
class TrialSetup:
    kind: str
    size: str
    receptacle: str
    receptacle_size: str
    placements: list[Placement]


@dataclasses.dataclass(frozen=True)
class TrialResult:
    setup: TrialSetup
    success: bool
    stage: str  # "pick", "drop", "predicate" or "ok": where it failed
    failure: str | None
    message: str
    plan_ms: float


def fits(kind: str, size: str, receptacle: str, receptacle_size: str) -> bool:
    """Whether ``kind`` can sensibly end up in/on ``receptacle`` (harness-side library knowledge)."""
    if kind == receptacle:
        return False
    relation, opening = RECEPTACLES[receptacle]
    obj, rec = object_kind(kind), object_kind(receptacle)
    scale = rec.sizes[receptacle_size] / rec.sizes[rec.default_size]
    half = obj.half_extents(size)
    longest = 2 * float(max(half[0], half[1]))
    if relation == "in":
        return longest <= opening * scale - 0.01 and obj.height_m(size) <= rec.height_m(receptacle_size) + 0.05
    return longest <= 1.2 * opening * scale and not (obj.container and longest > opening * scale)


def _placement(pid: str, kind: str, size: str, x: float, y: float, yaw: float, colour: str) -> Placement:
    return Placement(id=pid, kind=kind, label=pid, colour=colour, size=size, x=x, y=y, z=0.0, yaw=yaw)


def trial_setup(seed: int) -> TrialSetup:
    """A seeded random object, a receptacle it fits, their poses and maybe a distractor."""
    rng = np.random.default_rng(seed)
    while True:
        receptacle = str(rng.choice(list(RECEPTACLES)))
        rec_size = str(rng.choice(list(object_kind(receptacle).sizes)))
        kind = str(rng.choice(GRASPABLE))
        size = str(rng.choice(list(object_kind(kind).sizes)))
        if fits(kind, size, receptacle, rec_size):
            break
    side = 1.0 if rng.random() < 0.5 else -1.0
    obj_xy = (rng.uniform(0.38, 0.62), -side * rng.uniform(0.08, 0.28))
    rec_xy = (rng.uniform(0.42, 0.62), side * rng.uniform(0.14, 0.3))
    placements = [
        _placement("object", kind, size, *obj_xy, rng.uniform(-np.pi, np.pi), object_kind(kind).default_colour),
        _placement("receptacle", receptacle, rec_size, *rec_xy, rng.uniform(-0.5, 0.5), "blue"),
    ]
    if rng.random() < 0.5:
        distractor = str(rng.choice([k for k in GRASPABLE if not object_kind(k).container and k != kind]))
        for _ in range(20):
            xy = (rng.uniform(0.3, 0.7), rng.uniform(-0.35, 0.35))
            if min(np.hypot(xy[0] - p.x, xy[1] - p.y) for p in placements) > 0.2:
                placements.append(_placement("distractor", distractor, None, *xy, rng.uniform(-np.pi, np.pi), "green"))
                break
    return TrialSetup(kind, size, receptacle, rec_size, placements)


class SimStack:
    """Simulated robot bridge + sim perception + TAMP, wired in process (no transport)."""

    def __init__(self, placements: list[Placement], *, images: bool = False) -> None:
        self.bridge = SimulatedBridgeCore(make_robot(list(placements)), _no_reset)
        self.perception = PerceptionCore(SimDetector(), observe=self.bridge.observe)
        self.tamp = TampCore(
            InProcessClient(robot_bridge.SPEC, self.bridge),
            InProcessClient(perception.SPEC, self.perception),
            limits=self.bridge.limits(None),
            settings=TampSettings(images=images),
        )

    def holds(self, predicate: str) -> bool:
        return bool(evaluate(predicate, self.bridge.robot.episode.record(self.bridge.robot)))

    def close(self) -> None:
        self.bridge.robot.close()


def _no_reset(request):
    raise RuntimeError("bench stacks are built per trial; they do not reset")


def run_trial(seed: int) -> TrialResult:
    """Pick the object and DropAbove the receptacle; judge with the simulator's predicate."""
    setup = trial_setup(seed)
    stack = SimStack(setup.placements)
    try:
        pick = stack.tamp.pick(PickRequest(label="object"))
        plan_ms = stack.tamp.last_plan.planning_ms if stack.tamp.last_plan else float("nan")
        if not pick.success:
            return TrialResult(setup, False, "pick", str(pick.failure), pick.message, plan_ms)
        drop = stack.tamp.drop_above(DropAboveRequest(target_label="receptacle"))
        if not drop.success:
            return TrialResult(setup, False, "drop", str(drop.failure), drop.message, plan_ms)
        stack.bridge.robot.settle_objects(SETTLE_S)
        relation = RECEPTACLES[setup.receptacle][0]
        ok = stack.holds(f"{relation}(object, receptacle)")
        return TrialResult(setup, ok, "ok" if ok else "predicate", None, f"{relation} holds: {ok}", plan_ms)
    finally:
        stack.close()


def plan_timing(picks: int = 50, seed: int = 1000) -> tuple[list[float], list[float]]:
    """(wall, CPU) milliseconds to plan each of ``picks`` picks (grasp + IK + plan), cycling through the library.

    CPU time is this thread's: on a shared machine it shows the cost without the waiting.
    """
    rng = np.random.default_rng(seed)
    times, cpu = [], []
    for i in range(picks):
        kind = GRASPABLE[i % len(GRASPABLE)]
        placements = [_placement("object", kind, None, rng.uniform(0.38, 0.62), rng.uniform(-0.2, 0.2), 0.0, "red")]
        placements[0] = dataclasses.replace(placements[0], yaw=float(rng.uniform(-np.pi, np.pi)))
        for name in ("distractor_a", "distractor_b"):
            other = str(rng.choice([k for k in GRASPABLE if k != kind]))
            for _ in range(30):
                xy = (rng.uniform(0.3, 0.7), rng.uniform(-0.35, 0.35))
                if min(np.hypot(xy[0] - p.x, xy[1] - p.y) for p in placements) > 0.18:
                    placements.append(_placement(name, other, None, *xy, float(rng.uniform(-np.pi, np.pi)), "green"))
                    break
        stack = SimStack(placements)
        try:
            detections = stack.perception.perceive(_perceive_request()).detections
            scene = SceneModel.from_detections(detections)
            q = stack.bridge.robot.state().joint_positions
            t0, c0 = time.perf_counter(), time.thread_time()
            try:
                stack.tamp.tasks.plan_pick(scene, "object", q)
            except PlanFailure:  # a failed plan still took planning time
                pass
            times.append((time.perf_counter() - t0) * 1e3)
            cpu.append((time.thread_time() - c0) * 1e3)
        finally:
            stack.close()
    return times, cpu


def _perceive_request():
    return PerceiveRequest()


def run_tamp_bench(plan_picks: int = 50, pick_place_trials: int = 100, seed: int = 0) -> dict:
    t0 = time.perf_counter()
    times, cpu = plan_timing(plan_picks)
    results = [run_trial(seed + i) for i in range(pick_place_trials)]
    successes = sum(r.success for r in results)
    failures: dict[str, int] = {}
    for r in results:
        if not r.success:
            key = f"{r.stage}:{r.failure or 'predicate'}"
            failures[key] = failures.get(key, 0) + 1
    per_kind: dict[str, list[int]] = {}
    for r in results:
        per_kind.setdefault(r.setup.kind, [0, 0])
        per_kind[r.setup.kind][0] += int(r.success)
        per_kind[r.setup.kind][1] += 1
    return {
        "plan_median_ms": round(float(np.median(times)), 1),
        "plan_p90_ms": round(float(np.percentile(times, 90)), 1),
        "plan_cpu_median_ms": round(float(np.median(cpu)), 1),
        "plan_picks": len(times),
        "pick_place_trials": len(results),
        "pick_place_success_rate": round(successes / max(1, len(results)), 3),
        "failures": failures,
        "per_object": {k: f"{v[0]}/{v[1]}" for k, v in sorted(per_kind.items())},
        "wall_s": round(time.perf_counter() - t0, 1),
    }
