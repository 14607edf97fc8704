"""``pigey run``: one episode, on the running stack or on an embedded one started for it.

This is the harness side: it reads the task file (instruction, scene, success predicate), resets
the simulator, runs the episode through the orchestrator's loop (which sees none of the task
file), and then asks the simulator whether the predicate holds. On a real robot there is no
predicate to evaluate and ``success`` is null.
"""

from __future__ import annotations

import contextlib
import dataclasses
import difflib
import json
import logging
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml
from pigey_protocol import ServiceClient
from pigey_protocol.errors import RpcError
from pigey_protocol.messages.robot_bridge import EvaluateRequest, ResetRequest
from pigey_protocol.services import robot_bridge
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import live_services, open_session

from apps.up import LocalStack
from pigey.errors import ConfigError, PigeyError
from pigey.runtime.config import RuntimeConfig
from pigey.runtime.connections import ServiceConnections
from pigey.settings import AppSettings
from pigey.task import BUILTIN_SCENES, TASKS_DIR, SceneError, load_scene, load_task, scene_names
from services.orchestrator.backends import DEFAULT_RECORD, RemoteBackends
from services.orchestrator.errors import OrchestratorError
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.base import build_reasoner
from services.orchestrator.rerun_recorder import require_rerun, rerun_enabled

log = logging.getLogger("pigey.run")

BACKEND_SERVICES = ("robot_bridge", "perception", "tamp", "vla_server")


@dataclasses.dataclass
class RunSpec:
    instruction: str
    scene: str | None = None  # a built-in scene name
    task_yaml: str | None = None  # a task file's text (scene, perturbations, success)
    success_predicate: str | None = None
    seed: int = 0
    reasoner: str = "offline"
    condition: str = "agentic"
    max_steps: int = 40
    trace_dir: str = "traces"
    rerun: bool | None = None  # also write episode.rrd (a Rerun recording); None: PIGEY_RERUN
    record_steps: bool = True  # motions record per-step states, actions and frames (steps.jsonl, the video)


def task_files() -> dict[str, Path]:
    """Task id -> file, for every task file under ``tasks/`` (the built-in scenes have no id)."""
    out = {}
    for path in sorted(TASKS_DIR.rglob("*.yaml")):
        with contextlib.suppress(yaml.YAMLError, OSError):
            data = yaml.safe_load(path.read_text())
            if isinstance(data, dict) and "id" in data:
                out[str(data["id"])] = path
    return out


