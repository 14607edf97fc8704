"""Episodes behind the HTTP API: a bounded queue, one worker that runs them one at a time, live events.

One robot runs one episode at a time, so :class:`EpisodeManager` queues submitted episodes and runs
them in order on a single worker thread. A submission beyond ``max_queue`` waiting episodes is
refused with :class:`QueueFull` (the HTTP layer answers 429).

Status: ``queued`` → ``running`` → one of :data:`~.loop.FINAL_STATUSES`. A queued episode that
is cancelled never runs and ends ``cancelled``; cancelling a running one calls
:meth:`Episode.cancel` (the arm is stopped) and the loop ends it ``cancelled``.

Events: every trace event of an episode (``episode_start``, ``reasoner_turn``, ``tool_result``,
``open_loop_plan``, ``episode_end``) is kept in the episode's history and fanned out to
subscribers. Each episode's history ends with exactly one ``episode_end``, including episodes that
never ran. :meth:`EpisodeManager.subscribe` returns the history so far and an :class:`asyncio.Queue`
that receives every later event, in order, with no gap and no duplicate (both are taken under one
lock); events are handed to the subscriber's event loop with ``call_soon_threadsafe``.

Durability: every state change (queued, running, ended) is appended to ``<trace_root>/episodes.jsonl``
(:class:`EpisodeIndex`, one JSON line per change, fsynced). A new manager on the same folder reads it
back: ended episodes answer as before (their events from their trace), and episodes the previous
process left ``queued`` or ``running`` are reconciled: marked ``error`` with an ``episode_end`` in
their trace (and a ``result.json``), and ``stop_arm`` is called when one was running. An episode is
refused (:class:`DiskLow`) while the trace folder's disk has less than ``min_free_bytes`` free.
"""

from __future__ import annotations

import asyncio
import collections
import dataclasses
import json
import logging
import os
import shutil
import threading
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .backends import Backends
from .errors import OrchestratorError
from .loop import Episode, EpisodeConfig
from .reasoners.base import Reasoner, build_reasoner

log = logging.getLogger("pigey.orchestrator.episodes")

QUEUED, RUNNING = "queued", "running"


class QueueFull(OrchestratorError):
    """Too many episodes are waiting; try again when the queue has room."""


class UnknownEpisode(OrchestratorError):
    """No episode has this id (in this orchestrator process)."""


class EpisodeEnded(OrchestratorError):
    """The episode already has a final status."""


class ShuttingDown(OrchestratorError):
    """The orchestrator is stopping and accepts no new episodes."""


class ReasonerUnavailable(OrchestratorError):
    """The requested reasoner could not be built (unknown name, missing API key, ...)."""


class DiskLow(OrchestratorError):
    """The trace folder's disk is (nearly) full, or the episode index cannot be written; free space first."""


INDEX_FILE = "episodes.jsonl"
DEFAULT_MIN_FREE_BYTES = 200 * 1024 * 1024


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


class EpisodeIndex:
    """``<root>/episodes.jsonl``: one line per episode state change, the last line of an id wins.

    Each append is written, flushed and fsynced before it returns (the file is opened per append, so
    no handle stays open); a torn last line (a crash mid-write) is skipped on reading."""

    def __init__(self, root: Path) -> None:
        self.path = Path(root) / INDEX_FILE
        self._lock = threading.Lock()

    def load(self) -> dict[str, dict[str, Any]]:
        entries: dict[str, dict[str, Any]] = {}
        try:
            text = self.path.read_text(encoding="utf-8", errors="replace")
        except FileNotFoundError:
            return entries
        for line in text.splitlines():
            try:
                entry = json.loads(line)
            except ValueError:
                continue  # a torn line
            if isinstance(entry, dict) and isinstance(entry.get("id"), str):
                entries.pop(entry["id"], None)  # re-inserted: the order is that of the last change
                entries[entry["id"]] = entry
        return dict(sorted(entries.items(), key=lambda kv: kv[1].get("created_at") or 0))

    def append(self, entry: dict[str, Any]) -> None:
        """Raises OSError when the line cannot be made durable."""
        line = json.dumps(entry, default=str, separators=(",", ":")) + "\n"
        with self._lock:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            new = not self.path.exists()
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())
            if new:
                _fsync_dir(self.path.parent)

    def rewrite(self, entries: list[dict[str, Any]]) -> None:
        """Replace the file by ``entries`` (one line each), atomically."""
        tmp = self.path.with_name(f".{INDEX_FILE}.tmp")
        with self._lock:
            with open(tmp, "w", encoding="utf-8") as f:
                for entry in entries:
                    f.write(json.dumps(entry, default=str, separators=(",", ":")) + "\n")
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, self.path)
            _fsync_dir(self.path.parent)


