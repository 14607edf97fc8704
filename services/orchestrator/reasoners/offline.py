"""The offline reasoner: no network, general rules over what perception reports.

This version handles named pick-and-place ("pick up the X and put it in the Y", "put the X on
the Y", "place X into Y", "grab the X") with the paper's verify-retry-escalate routing:

1. Perceive first, and after anything that failed or whose outcome is unknown.
2. Ground X and Y on the newest detections (exact label, else head noun + colour/size words).
3. Not holding X: Pick it; after two failed Picks of X, VLARollout("pick up the X").
4. After a sensor-confirmed Pick, Perceive to see which object is between the fingers. Holding X:
   DropAbove Y. Holding something else: put it back where it was first seen (never on the
   destination) and try again.
5. After a place, Perceive; when X rests in/on Y by geometry, Done (right after that Perceive).

It never sees a task id or a predicate. An instruction it cannot parse, or an object it cannot find
after perceiving, ends the episode with ``reasoner_error`` saying which part it did not understand.
"""

from __future__ import annotations

import dataclasses
import re

from ..errors import ReasonerError
from ..tools import ToolCall
from .base import Decision, Reasoner, TurnView
from .grounding import placed_in_or_on, resolve

PICK_VERBS = r"(?:pick\s+up|pick|grab|take|get|lift|grasp|fetch)"
PLACE_VERBS = r"(?:put|place|set|drop|move|leave|stick|lay|transfer)"
PREPOSITIONS = r"(?:in|into|inside(?:\s+of)?|on|onto|on\s+top\s+of|to|over|atop)"
_PICK_AND_PLACE = re.compile(
    rf"^\s*(?:please\s+)?{PICK_VERBS}\s+(?P<obj>.+?)\s+(?:and\s+|then\s+|,\s*)*{PLACE_VERBS}\s+(?:it\s+|them\s+)?{PREPOSITIONS}\s+(?P<target>.+?)\s*[.!]?\s*$",
    re.I,
)
_PLACE = re.compile(
    rf"^\s*(?:please\s+)?{PLACE_VERBS}\s+(?P<obj>.+?)\s+{PREPOSITIONS}\s+(?P<target>.+?)\s*[.!]?\s*$", re.I
)
_PICK = re.compile(rf"^\s*(?:please\s+)?{PICK_VERBS}\s+(?P<obj>.+?)\s*[.!]?\s*$", re.I)
PICK_FAILURES_BEFORE_VLA = 2


@dataclasses.dataclass(frozen=True)
class Goal:
    obj: str  # phrase naming the object to move
    target: str | None  # phrase naming the destination; None: pick up and hold


def parse(instruction: str) -> Goal:
    for pattern in (_PICK_AND_PLACE, _PLACE):
        m = pattern.match(instruction)
        if m:
            return Goal(m.group("obj").strip(), m.group("target").strip())
    m = _PICK.match(instruction)
    if m and " and " not in m.group("obj"):
        return Goal(m.group("obj").strip(), None)
    raise ReasonerError(
        f"the offline reasoner did not understand {instruction!r}: it expects a named pick-and-place such as "
        "'put the X in the Y' or 'pick up the X and place it on the Y'"
    )


class OfflineReasoner(Reasoner):
    name = "offline"

    def __init__(self) -> None:
        self.goal: Goal | None = None

    def begin(self, instruction, tools) -> None:
        self.goal = parse(instruction)

    def decide(self, view: TurnView) -> Decision:
        assert self.goal is not None, "begin() first"
        if view.open_loop:
            return self._plan_step(view)
        last, result = view.last_call, view.last_result
        if last is None or result is None:
            return Decision("look at the scene first", ToolCall("Perceive"))
        if not result.ok:
            why = result.failure or result.rule_violated
            return Decision(f"{last.name} failed ({why}): perceive again before anything else", ToolCall("Perceive"))
        if last.name == "Pick":
            return self._after_grasp(view)
        if last.name != "Perceive":
            return Decision(f"{last.name} done: perceive to verify the outcome", ToolCall("Perceive"))
        return self._after_perceive(view)

    # -- steps ----------------------------------------------------------------------------------------

    def _after_perceive(self, view: TurnView) -> Decision:
        goal = self.goal
        obj = resolve(goal.obj, view.detections)
        holding = view.memory.get("currently_holding")
        if obj is None and holding is None:
            seen = ", ".join(d["label"] for d in view.detections) or "nothing"
            raise ReasonerError(f"no detected object matches {goal.obj!r}; perception reports: {seen}")
        if goal.target is None:
            if holding and obj is not None and holding == obj["label"]:
                return Decision(f"holding the {holding}, as asked", ToolCall("Done"))
            return self._pick(view, obj)
        target = resolve(goal.target, view.detections)
        if target is None:
            seen = ", ".join(d["label"] for d in view.detections) or "nothing"
            raise ReasonerError(
                f"no detected object matches the destination {goal.target!r}; perception reports: {seen}"
            )
        if holding is not None and obj is not None and holding != obj["label"]:
            return self._put_back(view, holding)
        if holding is not None:
            return Decision(f"holding the {holding}: place it on the {target['label']}", self._drop(target))
        if obj is not None and placed_in_or_on(obj, target):
            return Decision(f"the {obj['label']} rests in/on the {target['label']}: done", ToolCall("Done"))
        return self._pick(view, obj)

    def _after_grasp(self, view: TurnView) -> Decision:
        return Decision(
            "the gripper sensor confirms a grasp: look to verify which object is held", ToolCall("Perceive")
        )

    def _pick(self, view: TurnView, obj) -> Decision:
        failures = view.memory.get("pick_failures", {}).get(obj["label"], 0)
        if failures >= PICK_FAILURES_BEFORE_VLA:
            subgoal = f"pick up the {obj['label']}"
            return Decision(
                f"Pick of the {obj['label']} failed {failures} times: escalate to the VLA",
                ToolCall("VLARollout", {"subgoal": subgoal}),
            )
        return Decision(f"pick the {obj['label']} with TAMP", ToolCall("Pick", {"label": obj["label"]}))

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

    @staticmethod
    def _drop(target) -> ToolCall:
        return ToolCall("DropAbove", {"target_label": target["label"]})

    def _plan_step(self, view: TurnView) -> Decision:
        """Open loop: Pick then DropAbove from the one perception, then Done."""
        goal = self.goal
        obj = resolve(goal.obj, view.detections)
        if obj is None:
            raise ReasonerError(f"no detected object matches {goal.obj!r}")
        holding = view.memory.get("currently_holding")
        placed = view.memory.get("objects_placed", [])
        if not holding and not placed:
            return Decision(f"plan: pick the {obj['label']}", ToolCall("Pick", {"label": obj["label"]}))
        if holding and goal.target:
            target = resolve(goal.target, view.detections)
            if target is None:
                raise ReasonerError(f"no detected object matches the destination {goal.target!r}")
            return Decision(f"plan: place it on the {target['label']}", self._drop(target))
        return Decision("plan complete", ToolCall("Done"))
