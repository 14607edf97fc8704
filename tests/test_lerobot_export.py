"""``pigey export lerobot``: a real simulated episode (MuJoCo robot bridge, perception, TAMP and the
scripted VLA over zenoh; a VLA rollout and TAMP pick-and-place) is exported and read back with
lerobot's own ``LeRobotDataset``: one frame per recorded step, its actions, the instruction as the
task and the harness's success in the episode metadata. The CLI's errors are one line, exit 2."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pigey_protocol.messages.common import StepLog
from pigey_protocol.messages.robot_bridge import EvaluateRequest, ResetRequest
from pigey_protocol.services import robot_bridge
from pigey_protocol.testing import free_port, private_namespace

from apps.export import DEFAULT_REPO_ID, export_lerobot, import_lerobot, read_trace
from apps.run import BACKEND_SERVICES, task_files, write_evaluation
from apps.up import LocalStack
from pigey.runtime.config import load_config
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.scripted import ScriptedReasoner
from services.orchestrator.trace import TraceWriter

ROOT = Path(__file__).resolve().parents[1]
INSTRUCTION = "Pick up the cup and put it in the basket."
ROLLOUT_STEPS = 20
CALLS = [
    "Perceive",
    ("VLARollout", {"subgoal": "pick up the cup"}),
    "Perceive",
    ("Pick", {"label": "cup"}),
    "Perceive",
    ("DropAbove", {"target_label": "basket"}),
    "Perceive",
    "Done",
]


@pytest.fixture(scope="module")
def trace(tmp_path_factory) -> Path:
    """The trace folder of one episode on task PP3, with the harness's evaluation.json beside it."""
    root = tmp_path_factory.mktemp("traces")
    config = dataclasses.replace(load_config(None), namespace=private_namespace("lerobot"), log_level="warning")
    # a lease that survives a loaded machine's scheduling stalls: this test is about recording, not leases
    slack = {"PIGEY_ROBOT_LEASE_TTL_S": "3.0"}
    router = f"tcp/127.0.0.1:{free_port()}"
    with LocalStack(config, BACKEND_SERVICES, router_listen=router, extra_env=slack) as stack:
        stack.wait_live(180.0)
        connections = ServiceConnections(stack.config)
        try:
            robot = connections.client(robot_bridge.SPEC)
            robot.call(robot_bridge.RESET, ResetRequest(scene_yaml=task_files()["PP3"].read_text(), seed=2))
            config = EpisodeConfig(rollout_steps=ROLLOUT_STEPS)
            episode = Episode(
                INSTRUCTION, ScriptedReasoner(CALLS), RemoteBackends.from_connections(connections), root, config
            )
            result = episode.run()
            predicate = "in(cup, basket)"
            success = robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate=predicate)).holds
        finally:
            connections.close()
    assert result.final_status == "done", result.message
    write_evaluation(Path(result.trace_dir), success, predicate)
    return Path(result.trace_dir)


def _rows(trace: Path) -> list[dict]:
    return [json.loads(line) for line in (trace / "steps.jsonl").read_text().splitlines()]


