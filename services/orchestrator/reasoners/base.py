"""The reasoner interface: each turn, the episode so far in, one thought and one tool call out.

A reasoner sees only what a real robot's agent would: the instruction, the result of its last
call (typed failure or rule violation, robot state, detections), the newest images and the
episode memory. Never a task id, a success predicate or simulator state.

Contract (``tests/test_orchestrator_reasoners.py`` runs it on every implementation):

- :meth:`Reasoner.begin` is called once per episode, before any :meth:`Reasoner.decide`.
- :meth:`Reasoner.decide` returns a :class:`Decision` whose ``call`` is a :class:`ToolCall` of a
  tool in ``view.tools``; returning ``call=None`` ends the episode with ``reasoner_error``.
- A reasoner that cannot go on raises :class:`~services.orchestrator.errors.ReasonerError` with
  a message saying what it could not do; the episode ends ``reasoner_error`` with that message.
"""

from __future__ import annotations

import abc
import dataclasses
from typing import Any

import numpy as np

from pigey.runtime.registry import REASONERS as REASONERS_GROUP
from pigey.runtime.registry import load_registered, registered

from ..errors import OrchestratorError
from ..tools import ToolCall, ToolResult, ToolSpec


@dataclasses.dataclass
class TurnView:
    instruction: str
    step: int  # tool calls made so far
    max_steps: int
    tools: tuple[ToolSpec, ...]
    last_call: ToolCall | None
    last_result: ToolResult | None
    memory: dict[str, Any]  # EpisodeMemory.to_json()
    detections: list[dict[str, Any]]  # the newest Perceive's detections (JSON)
    images: dict[str, np.ndarray]  # the newest images: camera name -> (H, W, 3) uint8
    open_loop: bool = False  # results are not observed (open-loop condition): plan without feedback


@dataclasses.dataclass(frozen=True)
class Decision:
    thought: str
    call: ToolCall | None


class Reasoner(abc.ABC):
    name: str = "reasoner"

    def begin(self, instruction: str, tools: tuple[ToolSpec, ...]) -> None:  # noqa: B027 - optional hook
        """A new episode starts (forget the previous one)."""

    @abc.abstractmethod
    def decide(self, view: TurnView) -> Decision: ...

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release network clients and the like."""


# name -> "module:factory", read from the ``pigey.reasoners`` entry points (pyproject.toml), the one registry: a
# package of one's own adds a reasoner there. A factory takes keyword options (e.g. calls=[...] for scripted)
# and reads the rest of its settings from pigey.settings.
REASONERS: dict[str, str] = {name: ep.value for name, ep in registered(REASONERS_GROUP).items()}


# What people type for a reasoner that is registered under its API's name.
PROVIDER_NAMES: dict[str, str] = {
    "claude": "anthropic",
    "sonnet": "anthropic",
    "opus": "anthropic",
    "gpt": "openai",
    "chatgpt": "openai",
    "ollama": "openai",
    "vllm": "openai",
    "llama.cpp": "openai",
}


def build_reasoner(name: str, **options: Any) -> Reasoner:
    """The reasoner registered as ``name`` (case-insensitive), built with ``options``.

    Raises OrchestratorError for an unknown name (with a did-you-mean: ``claude`` -> ``anthropic``) and the
    reasoner's own ReasonerError when its settings are incomplete (an API reasoner without a key)."""
    if name not in REASONERS and name.lower() in REASONERS:
        name = name.lower()
    elif name not in REASONERS and name.lower() in PROVIDER_NAMES:
        meant = PROVIDER_NAMES[name.lower()]
        raise OrchestratorError(
            f"unknown reasoner {name!r}. Did you mean {meant!r} (the {meant} API reasoner)? "
            f"Known: {', '.join(REASONERS)}"
        )
    return load_registered(REASONERS_GROUP, name, "reasoner", OrchestratorError)(**options)
