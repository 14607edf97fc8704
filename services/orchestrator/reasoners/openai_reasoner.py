"""Any OpenAI-compatible chat-completions endpoint with tools (OpenAI, vLLM, Ollama, llama.cpp server).

Settings (``OpenAIReasoner.from_env``; keyword options override the environment):

- ``PIGEY_OPENAI_BASE_URL``, else ``OPENAI_BASE_URL`` (``base_url=``), e.g.
  ``http://127.0.0.1:8000/v1`` (vLLM), ``http://127.0.0.1:11434/v1`` (Ollama),
  ``http://127.0.0.1:8080/v1`` (llama.cpp). Unset: OpenAI's own API.
- ``OPENAI_API_KEY`` (``api_key=``): required for OpenAI's API; a placeholder is sent to a local
  server when it is unset.
- ``PIGEY_OPENAI_MODEL`` (``model=``): the model the server serves; defaults to
  :data:`DEFAULT_MODEL` only on OpenAI's API.
- ``PIGEY_OPENAI_IMAGES=0`` for text-only models (no images are sent, nor mentioned).
- ``PIGEY_OPENAI_TOOLS=0`` for servers without native tool calling (e.g. vLLM without
  ``--enable-auto-tool-choice``): no ``tools`` are sent; the system prompt asks for the call as JSON
  in the text instead.
- ``PIGEY_OPENAI_MAX_TOKENS`` (sent as ``max_tokens`` when set), ``PIGEY_REASONER_RETRIES`` /
  ``_BACKOFF_S`` / ``_MAX_BACKOFF_S`` / ``_TIMEOUT_S`` (:class:`.api.RetryPolicy`).

Each turn: a ``tool`` message per tool call of the previous reply (the first holds the result JSON
and the memory JSON, any others say they were not run), then a ``user`` message with the newest
images as ``image_url`` data URLs. Tool-call arguments arrive as JSON strings; arguments that do not
parse are sent back to the model as the error. Servers that cannot emit native tool calls may
write one as JSON in the text (``{"name": "Pick", "arguments": {"label": "cup"}}``); that is
accepted too, and its result comes back as a user message.
"""

from __future__ import annotations

import itertools
import json
import re
from collections.abc import Mapping
from typing import Any

from ..errors import ReasonerError
from ..tools import ToolSpec
from .api import ApiReasoner, ModelCall, ModelReply, Prunable, RetryPolicy, not_run_message, reasoner_settings
from .base import TurnView
from .prompt import (
    REMINDER,
    TurnContent,
    first_turn_text,
    pruned_image_text,
    pruned_memory_text,
    text_tool_protocol,
)

DEFAULT_MODEL = "gpt-4.1"
LOCAL_API_KEY = "not-needed"  # local servers ignore the key, but the SDK wants one
_ids = itertools.count(1)
_JSON_OBJECT = re.compile(r"\{.*\}", re.S)


