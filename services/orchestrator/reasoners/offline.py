"""The offline reasoner: no network, general rules over what perception reports.

1. :mod:`.instruction` parses the instruction into a typed goal (selection by name, category,
   world knowledge, attribute, superlative, exclusion, odd-one-out, quantity, relation; sequences,
   conditions, stacking, restore-after-shuffle, replay-a-demonstration). An instruction it cannot
   parse ends the episode with ``reasoner_error`` naming the part it did not understand.
2. After every Perceive, :class:`.planner.Planner` turns the goal and the newest detections into
   the next subgoal: move X to Y (a label or a table point), pick up X, or finished.
3. The subgoal runs through the verify-retry-escalate skill (paper, Appendix "Backend Routing
   Rules"): Pick, Perceive to see which object is between the fingers (the wrong one goes back
   where it was first seen, never onto the destination), DropAbove, Perceive to verify; after
   anything that failed, Perceive; after two failed Picks of a target, VLARollout with a short
   concrete subgoal (TAMP again afterwards if the VLA made no progress). Done only right after a
   Perceive in which the goal holds by geometry.
4. Restore: record every object's first pose, LookAway, poll LookBack(verify_only) until the
   exterior view is uncovered, LookBack, Perceive, then move each displaced object back to its
   recorded coordinates, blockers first. Imitate: Perceive while the demonstration runs, keep a
   numbered log of single-object moves, and once the scene is reset and stops changing, replay
   the moves in order.
5. Open loop: every step is planned from the first perception, with the effects of the plan's own
   actions imagined (nothing is observed).
6. Labels that drift between perceives ("bowl", then "basin") are mapped back to the name the
   object was first seen under (:mod:`.identity`), so a choice made early keeps its object.

It never sees a task id, a success predicate or simulator state: only detections, the robot
state, the images and the episode memory.
"""

from __future__ import annotations

import copy
import json
import math
from typing import Any

import numpy as np

from ..errors import ReasonerError
from ..tools import ToolCall
from . import grounding as g
from .base import Decision, Reasoner, TurnView
from .fallback import GoalFallback
from .goal import Imitate, Restore, to_json
from .identity import Identities
from .instruction import parse, understand
from .planner import Finished, Move, PickUp, Planner, Rollout

__all__ = ["OfflineReasoner", "parse"]

PICK_FAILURES_BEFORE_VLA = 2
PLACE_FAILURES_BEFORE_VLA = 2  # failed DropAbove over one target before a VLARollout places it
VLA_TRIES = 2  # VLA escalations for one object before the plan goes on without it
EXTERIOR = "exterior_1"
RESTORE_TOLERANCE_M = 0.02  # an object this far from its recorded position is moved back
RESTORE_TRIES = 3  # moves of one object back before accepting where it landed
MOVED_M = 0.03  # between two perceptions, an object this far from where it was has moved
MAX_POLLS = 12
MAX_WATCH = 16
OPEN_LOOP_MAX_ACTIONS = 24


def image_covered(image: np.ndarray | None, reference: np.ndarray | None) -> bool:
    """The exterior view is blocked: nearly one colour, or nothing like the view seen at the start."""
    if image is None or image.size == 0:
        return True
    a = np.asarray(image, dtype=np.float32)
    if a.ndim == 3 and a.mean(axis=2).std() < 12.0:
        return True
    if reference is not None and reference.shape == image.shape:
        return float(np.abs(a - np.asarray(reference, dtype=np.float32)).mean()) > 45.0
    return False


