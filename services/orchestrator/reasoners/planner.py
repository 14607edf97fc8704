"""From a parsed goal and the newest detections to the next subgoal, re-evaluated after every Perceive.

The planner is a pure function of what perception reports (plus what it decided before: which
object it chose for "a container", how far a sequence has got), so objects that move, labels that
drift and perturbations are handled by re-planning. It returns one of:

- :class:`Move` ``obj`` to a destination (a label, or a table point ``at`` for clearing, uncovering
  and restoring),
- :class:`PickUp` ``obj`` (the goal is to hold it),
- :class:`Finished` (the goal holds by geometry in this perception).

General strategies (paper, Appendix "Prompt Template"): existential vs universal reading;
superlative-constrained selection (rank, then filter by the constraint); occlusion search (target
not detected: move the most likely occluder aside and look again); clear a destination of items
that do not belong (a one-item receptacle that is taken, hazards where toys go); counting with
geometry; conditions evaluated on the current scene (the moved object itself ignored); ordered
steps that advance only once a step is seen to hold.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from ..errors import ReasonerError
from . import grounding as g
from .goal import Conditional, Hold, InOrder, Operate, Place, Placement, Rel, Selector, Stack, Test
from .knowledge import STRONG

Det = dict[str, Any]


@dataclasses.dataclass(frozen=True)
class Move:
    obj: str
    dest: str | None = None  # a detection label (relative DropAbove)
    at: tuple[float, float, float] | None = None  # a table point (absolute DropAbove): x, y, bottom z
    why: str = ""
    offset: tuple[float, float] = (0.0, 0.0)  # from the destination's centre: beside what is already in it


@dataclasses.dataclass(frozen=True)
class PickUp:
    obj: str
    why: str = ""


@dataclasses.dataclass(frozen=True)
class Finished:
    why: str


@dataclasses.dataclass(frozen=True)
class Rollout:
    """Hand ``subgoal`` to the VLA (an :class:`Operate` step)."""

    subgoal: str
    why: str = ""


Action = Move | PickUp | Finished | Rollout


class Planner:
    def __init__(self, goal) -> None:
        self.goal = goal
        self.locks: dict[tuple[int, str], str] = {}  # (step id, role) -> chosen label
        self.lock_pos: dict[tuple[int, str], list[float]] = {}
        self.seq_index: dict[int, int] = {}
        self.moved_aside: set[str] = set()
        self.aside_plan: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {}
        self.stack_order: dict[int, list[str]] = {}
        self.placed: list[tuple[str, str]] = []  # (object, destination) the robot placed
        self.commit: dict[str, Move] = {}  # the move each object was picked up for
        self.unmovable: set[str] = set()  # objects no backend could lift: planned around

    # -- entry -------------------------------------------------------------------------------------

    def next(self, detections: list[Det], holding: str | None) -> Action:
        """The next subgoal. ``holding``: the label in the gripper (sensor-confirmed), or None."""
        self._unmovable_dets = [d for d in detections if d["label"] in self.unmovable and d["label"] != holding]
        detections = [d for d in detections if d["label"] not in self.unmovable or d["label"] == holding]
        dets = [d for d in detections if not (holding and d["label"] == holding)]
        held = next((d for d in detections if holding and d["label"] == holding), None)
        action = self._step(self.goal, dets, holding, held)
        if holding is None:
            self.commit.clear()
        elif getattr(action, "obj", None) != holding and holding in self.commit:
            # the object in hand was picked for a move (set a cover aside, clear a destination): finish it
            # rather than putting it back where it was (that would hide the target again)
            committed = self.commit[holding]
            if committed.dest is None or any(d["label"] == committed.dest for d in dets):
                return committed
        if isinstance(action, Move):
            self.commit[action.obj] = action
        return action

    def note_placed(self, obj: str, dest: str | None) -> None:
        if dest:
            self.placed.append((obj, dest))

    # -- steps -------------------------------------------------------------------------------------

    def _step(self, step, dets: list[Det], holding: str | None, held: Det | None) -> Action:
        run = self._STEPS.get(type(step))
        if run is None:
            raise ReasonerError(f"the planner cannot carry out {type(step).__name__}")
        return run(self, step, dets, holding, held)

    def _in_order(self, step: InOrder, dets: list[Det], holding: str | None, held: Det | None) -> Action:
        i = self.seq_index.get(id(step), 0)
        while True:
            action = self._step(step.steps[i], dets, holding, held)
            if not isinstance(action, Finished) or i == len(step.steps) - 1:
                return action
            i += 1
            self.seq_index[id(step)] = i

    def _conditional(self, step: Conditional, dets: list[Det], holding: str | None, held: Det | None) -> Action:
        branch = step.then if self._holds(step, dets, holding, held) else step.otherwise
        if branch is None:
            return Finished("the condition does not hold, so there is nothing to do")
        return self._step(branch, dets, holding, held)

    def _all(self, dets: list[Det], held: Det | None) -> list[Det]:
        return dets + ([held] if held else [])

    def _holds(self, step: Conditional, dets, holding, held) -> bool:
        cond = step.condition
        movers = set()
        for branch in (step.then, step.otherwise):
            if isinstance(branch, (Place, Hold)):
                movers |= {d["label"] for d in g.select(branch.obj, self._all(dets, held))[:1]}
        if holding:
            movers.add(holding)
        subjects = g.select(cond.subject, dets, exclude=movers, ignore_in_counts=movers)
        if cond.test is Test.EXISTS:
            return bool(subjects)
        if cond.test is Test.ABSENT:
            return not subjects
        if not subjects:
            raise ReasonerError(f"the condition names {cond.subject.text!r}, which perception does not report")
        inside = g.contents(subjects[0], dets, ignore=movers)
        return not inside if cond.test is Test.EMPTY else bool(inside)

    # -- locking a choice --------------------------------------------------------------------------

    def _locked(
        self, key, candidates: list[Det], everything: list[Det], holding: str | None, *, where_it_was: bool = False
    ) -> Det | None:
        """Keep the object chosen before while it is still a candidate; else the best candidate.
        ``where_it_was``: the phrase says where the object was when chosen ("the doll in the bowl"), so the
        choice stands while the object is seen anywhere (moving it is the point)."""
        label = self.locks.get(key)
        if label is not None:
            for d in candidates:
                if d["label"] == label:
                    return d
            seen = next((d for d in everything if d["label"] == label), None)
            if holding == label or (where_it_was and seen is not None):
                return seen
        if not candidates:
            return None
        self.locks[key] = candidates[0]["label"]
        return candidates[0]

    # -- place -------------------------------------------------------------------------------------

    def _resolve_dest(self, step: Place, dets, holding, held, subject: Det | None, movers: set[str]) -> Det:
        key = (id(step), "dest")
        needs_subject = any(r.kind in (Rel.FITS, Rel.MATCHES_COLOUR) for r in step.dest.relations)
        cands = g.select(step.dest, dets, subject=subject, exclude=movers, ignore_in_counts=movers)
        if step.relation is Placement.IN:
            cands = [c for c in cands if not (g.kind_of(c) and g.kind_of(c).cover)] or cands
        if needs_subject and subject is None:
            cands = []
        dest = self._locked(key, cands, dets, holding)
        if dest is None:
            seen = ", ".join(d["label"] for d in dets) or "nothing"
            raise ReasonerError(f"no detected object is {step.dest.text!r}; perception reports: {seen}")
        return dest

    def _place(self, step: Place, dets: list[Det], holding, held) -> Action:
        everything = self._all(dets, held)
        obj_sel = step.obj
        dest_needs_subject = any(r.kind in (Rel.FITS, Rel.MATCHES_COLOUR) for r in step.dest.relations)
        pre_dest = None
        if not dest_needs_subject:
            movers = {holding} if holding else set()  # the moved object does not count in "an empty plate"
            if self.locks.get((id(step), "obj")):
                movers.add(self.locks[(id(step), "obj")])
            if not obj_sel.generic:
                movers |= {d["label"] for d in g.select(obj_sel, everything)}
            pre_dest = self._resolve_dest(step, dets, holding, held, None, movers)
        exclude = {pre_dest["label"]} if pre_dest else set()
        objs = g.select(obj_sel, everything, exclude=exclude)
        if obj_sel.generic and pre_dest is not None:  # "an object": not one that holds things for the destination
            objs = [o for o in objs if o["label"] != pre_dest["label"]]
        if obj_sel.one:
            key = (id(step), "obj")
            if holding and any(o["label"] == holding for o in objs) and self.locks.get(key) != holding:
                if self.locks.get(key) is None or not any(o["label"] == self.locks[key] for o in objs):
                    self.locks[key] = holding
                elif obj_sel.generic or obj_sel.kinds is None or len(objs) > 1:
                    self.locks[key] = holding  # another object of the description is already in hand
            obj = self._locked(key, objs, everything, holding, where_it_was=obj_sel.located)
            if obj is None:
                return self._uncover(obj_sel, dets, holding, avoid=[pre_dest] if pre_dest else [])
            dest = pre_dest or self._resolve_dest(step, dets, holding, held, obj, {obj["label"]})
            if obj["label"] != holding and g.placed(obj, dest, step.relation):
                return Finished(f"the {obj['label']} rests {step.relation} the {dest['label']}")
            if step.relation in g.PLACE_SIDES:
                return self._move_beside(step, obj, dest, dets, f"the {obj['label']} goes {_said(step)}")
            clear = self._clear(step, dest, dets, {obj["label"]}, holding, [obj])
            if clear is not None:
                return clear
            return Move(
                obj["label"],
                dest["label"],
                why=f"the {obj['label']} goes {step.relation} the {dest['label']}",
                offset=_beside_contents(dest, dets, obj, {obj["label"]}),
            )
        dest = pre_dest or self._resolve_dest(step, dets, holding, held, objs[0] if objs else None, set())
        objs = [o for o in objs if o["label"] != dest["label"]]
        if obj_sel.count is not None:
            return self._count(step, obj_sel.count, objs, dest, dets, holding)
        # universal: every object of the description, and nothing that does not belong
        wanted = {o["label"] for o in objs}
        clear = None if step.relation in g.PLACE_SIDES else self._clear(step, dest, dets, wanted, holding, objs)
        if clear is not None:
            return clear
        pending = [o for o in objs if o["label"] == holding or not g.placed(o, dest, step.relation)]
        # the one in hand first, then the largest (small things fit in around big ones, not the other way)
        pending.sort(key=lambda o: (o["label"] != holding, -round(g.footprint_area(o), 3), g.xy_distance(o, dest)))
        if not pending:
            if not objs:
                return Finished(f"nothing here is {obj_sel.text!r}")
            names = ", ".join(o["label"] for o in objs)
            return Finished(f"every one of {obj_sel.text!r} ({names}) rests {step.relation} the {dest['label']}")
        o = pending[0]
        if step.relation in g.PLACE_SIDES:
            return self._move_beside(
                step, o, dest, dets, f"the {o['label']} is one of {obj_sel.text!r}: {len(pending)} to go"
            )
        return Move(
            o["label"],
            dest["label"],
            why=f"the {o['label']} is one of {obj_sel.text!r}: {len(pending)} to go",
            offset=_beside_contents(dest, dets, o, {o["label"]}),
        )

    def _move_beside(self, step: Place, obj: Det, ref: Det, dets: list[Det], why: str) -> Move:
        """To a clear table point on the named side of ``ref`` (absolute DropAbove: the table, not the ref)."""
        point = g.point_beside(obj, ref, g.PLACE_SIDES[step.relation], [d for d in dets if d["label"] != obj["label"]])
        if point is None:
            raise ReasonerError(
                f"there is no clear, reachable spot {_said(step)} for the {obj['label']}; clear some space there"
            )
        return Move(obj["label"], at=(point[0], point[1], 0.0), why=f"{why} at ({point[0]:.2f}, {point[1]:.2f})")

    def _clear(self, step: Place, dest: Det, dets, wanted: set[str], holding, movers: list[Det]) -> Action | None:
        """An occupant that does not belong is moved out first: the destination takes only one item, or it
        holds hazards where toys or food go."""
        kind = g.kind_of(dest)
        occupants = [d for d in g.contents(dest, dets, ignore=wanted | ({holding} if holding else set()))]
        if not occupants:
            return None
        childlike = any(
            (g.kind_of(m) and (g.kind_of(m).has("toy") >= STRONG or g.kind_of(m).has("edible") >= STRONG))
            for m in movers
        )
        todo = []
        banned = {d["label"] for sel in step.keep_out for d in g.select(sel, occupants)}
        for occ in occupants:
            k = g.kind_of(occ)
            hazard = bool(k and k.has("hazard") >= STRONG)
            full = bool(kind and kind.capacity and len(occupants) + 1 > kind.capacity)
            if full or (hazard and childlike) or occ["label"] in banned:
                todo.append(occ)
        if not todo:
            return None
        occ = todo[0]
        if holding and holding != occ["label"]:
            return None  # finish with what is in hand first (the skill puts a wrong object back)
        x, y = g.free_spot(self._all(dets, None), occ, avoid=[dest])
        return Move(
            occ["label"],
            at=(x, y, 0.0),
            why=f"the {dest['label']} holds the {occ['label']}, which does not belong there: set it aside first",
        )

    def _count(self, step: Place, n: int, objs: list[Det], dest: Det, dets, holding) -> Action:
        inside = [d for d in g.contents(dest, dets) if d["label"] != holding]
        if holding and len(inside) < n:
            return Move(holding, dest["label"], why=f"{len(inside)} of {n} in the {dest['label']}: add the held one")
        if len(inside) == n and not holding:
            return Finished(f"exactly {n} objects are in the {dest['label']}")
        if len(inside) > n or (holding and len(inside) >= n):
            if holding:
                x, y = g.free_spot(dets, None, avoid=[dest])
                return Move(holding, at=(x, y, 0.0), why=f"already {len(inside)} in the {dest['label']}: set it aside")
            extra = inside[-1]
            x, y = g.free_spot(dets, extra, avoid=[dest])
            return Move(extra["label"], at=(x, y, 0.0), why=f"{len(inside)} in the {dest['label']}, {n} wanted")
        outside = [o for o in objs if not g.is_in(o, dest) and g.is_graspable(o) and not g.is_receptacle(o)]
        outside = outside or [o for o in objs if not g.is_in(o, dest) and g.is_graspable(o)]
        fitting = [o for o in outside if g.fits(o, dest)]
        ranked = sorted(fitting or outside, key=g.footprint_area)
        if not ranked:
            raise ReasonerError(f"only {len(inside)} objects can go in the {dest['label']}, {n} wanted")
        o = ranked[0]
        return Move(o["label"], dest["label"], why=f"{len(inside)} of {n} in the {dest['label']}: add the {o['label']}")

    # -- hold --------------------------------------------------------------------------------------

    def _hold(self, step: Hold, dets, holding, held) -> Action:
        everything = self._all(dets, held)
        objs = g.select(step.obj, everything)
        key = (id(step), "obj")
        chosen_before = step.obj.located and self.locks.get(key) == holding
        if holding and (chosen_before or any(o["label"] == holding for o in objs)):
            self.locks[key] = holding
            return Finished(f"holding the {holding}, which is {step.obj.text!r}")
        others = [o for o in objs if o["label"] != holding]
        obj = self._locked(key, others, everything, holding, where_it_was=step.obj.located)
        if obj is None:
            return self._uncover(step.obj, dets, holding, avoid=[])
        return PickUp(obj["label"], why=f"the {obj['label']} is {step.obj.text!r}")

    # -- operate -----------------------------------------------------------------------------------

    def _operate(self, step: Operate, dets, holding, held) -> Action:
        key = (id(step), "operated")
        if key in self.locks:
            return Finished(f"the VLA was asked to {step.text!r}; perception cannot confirm it further")
        objs = g.select(step.obj, self._all(dets, held))
        if not objs:
            raise ReasonerError(f"nothing seen is {step.obj.text!r}, so the robot cannot {step.verb} it")
        self.locks[key] = objs[0]["label"]
        return Rollout(step.text, why=f"{step.verb} the {objs[0]['label']}: a skill for the VLA, not a pick and place")

    # -- stack -------------------------------------------------------------------------------------

    def _stack(self, step: Stack, dets, holding, held) -> Action:
        everything = self._all(dets, held)
        key = id(step)
        if key not in self.stack_order:
            cands = [c for c in g.select(step.obj, everything) if g.is_graspable(c) or c is None]
            if len(cands) < 2:
                return Finished(f"fewer than two {step.obj.text!r}: nothing to stack")
            order = sorted(cands, key=lambda c: (-g.footprint_area(c), -g.volume(c)))
            self.stack_order[key] = [c["label"] for c in order]
        order = self.stack_order[key]
        by_label = {d["label"]: d for d in everything}
        for below, above in zip(order, order[1:], strict=False):
            top = by_label.get(above)
            base = by_label.get(below)
            if top is None or base is None:
                if (above, below) in self.placed:
                    continue  # nested out of sight after the robot placed it
                missing = above if top is None else below
                raise ReasonerError(f"the {missing} of the stack is no longer detected")
            if above != holding and g.placed(top, base, Placement.ON):
                continue
            return Move(above, below, why=f"stack the {above} onto the {below}")
        return Finished(f"every one of {step.obj.text!r} is in one stack: {' <- '.join(order)}")

    # -- occlusion search --------------------------------------------------------------------------

    def _uncover(self, sel: Selector, dets, holding, avoid: list[Det]) -> Action:
        """The target is not detected: move the most likely occluder aside (a cover first, then the largest)."""
        stuck = g.select(sel, getattr(self, "_unmovable_dets", []))
        if stuck:
            raise ReasonerError(
                f"the {stuck[0]['label']} is {sel.text!r} but neither TAMP nor the VLA could lift it; giving up"
            )
        if holding:
            plan = self.aside_plan.get(holding)
            x, y = plan[1] if plan else g.free_spot(dets, None, avoid=avoid)
            return Move(holding, at=(x, y, 0.0), why=f"no {sel.text!r} in sight: set the held {holding} aside")
        by_label = {d["label"]: d for d in dets}
        for label, (start, spot) in self.aside_plan.items():
            if label in self.moved_aside:
                continue
            d = by_label.get(label)
            if d is None or math.hypot(d["centroid_m"][0] - start[0], d["centroid_m"][1] - start[1]) > 0.05:
                self.moved_aside.add(label)
                continue
            return Move(label, at=(*spot, 0.0), why=f"no {sel.text!r} in sight yet: keep moving the {label} aside")
        avoid_labels = {a["label"] for a in avoid}
        options = [
            d
            for d in dets
            if d["label"] not in self.aside_plan and d["label"] not in avoid_labels and g.is_graspable(d)
        ]
        covers = [d for d in options if g.kind_of(d) and g.kind_of(d).cover]
        rest = sorted((d for d in options if d not in covers), key=lambda d: -g.volume(d))
        rest = [d for d in rest if g.volume(d) > 2.5e-4]
        choice = (covers or rest or [None])[0]
        if choice is None:
            seen = ", ".join(d["label"] for d in dets) or "nothing"
            raise ReasonerError(
                f"no detected object matches {sel.text!r} and nothing left could hide it; perception reports: {seen}"
            )
        x, y = g.free_spot(dets, choice, avoid=avoid + [choice])
        self.aside_plan[choice["label"]] = (tuple(choice["centroid_m"][:2]), (x, y))
        return Move(
            choice["label"],
            at=(x, y, 0.0),
            why=f"no {sel.text!r} in sight: it may be under the {choice['label']}; lift that aside and look again",
        )

    # one method per step type (the goal module's Step union)
    _STEPS = {
        InOrder: _in_order,
        Conditional: _conditional,
        Place: _place,
        Hold: _hold,
        Stack: _stack,
        Operate: _operate,
    }


MAX_OFFSET_M = 0.04
SIDE_WORDS = {"beside": "next to", "left_of": "to the left of", "right_of": "to the right of",
              "in_front_of": "in front of", "behind": "behind"}  # fmt: skip


def _said(step: Place) -> str:
    """The placement in words: "to the left of the plate"."""
    return f"{SIDE_WORDS.get(step.relation, step.relation)} {step.dest.text}"


def _beside_contents(dest: Det, dets: list[Det], obj: Det, ignore: set[str]) -> tuple[float, float]:
    """Where in ``dest`` to drop ``obj`` so it does not land on what is already there: the point of the disc
    inside the destination farthest from its contents (its centre when it is empty)."""
    inside = g.contents(dest, dets, ignore=ignore)
    if not inside:
        return (0.0, 0.0)
    reach = min(MAX_OFFSET_M, max(0.0, min(dest["extents_m"][:2]) / 2 - min(obj["extents_m"][:2]) / 2 - 0.01))
    if reach <= 0.005:
        return (0.0, 0.0)
    cx, cy = dest["centroid_m"][0], dest["centroid_m"][1]
    best, best_d = (0.0, 0.0), -1.0
    for i in range(16):
        for r in (reach, reach / 2):
            a = 2 * math.pi * i / 16
            x, y = cx + r * math.cos(a), cy + r * math.sin(a)
            d = min(math.hypot(x - o["centroid_m"][0], y - o["centroid_m"][1]) for o in inside)
            if d > best_d + 1e-6:
                best, best_d = (round(x - cx, 3), round(y - cy, 3)), d
    return best
