"""What the Anthropic and OpenAI-compatible reasoners share: the turn protocol, pruning and retries.

:class:`ApiReasoner` keeps one conversation per episode. Each :meth:`~ApiReasoner.decide` adds the
answer to the previous tool call(s) and the newest observation (:func:`.prompt.turn_content`),
asks the model, and returns its first tool call. Subclasses only translate to and from their
API's message shapes (:meth:`_add_turn`, :meth:`_request`, :meth:`_parse`, :meth:`_add_reply`,
:meth:`_add_repair`).

Turn protocol:

- Only the first tool call of a reply runs; the others are answered next turn with an error result
  (:data:`.prompt.ONE_TOOL_PER_TURN`), so every tool call the model made gets a result.
- A reply with no usable tool call (none, or arguments that are not a JSON object) is answered once
  with a reminder or the parse error and asked again; a second miss ends the episode
  (``Decision(call=None)``: ``reasoner_error``).
- Only the newest observation's images stay in the conversation, and only the newest copy of the
  episode memory: older ones are replaced by a short note before each request.
- 429, 408/409 and 5xx answers, timeouts and connection errors are retried with exponential backoff
  (:class:`RetryPolicy`); anything else, or running out of attempts, raises
  :class:`~services.orchestrator.errors.ReasonerError`. Credentials never appear in messages or logs.
"""

from __future__ import annotations

import abc
import dataclasses
import logging
import random
import threading
import time
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from pigey.errors import ConfigError
from pigey.settings import ReasonerSettings

from ..errors import ReasonerError
from ..tools import ToolCall, ToolSpec
from .base import Decision, Reasoner, TurnView
from .prompt import ONE_TOOL_PER_TURN, TurnContent, system_prompt, turn_content

log = logging.getLogger(__name__)
T = TypeVar("T")

RETRYABLE_STATUS = frozenset({408, 409, 429})
REPAIRS_PER_TURN = 1  # re-asks after a reply without a usable tool call


@dataclasses.dataclass(frozen=True)
class RetryPolicy:
    """Retries of one API request: ``retries`` more tries after the first, waiting ``backoff_s``,
    then twice that, ... at most ``max_backoff_s`` (or the server's Retry-After, if longer and still
    within ``max_backoff_s``); each request may take ``timeout_s``."""

    retries: int = 4
    backoff_s: float = 1.0
    max_backoff_s: float = 30.0
    timeout_s: float = 120.0

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None, **overrides: Any) -> RetryPolicy:
        """``PIGEY_REASONER_RETRIES``, ``PIGEY_REASONER_BACKOFF_S``, ``PIGEY_REASONER_TIMEOUT_S``; keyword
        overrides (``retries=``, ``backoff_s=``, ...) win."""
        s = reasoner_settings(env)
        values: dict[str, Any] = {
            "retries": s.retries,
            "backoff_s": s.backoff_s,
            "max_backoff_s": s.max_backoff_s,
            "timeout_s": s.timeout_s,
        }
        unknown = sorted(set(overrides) - {f.name for f in dataclasses.fields(cls)})
        if unknown:
            known = ", ".join(f.name for f in dataclasses.fields(cls))
            raise ReasonerError(f"unknown reasoner option {unknown[0]!r}; retry options: {known}")
        values.update({k: v for k, v in overrides.items() if v is not None})
        policy = cls(**values)
        if policy.retries < 0 or policy.backoff_s < 0 or policy.timeout_s <= 0:
            raise ReasonerError(f"invalid retry policy {policy}: retries and backoff must be >= 0, timeout > 0")
        return policy

    def delay_s(self, retry: int, retry_after_s: float | None = None) -> float:
        """Seconds to wait before retry number ``retry`` (1-based)."""
        wait = min(self.max_backoff_s, self.backoff_s * 2 ** (retry - 1)) * (1 + 0.1 * random.random())
        if retry_after_s is not None:
            wait = max(wait, min(retry_after_s, self.max_backoff_s))
        return wait


def status_of(exc: BaseException) -> int | None:
    status = getattr(exc, "status_code", None)
    return status if isinstance(status, int) else None