def _detections_by_label(detections: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    return {d["label"]: d for d in detections}


def _moved(a: dict[str, Any], b: dict[str, Any], threshold: float = MOVED_M) -> bool:
    return float(np.linalg.norm(np.subtract(a["centroid_m"], b["centroid_m"]))) > threshold


class OfflineReasoner(Reasoner):
    name = "offline"

    def __init__(self) -> None:
        self.goal = None
        self._reset()

    def _reset(self) -> None:
        self.reading: list[str] = []  # said once, in the first turn's thought
        self.planner: Planner | None = None
        self.first: dict[str, dict[str, Any]] | None = None  # the first perception, by label
        self.first_exterior: np.ndarray | None = None
        self.phase = "start"
        self.polls = 0
        self.restore_moves: dict[str, int] = {}
        self.watch: list[dict[str, dict[str, Any]]] = []
        self.demo: list[Move] | None = None
        self.demo_index = 0
        self.demo_dropped = False
        self.virtual: list[dict[str, Any]] | None = None
        self.planned = 0
        self.vla_tries: dict[str, int] = {}
        self.place_vla_at: dict[str, int] = {}
        self.identities = Identities()

    def begin(self, instruction, tools) -> None:
        """Reads the instruction into a goal. A refused instruction goes once to the optional fallback model
        (``PIGEY_OFFLINE_FALLBACK_URL``, :mod:`.fallback`) when one is set; what the reader corrected and the
        model's reading are said in the first turn's thought, so the trace shows them."""
        self._reset()
        try:
            self.goal, notes = understand(instruction)
            self.reading = [f"reading the instruction: {'; '.join(notes)}"] if notes else []
        except ReasonerError as refusal:
            fallback = GoalFallback.from_env()
            if fallback is None:
                raise
            answer = fallback.read(instruction, refusal)
            self.goal = answer.goal
            self.reading = [
                f"the offline reader refused ({refusal}); the fallback model {answer.model!r} at {answer.url} read "
                f"it as {json.dumps(to_json(answer.goal))}"
            ]
        if not isinstance(self.goal, (Restore, Imitate)):
            self.planner = Planner(self.goal)

    # -- the turn --------------------------------------------------------------------------------

    def decide(self, view: TurnView) -> Decision:
        """Plans on stable object names (labels may drift between perceives: :mod:`.identity`); the
        call goes out with the labels perception reports now."""
        assert self.goal is not None, "begin() first"
        decision = self.identities.decision(self._decide(self.identities.view(view)))
        if self.reading:
            decision = Decision(f"{' '.join(self.reading)}. {decision.thought}", decision.call)
            self.reading = []
        return decision

    def _decide(self, view: TurnView) -> Decision:
        if view.open_loop:
            return self._plan_step(view)
        last, result = view.last_call, view.last_result
        if last is None or result is None:
            return Decision("look at the scene first", ToolCall("Perceive"))
        if not result.ok and "starts in collision" in (result.message or ""):
            # the arm rests against something (a cancelled motion, a release in contact): back off first
            return Decision(
                f"{last.name} failed: the arm starts in collision, so move it clear first", ToolCall("GoHome")
            )
        if not result.ok:
            why = result.failure or result.rule_violated
            return Decision(f"{last.name} failed ({why}): perceive again before anything else", ToolCall("Perceive"))
        if isinstance(self.goal, Restore) and last.name in ("LookAway", "LookBack"):
            return self._blind(view)
        if last.name == "Pick":
            return Decision(
                "the gripper sensor confirms a grasp: look to verify which object is held", ToolCall("Perceive")
            )
        if last.name == "VLARollout" and not (result.data.get("robot") or {}).get("is_grasped"):
            return Decision(
                "the rollout ended with nothing in hand: clear the arm out of the view before looking",
                ToolCall("GoHome"),
            )
        if last.name != "Perceive":
            return Decision(f"{last.name} done: perceive to verify the outcome", ToolCall("Perceive"))
        if self.first is None:
            self.first = copy.deepcopy(_detections_by_label(view.detections))
            self.first_exterior = view.images.get(EXTERIOR)
        if isinstance(self.goal, Restore):
            return self._restore(view)
        if isinstance(self.goal, Imitate):
            return self._imitate(view)
        assert self.planner is not None
        for _ in range(4):
            action = self.planner.next(view.detections, self._holding(view))
            label = getattr(action, "obj", None)
            if self._holding(view) or label is None or self.vla_tries.get(label, 0) < VLA_TRIES:
                break
            self.planner.unmovable.add(label)  # neither TAMP nor the VLA can lift it: plan without it
        return self._act(view, action)

    # -- the skill: pick, verify, place, verify --------------------------------------------------

    @staticmethod
    def _holding(view: TurnView) -> str | None:
        holding = view.memory.get("currently_holding")
        if holding is None and view.memory.get("is_grasped"):
            picks = [a for a in view.memory.get("actions_taken", []) if a["tool"] == "Pick" and a["ok"]]
            holding = picks[-1]["args"].get("label") if picks else None
        return holding

    def _act(self, view: TurnView, action) -> Decision:
        holding = self._holding(view)
        if isinstance(action, Finished):
            return Decision(f"{action.why}: done", ToolCall("Done"))
        if isinstance(action, Rollout):
            return Decision(action.why, ToolCall("VLARollout", {"subgoal": action.subgoal}))
        if isinstance(action, PickUp):
            if holding and holding != action.obj:
                return self._put_back(view, holding)
            return self._pick(view, action.obj, action.why)
        assert isinstance(action, Move)
        if holding == action.obj:
            if self.planner is not None:
                self.planner.note_placed(action.obj, action.dest)
            if action.dest is not None:
                failed = [
                    a
                    for a in view.memory.get("actions_taken", [])
                    if a["tool"] == "DropAbove" and not a["ok"] and a["args"].get("target_label") == action.dest
                ]
                if (
                    len(failed) >= PLACE_FAILURES_BEFORE_VLA
                    and len(failed) % PLACE_FAILURES_BEFORE_VLA == 0
                    and self.place_vla_at.get(action.dest) != len(failed)
                ):
                    self.place_vla_at[action.dest] = len(failed)  # then TAMP again (bidirectional fallback)
                    rel = (
                        "in"
                        if g.is_receptacle(
                            next((d for d in view.detections if d["label"] == action.dest), {"label": action.dest})
                        )
                        else "on"
                    )
                    return Decision(
                        f"DropAbove over the {action.dest} failed {len(failed)} times: hand the place to the VLA",
                        ToolCall("VLARollout", {"subgoal": f"put the {holding} {rel} the {action.dest}"}),
                    )
                args: dict[str, Any] = {"target_label": action.dest}
                if action.offset != (0.0, 0.0):
                    args |= {"dx_m": action.offset[0], "dy_m": action.offset[1]}
                    why = f"{action.why}, beside what is already in it"
                else:
                    why = action.why
                return Decision(f"holding the {holding}: {why}", ToolCall("DropAbove", args))
            x, y, z = action.at
            return Decision(
                f"holding the {holding}: {action.why}",
                ToolCall("DropAbove", {"abs_x": round(x, 4), "abs_y": round(y, 4), "abs_z": round(z, 4)}),
            )
        if holding:
            return self._put_back(view, holding)
        return self._pick(view, action.obj, action.why)

    def _pick(self, view: TurnView, label: str, why: str) -> Decision:
        failures = view.memory.get("pick_failures", {}).get(label, 0)
        if failures >= PICK_FAILURES_BEFORE_VLA:
            self.vla_tries[label] = self.vla_tries.get(label, 0) + 1
            return Decision(
                f"Pick of the {label} failed {failures} times: escalate to the VLA",
                ToolCall("VLARollout", {"subgoal": f"pick up the {label}"}),
            )
        return Decision(f"{why}: pick the {label} with TAMP", ToolCall("Pick", {"label": label}))

    def _put_back(self, view: TurnView, held: str) -> Decision:
        home = view.memory.get("initial_poses", {}).get(held)
        if home is None:
            return Decision(
                f"holding the wrong object ({held}) and no record of where it was: release it", ToolCall("Release")
            )
        x, y, z = home
        return Decision(
            f"holding the wrong object ({held}): put it back where it was first seen, not on the destination",
            ToolCall("DropAbove", {"abs_x": x, "abs_y": y, "abs_z": z}),
        )

    # -- restore after a shuffle -----------------------------------------------------------------

    def _restore(self, view: TurnView) -> Decision:
        if self.phase == "start":
            self.phase = "away"
        if self.phase == "away":
            return Decision(
                "the start is recorded (every object's coordinates): look away while the scene is shuffled",
                ToolCall("LookAway", {"wait_s": 0.5}),
            )
        if self.phase == "polling":
            return Decision("still turned away: check whether the view is clear", self._poll())
        return self._act(view, self._restore_plan(view))

    def _poll(self) -> ToolCall:
        self.polls += 1
        return ToolCall("LookBack", {"verify_only": True, "wait_s": 1.0})

    def _blind(self, view: TurnView) -> Decision:
        last = view.last_call
        if last.name == "LookAway":
            self.phase = "polling"
            return Decision("turned away: wait, then look at the exterior view only", self._poll())
        if last.args.get("verify_only"):
            image = view.last_result.images.get(EXTERIOR) if view.last_result else None
            if image_covered(image, self.first_exterior) and self.polls < MAX_POLLS:
                return Decision("the exterior view is still covered: wait and check again", self._poll())
            self.phase = "back"
            return Decision(
                "the view is clear again: turn back to the table", ToolCall("LookBack", {"verify_only": False})
            )
        self.phase = "restoring"
        return Decision("back at the capture pose: perceive the shuffled scene", ToolCall("Perceive"))

    def _match(self, detections: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
        """Each first-seen object -> its detection now: the same label, else the nearest of the same kind and colour."""
        assert self.first is not None
        now = _detections_by_label(detections)
        out = {label: now[label] for label in self.first if label in now}
        spare = [d for d in detections if d["label"] not in self.first]
        for label, first in self.first.items():
            if label in out:
                continue
            same = [d for d in spare if g.kind_name(d) == g.kind_name(first) and g.colour_of(d) == g.colour_of(first)]
            if same:
                best = min(same, key=lambda d: g.xy_distance(d, first))
                out[label] = best
                spare.remove(best)
        return out

    def _restore_plan(self, view: TurnView):
        assert self.first is not None
        holding = self._holding(view)
        matched = self._match(view.detections)
        by_now = {d["label"]: label for label, d in matched.items()}
        home_of = {label: self.first[label] for label in matched}

        def target(label: str) -> tuple[float, float, float]:
            d = home_of[label]
            return (d["centroid_m"][0], d["centroid_m"][1], max(0.0, g.bottom_z(d)))

        if holding:
            first_label = by_now.get(holding, holding)
            if first_label in home_of:
                self.restore_moves[first_label] = self.restore_moves.get(first_label, 0) + 1
                return Move(holding, at=target(first_label), why=f"back to where the {first_label} was at the start")
        displaced = [
            (label, d)
            for label, d in matched.items()
            if g.xy_distance(d, home_of[label]) > RESTORE_TOLERANCE_M
            and self.restore_moves.get(label, 0) < RESTORE_TRIES
            and g.is_graspable(d)
        ]
        if not displaced:
            return Finished("every object is back where it was at the start")

        def blocker(label: str) -> dict[str, Any] | None:
            home = home_of[label]
            for other in view.detections:
                if other["label"] == matched[label]["label"]:
                    continue
                reach = 0.4 * (math.hypot(*home["extents_m"][:2]) + math.hypot(*other["extents_m"][:2]))
                if g.xy_distance(other, home) < reach:
                    return other
            return None

        for label, d in sorted(displaced, key=lambda item: blocker(item[0]) is not None):
            if blocker(label) is None:
                return Move(d["label"], at=target(label), why=f"the {label} was moved: put it back at its start")
        label, d = displaced[0]
        b = blocker(label)
        assert b is not None
        homes = [home_of[lab] for lab in home_of]
        x, y = g.free_spot(view.detections + homes, b, avoid=homes)
        return Move(
            b["label"], at=(x, y, 0.0), why=f"the {b['label']} stands where the {label} belongs: clear it first"
        )

    # -- imitation -------------------------------------------------------------------------------

    def _imitate(self, view: TurnView) -> Decision:
        if self.demo is None:
            self.watch.append(copy.deepcopy(_detections_by_label(view.detections)))
            diffs = [self._changed(a, b) for a, b in zip(self.watch, self.watch[1:], strict=False)]
            if len(diffs) >= 2 and not diffs[-1] and any(diffs) or len(self.watch) >= MAX_WATCH:
                self.demo = self._demonstrated(diffs)
                if not self.demo:
                    raise ReasonerError("watched the scene but saw no demonstrated move to replay")
                log = "; ".join(f"{i + 1}. {m.why}" for i, m in enumerate(self.demo))
                view_note = f"the demonstration is over and the scene was reset: replay {len(self.demo)} moves ({log})"
                return self._replay(view, view_note)
            n = sum(1 for d in diffs if d)
            return Decision(
                f"watching the demonstration ({n} changes seen so far): perceive again", ToolCall("Perceive")
            )
        return self._replay(view, "")

    @staticmethod
    def _changed(a: dict[str, dict[str, Any]], b: dict[str, dict[str, Any]]) -> list[str]:
        return [label for label in b if label in a and _moved(a[label], b[label])]

    def _demonstrated(self, diffs: list[list[str]]) -> list[Move]:
        """The numbered log: the first frame against the reset scene, then frame to frame, up to the reset."""
        frames = self.watch
        reset = max(i for i, d in enumerate(diffs) if d) + 1  # frames[reset]: the scene reset to its start
        start = frames[-1]
        moves: list[Move] = []
        steps = [(start, frames[0])] + [(frames[i - 1], frames[i]) for i in range(1, reset)]
        for before, after in steps:
            for label in self._changed(before, after):
                d = after[label]
                onto = [
                    o for o in after.values() if o["label"] != label and g.is_receptacle(o) and g.placed_in_or_on(d, o)
                ]
                if onto:
                    moves.append(
                        Move(label, dest=onto[0]["label"], why=f"the {label} into/onto the {onto[0]['label']}")
                    )
                else:
                    x, y = d["centroid_m"][0], d["centroid_m"][1]
                    z = max(0.0, g.bottom_z(d))
                    moves.append(Move(label, at=(x, y, z), why=f"the {label} to ({x:.2f}, {y:.2f})"))
        return moves

    def _replay(self, view: TurnView, note: str) -> Decision:
        assert self.demo is not None
        holding = self._holding(view)
        now = _detections_by_label(view.detections)
        while self.demo_index < len(self.demo):
            move = self.demo[self.demo_index]
            d = now.get(move.obj)
            if self.demo_dropped and holding is None and d is not None and self._move_done(move, d, now):
                self.demo_index += 1
                self.demo_dropped = False
                continue
            break
        if self.demo_index >= len(self.demo):
            return Decision("every demonstrated move is replayed in order: done", ToolCall("Done"))
        move = self.demo[self.demo_index]
        prefix = f"{note}; " if note else ""
        why = f"{prefix}move {self.demo_index + 1} of {len(self.demo)}: {move.why}"
        if holding == move.obj:
            self.demo_dropped = True
        return self._act(view, Move(move.obj, move.dest, move.at, why))

    @staticmethod
    def _move_done(move: Move, d: dict[str, Any], now: dict[str, dict[str, Any]]) -> bool:
        if move.dest is not None:
            dest = now.get(move.dest)
            return dest is not None and g.placed_in_or_on(d, dest)
        x, y, _ = move.at
        return math.hypot(d["centroid_m"][0] - x, d["centroid_m"][1] - y) < MOVED_M

    # -- open loop -------------------------------------------------------------------------------

    def _plan_step(self, view: TurnView) -> Decision:
        """Open loop: plan every step from the one perception, imagining each action's effect."""
        if self.virtual is None:
            self.virtual = copy.deepcopy(view.detections)
        if self.planner is None:
            return Decision("this goal needs feedback the open loop does not give: plan complete", ToolCall("Done"))
        self.planned += 1
        if self.planned > OPEN_LOOP_MAX_ACTIONS:
            return Decision("plan too long: stop planning", ToolCall("Done"))
        holding = view.memory.get("currently_holding")
        try:
            action = self.planner.next(self.virtual, holding)
        except ReasonerError as exc:
            if self.planned == 1:
                raise
            # e.g. the target was hidden under what the plan lifts aside: seeing it needs a perception
            return Decision(f"plan ends here, the rest needs observation: {exc}", ToolCall("Done"))
        if isinstance(action, Finished):
            return Decision(f"plan complete: {action.why}", ToolCall("Done"))
        if isinstance(action, PickUp):
            if holding == action.obj:
                return Decision("plan complete: holding it", ToolCall("Done"))
            return Decision(f"plan: pick the {action.obj}", ToolCall("Pick", {"label": action.obj}))
        if holding != action.obj:
            if holding:
                raise ReasonerError(f"open-loop plan holds the {holding} but needs the {action.obj}")
            return Decision(f"plan: pick the {action.obj} ({action.why})", ToolCall("Pick", {"label": action.obj}))
        self._imagine(action)
        if action.dest is not None:
            return Decision(f"plan: {action.why}", ToolCall("DropAbove", {"target_label": action.dest}))
        x, y, z = action.at
        return Decision(f"plan: {action.why}", ToolCall("DropAbove", {"abs_x": x, "abs_y": y, "abs_z": z}))

    def _imagine(self, action: Move) -> None:
        """The planned placement's assumed effect on the imagined scene."""
        assert self.virtual is not None
        obj = next((d for d in self.virtual if d["label"] == action.obj), None)
        if obj is None:
            return
        ex = list(obj["extents_m"])
        if action.dest is not None:
            dest = next(d for d in self.virtual if d["label"] == action.dest)
            ex[0], ex[1] = min(ex[0], 0.8 * dest["extents_m"][0]), min(ex[1], 0.8 * dest["extents_m"][1])
            x, y = dest["centroid_m"][0], dest["centroid_m"][1]
            z = g.bottom_z(dest) + 0.01 + ex[2] / 2
        else:
            x, y, z0 = action.at
            z = z0 + ex[2] / 2
        obj["centroid_m"], obj["extents_m"] = [x, y, z], ex
