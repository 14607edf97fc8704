"""The optional Rerun recording (``episode.rrd``): a real simulated episode recorded with ``--rerun``
and read back with Rerun's own reader (``rerun.chunk.RrdReader``) and checked by ``rerun rrd verify``;
``PIGEY_RERUN`` on fake backends; no file without the setting; a killed process leaves a readable
file; a missing ``rerun-sdk`` is one line and exit 2 before any stack starts."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from collections import defaultdict
from importlib.util import find_spec
from pathlib import Path

import msgspec
import numpy as np
import pytest
import zenoh
from fakes.fake_backends import GRIPPER_AT, FakeBackends

from apps.cli import build_parser, main
from pigey.errors import ConfigError
from services.orchestrator import rerun_recorder
from services.orchestrator.loop import Episode
from services.orchestrator.reasoners.scripted import ScriptedReasoner
from services.orchestrator.service import HttpSettings
from services.orchestrator.trace import TraceSink

needs_rerun = pytest.mark.skipif(
    find_spec("rerun") is None, reason="rerun-sdk (requirements-torch.lock) is installed by scripts/setup.sh --test"
)
PIGEY = [sys.executable, "-m", "pigey"]
ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ["Perceive", ("Pick", {"label": "cup"}), ("DropAbove", {"target_label": "basket"}), "Perceive", "Done"]


def read_rrd(path: Path) -> dict[str, dict[str, list]]:
    """entity path -> archetype (``Boxes2D``, ``Scalars``, ...) -> rows, each ``{"step": int, field: value}``."""
    from rerun.chunk import RrdReader

    out: dict[str, dict[str, list]] = defaultdict(lambda: defaultdict(list))
    for chunk in RrdReader(path).stream():
        if chunk.is_static:
            continue
        batch = chunk.to_record_batch()
        fields = [n for n in batch.schema.names if ":" in n]
        archetype = fields[0].split(":")[0]
        steps = batch.column("step").to_pylist()
        values = {n.split(":")[1]: batch.column(n).to_pylist() for n in fields}
        for i, step in enumerate(steps):
            out[chunk.entity_path][archetype].append({"step": step, **{k: v[i] for k, v in values.items()}})
    return out


def env_without_rerun() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k != "PIGEY_RERUN"}


@needs_rerun
def test_pigey_run_rerun_records_images_boxes_joints_plans_and_sentences_on_one_timeline(tmp_path):
    proc = subprocess.run(
        [*PIGEY, "run", "--task", "PP3", "--rerun", "--json", "--trace-dir", str(tmp_path / "traces")],
        cwd=tmp_path,
        env=env_without_rerun(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(proc.stdout)
    trace = Path(result["trace_dir"])
    rrd = trace / "episode.rrd"
    assert rrd.is_file()
    events = [json.loads(line) for line in (trace / "events.jsonl").read_text().splitlines()]
    results = [e for e in events if e["kind"] == "tool_result"]
    steps = result["steps"]
    names = [r["call"]["name"] for r in results]
    perceives = [r["step"] for r in results if r["call"]["name"] == "Perceive"]
    data = read_rrd(rrd)

    # one text row per tool call and per reasoner turn, each at its call's step
    assert [r["step"] for r in data["/tools"]["TextLog"]] == list(range(1, steps + 1))
    assert [t[0].split("(")[0] for t in (r["text"] for r in data["/tools"]["TextLog"])] == names
    turns = data["/reasoner"]["TextLog"]
    assert [r["step"] for r in turns] == list(range(1, steps + 1))
    assert all(r["text"][0].strip() for r in turns)
    # the images of every step that returned some, per camera
    for camera in ("exterior_1", "wrist"):
        images = data[f"/world/cameras/{camera}/image"]["EncodedImage"]
        with_camera = [r["step"] for r in results if any(f"_{camera}.png" in f for f in r["images"])]
        assert [r["step"] for r in images] == with_camera and len(images) >= steps - 1
        assert all(r["media_type"] == ["image/jpeg"] for r in images)
    # Perceive's pixel boxes (labelled) on the camera images, its objects in 3-D, the joints per observation
    boxes = data["/world/cameras/exterior_1/image/detections"]["Boxes2D"]
    assert [r["step"] for r in boxes] == perceives
    assert {"cup", "basket"} <= set(boxes[0]["labels"])
    objects = data["/world/objects/boxes"]["Boxes3D"]
    assert [r["step"] for r in objects] == perceives and set(objects[0]["labels"]) == {"cup", "basket"}
    seen = {d["label"]: d["centroid_m"] for d in results[0]["result"]["detections"]}
    for label, centre in zip(objects[0]["labels"], objects[0]["centers"], strict=True):
        assert np.allclose(centre, seen[label], atol=1e-3)  # the same detections the trace keeps
    for joint in range(1, 8):
        assert [r["step"] for r in data[f"/robot/joints/joint{joint}"]["Scalars"]] == perceives
    tcp = data["/world/robot/tcp"]["Points3D"]
    assert np.allclose(tcp[0]["positions"][0], results[0]["result"]["robot"]["ee_position_m"], atol=1e-3)
    # each TAMP action's joint path (Pick, DropAbove), starting where the arm was observed
    tamp_steps = [r["step"] for r in results if r["call"]["name"] in ("Pick", "DropAbove")]
    for joint in range(1, 8):
        plan = data[f"/tamp/plan/joint{joint}"]["Scalars"]
        assert sorted({r["step"] for r in plan}) == tamp_steps
        first = [r["scalars"][0] for r in plan if r["step"] == tamp_steps[0]]
        observed = data[f"/robot/joints/joint{joint}"]["Scalars"][0]["scalars"][0]
        assert len(first) >= 5 and abs(first[0] - observed) < 0.01
    ends = [r["text"][0] for r in data["/episode"]["TextLog"]]
    assert ends[0].startswith("episode start") and ends[-1].startswith("episode end: done")
    # Rerun's own checker loads and interprets the file
    verify = subprocess.run(
        [sys.executable, "-m", "rerun", "rrd", "verify", str(rrd)],
        env={**os.environ, "CI": "1"},  # the rerun CLI keeps its usage analytics off in CI
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert verify.returncode == 0, verify.stderr[-2000:]


def episode(tmp_path: Path, **kwargs) -> Episode:
    return Episode("put the cup in the basket", ScriptedReasoner(list(SCRIPT)), FakeBackends(), tmp_path, **kwargs)


def test_without_the_setting_no_rrd_is_written(tmp_path, monkeypatch):
    monkeypatch.delenv("PIGEY_RERUN", raising=False)
    plain = episode(tmp_path / "plain")
    assert plain.run().final_status == "done"
    assert (plain.trace.dir / "events.jsonl").is_file() and not (plain.trace.dir / "episode.rrd").exists()
    monkeypatch.setenv("PIGEY_RERUN", "1")
    off = episode(tmp_path / "off", rerun=False)  # the argument (--rerun absent is None) overrides the variable
    assert off.run().final_status == "done"
    assert not (off.trace.dir / "episode.rrd").exists()


@needs_rerun
def test_pigey_rerun_records_an_episode_on_fake_backends(tmp_path, monkeypatch):
    monkeypatch.setenv("PIGEY_RERUN", "1")
    recorded = episode(tmp_path)
    assert recorded.run().final_status == "done"
    data = read_rrd(recorded.trace.dir / "episode.rrd")
    assert len(data["/tools"]["TextLog"]) == len(SCRIPT)
    assert [r["step"] for r in data["/robot/joints/joint1"]["Scalars"]] == [1, 4]  # the two Perceives
    assert np.allclose(data["/world/robot/tcp"]["Points3D"][0]["positions"][0], GRIPPER_AT)
    assert data["/world/objects/boxes"]["Boxes3D"][0]["labels"] == ["cup", "basket"]
    assert not recorded.trace.sinks  # closed with the trace


class FilmingBackends(FakeBackends):
    def rollout(self, subgoal, max_steps):
        reply = super().rollout(subgoal, max_steps)
        frames = {
            "exterior_image_1_left": np.zeros((7, 24, 32, 3), np.uint8),
            "wrist_image_left": np.zeros((7, 24, 32, 3), np.uint8),
        }
        return msgspec.structs.replace(reply, frames=frames, steps=7)


@needs_rerun
def test_every_vla_rollout_frame_is_recorded_on_its_own_timeline(tmp_path, monkeypatch):
    script = ["Perceive", ("VLARollout", {"subgoal": "put the cup in the basket"}), "Perceive", "Done"]
    ep = Episode("put the cup in the basket", ScriptedReasoner(script), FilmingBackends(), tmp_path, rerun=True)
    assert ep.run().final_status == "done"
    data = read_rrd(ep.trace.dir / "episode.rrd")
    for camera in ("exterior_image_1_left", "wrist_image_left"):
        assert [r["step"] for r in data[f"/vla/{camera}"]["EncodedImage"]] == [2] * 7
    assert [r["step"] for r in data["/robot/joints/joint3"]["Scalars"]] == [1, 2, 3]  # the rollout's observation too


@needs_rerun
def test_a_process_killed_mid_episode_leaves_every_finished_call_in_the_rrd(tmp_path):
    child = textwrap.dedent(
        f"""
        import os, signal, sys
        import numpy as np
        sys.path[:0] = [{str(ROOT)!r}]
        from services.orchestrator.rerun_recorder import RerunRecorder
        from services.orchestrator.trace import TraceWriter
        trace = TraceWriter({str(tmp_path)!r}, "ep")
        trace.add_sink(RerunRecorder(trace.dir / "episode.rrd", "ep"))
        for step in (1, 2, 3):
            call = {{"name": "GoHome", "args": {{}}}}
            trace.event("reasoner_turn", step=step - 1, thought=f"turn {{step}}", call=call)
            trace.images(step, {{"wrist": np.full((48, 64, 3), 40 * step, np.uint8)}})
            trace.event("tool_result", step=step, call=call, result={{"ok": True}})
        os.kill(os.getpid(), signal.SIGKILL)  # no close, no footer
        """
    )
    proc = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=120)
    assert proc.returncode == -9, proc.stderr[-2000:]
    with pytest.warns(Warning, match="no footer"):  # the footer is written on close only
        data = read_rrd(tmp_path / "ep" / "episode.rrd")
    assert [r["step"] for r in data["/tools"]["TextLog"]] == [1, 2, 3]
    assert [r["step"] for r in data["/world/cameras/wrist/image"]["EncodedImage"]] == [1, 2, 3]
    assert [r["text"] for r in data["/reasoner"]["TextLog"]] == [[f"turn {s} -> GoHome()"] for s in (1, 2, 3)]


class Broken(TraceSink):
    closed = 0

    def on_event(self, record):
        raise RuntimeError("disk gone")

    def close(self):
        Broken.closed += 1


def test_a_failing_sink_is_detached_and_the_episode_goes_on(tmp_path, monkeypatch):
    monkeypatch.delenv("PIGEY_RERUN", raising=False)
    ep = episode(tmp_path)
    ep.trace.add_sink(Broken())
    assert ep.run().final_status == "done"
    assert not ep.trace.sinks and Broken.closed == 1


def test_rerun_flag_on_run_and_eval_and_one_line_when_rerun_sdk_is_missing(monkeypatch, capsys, tmp_path):
    parser = build_parser()
    assert parser.parse_args(["run", "go", "--rerun"]).rerun is True
    assert parser.parse_args(["run", "go"]).rerun is None  # None: PIGEY_RERUN decides
    assert parser.parse_args(["eval", "--rerun"]).rerun is True

    def refuse(*args, **kwargs):
        raise AssertionError("a stack was started")

    monkeypatch.setattr(zenoh, "open", refuse)
    monkeypatch.setattr(subprocess, "Popen", refuse)
    monkeypatch.setattr(rerun_recorder, "find_spec", lambda name: None)  # as if rerun-sdk were not installed
    monkeypatch.delenv("PIGEY_RERUN", raising=False)
    for argv in (
        ["run", "--task", "PP3", "--rerun"],
        ["eval", "--tasks", "PP3", "--rerun", "--out", str(tmp_path)],
    ):
        capsys.readouterr()
        assert main(argv) == 2
        err = capsys.readouterr().err.splitlines()
        assert len(err) == 1 and "needs the rerun-sdk package" in err[0] and "pip install rerun-sdk==0.41.0" in err[0]
    monkeypatch.setenv("PIGEY_RERUN", "1")
    with pytest.raises(rerun_recorder.RerunUnavailable):
        episode(tmp_path / "episode")
    with pytest.raises(ConfigError, match="needs the rerun-sdk package"):  # the orchestrator service, at start-up
        HttpSettings.load({"PIGEY_RERUN": "1"})
    assert HttpSettings.load({"PIGEY_RERUN": "0"}).port == 8080
    monkeypatch.setenv("PIGEY_RERUN", "maybe")
    with pytest.raises(ConfigError, match="PIGEY_RERUN='maybe': use 1 or 0"):
        rerun_recorder.rerun_enabled()