@dataclasses.dataclass(frozen=True)
class EpisodeRequest:
    instruction: str
    reasoner: str = "offline"
    condition: str = "agentic"
    max_steps: int = 40
    max_consecutive_failures: int = 5
    rollout_steps: int = 300
    scene: str | None = None  # reset the simulated world to this scene first (``prepare`` does it)
    seed: int = 0
    reasoner_options: dict[str, Any] = dataclasses.field(default_factory=dict)  # e.g. calls=[...] for scripted

    def episode_config(self) -> EpisodeConfig:
        """The loop's configuration: every :class:`EpisodeConfig` field, taken from this request."""
        return EpisodeConfig(**{f.name: getattr(self, f.name) for f in dataclasses.fields(EpisodeConfig)})


def new_episode_id() -> str:
    return time.strftime("%Y%m%d-%H%M%S-") + uuid.uuid4().hex[:8]


class EpisodeRecord:
    """What the manager knows of one episode. Read it through :meth:`snapshot` (thread-safe)."""

    def __init__(self, episode_id: str, request: EpisodeRequest, reasoner: Reasoner | None) -> None:
        self.id = episode_id
        self.request = request
        self.reasoner = reasoner
        self.status = QUEUED
        self.message = ""
        self.created_at = time.time()
        self.started_at: float | None = None
        self.finished_at: float | None = None
        self.wall_s: float | None = None
        self.steps = 0
        self.tool_calls: list[dict[str, Any]] = []
        self.trace_dir: str | None = None
        self.cancel_requested = False
        self.stop: str | None = None  # the latest stop's outcome: stopped | stop_unconfirmed
        self.events: list[dict[str, Any]] = []
        self.episode: Episode | None = None
        self._subscribers: list[tuple[asyncio.AbstractEventLoop, asyncio.Queue]] = []
        self._lock = threading.Lock()
        self.on_end: Callable[[EpisodeRecord], None] | None = None  # called once, after episode_end
        self._restored_events: int | None = None  # restored from the index: events not loaded yet

    @classmethod
    def restore(cls, entry: dict[str, Any]) -> EpisodeRecord:
        """An ended episode as the index recorded it (its events are read from its trace on demand)."""
        request = EpisodeRequest(
            instruction=str(entry.get("instruction", "")),
            reasoner=str(entry.get("reasoner", "")),
            condition=str(entry.get("condition", "agentic")),
            max_steps=int(entry.get("max_steps") or 0),
        )
        record = cls(entry["id"], request, None)
        record.status = str(entry.get("status") or "error")
        record.message = str(entry.get("message") or "")
        for name in ("created_at", "started_at", "finished_at", "wall_s"):
            setattr(record, name, entry.get(name, getattr(record, name)))
        record.steps = int(entry.get("steps") or 0)
        record.tool_calls = list(entry.get("tool_calls") or [])
        record.trace_dir = entry.get("trace_dir")
        record.cancel_requested = bool(entry.get("cancel_requested"))
        record._restored_events = int(entry.get("events") or 0)
        return record

    def _load_restored_events(self) -> None:
        """(under the lock) the trace's events of a restored episode, ending with one episode_end."""
        if self._restored_events is None:
            return
        self._restored_events = None
        events: list[dict[str, Any]] = []
        if self.trace_dir:
            try:
                with open(Path(self.trace_dir) / "events.jsonl", encoding="utf-8", errors="replace") as f:
                    for line in f:
                        try:
                            event = json.loads(line)
                        except ValueError:
                            continue
                        if isinstance(event, dict):
                            events.append(event)
            except OSError:
                pass
        if not events or events[-1].get("kind") != "episode_end":
            events.append(self._end_event(self.status, self.message))
        self.events = events

    def _end_event(self, status: str, message: str) -> dict[str, Any]:
        return {
            "t": round(time.time(), 3),
            "kind": "episode_end",
            "episode_id": self.id,
            "instruction": self.request.instruction,
            "condition": self.request.condition,
            "reasoner": self.request.reasoner,
            "final_status": status,
            "message": message,
            "steps": self.steps,
            "wall_s": 0.0 if self.started_at is None else round(time.time() - self.started_at, 3),
            "trace_dir": self.trace_dir,
        }

    @property
    def finished(self) -> bool:
        return self.status not in (QUEUED, RUNNING)

    def snapshot(self) -> dict[str, Any]:
        with self._lock:
            return {
                "id": self.id,
                "instruction": self.request.instruction,
                "reasoner": self.request.reasoner,
                "condition": self.request.condition,
                "max_steps": self.request.max_steps,
                "status": self.status,
                "final_status": self.status if self.finished else None,
                "message": self.message,
                "steps": self.steps,
                "tool_calls": [dict(c) for c in self.tool_calls],
                "created_at": self.created_at,
                "started_at": self.started_at,
                "finished_at": self.finished_at,
                "wall_s": self.wall_s,
                "cancel_requested": self.cancel_requested,
                "stop": self.stop,
                "trace_dir": self.trace_dir,
                "events": len(self.events) if self._restored_events is None else self._restored_events,
            }

    def index_entry(self) -> dict[str, Any]:
        """What the index keeps: the snapshot (tool calls included)."""
        return self.snapshot()

    # -- events ---------------------------------------------------------------------------------------

    def publish(self, event: dict[str, Any]) -> None:
        """Record one event and hand it to every subscriber (any thread)."""
        with self._lock:
            self._load_restored_events()
            if self.events and self.events[-1].get("kind") == "episode_end":
                return  # the history is closed; nothing follows episode_end
            self._apply(event)
            self.events.append(event)
            alive = []
            for loop, q in self._subscribers:
                try:
                    loop.call_soon_threadsafe(q.put_nowait, event)
                except RuntimeError:  # the subscriber's event loop is closed
                    continue
                alive.append((loop, q))
            self._subscribers = alive
            ended = event.get("kind") == "episode_end"
        if ended and self.on_end is not None:
            self.on_end(self)

    def _apply(self, event: dict[str, Any]) -> None:
        kind = event.get("kind")
        if kind == "tool_result":
            call, result = event.get("call") or {}, event.get("result") or {}
            self.steps = int(event.get("step", self.steps + 1))
            self.tool_calls.append(
                {
                    "name": call.get("name"),
                    "args": call.get("args", {}),
                    "ok": bool(result.get("ok")),
                    "failure": result.get("failure") or result.get("rule_violated"),
                }
            )
        elif kind == "stop":
            self.stop = event.get("status")
        elif kind == "episode_end":
            self.status = event.get("final_status", "error")
            self.message = event.get("message", "")
            self.steps = int(event.get("steps", self.steps))
            self.wall_s = event.get("wall_s")
            self.finished_at = time.time()

    def subscribe(self, loop: asyncio.AbstractEventLoop) -> Subscription:
        q: asyncio.Queue = asyncio.Queue()
        with self._lock:
            self._load_restored_events()
            history = list(self.events)
            if not (history and history[-1].get("kind") == "episode_end"):
                self._subscribers.append((loop, q))
        return Subscription(self, history, q)

    def _unsubscribe(self, q: asyncio.Queue) -> None:
        with self._lock:
            self._subscribers = [(lp, sq) for lp, sq in self._subscribers if sq is not q]

    def end_without_running(self, status: str, message: str) -> None:
        """Close an episode that never ran (cancelled while queued, refused at shutdown, ...)."""
        self.publish(self._end_event(status, message))


