"""Claude through the Anthropic Messages API with tool use and images.

Settings (``AnthropicReasoner.from_env``; keyword options override the environment):

- ``ANTHROPIC_API_KEY`` (required; ``api_key=``).
- ``PIGEY_ANTHROPIC_MODEL`` (default :data:`DEFAULT_MODEL`; ``model=``).
- ``ANTHROPIC_BASE_URL`` is read by the SDK itself (``base_url=`` overrides it).
- ``PIGEY_ANTHROPIC_PROMPT_CACHE=0`` stops marking the system prompt and tools for prompt caching
  (for gateways that reject ``cache_control``).
- ``PIGEY_ANTHROPIC_MAX_TOKENS`` (default 2048), ``PIGEY_REASONER_RETRIES`` / ``_BACKOFF_S`` /
  ``_MAX_BACKOFF_S`` / ``_TIMEOUT_S`` (:class:`.api.RetryPolicy`).

Each turn is one user message: ``tool_result`` blocks for the previous reply's ``tool_use`` blocks
(the first holds the result JSON, the memory JSON and the newest images as base64 PNG image
blocks; any others say they were not run), or plain text on the first turn.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import ReasonerError
from .api import ApiReasoner, ModelCall, ModelReply, Prunable, RetryPolicy, not_run_message, reasoner_settings
from .base import TurnView
from .prompt import (
    ONE_TOOL_PER_TURN,
    REMINDER,
    TurnContent,
    first_turn_text,
    pruned_image_text,
    pruned_memory_text,
)

DEFAULT_MODEL = "claude-sonnet-4-5"
DEFAULT_MAX_TOKENS = 2048


class AnthropicReasoner(ApiReasoner):
    name = "anthropic"
    provider = "Anthropic"

    def __init__(
        self,
        make_client,
        *,
        model: str = DEFAULT_MODEL,
        max_tokens: int = DEFAULT_MAX_TOKENS,
        prompt_cache: bool = True,
        **kw,
    ) -> None:
        super().__init__(make_client, model=model, **kw)
        self.max_tokens = max_tokens
        self.prompt_cache = prompt_cache

    @classmethod
    def from_env(
        cls,
        *,
        api_key: str | None = None,
        model: str | None = None,
        base_url: str | None = None,
        max_tokens: int | None = None,
        prompt_cache: bool | None = None,
        env: Mapping[str, str] | None = None,
        **retry: Any,
    ) -> AnthropicReasoner:
        """A reasoner configured from the environment (see the module docstring)."""
        settings = reasoner_settings(env)
        key = api_key or settings.anthropic_api_key
        if not key:
            raise ReasonerError(
                "the anthropic reasoner needs an API key: set ANTHROPIC_API_KEY (and optionally PIGEY_ANTHROPIC_MODEL, "
                "ANTHROPIC_BASE_URL), or use --reasoner offline"
            )
        policy = RetryPolicy.from_env(env, **retry)

        def make_client():
            import anthropic  # start-up cost: the SDK loads only when this reasoner is used

            # max_retries=0: the retries are ours (RetryPolicy), the same for every API reasoner.
            # base_url=None lets the SDK read ANTHROPIC_BASE_URL.
            return anthropic.Anthropic(api_key=key, base_url=base_url, max_retries=0, timeout=policy.timeout_s)

        return cls(
            make_client,
            model=model or settings.anthropic_model or DEFAULT_MODEL,
            max_tokens=max_tokens or settings.anthropic_max_tokens or DEFAULT_MAX_TOKENS,
            prompt_cache=settings.anthropic_prompt_cache if prompt_cache is None else prompt_cache,
            retry=policy,
        )

    # -- turns ----------------------------------------------------------------------------------------

    def _add_turn(self, view: TurnView, content: TurnContent, pending: ModelReply | None) -> None:
        first = pending is None and not self.messages
        blocks: list[dict[str, Any]] = [_text(first_turn_text(self.instruction))] if first else []
        blocks.append(_text(content.result_text))
        self._keep_until_newer_memory(Prunable(blocks, len(blocks), _text(pruned_memory_text(view.step))))
        blocks.append(_text(content.memory_text))
        for image in content.images:
            note = _text(pruned_image_text(image.camera, view.step))
            self._keep_until_newer_images(Prunable(blocks, len(blocks), note))
            blocks.append(
                {"type": "image", "source": {"type": "base64", "media_type": image.media_type, "data": image.data_b64}}
            )
        if pending is None:
            self.messages.append({"role": "user", "content": blocks})
            return
        # Every tool_use of the previous reply gets a tool_result: the first (the one that ran) carries
        # the turn's content; the others say they were not run.
        executed = bool(pending.calls) and view.last_call is not None and view.last_call.id == pending.calls[0].id
        results: list[dict[str, Any]] = []
        for i, call in enumerate(pending.calls):
            if i == 0 and executed:
                result = {"type": "tool_result", "tool_use_id": call.id, "content": blocks}
                if view.last_result is not None and not view.last_result.ok:
                    result["is_error"] = True
                results.append(result)
            else:
                results.append(_error_result(call.id, ONE_TOOL_PER_TURN))
        if not executed:
            results.extend(blocks)
        self.messages.append({"role": "user", "content": results})

    def _request(self, *, repair: bool) -> Any:
        # The tools and the system prompt are the same every turn: one cache breakpoint after the system
        # prompt caches that prefix. (Pruning rewrites older turns, so the messages are not cached.)
        system: Any = self.system
        if self.prompt_cache:
            system = [{"type": "text", "text": self.system, "cache_control": {"type": "ephemeral"}}]
        return self.client.messages.create(
            model=self.model,
            max_tokens=self.max_tokens,
            system=system,
            tools=[t.to_json() for t in self.tools],
            tool_choice={"type": "any"} if repair else {"type": "auto"},
            messages=self.messages,
        )

    def _parse(self, response: Any) -> ModelReply:
        thought: list[str] = []
        calls: list[ModelCall] = []
        for block in response.content or []:
            kind = getattr(block, "type", None)
            if kind == "text" and block.text:
                thought.append(block.text)
            elif kind == "tool_use":
                args = block.input if isinstance(block.input, dict) else None
                error = None if args is not None else f"the input must be a JSON object, got {block.input!r:.200}"
                calls.append(ModelCall(block.id, block.name, args or {}, error))
        return ModelReply("\n".join(thought), calls)

    def _add_reply(self, response: Any, reply: ModelReply) -> None:
        blocks: list[dict[str, Any]] = [_text(reply.thought)] if reply.thought.strip() else []
        blocks += [{"type": "tool_use", "id": c.id, "name": c.name, "input": c.args} for c in reply.calls]
        self.messages.append({"role": "assistant", "content": blocks or [_text("(no reply)")]})

    def _add_repair(self, reply: ModelReply) -> None:
        if not reply.calls:
            self.messages.append({"role": "user", "content": [_text(REMINDER)]})
            return
        results = [_error_result(c.id, not_run_message(c)) for c in reply.calls]
        self.messages.append({"role": "user", "content": results})

    def _api_errors(self) -> tuple[type[BaseException], ...]:
        import anthropic  # start-up cost, as in make_client

        return (anthropic.APIError,)

    def _connection_errors(self) -> tuple[type[BaseException], ...]:
        import anthropic  # start-up cost, as in make_client

        return (anthropic.APIConnectionError,)

    def _hint(self, status: int | None) -> str:
        if status in (401, 403):
            return "; check ANTHROPIC_API_KEY"
        if status == 404:
            return f"; check PIGEY_ANTHROPIC_MODEL ({self.model!r}) and ANTHROPIC_BASE_URL"
        return ""


def _text(text: str) -> dict[str, Any]:
    return {"type": "text", "text": text}


def _error_result(tool_use_id: str, message: str) -> dict[str, Any]:
    return {"type": "tool_result", "tool_use_id": tool_use_id, "content": message, "is_error": True}