@pytest.mark.timeout(360)  # the stack, the episode, lerobot's import and the export: ~60 s on a loaded machine
def test_an_exported_episode_loads_in_lerobot_with_the_traces_frames_actions_task_and_success(trace, tmp_path):
    rows = _rows(trace)
    tools = [r["tool"] for r in rows]
    assert tools.count("VLARollout") == ROLLOUT_STEPS  # one row per rollout control step
    assert tools.count("Pick") > 15 and tools.count("DropAbove") > 15  # TAMP motions at 15 Hz
    evaluation = json.loads((trace / "evaluation.json").read_text())
    events = [json.loads(line) for line in (trace / "events.jsonl").read_text().splitlines()]
    named = {e["call"]["name"]: e["motion_rows"] for e in events if e["kind"] == "tool_result" and e["motion_rows"]}
    assert named["VLARollout"]["count"] == ROLLOUT_STEPS and named["VLARollout"]["action_space"] == "joint_velocity"
    assert rows[named["Pick"]["first"]]["tool"] == "Pick"

    summary = export_lerobot([trace], tmp_path / "dataset")
    assert summary["episodes"] == 1 and summary["frames"] == len(rows)
    assert summary["cameras"] == ["exterior_1", "wrist"]

    dataset = import_lerobot()(DEFAULT_REPO_ID, root=tmp_path / "dataset")  # lerobot's own loader
    assert len(dataset) == dataset.num_frames == len(rows) and dataset.num_episodes == 1 and dataset.fps == 15
    episode = dataset.meta.episodes[0]
    assert episode["length"] == len(rows)
    assert episode["tasks"] == [INSTRUCTION] and list(dataset.meta.tasks.index) == [INSTRUCTION]
    assert episode["success"] is evaluation["success"] and episode["evaluated"] is True
    assert episode["final_status"] == "done" and episode["pigey_episode_id"] == trace.name
    # the non-image columns only: a whole row decodes both cameras' PNGs (3 x 2 per row took ~60 s at load 8)
    columns = dataset.hf_dataset.select_columns(["action", "observation.state", "action_space"])
    actions = np.stack([np.asarray(a) for a in columns["action"]])
    states = np.stack([np.asarray(s) for s in columns["observation.state"]])
    assert actions.shape == (len(rows), 8)
    assert np.allclose(actions, [r["action"] for r in rows], atol=1e-5)
    assert np.allclose(states, [r["state"] for r in rows], atol=1e-5)
    assert np.allclose(dataset.hf_dataset[len(rows) - 1]["action"].numpy(), rows[-1]["action"], atol=1e-5)  # a row
    spaces = list(columns["action_space"])
    assert spaces == [r["action_space"] for r in rows]
    assert set(spaces) == {"joint_velocity", "joint_position"}
    frame = dataset[len(rows) - 1]
    assert frame["task"] == INSTRUCTION
    assert tuple(frame["observation.images.wrist"].shape) == (3, 120, 160)
    first = dataset[0]["observation.images.exterior_1"].numpy()
    assert not np.allclose(first, dataset[len(rows) - 1]["observation.images.exterior_1"].numpy())  # it moved


def _pigey(*args: str, code: str | None = None) -> subprocess.CompletedProcess:
    command = [sys.executable, "-c", code or "from apps.cli import main; raise SystemExit(main())", *args]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)


def test_a_trace_without_steps_is_one_line_and_exit_2(tmp_path):
    (tmp_path / "ep").mkdir()
    (tmp_path / "ep" / "events.jsonl").write_text('{"kind": "episode_start", "instruction": "x"}\n')
    done = _pigey("export", "lerobot", str(tmp_path / "ep"), "--out", str(tmp_path / "out"))
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "has no recorded steps" in done.stderr
    assert not (tmp_path / "out").exists()


def test_without_lerobot_the_export_is_one_line_and_exit_2(trace, tmp_path):
    no_lerobot = "import sys; sys.modules['lerobot'] = None; from apps.cli import main; raise SystemExit(main())"
    done = _pigey("export", "lerobot", str(trace), "--out", str(tmp_path / "out"), code=no_lerobot)
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "needs lerobot==0.4.4" in done.stderr
    assert not (tmp_path / "out").exists()


def test_a_trace_cut_short_by_a_crash_reads_up_to_its_last_whole_row(tmp_path):
    log = StepLog(
        times_s=np.arange(3) / 15,
        state=np.zeros((3, 8)),
        action=np.ones((3, 8)),
        action_space="joint_velocity",
        images={"wrist": np.zeros((3, 4, 4, 3), np.uint8)},
    )
    trace = TraceWriter(tmp_path, "ep")
    trace.event("episode_start", instruction="put the cup in the basket")
    trace.steps(1, "VLARollout", log)
    trace.close()  # no result.json, no evaluation.json: the process died here, mid-line
    with open(tmp_path / "ep" / "steps.jsonl", "a") as f:
        f.write('{"index": 3, "step": 1, "to')
    episode = read_trace(tmp_path / "ep")
    assert len(episode.rows) == 3 and episode.instruction == "put the cup in the basket"
    assert episode.success is None and episode.final_status is None and episode.cameras == {"wrist"}
