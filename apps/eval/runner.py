"""Run the episodes of an evaluation: tasks x conditions x trials, resumable, on N stacks.

Each episode goes through :func:`apps.run.run_episode` (reset the simulator to the task
file with seed = trial index, run the orchestrator's loop, which sees none of the task file, then
evaluate the success predicate on ground truth). Afterwards the harness alone reads the
simulator's event log (``sim_state``: grasps, perturbations fired); nothing of it reaches the
orchestrator.

Resumable: each finished episode is appended to ``<out>/runs.jsonl`` (one JSON object per line,
flushed and fsynced) before the next starts; a rerun skips every (task, condition, trial) already
there for the same reasoner and the same task file contents (a changed file is rerun). An episode
cut off by an interrupt is not written, so it runs again.

Workers: ``workers=1`` uses the running stack when one is live in the configured namespace, else
starts an embedded one (as ``pigey run`` does). ``workers=N>1`` starts N full backend stacks, each
in its own ``PIGEY_NAMESPACE``; each worker runs its episodes one after another. Where the stacks
run is ``options.executor`` (:mod:`.executors`): child processes behind one local router, or Ray
actors across a cluster (``--ray``); the records and results files are the same either way.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import logging
import os
import queue
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any, TextIO

from pigey_protocol.messages.robot_bridge import EvaluateRequest
from pigey_protocol.services import robot_bridge
from pigey_protocol.testing import private_namespace

from apps.run import BACKEND_SERVICES, RunSpec, backend_stack, check_reasoner, run_episode
from apps.up import LocalStack
from pigey.errors import ConfigError
from pigey.runtime.config import RuntimeConfig
from pigey.runtime.connections import ServiceConnections
from pigey.settings import AppSettings
from pigey.task.predicates import And, Unmoved, parse
from services.orchestrator.rerun_recorder import require_rerun, rerun_enabled

from .executors import Executor, LocalExecutor, Recipe, Worker
from .report import summarise, write_results
from .scoring import SYSTEM, classify_failure, is_success, read_tool_results
from .suite import EvalTask, select_tasks

log = logging.getLogger("apps.eval")

CONDITIONS = ("agentic", "direct", "open_loop")


@dataclasses.dataclass
class EvalOptions:
    """What ``pigey eval`` runs. ``max_episodes``: stop after this many new episodes (a rerun
    continues); None: run everything."""

    tasks: str | None = None  # comma list of ids, id prefixes or categories; None: the whole suite
    task_files: Sequence[str | Path] = ()
    conditions: Sequence[str] = CONDITIONS
    trials: int = 1
    out: Path = Path("runs/eval")
    reasoner: str = "offline"
    workers: int = 1
    max_steps: int = 40
    max_episodes: int | None = None
    progress: bool = True
    rerun: bool | None = None  # an episode.rrd per episode; None: PIGEY_RERUN
    # per-step rows and motion frames in each trace (pigey export lerobot): off by default here, since
    # rendering both cameras at 15 Hz during every motion makes an episode ~2-3x slower on a CPU
    record_steps: bool = False
    executor: Executor = LocalExecutor()  # where the workers run (executors.EXECUTORS)

    def validate(self) -> None:
        unknown = [c for c in self.conditions if c not in CONDITIONS]
        if unknown or not self.conditions:
            raise ConfigError(f"--conditions: unknown {unknown or 'empty list'}; use a comma list of {CONDITIONS}")
        if self.trials < 1:
            raise ConfigError(f"--trials must be at least 1, got {self.trials}")
        if self.workers < 1:
            raise ConfigError(f"--workers must be at least 1, got {self.workers}")
        if self.max_steps < 1:
            raise ConfigError(f"--max-steps must be at least 1, got {self.max_steps}")
        if self.max_episodes is not None and self.max_episodes < 0:
            raise ConfigError(f"--max-episodes must be 0 or more, got {self.max_episodes}")
        check_reasoner(self.reasoner)  # names and API keys: before any stack starts (run_eval selects tasks next)
        if rerun_enabled(self.rerun):
            require_rerun()
        self.executor.check()  # e.g. --ray without Ray installed


@dataclasses.dataclass(frozen=True)
class Job:
    task: EvalTask
    condition: str
    trial: int


class RunLog:
    """``runs.jsonl``: one record per finished episode, appended as it finishes."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.records: list[dict[str, Any]] = []
        self._lock = threading.Lock()
        if path.exists():
            data = path.read_bytes()
            if data and not data.endswith(b"\n"):  # a line cut short: the next record starts on a new line
                with open(path, "ab") as f:
                    f.write(b"\n")
            for line in data.decode("utf-8", errors="replace").splitlines():
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    continue  # a line cut short when the last run was killed
                if isinstance(record, dict) and {"task", "condition", "trial"} <= record.keys():
                    self.records.append(record)

    @staticmethod
    def key(task: EvalTask, condition: str, trial: int, reasoner: str) -> tuple:
        return (task.id, task.sha, condition, trial, reasoner)

    def finished(self) -> set[tuple]:
        return {(r["task"], r.get("task_sha"), r["condition"], r["trial"], r.get("reasoner")) for r in self.records}

    def append(self, record: dict[str, Any]) -> None:
        with self._lock:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(json.dumps(record, ensure_ascii=False) + "\n")
                f.flush()
                os.fsync(f.fileno())
            self.records.append(record)

    def selected(self, tasks: Sequence[EvalTask], conditions: Sequence[str], trials: int, reasoner: str) -> list:
        """The newest record of each (task, condition, trial) this evaluation asks for."""
        wanted = {(t.id, t.sha) for t in tasks}
        latest: dict[tuple, dict[str, Any]] = {}
        for r in self.records:
            if (
                (r["task"], r.get("task_sha")) in wanted
                and r["condition"] in conditions
                and r["trial"] < trials
                and r.get("reasoner") == reasoner
            ):
                latest[(r["task"], r["condition"], r["trial"])] = r
        return list(latest.values())