@dataclasses.dataclass
class Subscription:
    """The history at subscription time, then every later event on ``queue`` (until ``episode_end``)."""

    record: EpisodeRecord
    history: list[dict[str, Any]]
    queue: asyncio.Queue

    def close(self) -> None:
        self.record._unsubscribe(self.queue)


BackendsFactory = Callable[[], Backends]
ReasonerFactory = Callable[..., Reasoner]
Prepare = Callable[[EpisodeRequest], None]


class EpisodeManager:
    """Queue and run episodes one at a time; see the module docstring.

    ``backends_factory()`` is called once per episode (it may return the same object each time);
    ``reasoner_factory(name, **options)`` builds a reasoner at submission, so a reasoner that cannot
    be built is refused before the episode is queued. ``prepare(request)``, when given, runs on the
    worker just before the episode (e.g. resets the simulated scene); if it raises, the episode ends
    ``error`` with its message. ``max_history`` bounds the finished episodes kept in memory and in the
    index (their traces stay on disk). ``stop_arm()`` is called (on a thread) when the index shows an
    episode the previous process left running; ``min_free_bytes``: episodes are refused below it.
    """

    def __init__(
        self,
        backends_factory: BackendsFactory,
        trace_root: str | Path,
        *,
        reasoner_factory: ReasonerFactory = build_reasoner,
        prepare: Prepare | None = None,
        max_queue: int = 16,
        max_history: int = 500,
        stop_arm: Callable[[], None] | None = None,
        min_free_bytes: int = DEFAULT_MIN_FREE_BYTES,
    ) -> None:
        if max_queue < 1:
            raise ValueError("max_queue must be at least 1")
        self.backends_factory = backends_factory
        self.trace_root = Path(trace_root)
        self.reasoner_factory = reasoner_factory
        self.prepare = prepare
        self.max_queue = max_queue
        self.max_history = max_history
        self.min_free_bytes = min_free_bytes
        self.index = EpisodeIndex(self.trace_root)
        self._records: dict[str, EpisodeRecord] = {}  # insertion order = submission order
        self._queue: collections.deque[EpisodeRecord] = collections.deque()
        self._running: EpisodeRecord | None = None
        self._cond = threading.Condition()
        self._stopping = False
        self.reconciled = self._reconcile(stop_arm)
        self._worker = threading.Thread(target=self._work, name="episode-worker", daemon=True)
        self._worker.start()

    # -- durability -------------------------------------------------------------------------------

    def _reconcile(self, stop_arm: Callable[[], None] | None) -> list[str]:
        """Restore the index's episodes; end the ones a previous process left unfinished. Returns their ids."""
        self.trace_root.mkdir(parents=True, exist_ok=True)
        entries = list(self.index.load().values())[-self.max_history :]
        orphans, was_running = [], False
        for entry in entries:
            if entry.get("status") in (QUEUED, RUNNING):
                was_running = was_running or entry["status"] == RUNNING
                entry.update(
                    status="error",
                    message=f"the orchestrator stopped while this episode was {entry['status']}; it did not finish",
                    finished_at=time.time(),
                )
                orphans.append(entry["id"])
            record = EpisodeRecord.restore(entry)
            if record.id in orphans:
                _close_orphan_trace(record)
            self._records[record.id] = record
        try:
            self.index.rewrite([r.index_entry() for r in self._records.values()])
        except OSError as exc:
            log.error("could not rewrite the episode index %s: %s", self.index.path, exc)
        if orphans:
            log.warning("%d episode(s) left unfinished by a previous run marked error: %s", len(orphans), orphans)
        if was_running and stop_arm is not None:
            threading.Thread(target=_stop_quietly, args=(stop_arm,), name="orphan-stop", daemon=True).start()
        return orphans

    def _record_change(self, record: EpisodeRecord) -> None:
        try:
            self.index.append(record.index_entry())
        except OSError as exc:
            log.error("episode %s: could not update the index %s: %s", record.id, self.index.path, exc)

    def _check_disk(self) -> None:
        try:
            free = shutil.disk_usage(self.trace_root).free
        except OSError as exc:
            raise DiskLow(f"cannot read the free space of {self.trace_root}: {exc}") from None
        if free < self.min_free_bytes:
            raise DiskLow(
                f"only {free / 2**20:.0f} MiB free where traces go ({self.trace_root}); an episode needs "
                f"{self.min_free_bytes / 2**20:.0f} MiB (PIGEY_MIN_FREE_DISK_MB): free space first"
            )

    # -- submit / query ---------------------------------------------------------------------------

    def submit(self, request: EpisodeRequest) -> EpisodeRecord:
        """Queue an episode; raises QueueFull, ShuttingDown, DiskLow or ReasonerUnavailable."""
        with self._cond:
            self._check_room()
        self._check_disk()
        try:
            reasoner = self.reasoner_factory(request.reasoner, **request.reasoner_options)
        except Exception as exc:  # noqa: BLE001 - any factory failure is the caller's to read
            raise ReasonerUnavailable(f"reasoner {request.reasoner!r} is not available: {exc}") from exc
        record = EpisodeRecord(new_episode_id(), request, reasoner)
        record.on_end = self._record_change
        with self._cond:
            self._check_room()  # again: the reasoner was built outside the lock
            try:
                self.index.append(record.index_entry())
            except OSError as exc:
                reasoner.close()
                raise DiskLow(f"the episode index {self.index.path} cannot be written: {exc}") from None
            self._records[record.id] = record
            self._queue.append(record)
            self._forget_old()
            self._cond.notify_all()
        log.info("queued episode %s (%s, %s)", record.id, request.reasoner, request.condition)
        return record

    def _check_room(self) -> None:
        if self._stopping:
            raise ShuttingDown("the orchestrator is shutting down; no new episodes")
        if len(self._queue) >= self.max_queue:
            raise QueueFull(
                f"{len(self._queue)} episodes are already waiting (the limit is {self.max_queue}); "
                "try again when one has finished"
            )

    def _forget_old(self) -> None:
        finished = [r for r in self._records.values() if r.finished]
        for record in finished[: max(0, len(finished) - self.max_history)]:
            del self._records[record.id]

    def get(self, episode_id: str) -> EpisodeRecord:
        with self._cond:
            record = self._records.get(episode_id)
        if record is None:
            raise UnknownEpisode(f"no episode with id {episode_id!r}; GET /v1/episodes lists the known ones")
        return record

    def list(self) -> list[EpisodeRecord]:
        """Every known episode, newest first."""
        with self._cond:
            return list(reversed(self._records.values()))

    def queue_position(self, episode_id: str) -> int | None:
        """0 for the next episode to run; None when not waiting."""
        with self._cond:
            for i, record in enumerate(self._queue):
                if record.id == episode_id:
                    return i
        return None

    @property
    def running(self) -> EpisodeRecord | None:
        return self._running

    @property
    def queued(self) -> int:
        return len(self._queue)

    def subscribe(self, episode_id: str, loop: asyncio.AbstractEventLoop) -> Subscription:
        return self.get(episode_id).subscribe(loop)

    # -- cancel / shutdown ------------------------------------------------------------------------

    def cancel(self, episode_id: str) -> EpisodeRecord:
        """Cancel a queued (never runs) or running (arm stopped) episode; EpisodeEnded if it has ended."""
        record = self.get(episode_id)
        with self._cond:
            if record.finished:
                raise EpisodeEnded(f"episode {episode_id} already ended {record.status}")
            record.cancel_requested = True
            waiting = record in self._queue
            if waiting:
                self._queue.remove(record)
            episode = record.episode
        if waiting:
            record.end_without_running("cancelled", "cancelled while queued; it never ran")
            log.info("cancelled queued episode %s", episode_id)
        elif episode is not None:
            log.info("cancelling running episode %s (stopping the arm)", episode_id)
            episode.cancel()
        # else: the worker is constructing it and cancels it before it runs (cancel_requested)
        return record

    def cancel_running(self) -> None:
        """Stop the running episode, if any (the arm stops); queued ones stay queued."""
        record = self._running
        if record is not None and not record.finished:
            try:
                self.cancel(record.id)
            except EpisodeEnded:
                pass

    def shutdown(self, timeout_s: float = 10.0) -> None:
        """Refuse new episodes, cancel the queued ones and the running one, wait for the worker."""
        with self._cond:
            self._stopping = True
            waiting = list(self._queue)
            self._queue.clear()
            self._cond.notify_all()
        for record in waiting:
            record.cancel_requested = True
            record.end_without_running("cancelled", "the orchestrator shut down before this episode ran")
        self.cancel_running()
        self._worker.join(timeout_s)
        if self._worker.is_alive():
            log.warning("the running episode did not end within %.0f s of shutdown", timeout_s)

    # -- worker -----------------------------------------------------------------------------------

    def _work(self) -> None:
        while True:
            with self._cond:
                while not self._queue and not self._stopping:
                    self._cond.wait()
                if self._stopping:
                    return
                record = self._queue.popleft()
                self._running = record
                record.status = RUNNING
                record.started_at = time.time()
            try:
                self._run(record)
            finally:
                with self._cond:
                    self._running = None

    def _run(self, record: EpisodeRecord) -> None:
        request = record.request
        try:
            self._check_disk()
        except DiskLow as exc:
            record.end_without_running("error", str(exc))
            return
        if self.prepare is not None and not record.cancel_requested:
            try:
                self.prepare(request)
            except Exception as exc:  # noqa: BLE001 - the episode ends typed; the worker goes on
                log.warning("episode %s: preparing failed: %s", record.id, exc)
                record.end_without_running("error", f"could not prepare the episode: {exc}")
                return
        try:
            backends = self.backends_factory()
            episode = Episode(
                request.instruction,
                record.reasoner,
                backends,
                str(self.trace_root),
                request.episode_config(),
                episode_id=record.id,
                listener=record.publish,
            )
        except Exception as exc:  # noqa: BLE001 - the episode ends typed; the worker goes on
            log.exception("episode %s could not start", record.id)
            record.end_without_running("error", f"the episode could not start: {type(exc).__name__}: {exc}")
            return
        with self._cond:
            record.episode = episode
            record.trace_dir = str(episode.trace.dir)
            cancel_now = record.cancel_requested
        self._record_change(record)  # running, with its trace folder
        if cancel_now:
            episode.cancel()
        try:
            result = episode.run()
            log.info("episode %s ended %s after %d steps", record.id, result.final_status, result.steps)
        except Exception as exc:  # noqa: BLE001 - e.g. the trace could not be written
            log.exception("episode %s failed", record.id)
            record.end_without_running("error", f"{type(exc).__name__}: {exc}")
            return
        record.end_without_running(result.final_status, result.message)  # no-op when the loop already ended it