def retry_after_of(exc: BaseException) -> float | None:
    response = getattr(exc, "response", None)
    headers = getattr(response, "headers", None)
    if headers is None:
        return None
    for name, scale in (("retry-after-ms", 1e-3), ("retry-after", 1.0)):
        raw = headers.get(name)
        if raw:
            try:
                return float(raw) * scale
            except ValueError:
                return None
    return None


def _describe(exc: BaseException) -> str:
    status = status_of(exc)
    text = str(exc).strip().replace("\n", " ")
    if len(text) > 300:
        text = text[:300] + "..."
    return f"HTTP {status}: {text}" if status is not None else f"{type(exc).__name__}: {text}"


def call_with_retries(
    fn: Callable[[], T],
    policy: RetryPolicy,
    *,
    provider: str,
    api_errors: tuple[type[BaseException], ...],
    connection_errors: tuple[type[BaseException], ...],
    hint: Callable[[int | None], str] = lambda status: "",
    sleep: Callable[[float], None] = time.sleep,
) -> T:
    """``fn()``, retried on rate limits, server errors and lost connections; else a ReasonerError."""
    retry = 0
    while True:
        try:
            return fn()
        except api_errors as exc:
            status = status_of(exc)
            transient = isinstance(exc, connection_errors) or status in RETRYABLE_STATUS or (status or 0) >= 500
            if not transient:
                raise ReasonerError(f"the {provider} API refused the request ({_describe(exc)}){hint(status)}") from exc
            if retry >= policy.retries:
                raise ReasonerError(
                    f"the {provider} API failed {retry + 1} times in a row (last: {_describe(exc)}){hint(status)}"
                ) from exc
            retry += 1
            wait = policy.delay_s(retry, retry_after_of(exc))
            log.warning("%s API: %s; retry %d of %d in %.2f s", provider, _describe(exc), retry, policy.retries, wait)
            sleep(wait)


@dataclasses.dataclass
class ModelCall:
    """One tool call as the model made it; ``error`` says why it cannot be run (bad JSON)."""

    id: str
    name: str
    args: dict[str, Any]
    error: str | None = None


def not_run_message(call: ModelCall) -> str:
    """The result for a call that was not run: its own error, or the one-tool-per-turn note."""
    return f"not executed: {call.error}; call the tool again with valid arguments" if call.error else ONE_TOOL_PER_TURN


@dataclasses.dataclass
class ModelReply:
    thought: str
    calls: list[ModelCall]
    native: bool = True  # the calls came as the API's tool calls (False: parsed from the text)


@dataclasses.dataclass
class Prunable:
    """A block or field of an older message to replace with ``replacement`` once a newer one exists."""

    container: Any  # a list or dict inside the conversation
    key: Any  # index or key
    replacement: Any

    def apply(self) -> None:
        self.container[self.key] = self.replacement


