"""An optional language-model reading for instructions the offline reader refuses.

When ``PIGEY_OFFLINE_FALLBACK_URL`` names an OpenAI-compatible chat-completions endpoint (a
llama.cpp server, Ollama, vLLM: the base URL, e.g. ``http://127.0.0.1:8080/v1``), an instruction
the offline reader cannot parse is sent there once, with the goal's JSON schema
(:data:`.goal.JSON_SCHEMA`) as the required output, the object kinds and knowledge predicates it
may use, and the reader's refusal. The answer is checked by the same typed goal checks as every
goal (:func:`.goal.from_json`: step types, enum values, known kinds and predicates); an answer that
fails them, or no answer, leaves the refusal standing, with the model's problem added. The reading
is returned as JSON so the reasoner can show it in the trace.

Settings: ``PIGEY_OFFLINE_FALLBACK_URL`` (unset: no fallback), ``PIGEY_OFFLINE_FALLBACK_MODEL``
(default ``default``, what llama.cpp accepts), ``PIGEY_OFFLINE_FALLBACK_KEY`` (sent as the bearer
token; a placeholder for servers that want none), ``PIGEY_OFFLINE_FALLBACK_TIMEOUT_S`` (default
30 seconds). Nothing here runs unless the URL is set: the default offline reasoner needs no network.
"""

from __future__ import annotations

import dataclasses
import json
import re
from collections.abc import Mapping
from typing import Any

from pigey.errors import ConfigError
from pigey.settings import ReasonerSettings

from ..errors import ReasonerError
from . import goal as g
from .knowledge import load as load_knowledge

PROMPT = """You turn a user's instruction to a tabletop robot arm into a goal, as JSON that follows the
given JSON schema exactly. The robot picks objects up and places them; it can do nothing else.

Object kinds (use only these in "kinds"): {kinds}.
Knowledge predicates (use only these in "predicates" / "any_of"): {predicates}.

Rules: "place" moves obj to dest with relation in/on (or beside, left_of, right_of, in_front_of, behind:
on the table next to dest, from the robot's point of view); "hold" picks obj up and keeps it; "stack"
stacks every obj; "if" tests the subject on the current scene (empty, occupied, exists, absent) and
runs "then" or "otherwise" (null: nothing); "in_order" runs its steps one after another; "restore"
puts everything back where it was; "imitate" repeats a demonstration. A selector's "quantity" is
"one" (any one), "all" (every one) or a count. Leave "kinds" out for any object. Resolve pronouns.
If the instruction asks for something the robot cannot do, or for an object not among the kinds,
answer {{"step": "refuse", "reason": "..."}} instead.

Answer with the JSON object only."""


@dataclasses.dataclass(frozen=True)
class FallbackReading:
    goal: g.Step
    raw: Any  # the model's JSON, as it answered
    url: str
    model: str


class GoalFallback:
    """One OpenAI-compatible endpoint asked for goals; built by :meth:`from_env`."""

    def __init__(
        self, base_url: str, *, model: str = "default", api_key: str | None = None, timeout_s: float = 30.0
    ) -> None:
        import openai  # the SDK is a dependency anyway; imported here so the offline path never loads it

        self.base_url = base_url
        self.model = model
        self._client = openai.OpenAI(
            base_url=base_url, api_key=api_key or "not-needed", timeout=timeout_s, max_retries=1
        )

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None) -> GoalFallback | None:
        """The fallback the settings name (:class:`pigey.settings.ReasonerSettings`), or None when no URL is set."""
        try:
            settings = ReasonerSettings.from_env(env)
        except ConfigError as exc:  # a malformed value: the settings module's message says which and why
            raise ReasonerError(str(exc)) from None
        url = (settings.offline_fallback_url or "").strip()
        if not url:
            return None
        if not re.match(r"^https?://", url):
            raise ReasonerError(
                f"PIGEY_OFFLINE_FALLBACK_URL={url!r} is not an http(s) URL; set it to an OpenAI-compatible base URL "
                "such as http://127.0.0.1:8080/v1, or unset it"
            )
        return cls(
            url,
            model=settings.offline_fallback_model,
            api_key=settings.offline_fallback_key,
            timeout_s=settings.offline_fallback_timeout_s,
        )

    def read(self, instruction: str, refusal: ReasonerError) -> FallbackReading:
        """The model's goal for ``instruction``; raises :class:`ReasonerError` (the refusal, with why the model's
        answer did not help) when there is none or it fails the goal checks."""
        k = load_knowledge()
        kinds = frozenset(k.kinds)
        predicates = frozenset(k.descriptions)
        system = PROMPT.format(kinds=", ".join(sorted(kinds)), predicates=", ".join(sorted(predicates)))
        user = f"Instruction: {instruction}\nThe offline reader could not read it: {refusal}"
        import openai  # start-up cost, as in __init__

        try:
            reply = self._client.chat.completions.create(
                model=self.model,
                messages=[{"role": "system", "content": system}, {"role": "user", "content": user}],
                temperature=0,
                response_format={
                    "type": "json_schema",
                    "json_schema": {"name": "goal", "schema": g.JSON_SCHEMA, "strict": False},
                },
            )
        except openai.OpenAIError as exc:
            raise ReasonerError(f"{refusal} (the fallback model at {self.base_url} gave no reading: {exc})") from None
        text = (reply.choices[0].message.content or "") if reply.choices else ""
        try:
            raw = json.loads(_json_text(text))
        except json.JSONDecodeError:
            raise ReasonerError(f"{refusal} (the fallback model answered no JSON: {text[:200]!r})") from None
        if isinstance(raw, dict) and raw.get("step") == "refuse":
            raise ReasonerError(f"{refusal} (the fallback model refuses too: {raw.get('reason', '')})")
        try:
            goal = g.from_json(raw, kinds=kinds, predicates=predicates)
        except ReasonerError as exc:
            raise ReasonerError(f"{refusal} (the fallback model's reading is no valid goal: {exc})") from None
        return FallbackReading(goal, raw, self.base_url, self.model)


def _json_text(text: str) -> str:
    """The JSON object in a model's answer (some servers wrap it in a code fence despite the format)."""
    m = re.search(r"```(?:json)?\s*(\{.*\})\s*```", text, re.S)
    if m:
        return m.group(1)
    start, end = text.find("{"), text.rfind("}")
    return text[start : end + 1] if start >= 0 and end > start else text
