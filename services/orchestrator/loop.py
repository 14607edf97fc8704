"""The closed agent loop (paper, Algorithm 1) and the two baseline conditions (DESIGN.md section 6).

``agentic``: each turn the reasoner sees the last result, the memory and the newest images and
picks one tool; :mod:`.rules` may refuse it; the executor runs it; the trace records it. The
episode ends on ``Done`` (``done``), at ``max_steps`` tool calls (``max_steps``), after
``max_consecutive_failures`` failed or refused calls in a row (``aborted_consecutive_fails``),
when the reasoner gives up (``reasoner_error``), on cancel (``cancelled``, the arm is stopped) or
when a backend is gone (``error``, the arm is stopped).

The whole episode runs under robot_bridge's motion lease (renewed on a thread; if this process
dies the arm holds 0.5 s later). A second episode beside a running one ends ``error`` at once
(the lease is ``busy``) without touching the arm. Every stop is the verified stop of
:meth:`Backends.stop`: its report is a ``stop`` trace event and the result's ``stop`` field
(``stopped`` when robot_bridge acknowledged it, ``stop_unconfirmed`` when it never did).

``direct``: the whole instruction goes to VLARollout once, then Perceive and Done.
``open_loop``: one Perceive; the reasoner then plans every step without seeing any outcome
(results say only "queued"); the plan's Pick/DropAbove/Release/GoHome/VLARollout calls run in
order without verification or re-perception; then Done.
"""

from __future__ import annotations

import dataclasses
import threading
import time
import uuid
from collections.abc import Callable
from typing import Any

from pigey_protocol.errors import Cancelled, RpcError

from .backends import Backends
from .errors import ReasonerError, ToolArgumentError
from .executor import BackendDown, ToolExecutor
from .memory import EpisodeMemory
from .reasoners.base import Decision, Reasoner, TurnView
from .rerun_recorder import RRD_NAME, RerunRecorder, rerun_enabled
from .rules import apply_grasp_sensor, check
from .tools import TOOLS, ToolCall, ToolResult, validate
from .trace import TraceWriteError, TraceWriter

FINAL_STATUSES = ("done", "max_steps", "aborted_consecutive_fails", "reasoner_error", "cancelled", "error")
OPEN_LOOP_ACTIONS = ("Pick", "DropAbove", "Release", "GoHome", "VLARollout")


@dataclasses.dataclass
class EpisodeConfig:
    condition: str = "agentic"
    max_steps: int = 40  # T_max: tool calls, refused ones included
    max_consecutive_failures: int = 5
    rollout_steps: int = 300


@dataclasses.dataclass
class EpisodeResult:
    episode_id: str
    instruction: str
    condition: str
    reasoner: str
    final_status: str
    message: str
    steps: int
    tool_calls: list[dict[str, Any]]
    wall_s: float
    trace_dir: str
    reasoner_usage: dict[str, Any] = dataclasses.field(default_factory=dict)  # API requests and tokens, if any
    stop: str | None = None  # the latest stop: "stopped" (acknowledged) or "stop_unconfirmed"; None = none sent

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


class _Stop(Exception):
    def __init__(self, status: str, message: str) -> None:
        self.status, self.message = status, message


Listener = Callable[[dict[str, Any]], None]


