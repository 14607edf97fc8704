"""Stable names for objects whose detector label drifts between perceives.

An open-vocabulary detector may call one object a "green bowl" on one call and a "green basin" on
the next (paper, "label drift"). The offline reasoner's plan refers to objects by name across many
turns (the bowl it chose, the stack it builds, the demonstration it logged), so it works on stable
names: the first label an object was seen under. :class:`Identities` maps each newly seen label to
a stable name when it names the same kind of thing with the same attributes (colour, size and
side words) as a known object missing from this perception, the nearest such one; tool calls go out
with the label perception reports now, since the executor and TAMP resolve labels verbatim.

Everything here reads detections and the episode memory only.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from ..tools import ToolCall
from . import grounding as g
from .base import Decision, TurnView

LABEL_ARGS = ("label", "target_label")


def _attributes(d: dict[str, Any]) -> tuple[str | None, str, frozenset[str]]:
    """What must agree for two labels to name one object: kind, and the colour, size and side words of
    the label. Not perception's measured colour: it flips as light changes (a white cup reads grey in a
    shadow), while the detector's own words are what tells two such objects apart."""
    ws = g.words(d["label"])
    colour = next((g.colour_of({"label": w}) for w in ws if g.colour_of({"label": w})), None)
    extra = frozenset(w for w in ws if w in g.SIZES or w in {"left", "right"} or w.isdigit())
    return colour, g.kind_name(d), extra


class Identities:
    """Label aliases for one episode: any label seen -> the stable name of its object."""

    def __init__(self) -> None:
        self.alias: dict[str, str] = {}  # a label perception used -> stable name
        self.current: dict[str, str] = {}  # stable name -> the label perception used last
        self.last: dict[str, dict[str, Any]] = {}  # stable name -> its latest detection

    # -- in: perception's labels -> stable names --------------------------------------------------

    def observe(self, detections: list[dict[str, Any]]) -> list[dict[str, Any]]:
        """The detections under stable names (copies); learns new aliases."""
        stable: list[str | None] = [self.alias.get(d["label"]) for d in detections]
        claimed = {s for s in stable if s is not None}
        for i, d in enumerate(detections):
            if stable[i] is None:
                match = self._match(d, claimed)
                stable[i] = match or d["label"]
                self.alias[d["label"]] = stable[i]
                claimed.add(stable[i])
        out = []
        for d, name in zip(detections, stable, strict=True):
            assert name is not None
            self.current[name] = d["label"]
            self.last[name] = d
            out.append(d if name == d["label"] else {**d, "label": name})
        return out

    def _match(self, d: dict[str, Any], claimed: set[str]) -> str | None:
        key = _attributes(d)
        candidates = [
            name
            for name, prev in self.last.items()
            if name not in claimed and prev["label"] != d["label"] and _attributes(prev) == key
        ]
        if not candidates:
            return None
        return min(candidates, key=lambda name: g.xy_distance(self.last[name], d))

    def stable(self, label: str | None) -> str | None:
        return None if label is None else self.alias.get(label, label)

    def view(self, view: TurnView) -> TurnView:
        """The turn as the planner sees it: detections and memory under stable names."""
        detections = self.observe(view.detections) if view.detections else []
        memory = dict(view.memory)
        memory["currently_holding"] = self.stable(memory.get("currently_holding"))
        for key in ("initial_poses", "pick_failures"):
            merged: dict[str, Any] = {}
            for label, value in (memory.get(key) or {}).items():
                name = self.stable(label)
                if key == "pick_failures":
                    merged[name] = merged.get(name, 0) + value
                else:
                    merged.setdefault(name, value)
            memory[key] = merged
        memory["actions_taken"] = [
            {**a, "args": {k: (self.stable(v) if k in LABEL_ARGS else v) for k, v in a.get("args", {}).items()}}
            for a in memory.get("actions_taken", [])
        ]
        return dataclasses.replace(view, detections=detections, memory=memory)

    # -- out: stable names -> the labels perception reports now ------------------------------------

    def now(self, name: str) -> str:
        return self.current.get(name, name)

    def decision(self, decision: Decision) -> Decision:
        """The decision with its call's labels as perception reports them now."""
        call = decision.call
        if call is None or not call.args:
            return decision
        args = dict(call.args)
        for key in LABEL_ARGS:
            if isinstance(args.get(key), str):
                args[key] = self.now(args[key])
        if isinstance(args.get("subgoal"), str):
            text = args["subgoal"]
            for name, label in self.current.items():
                if name != label:
                    text = text.replace(f"the {name}", f"the {label}")
            args["subgoal"] = text
        if args == call.args:
            return decision
        return Decision(decision.thought, ToolCall(call.name, args, call.id))