def _stop_quietly(stop_arm: Callable[[], None]) -> None:
    try:
        stop_arm()
        log.info("told the arm to stop (an episode of the previous run was still running)")
    except Exception as exc:  # noqa: BLE001 - logged; nothing else can be done at start-up
        log.error("could not tell the arm to stop after an unfinished episode: %s", exc)


def _close_orphan_trace(record: EpisodeRecord) -> None:
    """Append the missing ``episode_end`` to an orphan's events.jsonl and write its result.json (best effort)."""
    if not record.trace_dir:
        return
    folder = Path(record.trace_dir)
    events = folder / "events.jsonl"
    try:
        last = events.read_text(encoding="utf-8", errors="replace").rstrip("\n").rsplit("\n", 1)[-1]
    except OSError:
        return  # no trace was started
    try:
        if '"kind": "episode_end"' not in last and '"kind":"episode_end"' not in last:
            with open(events, "a", encoding="utf-8") as f:
                f.write(json.dumps(record._end_event(record.status, record.message), default=str) + "\n")
                f.flush()
                os.fsync(f.fileno())
        result = folder / "result.json"
        if not result.exists():
            snap = record.snapshot()
            result.write_text(
                json.dumps(
                    {
                        "episode_id": record.id,
                        "instruction": snap["instruction"],
                        "condition": snap["condition"],
                        "reasoner": snap["reasoner"],
                        "final_status": record.status,
                        "message": record.message,
                        "steps": record.steps,
                        "tool_calls": snap["tool_calls"],
                        "trace_dir": record.trace_dir,
                    },
                    indent=2,
                    default=str,
                ),
                encoding="utf-8",
            )
    except OSError as exc:
        log.error("could not close the trace of unfinished episode %s: %s", record.id, exc)
