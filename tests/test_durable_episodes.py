"""Episodes survive the orchestrator: an index on disk restored at start-up, unfinished episodes of a
killed process reconciled (``error``, ``episode_end`` in their trace, the arm told to stop), a full disk
never reported as ``done``, and no file handle left open by failed episodes.

The orchestrator here is the real HTTP API and episode manager on fake backends (no simulator); the
crash is a real SIGKILL of a child process in the middle of an episode.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest
from fakes.fake_backends import FakeBackends
from test_orchestrator_http import INSTRUCTION, Harness

from services.orchestrator.episodes import DiskLow, EpisodeManager, EpisodeRequest

TESTS = Path(__file__).resolve().parent


def _wait_ended(manager: EpisodeManager, episode_id: str, timeout_s: float = 30.0) -> dict:
    deadline = time.monotonic() + timeout_s
    while True:
        snap = manager.get(episode_id).snapshot()
        if snap["final_status"] is not None:
            return snap
        assert time.monotonic() < deadline, f"episode {episode_id} did not end: {snap}"
        time.sleep(0.02)


def test_after_a_restart_old_episode_ids_answer_with_their_final_status_and_events(tmp_path):
    first = Harness(tmp_path)
    try:
        ids = [first.post()["id"] for _ in range(2)]
        ended = [first.wait(i) for i in ids]
        cancelled = first.client.post("/v1/episodes", json={"instruction": INSTRUCTION}).json()
    finally:
        first.close()  # shutdown cancels what is still queued or running
    assert [e["status"] for e in ended] == ["done", "done"]
    assert (tmp_path / "traces" / "episodes.jsonl").is_file()

    second = Harness(tmp_path)  # a new process on the same trace folder
    try:
        listed = second.client.get("/v1/episodes").json()
        assert {e["id"] for e in listed["data"]} >= {*ids, cancelled["id"]}
        for before in ended:
            after = second.client.get(f"/v1/episodes/{before['id']}").json()
            for field in ("status", "final_status", "steps", "tool_calls", "instruction", "trace_dir", "message"):
                assert after[field] == before[field], field
            events = second.events(before["id"])
            assert events[0][1] == "episode_start" and events[-1][1] == "episode_end"
            assert events[-1][2]["final_status"] == "done"
        assert second.client.get(f"/v1/episodes/{cancelled['id']}").json()["final_status"] == "cancelled"
        assert second.wait(second.post()["id"])["status"] == "done"  # and it runs new ones
    finally:
        second.close()


CRASHING_ORCHESTRATOR = textwrap.dedent(
    """
    import sys, threading, time
    sys.path[:0] = [{tests!r}, {root!r}]
    from fakes.fake_backends import FakeBackends
    from services.orchestrator.episodes import EpisodeManager, EpisodeRequest

    class Slow(FakeBackends):
        def perceive(self):
            time.sleep(0.2)
            return super().perceive()

    manager = EpisodeManager(Slow, {traces!r})
    running = manager.submit(EpisodeRequest({instruction!r}, max_steps=500))
    queued = manager.submit(EpisodeRequest({instruction!r}))
    while manager.get(running.id).snapshot()["steps"] < 2:
        time.sleep(0.01)
    print(running.id, queued.id, flush=True)
    threading.Event().wait()  # until SIGKILL
    """
)


def test_episodes_left_running_by_a_killed_orchestrator_end_error_with_their_episode_end(tmp_path):
    traces = tmp_path / "traces"
    script = CRASHING_ORCHESTRATOR.format(
        tests=str(TESTS), root=str(TESTS.parent), traces=str(traces), instruction=INSTRUCTION
    )
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        line = child.stdout.readline()
        assert line, "the child orchestrator did not start its episode"
        running_id, queued_id = line.split()
    finally:
        child.send_signal(signal.SIGKILL)
        child.wait(30)
    events_file = traces / running_id / "events.jsonl"
    assert "episode_end" not in events_file.read_text()  # killed mid-episode

    stops = threading.Event()
    manager = EpisodeManager(FakeBackends, traces, stop_arm=stops.set)
    try:
        assert sorted(manager.reconciled) == sorted([running_id, queued_id])
        for episode_id in (running_id, queued_id):
            snap = manager.get(episode_id).snapshot()
            assert snap["status"] == "error" and "did not finish" in snap["message"], snap
        assert stops.wait(10), "the arm was not told to stop"
        last = json.loads(events_file.read_text().splitlines()[-1])
        assert last["kind"] == "episode_end" and last["final_status"] == "error"
        result = json.loads((traces / running_id / "result.json").read_text())
        assert result["final_status"] == "error" and result["episode_id"] == running_id
    finally:
        manager.shutdown()
    again = EpisodeManager(FakeBackends, traces, stop_arm=lambda: pytest.fail("nothing was running"))
    try:  # reconciled once: a second start-up finds nothing unfinished
        assert again.reconciled == [] and again.get(running_id).status == "error"
    finally:
        again.shutdown()


def _full_disk(monkeypatch) -> None:
    """What OpenCV does on a full disk: ``imwrite`` returns False and writes nothing."""
    import cv2

    monkeypatch.setattr(cv2, "imwrite", lambda *args, **kwargs: False)


def _open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="counts descriptors in /proc")
def test_on_a_full_disk_no_episode_reports_done_and_descriptors_stay_flat(tmp_path, monkeypatch):
    manager = EpisodeManager(FakeBackends, tmp_path / "traces")
    try:
        warm = manager.submit(EpisodeRequest(INSTRUCTION))  # imports, caches: before counting
        assert _wait_ended(manager, warm.id)["status"] == "done"
        _full_disk(monkeypatch)
        before = _open_fds()
        ended = [_wait_ended(manager, manager.submit(EpisodeRequest(INSTRUCTION)).id) for _ in range(20)]
        after = _open_fds()
    finally:
        manager.shutdown()
    assert [e["status"] for e in ended] == ["error"] * 20
    assert all("could not write" in e["message"] and ".png" in e["message"] for e in ended), ended[0]["message"]
    for e in ended:  # the trace says so too: result.json and a closed history
        result = json.loads((Path(e["trace_dir"]) / "result.json").read_text())
        assert result["final_status"] == "error"
        assert json.loads((Path(e["trace_dir"]) / "events.jsonl").read_text().splitlines()[-1])["kind"] == (
            "episode_end"
        )
    assert after - before <= 2, f"{after - before} descriptors more after 20 failed episodes"


def test_an_episode_whose_result_cannot_be_written_is_not_reported_done(tmp_path, monkeypatch):
    from services.orchestrator import trace

    def refuse(self, name, value):
        raise trace.TraceWriteError(f"could not write {self.dir / name}: No space left on device")

    manager = EpisodeManager(FakeBackends, tmp_path / "traces")
    try:
        monkeypatch.setattr(trace.TraceWriter, "_atomic_json", refuse)
        snap = _wait_ended(manager, manager.submit(EpisodeRequest(INSTRUCTION)).id)
    finally:
        manager.shutdown()
    assert snap["status"] == "error" and "No space left" in snap["message"]


def test_episodes_are_refused_below_the_free_space_threshold(tmp_path):
    manager = EpisodeManager(FakeBackends, tmp_path / "traces", min_free_bytes=1 << 62)
    try:
        with pytest.raises(DiskLow, match="PIGEY_MIN_FREE_DISK_MB"):
            manager.submit(EpisodeRequest(INSTRUCTION))
    finally:
        manager.shutdown()
    h = Harness(tmp_path / "http", min_free_bytes=1 << 62)
    try:
        response = h.client.post("/v1/episodes", json={"instruction": INSTRUCTION})
        assert response.status_code == 507 and "free" in response.json()["detail"]
    finally:
        h.close()


@pytest.fixture
def tiny_disk(tmp_path):
    """A 256 KiB tmpfs (root only; skipped elsewhere), unmounted afterwards."""
    mount = tmp_path / "disk"
    mount.mkdir()
    if os.geteuid() != 0 or not shutil.which("mount"):
        pytest.skip("mounting a small tmpfs needs root")
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mount)], capture_output=True)
    if made.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {made.stderr.decode().strip()}")
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False)


def test_a_really_full_disk_never_gives_a_done_episode_with_missing_files(tiny_disk):
    """ENOSPC from the kernel, not a stub: episodes run on a 256 KiB disk until it is full."""
    traces = tiny_disk / "traces"
    manager = EpisodeManager(FakeBackends, traces, min_free_bytes=0)
    outcomes = []
    try:
        for _ in range(40):
            try:
                record = manager.submit(EpisodeRequest(INSTRUCTION))
            except DiskLow:
                outcomes.append({"status": "refused"})
                continue
            outcomes.append(_wait_ended(manager, record.id))
    finally:
        manager.shutdown()
    statuses = [o["status"] for o in outcomes]
    assert "done" in statuses and set(statuses) - {"done"}, statuses  # it filled up part-way
    for episode in outcomes:
        if episode["status"] != "done":
            continue
        folder = Path(episode["trace_dir"])
        assert json.loads((folder / "result.json").read_text())["final_status"] == "done"
        for line in (folder / "events.jsonl").read_text().splitlines():
            for image in json.loads(line).get("images") or []:
                assert (folder / image).stat().st_size > 0, f"{episode['id']} is done without {image}"