class Episode:
    """One episode: construct, then :meth:`run` (blocking). :meth:`cancel` may come from any thread."""

    def __init__(
        self,
        instruction: str,
        reasoner: Reasoner,
        backends: Backends,
        trace_root: str,
        config: EpisodeConfig | None = None,
        *,
        episode_id: str | None = None,
        listener: Listener | None = None,
        rerun: bool | None = None,
    ) -> None:
        """``rerun``: also write ``episode.rrd`` in the trace folder (:mod:`.rerun_recorder`); None: ``PIGEY_RERUN``.
        Raises :class:`~.rerun_recorder.RerunUnavailable` when it is asked for and ``rerun-sdk`` is missing."""
        self.instruction = instruction
        self.reasoner = reasoner
        self.backends = backends
        self.config = config or EpisodeConfig()
        if self.config.condition not in CONDITIONS:
            raise ValueError(f"unknown condition {self.config.condition!r}; use one of {', '.join(CONDITIONS)}")
        self.id = episode_id or time.strftime("%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:6]
        self.trace = TraceWriter(trace_root, self.id)
        if rerun_enabled(rerun):
            try:
                self.trace.add_sink(RerunRecorder(self.trace.dir / RRD_NAME, self.id))
            except BaseException:
                self.trace.close()
                raise
        self.memory = EpisodeMemory(instruction)
        self.executor = ToolExecutor(backends, self.memory, self.config.rollout_steps)
        self.listener = listener
        self.cancelled = threading.Event()
        self.step = 0
        self.calls: list[dict[str, Any]] = []
        self.images: dict = {}
        self.last_call: ToolCall | None = None
        self.last_result: ToolResult | None = None
        self.result: EpisodeResult | None = None
        self.stop_status: str | None = None

    def cancel(self) -> None:
        self.cancelled.set()
        cancel_reasoner = getattr(self.reasoner, "cancel", None)
        if callable(cancel_reasoner):
            cancel_reasoner()  # an API reasoner stops waiting between retries
        self.stop_arm("cancel")

    def stop_arm(self, reason: str) -> None:
        """The verified stop; its report goes to the trace (``stop`` event) and the result."""
        report = self.backends.stop()
        if report is None:  # a Backends that reports nothing
            return
        self.stop_status = report.status
        self._emit("stop", reason=reason, **report.to_json())

    # -- running ------------------------------------------------------------------------------------

    def run(self) -> EpisodeResult:
        started = time.monotonic()
        status, message = "error", ""
        try:
            self._emit(
                "episode_start",
                instruction=self.instruction,
                condition=self.config.condition,
                reasoner=self.reasoner.name,
                max_steps=self.config.max_steps,
            )
            with self.backends.motion_lease(f"orchestrator/{self.id}"):
                status, message = self._run_condition()
        except RpcError as exc:  # the lease could not be taken: the arm belongs to someone else, or is gone
            status, message = "error", f"robot_bridge motion lease not granted: {exc}"
        except Exception as exc:  # noqa: BLE001 - e.g. the trace cannot be written: typed, and the arm stopped
            status, message = "error", f"{type(exc).__name__}: {exc}"
            self.stop_arm("error")
        finally:
            self.reasoner.close()
        self.result = EpisodeResult(
            episode_id=self.id,
            instruction=self.instruction,
            condition=self.config.condition,
            reasoner=self.reasoner.name,
            final_status=status,
            message=message,
            steps=self.step,
            tool_calls=self.calls,
            wall_s=round(time.monotonic() - started, 3),
            trace_dir=str(self.trace.dir),
            stop=self.stop_status,
            reasoner_usage={
                "requests": getattr(self.reasoner, "requests", 0),
                **dict(getattr(self.reasoner, "usage", {}) or {}),
            },
        )
        try:  # result.json before episode_end: an episode never reports its end without its files
            try:
                self.trace.memory(self.memory.to_json())
                self.trace.result(self.result.to_json())
            except TraceWriteError as exc:
                self.result = dataclasses.replace(
                    self.result, final_status="error", message=f"{exc} (the episode had ended {status})"
                )
            self._emit(
                "episode_end",
                **{k: v for k, v in self.result.to_json().items() if k not in ("tool_calls", "episode_id")},
            )
            self.trace.finish(None)
        finally:
            self.trace.close()  # every handle released, whatever failed above
        return self.result

    def _run_condition(self) -> tuple[str, str]:
        """The condition's loop; (final status, message). Stops the arm (verified) when it ends abnormally."""
        try:
            self.reasoner.begin(self.instruction, TOOLS)
            CONDITIONS[self.config.condition](self)
            return "max_steps", f"used all {self.config.max_steps} tool calls without Done"
        except _Stop as stop:
            return stop.status, stop.message
        except ReasonerError as exc:
            return "reasoner_error", str(exc)
        except (BackendDown, Cancelled) as exc:
            status = "cancelled" if self.cancelled.is_set() else "error"
            self.stop_arm(status)
            return status, str(exc)
        except Exception as exc:  # noqa: BLE001 - an orchestrator bug ends the episode, typed, with the trace kept
            self.stop_arm("error")
            return "error", f"{type(exc).__name__}: {exc}"

    def view(self, open_loop: bool = False) -> TurnView:
        return TurnView(
            instruction=self.instruction,
            step=self.step,
            max_steps=self.config.max_steps,
            tools=TOOLS,
            last_call=self.last_call,
            last_result=self.last_result,
            memory=self.memory.to_json(),
            detections=[dict(d) for d in (self.last_detections or [])],
            images=self.images,
            open_loop=open_loop,
        )

    @property
    def last_detections(self) -> list[dict[str, Any]]:
        """The newest Perceive's detections, as the reasoner sees them (JSON, base frame, metres)."""
        return [
            self.memory.objects_seen[label].to_json()
            for label in self.memory.latest_labels
            if label in self.memory.objects_seen
        ]

    def decide(self, open_loop: bool = False) -> ToolCall:
        self._check_cancel()
        t0 = time.monotonic()
        decision: Decision = self.reasoner.decide(self.view(open_loop))
        self._emit(
            "reasoner_turn",
            step=self.step,
            thought=decision.thought,
            call=decision.call.to_json() if decision.call else None,
            reasoner_s=round(time.monotonic() - t0, 3),
        )
        if decision.call is None:
            raise _Stop("reasoner_error", f"the reasoner made no tool call: {decision.thought}")
        return decision.call

    def act(self, call: ToolCall, *, enforce_rules: bool = True) -> ToolResult:
        """Validate, check the rules, run, record. Raises _Stop when the episode ends."""
        self._check_cancel()
        t0 = time.monotonic()
        ran = False  # the executor ran the call (not refused)
        self.executor.last_steps = None  # a refused call records no motion
        try:
            call = validate(call)
            violation = check(call, self.memory) if enforce_rules else None
        except ToolArgumentError as exc:
            violation = None
            result = ToolResult(ok=False, rule_violated="invalid_arguments", message=str(exc))
        else:
            if violation is not None:
                result = ToolResult(ok=False, rule_violated=violation.rule, message=violation.message)
            else:
                result = apply_grasp_sensor(call, self.executor.run(call, self.step + 1))
                ran = True
        self.step += 1
        self.memory.record_action(self.step, call.name, call.args, result.ok, result.failure or result.rule_violated)
        motion = self.executor.last_steps
        rows = None
        if motion is not None and len(motion):
            rows = {"first": self.trace.steps_written, "count": len(motion), "action_space": motion.action_space}
            self.trace.steps(self.step, call.name, motion)  # steps.jsonl, and the motion into the video
        files = self.trace.images(self.step, result.images) if result.images else []
        if ran:
            self.trace.messages(self.step, self.executor.messages)
        if result.images:
            self.images = {**self.images, **result.images} if call.name != "Perceive" else dict(result.images)
            self.trace.video_frame(self.images)
        if call.name == "VLARollout" and self.executor.rollout_frames and motion is None:
            self.trace.rollout_frames(self.executor.rollout_frames)
        self.trace.memory(self.memory.to_json())
        self.calls.append(
            {"name": call.name, "args": call.args, "ok": result.ok, "failure": result.failure or result.rule_violated}
        )
        # the loop's own cost: validation, rules, memory, trace files (the backend's time excluded)
        overhead_ms = (time.monotonic() - t0 - result.elapsed_s) * 1e3
        self._emit(
            "tool_result",
            step=self.step,
            call=call.to_json(),
            result=result.to_json(),
            images=files,
            motion_rows=rows,  # this call's rows in steps.jsonl (index first .. first + count - 1), or None
            elapsed_s=result.elapsed_s,
            overhead_ms=round(overhead_ms, 3),
        )
        self.last_call, self.last_result = call, result
        if call.name == "Done" and result.ok:
            raise _Stop("done", "the reasoner called Done after Perceive")
        if self.memory.consecutive_failures >= self.config.max_consecutive_failures:
            raise _Stop("aborted_consecutive_fails", f"{self.memory.consecutive_failures} failed calls in a row")
        if self.step >= self.config.max_steps:
            raise _Stop("max_steps", f"used all {self.config.max_steps} tool calls without Done")
        return result

    def _check_cancel(self) -> None:
        if self.cancelled.is_set():
            raise _Stop("cancelled", "the episode was cancelled; the arm was stopped")

    def _emit(self, kind: str, **fields: Any) -> None:
        record = self.trace.event(kind, episode_id=self.id, **fields)
        if self.listener is not None:
            try:
                self.listener(record)
            except Exception:  # noqa: BLE001 - a broken listener must not end the episode
                pass


# -- conditions -------------------------------------------------------------------------------------


def run_agentic(episode: Episode) -> None:
    while True:
        episode.act(episode.decide())


def run_direct(episode: Episode) -> None:
    episode.act(ToolCall("VLARollout", {"subgoal": episode.instruction}), enforce_rules=False)
    episode.act(ToolCall("Perceive"), enforce_rules=False)
    episode.act(ToolCall("Done"), enforce_rules=False)


def run_open_loop(episode: Episode) -> None:
    episode.act(ToolCall("Perceive"))
    memory = episode.memory
    before = (memory.holding, list(memory.placed))
    plan: list[ToolCall] = []
    while len(plan) < episode.config.max_steps:
        call = episode.decide(open_loop=True)
        if call.name == "Done":
            break
        if call.name in OPEN_LOOP_ACTIONS:
            plan.append(call)
        queued = ToolResult(ok=True, message="queued; open loop: the outcome will not be observed")
        episode.last_call, episode.last_result = call, queued
        _note_planned(episode, call)
    memory.holding, memory.placed = before
    episode._emit("open_loop_plan", plan=[c.to_json() for c in plan])
    for call in plan:
        episode.act(call, enforce_rules=False)
    episode.act(ToolCall("Perceive"), enforce_rules=False)
    episode.act(ToolCall("Done"), enforce_rules=False)


def _note_planned(episode: Episode, call: ToolCall) -> None:
    """What the planner assumes happened: a planned Pick holds its object, a DropAbove places it."""
    memory = episode.memory
    if call.name == "Pick":
        memory.holding = call.args.get("label")
    elif call.name in ("DropAbove", "Release"):
        if call.name == "DropAbove" and memory.holding:
            memory.placed.append({"object": memory.holding, "target": call.args.get("target_label"), "step": None})
        memory.holding = None


CONDITIONS: dict[str, Callable[[Episode], None]] = {
    "agentic": run_agentic,
    "direct": run_direct,
    "open_loop": run_open_loop,
}