class Progress:
    """A progress bar on stderr (one line per episode when stderr is not a terminal)."""

    def __init__(self, total: int, skipped: int, stream: TextIO | None = None, enabled: bool = True) -> None:
        self.total, self.done, self.successes = total, 0, 0
        self.skipped = skipped
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = self.stream.isatty()
        self.started = time.monotonic()
        self._lock = threading.Lock()
        if enabled and skipped:
            self.stream.write(f"pigey eval: {skipped} episode(s) already in runs.jsonl, {total} to run\n")
            self.stream.flush()

    def update(self, record: dict[str, Any]) -> None:
        with self._lock:
            self.done += 1
            self.successes += bool(record["success"])
            if not self.enabled:
                return
            elapsed = time.monotonic() - self.started
            eta = elapsed / self.done * (self.total - self.done)
            width = 24
            filled = round(width * self.done / max(1, self.total))
            bar = "#" * filled + "-" * (width - filled)
            mark = "ok" if record["success"] else (record.get("failure_mode") or "fail")
            text = (
                f"[{bar}] {self.done}/{self.total} {record['task']} {record['condition']} t{record['trial']}: "
                f"{mark} ({record['final_status']}, {record['episode_s']:.0f} s) "
                f"| {self.successes} ok | {elapsed:.0f} s, eta {eta:.0f} s"
            )
            if self.tty:
                self.stream.write("\r\033[K" + text + ("\n" if self.done == self.total else ""))
            else:
                self.stream.write(text + "\n")
            self.stream.flush()


@dataclasses.dataclass(frozen=True)
class ProbeRecipe(Recipe):
    """A probe-suite worker: the simulated backend stack in its own namespace, episodes by :func:`run_job`."""

    options: EvalOptions

    def stack(self, config: RuntimeConfig, index: int, router: str, *, start_router: bool) -> LocalStack:
        cfg = dataclasses.replace(
            config, namespace=private_namespace(f"eval{index}"), log_level=AppSettings.from_env().run_child_log
        )
        return LocalStack(
            cfg,
            BACKEND_SERVICES,
            router_listen=router,
            start_router=start_router,
            extra_env={"PIGEY_VLA_WS_PORT": "0"},  # no openpi websocket: N stacks would share a port
        )

    def run(self, stack_config: RuntimeConfig, connections: ServiceConnections, job: Any) -> dict[str, Any]:
        return run_job(stack_config, connections.client(robot_bridge.SPEC), job, self.options)

    def check_worker(self) -> None:
        check_reasoner(self.options.reasoner)

    def solo(self, config: RuntimeConfig) -> contextlib.AbstractContextManager[RuntimeConfig]:
        return backend_stack(config)  # the running stack when one is live, else an embedded one


