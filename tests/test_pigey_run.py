"""``pigey run`` end to end: the embedded stack, a real simulated episode, DESIGN.md section 4's JSON."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import cv2

PIGEY = [sys.executable, "-m", "pigey"]
FIELDS = {
    "episode_id",
    "instruction",
    "condition",
    "reasoner",
    "final_status",
    "success",
    "steps",
    "tool_calls",
    "wall_s",
    "trace_dir",
}


def run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([*PIGEY, "run", *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def test_pp3_runs_to_done_with_success_and_a_complete_trace(tmp_path):
    proc = run("--task", "PP3", "--json", "--trace-dir", str(tmp_path / "traces"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(proc.stdout)
    assert set(result) == FIELDS
    assert result["final_status"] == "done" and result["success"] is True
    assert result["instruction"] == "Pick up the cup and put it in the basket."
    assert [c["name"] for c in result["tool_calls"]][-2:] == ["Perceive", "Done"]
    assert all(set(c) == {"name", "args", "ok", "failure"} for c in result["tool_calls"])
    trace = Path(result["trace_dir"])
    kinds = [json.loads(line)["kind"] for line in (trace / "events.jsonl").read_text().splitlines()]
    assert kinds[0] == "episode_start" and kinds[-1] == "episode_end" and kinds.count("tool_result") == result["steps"]
    assert json.loads((trace / "result.json").read_text())["final_status"] == "done"
    assert len(list((trace / "images").glob("*.png"))) >= 3 * result["steps"] // 2
    video = cv2.VideoCapture(str(trace / "video.mp4"))
    ok, frame = video.read()
    assert ok and frame.shape[0] == 240  # a playable MP4


def test_usage_errors_exit_2_with_a_message(tmp_path):
    proc = run("--task", "PP99", cwd=tmp_path)
    assert proc.returncode == 2 and "unknown task 'PP99'" in proc.stderr and "PP3" in proc.stderr
    proc = run(cwd=tmp_path)
    assert proc.returncode == 2 and "give an INSTRUCTION" in proc.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("id: X\ninstruction: go\nscene: {objects: [{id: a, kind: cupp, pose: {x: 0.5, y: 0}}]}\n")
    proc = run("--task-file", str(bad), cwd=tmp_path)
    assert proc.returncode == 2 and "cupp" in proc.stderr


def test_an_instruction_the_offline_reasoner_cannot_parse_fails_with_exit_1(tmp_path):
    proc = run("dance for me", "--json", "--trace-dir", str(tmp_path), cwd=tmp_path)
    assert proc.returncode == 1
    result = json.loads(proc.stdout)
    assert result["final_status"] == "reasoner_error" and result["success"] is None and result["steps"] == 0