class OpenAIReasoner(ApiReasoner):
    name = "openai"
    provider = "OpenAI-compatible"

    def __init__(
        self, make_client, *, model: str, max_tokens: int | None = None, native_tools: bool = True, **kw
    ) -> None:
        super().__init__(make_client, model=model, **kw)
        self.max_tokens = max_tokens
        self.native_tools = native_tools

    def begin(self, instruction: str, tools: tuple[ToolSpec, ...]) -> None:
        super().begin(instruction, tools)
        if not self.native_tools:
            self.system += "\n\n" + text_tool_protocol(self.tools)

    @classmethod
    def from_env(
        cls,
        *,
        api_key: str | None = None,
        model: str | None = None,
        base_url: str | None = None,
        images: bool | None = None,
        native_tools: bool | None = None,
        max_tokens: int | None = None,
        env: Mapping[str, str] | None = None,
        **retry: Any,
    ) -> OpenAIReasoner:
        """A reasoner configured from the environment (see the module docstring)."""
        settings = reasoner_settings(env)
        url = base_url or settings.openai_base_url or settings.openai_sdk_base_url or None
        key = api_key or settings.openai_api_key
        if not key:
            if url is None:
                raise ReasonerError(
                    "the openai reasoner needs OPENAI_API_KEY for OpenAI's API, or PIGEY_OPENAI_BASE_URL pointing at "
                    "an OpenAI-compatible server (vLLM, Ollama, llama.cpp), e.g. http://127.0.0.1:11434/v1"
                )
            key = LOCAL_API_KEY
        chosen = model or settings.openai_model
        if not chosen:
            if url is not None:
                raise ReasonerError(
                    f"set PIGEY_OPENAI_MODEL to the model the server at {url} serves "
                    "(vLLM: the --served-model-name; Ollama: a name from `ollama list`)"
                )
            chosen = DEFAULT_MODEL
        policy = RetryPolicy.from_env(env, **retry)

        def make_client():
            import openai  # start-up cost: the SDK loads only when this reasoner is used

            # max_retries=0: the retries are ours (RetryPolicy), the same for every API reasoner.
            return openai.OpenAI(api_key=key, base_url=url, max_retries=0, timeout=policy.timeout_s)

        return cls(
            make_client,
            model=chosen,
            max_tokens=max_tokens or settings.openai_max_tokens or None,
            retry=policy,
            images=settings.openai_images if images is None else images,
            native_tools=settings.openai_tools if native_tools is None else native_tools,
        )

    # -- turns ----------------------------------------------------------------------------------------

    def _add_turn(self, view: TurnView, content: TurnContent, pending: ModelReply | None) -> None:
        text = content.result_text + "\n\n" + content.memory_text
        pruned = content.result_text + "\n\n" + pruned_memory_text(view.step)
        executed = (
            pending is not None
            and bool(pending.calls)
            and view.last_call is not None
            and view.last_call.id == pending.calls[0].id
        )
        native = pending is not None and pending.native
        if native:
            for i, call in enumerate(pending.calls):
                if i == 0 and executed:
                    message = {"role": "tool", "tool_call_id": call.id, "content": text}
                    self._keep_until_newer_memory(Prunable(message, "content", pruned))
                else:
                    message = {"role": "tool", "tool_call_id": call.id, "content": not_run_message(call)}
                self.messages.append(message)
        parts: list[dict[str, Any]] = []
        if not (executed and native):  # the turn's text goes in a user message (plain text when no images)
            prefix = first_turn_text(self.instruction) + "\n\n" if not self.messages else ""
            if not content.images:
                message = {"role": "user", "content": prefix + text}
                self._keep_until_newer_memory(Prunable(message, "content", prefix + pruned))
                self.messages.append(message)
                return
            parts.append({"type": "text", "text": prefix + text})
            self._keep_until_newer_memory(Prunable(parts[0], "text", prefix + pruned))
        elif content.images:
            parts.append({"type": "text", "text": "The newest images, after the call above:"})
        for image in content.images:
            note = {"type": "text", "text": pruned_image_text(image.camera, view.step)}
            self._keep_until_newer_images(Prunable(parts, len(parts), note))
            parts.append({"type": "image_url", "image_url": {"url": image.data_url}})
        if parts:
            self.messages.append({"role": "user", "content": parts})

    def _request(self, *, repair: bool) -> Any:
        kwargs: dict[str, Any] = {}
        if self.max_tokens:
            kwargs["max_tokens"] = self.max_tokens
        if self.native_tools:
            kwargs.update(tools=[_function_tool(t) for t in self.tools], tool_choice="auto")
        return self.client.chat.completions.create(
            model=self.model, messages=[{"role": "system", "content": self.system}, *self.messages], **kwargs
        )

    def _parse(self, response: Any) -> ModelReply:
        choices = getattr(response, "choices", None) or []
        if not choices:
            return ModelReply("(the server returned no choices)", [])
        message = choices[0].message
        thought = message.content or ""
        calls = []
        for tc in message.tool_calls or []:
            function = getattr(tc, "function", None)
            if function is None:
                continue
            args, error = parse_arguments(function.arguments)
            calls.append(ModelCall(tc.id or f"call_{next(_ids)}", function.name, args, error))
        if calls:
            return ModelReply(thought, calls)
        written = self._call_in_text(thought)
        return ModelReply(thought, [written] if written else [], native=False)

    def _call_in_text(self, text: str) -> ModelCall | None:
        """A tool call a model without native tool calling wrote as JSON in its text."""
        names = {t.name for t in self.tools}
        match = _JSON_OBJECT.search(text or "")
        if match is None:
            return None
        try:
            obj = json.loads(match.group(0))
        except json.JSONDecodeError:
            return None
        if not isinstance(obj, dict) or obj.get("name") not in names:
            return None
        args = next((obj[k] for k in ("arguments", "args", "parameters", "input") if k in obj), {})
        if isinstance(args, str):
            args, error = parse_arguments(args)
        else:
            error = None if isinstance(args, dict) else "the arguments must be a JSON object"
        return ModelCall(f"text_{next(_ids)}", obj["name"], args if isinstance(args, dict) else {}, error)

    def _add_reply(self, response: Any, reply: ModelReply) -> None:
        calls = reply.native and bool(reply.calls)
        message: dict[str, Any] = {"role": "assistant", "content": reply.thought or ("" if calls else "(no reply)")}
        if calls:
            message["tool_calls"] = [
                {"id": c.id, "type": "function", "function": {"name": c.name, "arguments": _raw_arguments(response, c)}}
                for c in reply.calls
            ]
        self.messages.append(message)

    def _add_repair(self, reply: ModelReply) -> None:
        if reply.native and reply.calls:
            for call in reply.calls:
                self.messages.append({"role": "tool", "tool_call_id": call.id, "content": not_run_message(call)})
            return
        note = not_run_message(reply.calls[0]) if reply.calls else REMINDER
        self.messages.append({"role": "user", "content": note})

    def _api_errors(self) -> tuple[type[BaseException], ...]:
        import openai  # start-up cost, as in make_client

        return (openai.APIError,)

    def _connection_errors(self) -> tuple[type[BaseException], ...]:
        import openai  # start-up cost, as in make_client

        return (openai.APIConnectionError,)

    def _hint(self, status: int | None) -> str:
        if status in (401, 403):
            return "; check OPENAI_API_KEY"
        if status == 404:
            return f"; check PIGEY_OPENAI_MODEL ({self.model!r}) and PIGEY_OPENAI_BASE_URL"
        return ""


def _function_tool(tool: ToolSpec) -> dict[str, Any]:
    return {
        "type": "function",
        "function": {"name": tool.name, "description": tool.description, "parameters": tool.input_schema},
    }


def parse_arguments(raw: Any) -> tuple[dict[str, Any], str | None]:
    """Tool-call arguments from their JSON string: (args, None), or ({}, what is wrong with them)."""
    if isinstance(raw, dict):
        return raw, None
    if raw is None or (isinstance(raw, str) and not raw.strip()):
        return {}, None
    try:
        value = json.loads(raw)
    except (TypeError, json.JSONDecodeError) as exc:
        return {}, f"the arguments are not valid JSON ({exc}): {str(raw)[:200]!r}"
    if not isinstance(value, dict):
        return {}, f"the arguments must be a JSON object, got {str(raw)[:200]!r}"
    return value, None


def _raw_arguments(response: Any, call: ModelCall) -> str:
    """The arguments string exactly as the model wrote it (so the conversation replays faithfully)."""
    for tc in response.choices[0].message.tool_calls or []:
        if tc.id == call.id and getattr(tc, "function", None) is not None:
            return tc.function.arguments if isinstance(tc.function.arguments, str) else json.dumps(call.args)
    return json.dumps(call.args)