@contextlib.contextmanager
def _quiet(logger: str) -> Iterator[None]:
    """run_episode logs "using the running stack" per episode at info: keep that out of the progress bar."""
    target = logging.getLogger(logger)
    level = target.level
    target.setLevel(max(logging.WARNING, level))
    try:
        yield
    finally:
        target.setLevel(level)


def run_job(stack_config: RuntimeConfig, robot: Any, job: Job, options: EvalOptions) -> dict[str, Any]:
    """One episode, scored and classified: the record ``runs.jsonl`` keeps."""
    task = job.task
    spec = RunSpec(
        instruction=task.instruction,
        task_yaml=task.path.read_text(encoding="utf-8"),
        success_predicate=task.success,
        seed=job.trial,
        reasoner=options.reasoner,
        condition=job.condition,
        max_steps=options.max_steps,
        trace_dir=str(Path(options.out) / "traces" / task.id / job.condition),
        rerun=options.rerun,
        record_steps=options.record_steps,
    )
    started = time.monotonic()
    try:
        result = run_episode(stack_config, spec)
    except Exception as exc:  # noqa: BLE001 - a failed episode is recorded, the evaluation goes on
        log.warning("%s %s trial %d: %s", task.id, job.condition, job.trial, exc)
        result = {"final_status": "error", "success": None, "message": f"{type(exc).__name__}: {exc}"}
    fired: list[str] = []
    grasped: list[str] = []
    if result["final_status"] != "error" or result.get("episode_id"):
        try:
            state = robot.call(robot_bridge.SIM_STATE)
            fired = [e.detail for e in state.events if e.kind == "perturbation"]
            if any(e.kind == "demo_move" for e in state.events):  # a demonstration logs its moves, not a perturbation
                fired.append("demonstrate")
            grasped = [e.objects[0] for e in state.events if e.kind == "grasp" and e.objects]
        except Exception as exc:  # noqa: BLE001 - the score stands without the event log
            log.warning("could not read the simulator's events: %s", exc)
    holds = result.get("success")
    parts = _failed_parts(robot, task.success) if holds is False else []
    success = is_success(result["final_status"], holds)
    tool_results = read_tool_results(result.get("trace_dir"))
    mode = None
    if not success:
        mode = classify_failure(
            condition=job.condition,
            final_status=result["final_status"],
            message=result.get("message") or "",
            tool_results=tool_results,
            grasped=grasped,
            protected=task.protected,
            perturbations_fired=fired,
        )
    return {
        "task": task.id,
        "category": task.category,
        "condition": job.condition,
        "trial": job.trial,
        "seed": job.trial,
        "reasoner": options.reasoner,
        "task_sha": task.sha,
        "task_file": str(task.path),
        "final_status": result["final_status"],
        "predicate_holds": holds,
        "predicate_failed_parts": parts,
        "success": success,
        "failure_mode": mode,
        "message": result.get("message"),
        "steps": result.get("steps", 0),
        "tool_calls": [
            {"name": c["name"], "ok": c["ok"], "failure": c.get("failure")} for c in result.get("tool_calls", [])
        ],
        "perturbations_declared": list(task.perturbations),
        "perturbations_fired": fired,
        "grasped": grasped,
        "episode_s": round(time.monotonic() - started, 2),
        "wall_s": result.get("wall_s"),
        "episode_id": result.get("episode_id"),
        "trace_dir": result.get("trace_dir"),
        "finished_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }


def _failed_parts(robot: Any, success: str) -> list[str]:
    """The top-level conjuncts of a false predicate that are false (harness-side diagnosis: which
    part of the goal was missed, e.g. a non-target object displaced); a false ``unmoved`` over every
    object also names the objects that moved ("unmoved(*, tol=0.03): moved plate")."""
    pred = parse(success)
    failed = []
    for part in pred.items if isinstance(pred, And) else (pred,):
        try:
            if not robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate=str(part))).holds:
                failed.append(str(part) + _moved(robot, part))
        except Exception as exc:  # noqa: BLE001 - a diagnosis only
            log.warning("could not evaluate %s: %s", part, exc)
    return failed


def _moved(robot: Any, part: Any) -> str:
    """For a false ``unmoved(*, ...)``: ": moved A, B", the objects now listed that fail it alone."""
    if not isinstance(part, Unmoved) or part.objects is not None:
        return ""
    excluded = {str(r) for r in part.excluded}
    names = [o.object_id for o in robot.call(robot_bridge.SIM_STATE).objects if o.object_id not in excluded]
    moved = [
        n
        for n in names
        if not robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate=f"unmoved({n}, tol={part.tol:g})")).holds
    ]
    return f": moved {', '.join(moved)}" if moved else ""