class ApiReasoner(Reasoner):
    """A reasoner backed by a chat API with tool use; one conversation per episode."""

    provider = "API"  # for messages: "Anthropic", "OpenAI-compatible"

    def __init__(self, make_client: Callable[[], Any], *, model: str, retry: RetryPolicy, images: bool = True) -> None:
        self._make_client = make_client
        self._client: Any = None
        self.model = model
        self.retry = retry
        self.images = images
        self.instruction = ""
        self.tools: tuple[ToolSpec, ...] = ()
        self.system = system_prompt()
        self.messages: list[dict[str, Any]] = []
        self.requests = 0  # API requests answered this episode (retries not counted)
        self.usage: dict[str, int] = {}  # token counts the API reported this episode, summed
        self._pending: ModelReply | None = None  # the reply whose tool calls await results
        self._old_memory: list[Prunable] = []
        self._old_images: list[Prunable] = []
        self._cancelled = threading.Event()

    # -- the Reasoner interface ---------------------------------------------------------------------

    @property
    def client(self) -> Any:
        if self._client is None:
            self._client = self._make_client()
        return self._client

    def begin(self, instruction: str, tools: tuple[ToolSpec, ...]) -> None:
        self.instruction, self.tools = instruction, tuple(tools)
        self.system = system_prompt(self.tools)
        self.messages = []
        self.requests = 0
        self.usage = {}
        self._cancelled.clear()
        self._pending = None
        self._old_memory, self._old_images = [], []

    def decide(self, view: TurnView) -> Decision:
        if not self.tools:
            self.begin(view.instruction, view.tools)
        content = turn_content(view, images=self.images)
        self._prune(new_images=bool(content.images))
        self._add_turn(view, content, self._pending)
        self._pending = None
        thought = ""
        for attempt in range(REPAIRS_PER_TURN + 1):
            t0 = time.monotonic()
            response = call_with_retries(
                lambda attempt=attempt: self._request(repair=attempt > 0),
                self.retry,
                provider=self.provider,
                api_errors=self._api_errors(),
                connection_errors=self._connection_errors(),
                hint=self._hint,
                sleep=self._backoff,
            )
            self.requests += 1
            self._count_usage(getattr(response, "usage", None))
            log.debug(
                "%s %s: request %d answered in %.2f s", self.provider, self.model, self.requests, time.monotonic() - t0
            )
            reply = self._parse(response)
            thought = reply.thought.strip()
            self._add_reply(response, reply)
            first = reply.calls[0] if reply.calls else None
            if first is not None and first.error is None:
                self._pending = reply
                call = ToolCall(first.name, first.args, first.id)
                return Decision(thought or f"(no reasoning given) {first.name}", call)
            if attempt < REPAIRS_PER_TURN:
                self._add_repair(reply)
        why = reply.calls[0].error if reply.calls else "no tool call"
        return Decision(f"{thought} [the model made no usable tool call after a reminder: {why}]".strip(), None)

    def cancel(self) -> None:
        """Stop waiting between retries (from any thread): the pending decide raises ReasonerError."""
        self._cancelled.set()

    def _backoff(self, seconds: float) -> None:
        if self._cancelled.wait(seconds):
            raise ReasonerError(f"the {self.provider} request was cancelled while waiting to retry")

    def close(self) -> None:
        client, self._client = self._client, None
        if client is not None:
            try:
                client.close()
            except Exception:  # noqa: BLE001 - closing is best effort
                log.debug("closing the %s client failed", self.provider, exc_info=True)

    def _count_usage(self, usage: Any) -> None:
        for key, value in (getattr(usage, "__dict__", None) or {}).items():
            if isinstance(value, int) and not isinstance(value, bool) and key.endswith("tokens"):
                self.usage[key] = self.usage.get(key, 0) + value

    # -- pruning ------------------------------------------------------------------------------------

    def _prune(self, *, new_images: bool) -> None:
        for item in self._old_memory:
            item.apply()
        self._old_memory = []
        if new_images:
            for item in self._old_images:
                item.apply()
            self._old_images = []

    def _keep_until_newer_memory(self, item: Prunable) -> None:
        self._old_memory.append(item)

    def _keep_until_newer_images(self, item: Prunable) -> None:
        self._old_images.append(item)

    # -- what each API does -------------------------------------------------------------------------

    @abc.abstractmethod
    def _add_turn(self, view: TurnView, content: TurnContent, pending: ModelReply | None) -> None:
        """Append the results of ``pending``'s calls (the first is ``view.last_call``) and ``content``."""

    @abc.abstractmethod
    def _request(self, *, repair: bool) -> Any:
        """One API request over ``self.messages`` (``repair``: after a reply without a usable call)."""

    @abc.abstractmethod
    def _parse(self, response: Any) -> ModelReply: ...

    @abc.abstractmethod
    def _add_reply(self, response: Any, reply: ModelReply) -> None:
        """Append the model's reply to the conversation, as the API expects to see it again."""

    @abc.abstractmethod
    def _add_repair(self, reply: ModelReply) -> None:
        """Answer a reply without a usable tool call (results for its calls, a reminder)."""

    @abc.abstractmethod
    def _api_errors(self) -> tuple[type[BaseException], ...]: ...

    @abc.abstractmethod
    def _connection_errors(self) -> tuple[type[BaseException], ...]: ...

    def _hint(self, status: int | None) -> str:
        return ""


def reasoner_settings(env: Mapping[str, str] | None = None) -> ReasonerSettings:
    """The reasoners' settings from ``env`` (default: the process environment), a malformed value as a
    :class:`ReasonerError` naming the variable (:mod:`pigey.settings`)."""
    try:
        return ReasonerSettings.from_env(env)
    except ConfigError as exc:
        raise ReasonerError(str(exc)) from None