def find_task(task_id: str) -> Path:
    """The file of suite task ``task_id``, matched case-insensitively (``pp3`` is ``PP3``); raises
    ConfigError with a did-you-mean and the known ids when there is none."""
    files = task_files()
    by_lower = {name.lower(): path for name, path in files.items()}
    path = files.get(task_id) or by_lower.get(task_id.strip().lower())
    if path is not None:
        return path
    close = difflib.get_close_matches(task_id.upper(), list(files), n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise ConfigError(f"unknown task {task_id!r}{hint} (`pigey tasks` lists them: {', '.join(files) or 'none'})")


def check_reasoner(name: str) -> None:
    """Raise ConfigError unless reasoner ``name`` exists and its settings (API key, model) are complete.

    Builds the reasoner and closes it: construction reads settings only (no network), so this costs
    milliseconds and runs before any stack boots."""
    try:
        build_reasoner(name).close()
    except OrchestratorError as exc:
        raise ConfigError(str(exc)) from None


def check_scene(scene: str) -> None:
    """Raise ConfigError unless ``scene`` is a built-in scene name (``pigey scenes``), with a did-you-mean."""
    if scene in BUILTIN_SCENES:
        return
    close = difflib.get_close_matches(scene, scene_names(), n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise ConfigError(f"unknown scene {scene!r}{hint} (built-in: {', '.join(scene_names())}; or give a scene file)")


def check_spec(spec: RunSpec) -> None:
    """Everything about ``spec`` that can be checked without a stack: the reasoner (name, keys), the scene,
    seed and budget, rerun-sdk when a recording is asked for. Raises ConfigError (RerunUnavailable) saying what
    to change; ``pigey run``/``eval`` call it first."""
    if spec.seed < 0:
        raise ConfigError(f"--seed must be 0 or more, got {spec.seed}")
    if spec.max_steps < 1:
        raise ConfigError(f"--max-steps must be at least 1, got {spec.max_steps}")
    if spec.scene is not None:
        check_scene(spec.scene)
    check_reasoner(spec.reasoner)
    if rerun_enabled(spec.rerun):
        require_rerun()  # rerun-sdk installed, before a stack boots


def scene_spec(scene: str, instruction: str, **options: Any) -> RunSpec:
    """A RunSpec for INSTRUCTION in ``scene``: a built-in scene name, or a scene/task file (sent as YAML)."""
    path = Path(scene)
    if scene not in BUILTIN_SCENES and (path.suffix in (".yaml", ".yml") or path.is_file()):
        if not path.is_file():
            raise ConfigError(f"--scene: no such file {scene!r}")
        try:
            load_scene(path)
        except SceneError as exc:
            raise ConfigError(f"invalid scene file: {exc}") from None
        return RunSpec(instruction=instruction, task_yaml=path.read_text(encoding="utf-8"), **options)
    return RunSpec(instruction=instruction, scene=scene, **options)


def read_task_file(path: Path) -> Any:
    """The validated task file (a ``TaskSpec``): raises ConfigError saying what is wrong with it."""
    if not Path(path).is_file():
        raise ConfigError(f"--task-file: no such file {str(path)!r}")
    try:
        task = load_task(path)
    except SceneError as exc:
        raise ConfigError(f"invalid task file: {exc}") from None
    if not task.instruction:
        raise ConfigError(f"task file {path} has no instruction")
    return task


def spec_from_task(path: Path, **overrides: Any) -> RunSpec:
    task = read_task_file(path)
    return RunSpec(
        instruction=task.instruction, task_yaml=path.read_text(), success_predicate=task.success, **overrides
    )


@contextlib.contextmanager
def backend_stack(config: RuntimeConfig) -> Iterator[RuntimeConfig]:
    """The running stack's configuration when all backend services are live, else an embedded one's."""
    live: set[str] = set()
    if "zenoh" in config.transports:
        try:
            session = open_session(config.zenoh, attempts=1)
        except Exception:  # noqa: BLE001 - no router: nothing is running
            session = None
        if session is not None:
            try:
                live = live_services(session, config.namespace, timeout_s=0.5)
            finally:
                session.close()
    if set(BACKEND_SERVICES) <= live:
        log.info("using the running stack in namespace %s", config.namespace)
        yield config
        return
    embedded = dataclasses.replace(
        config, namespace=private_namespace("run"), log_level=AppSettings.from_env().run_child_log
    )
    router = f"tcp/127.0.0.1:{free_port()}"
    log.info("no running stack: starting an embedded one on %s", router)
    no_websocket = {"vla_server": ["--ws-port", "0"]}  # the episode reaches the VLA over zenoh only
    with LocalStack(embedded, BACKEND_SERVICES, router_listen=router, service_args=no_websocket) as stack:
        stack.wait_live(180.0)
        yield stack.config


def run_episode(config: RuntimeConfig, spec: RunSpec) -> dict[str, Any]:
    """Run one episode; returns DESIGN.md section 4's JSON object (plus ``message`` and ``video``).

    Checks ``spec`` (:func:`check_spec`) before it looks for or starts a stack."""
    check_spec(spec)
    with backend_stack(config) as stack_config:
        connections = ServiceConnections(stack_config)
        try:
            robot = connections.client(robot_bridge.SPEC)
            simulated = robot_bridge.SIM_EVALUATE.name in robot.health()[0].methods
            if simulated:
                request = (
                    ResetRequest(scene=spec.scene, seed=spec.seed)
                    if spec.task_yaml is None
                    else ResetRequest(scene_yaml=spec.task_yaml, seed=spec.seed)
                )
                robot.call(robot_bridge.RESET, request)
            episode = Episode(
                spec.instruction,
                build_reasoner(spec.reasoner),
                RemoteBackends.from_connections(connections, record=DEFAULT_RECORD if spec.record_steps else None),
                spec.trace_dir,
                EpisodeConfig(condition=spec.condition, max_steps=spec.max_steps),
                rerun=spec.rerun,
            )
            result = episode.run()
            success = _evaluate(robot, spec.success_predicate) if simulated and spec.success_predicate else None
        finally:
            connections.close()
    out = result.to_json()
    write_evaluation(Path(result.trace_dir), success, spec.success_predicate if simulated else None)
    video = Path(result.trace_dir) / "video.mp4"
    return {
        "episode_id": out["episode_id"],
        "instruction": out["instruction"],
        "condition": out["condition"],
        "reasoner": out["reasoner"],
        "final_status": out["final_status"],
        "success": success,
        "steps": out["steps"],
        "tool_calls": out["tool_calls"],
        "wall_s": out["wall_s"],
        "trace_dir": out["trace_dir"],
        "message": out["message"],
        "video": str(video) if video.exists() else None,
    }


def write_evaluation(trace_dir: Path, success: bool | None, predicate: str | None) -> None:
    """``evaluation.json`` in the trace: the harness's judgement (``success``: the predicate on the
    simulator's ground truth, None when none was evaluated), which the orchestrator never sees;
    ``pigey export lerobot`` puts it in the dataset's episode metadata. A trace folder that is gone
    is left alone."""
    if not trace_dir.is_dir():
        return
    tmp = trace_dir / ".evaluation.json.tmp"
    tmp.write_text(json.dumps({"success": success, "predicate": predicate}, indent=2), encoding="utf-8")
    os.replace(tmp, trace_dir / "evaluation.json")


def _evaluate(robot: ServiceClient, predicate: str) -> bool:
    try:
        return bool(robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate=predicate)).holds)
    except RpcError as exc:
        raise PigeyError(f"could not evaluate the success predicate {predicate!r}: {exc}") from exc


def exit_code(result: dict[str, Any]) -> int:
    """0: done and the predicate (if any) holds; 1: the task failed."""
    return 0 if result["final_status"] == "done" and result["success"] in (True, None) else 1