class _Budget:
    def __init__(self, limit: int | None) -> None:
        self.left = limit
        self._lock = threading.Lock()

    def take(self) -> bool:
        with self._lock:
            if self.left is None:
                return True
            if self.left <= 0:
                return False
            self.left -= 1
            return True


def _work(
    worker: Worker,
    jobs: queue.Queue[Any],
    runs: RunLog,
    progress: Progress,
    budget: _Budget,
    stop: threading.Event,
    errors: list[BaseException],
) -> None:
    try:
        while not stop.is_set():
            try:
                job = jobs.get_nowait()
            except queue.Empty:
                return
            if not budget.take():
                return
            record = worker.run(job)
            if stop.is_set() and record.get("failure_mode") == SYSTEM:
                return  # cut off by the interrupt: not recorded, so a rerun runs it again
            runs.append(record)
            progress.update(record)
    except BaseException as exc:  # noqa: BLE001 - reported by the main thread
        errors.append(exc)
        stop.set()


def dispatch(
    executor: Executor,
    config: RuntimeConfig,
    recipe: Recipe,
    pending: Sequence[Any],
    runs: RunLog,
    progress: Progress,
    *,
    workers: int,
    max_episodes: int | None = None,
) -> None:
    """Run the ``pending`` jobs on ``workers`` workers of ``executor`` (one driver thread each, one
    job at a time), appending each record to ``runs`` as it comes back; at most ``max_episodes``
    (None: all). Ctrl-C stops handing out jobs (an episode it cut off is not recorded); the first
    error of a worker stops the others and is raised here. Both suites run through this."""
    jobs: queue.Queue[Any] = queue.Queue()
    for job in pending:
        jobs.put(job)
    stop = threading.Event()
    errors: list[BaseException] = []
    budget = _Budget(max_episodes)
    with executor.workers(config, recipe, workers) as live, _quiet("pigey.run"):
        threads = [
            threading.Thread(
                target=_work,
                args=(worker, jobs, runs, progress, budget, stop, errors),
                name=f"eval-{worker.name}",
                daemon=True,
            )
            for worker in live
        ]
        for t in threads:
            t.start()
        try:
            while any(t.is_alive() for t in threads):
                for t in threads:
                    t.join(timeout=0.5)
        except KeyboardInterrupt:
            stop.set()
            sys.stderr.write("\npigey eval: interrupted; finished episodes are kept, rerun to continue\n")
            raise
        finally:
            stop.set()
    if errors:
        raise errors[0]


def run_eval(config: RuntimeConfig, options: EvalOptions) -> dict[str, Any]:
    """Run what is not yet in ``<out>/runs.jsonl``, then write ``results.json`` and ``results.md``.

    Returns the results object with ``complete`` (every selected episode has a record) and
    ``ran`` (episodes run by this call) added."""
    options.validate()
    tasks = select_tasks(options.tasks, options.task_files)
    out = Path(options.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = RunLog(out / "runs.jsonl")
    finished = runs.finished()
    pending = [
        Job(task, cond, trial)
        for task in tasks
        for trial in range(options.trials)
        for cond in options.conditions
        if RunLog.key(task, cond, trial, options.reasoner) not in finished
    ]
    skipped = len(tasks) * len(options.conditions) * options.trials - len(pending)
    total = len(pending) if options.max_episodes is None else min(len(pending), options.max_episodes)
    progress = Progress(total, skipped, enabled=options.progress)
    started = time.monotonic()
    ran_before = len(runs.records)
    if total:
        dispatch(
            options.executor,
            config,
            ProbeRecipe(options),
            pending,
            runs,
            progress,
            workers=min(options.workers, total),
            max_episodes=options.max_episodes,
        )
    selected = runs.selected(tasks, options.conditions, options.trials, options.reasoner)
    results = summarise(
        selected,
        tasks,
        options.conditions,
        options.trials,
        reasoner=options.reasoner,
        wall_s=time.monotonic() - started,
    )
    write_results(out, results, tasks)
    results["complete"] = len(selected) == len(tasks) * len(options.conditions) * options.trials
    results["ran"] = len(runs.records) - ran_before
    return results
