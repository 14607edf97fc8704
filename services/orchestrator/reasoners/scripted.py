"""Replays a fixed list of tool calls (for tests and for replaying a recorded episode)."""

from __future__ import annotations

from typing import Any

from ..tools import ToolCall
from .base import Decision, Reasoner, TurnView


class ScriptedReasoner(Reasoner):
    name = "scripted"

    def __init__(self, calls: list[ToolCall | tuple[str, dict[str, Any]] | str] | None = None) -> None:
        self.calls = [self._as_call(c) for c in calls or []]
        self.views: list[TurnView] = []  # what it was shown, for tests to inspect
        self._next = 0

    @staticmethod
    def _as_call(item) -> ToolCall:
        if isinstance(item, ToolCall):
            return item
        if isinstance(item, str):
            return ToolCall(item, {})
        name, args = item
        return ToolCall(name, dict(args))

    def begin(self, instruction, tools) -> None:
        self._next = 0
        self.views = []

    def decide(self, view: TurnView) -> Decision:
        self.views.append(view)
        if self._next >= len(self.calls):
            return Decision("the script has no more calls", None)
        call = self.calls[self._next]
        self._next += 1
        return Decision(f"scripted call {self._next} of {len(self.calls)}", ToolCall(call.name, dict(call.args)))
