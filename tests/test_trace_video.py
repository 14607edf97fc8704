"""The trace video: H.264 MP4 at a steady rate that PyAV decodes, that survives a killed writer, and
that headless Chromium plays inline in the viewer."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import av
import cv2
import httpx
import numpy as np
import pytest
from fakes.fake_backends import FakeBackends
from pigey_protocol.testing import free_port

from services.orchestrator.episodes import EpisodeManager
from services.orchestrator.http_api import HttpServer, create_app
from services.orchestrator.trace import STEP_FRAME_REPEAT, VIDEO_FPS, TraceWriter
from services.orchestrator.video import KEYFRAME_EVERY_S, Mp4Writer

ROOT = Path(__file__).resolve().parents[1]


def _views(i: int) -> dict[str, np.ndarray]:
    """Two 240x320 camera images with a bar that moves with ``i`` (so consecutive frames differ)."""
    ext = np.full((240, 320, 3), 40, np.uint8)
    ext[:, (i * 9) % 300 : (i * 9) % 300 + 20] = (230, 60, 20)
    wrist = np.full((240, 320, 3), 90, np.uint8)
    wrist[(i * 5) % 220 : (i * 5) % 220 + 20] = (20, 200, 60)
    return {"exterior_1": ext, "wrist": wrist}


def _decode(path: Path) -> tuple[str, float, list[np.ndarray]]:
    """(codec, frame rate, frames) of ``path`` as PyAV reads it."""
    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        frames = [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
        return stream.codec_context.name, float(stream.average_rate or stream.guessed_rate), frames


def test_the_trace_video_is_h264_at_a_steady_rate_with_every_rollout_frame(tmp_path):
    trace = TraceWriter(tmp_path, "ep")
    trace.video_frame(_views(0))  # a step's images: held STEP_HOLD_S
    rollout = {name: np.stack([_views(i)[name][::2, ::2] for i in range(30)]) for name in ("exterior_1", "wrist")}
    trace.rollout_frames(rollout)  # (T, H/2, W/2, 3) per camera, as a rollout reply carries them
    trace.video_frame(_views(40))
    trace.finish({"final_status": "done"})
    codec, fps, frames = _decode(tmp_path / "ep" / "video.mp4")
    assert codec == "h264" and fps == pytest.approx(VIDEO_FPS)
    assert len(frames) == trace.frames_written == 2 * STEP_FRAME_REPEAT + 30
    assert frames[0].shape == (240, 640, 3)
    # the rollout's frames are all there, in order: the exterior bar moves 9 px a frame
    first = STEP_FRAME_REPEAT
    bars = [int(np.argmax(f[120, :320, 0] > 150)) for f in frames[first : first + 30 : 5]]
    assert bars == sorted(bars) and bars[-1] > bars[0]
    with av.open(str(tmp_path / "ep" / "video.mp4")) as container:
        assert container.duration / 1e6 == pytest.approx(len(frames) / VIDEO_FPS, abs=0.1)


def test_odd_frame_sizes_are_padded_to_even(tmp_path):
    writer = Mp4Writer(tmp_path / "odd.mp4", 15.0)
    writer.write(np.full((121, 161, 3), 200, np.uint8), repeat=3)
    writer.close()
    _, _, frames = _decode(tmp_path / "odd.mp4")
    assert len(frames) == 3 and frames[0].shape == (122, 162, 3)


KILLED_WRITER = textwrap.dedent(
    """
    import os, signal, sys
    import numpy as np
    from services.orchestrator.video import Mp4Writer
    writer = Mp4Writer(sys.argv[1], 15.0)
    for i in range(int(sys.argv[2])):
        frame = np.zeros((240, 320, 3), np.uint8)
        frame[:, (i * 9) % 300 : (i * 9) % 300 + 20] = 255
        writer.write(frame)
    os.kill(os.getpid(), signal.SIGKILL)  # no close(): no trailer, the encoder's queue lost
    """
)


def test_a_writer_killed_mid_episode_leaves_a_video_pyav_decodes(tmp_path):
    path, written = tmp_path / "killed.mp4", 75  # 5 s at 15 fps
    proc = subprocess.run(
        [sys.executable, "-c", KILLED_WRITER, str(path), str(written)], cwd=ROOT, capture_output=True, timeout=60
    )
    assert proc.returncode == -9, proc.stderr.decode()[-2000:]
    codec, _, frames = _decode(path)
    assert codec == "h264"
    # every fragment before the last keyframe survives: at most KEYFRAME_EVERY_S (+ x264's lookahead) is lost
    assert written - 2 * round(15 * KEYFRAME_EVERY_S) <= len(frames) <= written


def test_a_truncated_video_still_decodes_up_to_the_cut(tmp_path):
    writer = Mp4Writer(tmp_path / "full.mp4", 15.0)
    for i in range(60):
        writer.write(_views(i)["exterior_1"])
    writer.close()
    data = (tmp_path / "full.mp4").read_bytes()
    cut = tmp_path / "cut.mp4"
    cut.write_bytes(data[: len(data) * 6 // 10])  # a copy interrupted, a disk that filled up
    frames = []
    with av.open(str(cut)) as container:  # the header is whole (moov first); packets are read until the cut
        for packet in container.demux(video=0):
            try:
                frames += packet.decode()
            except av.InvalidDataError:
                break  # the packet the cut went through
    assert 15 <= len(frames) < 60 and frames[0].to_ndarray(format="rgb24").shape == (240, 320, 3)


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")


def _viewer_dom(url: str, profile: Path) -> str:
    profile.mkdir(exist_ok=True)
    flags = "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
    flags += " --disable-component-update --disable-sync --autoplay-policy=no-user-gesture-required"
    return subprocess.run(
        [CHROMIUM, *flags.split(), f"--user-data-dir={profile}", "--dump-dom", "--virtual-time-budget=5000", url],
        capture_output=True,
        text=True,
        timeout=60,
    ).stdout


def _video_tag(dom: str) -> str:
    found = re.search(r"<video[^>]*>", dom)
    assert found, f"no <video> in the viewer: {dom[-2000:]}"
    return found.group(0)


@pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium is not installed (apt-get install chromium)")
def test_the_viewer_plays_the_episode_video_inline_in_headless_chromium(tmp_path):
    manager = EpisodeManager(FakeBackends, tmp_path / "traces")
    server = HttpServer(create_app(manager), "127.0.0.1", free_port()).start()
    try:
        with httpx.Client(base_url=server.url, timeout=10.0) as client:
            episode = client.post("/v1/episodes", json={"instruction": "put the cup in the basket"}).json()
            deadline = time.monotonic() + 30
            while client.get(f"/v1/episodes/{episode['id']}").json()["final_status"] is None:
                assert time.monotonic() < deadline, "the episode did not end"
                time.sleep(0.05)
        tag = _video_tag(_viewer_dom(f"{server.url}/?episode={episode['id']}", tmp_path / "profile"))
        assert f'src="/v1/episodes/{episode["id"]}/video"' in tag and "data-error" not in tag, tag
        ready = int(re.search(r'data-ready-state="(\d)"', tag).group(1))
        duration = float(re.search(r'data-duration="([\d.]+)"', tag).group(1))
        assert ready >= 2 and duration > 0  # HAVE_CURRENT_DATA: a frame is decoded
        # the control: the MPEG-4 Part 2 file OpenCV wrote before does not play, and the viewer says so
        trace = next(p for p in (tmp_path / "traces").iterdir() if p.is_dir())  # beside it: episodes.jsonl
        mp4v = cv2.VideoWriter(str(trace / "video.mp4"), cv2.VideoWriter_fourcc(*"mp4v"), 8.0, (320, 240))
        for i in range(16):
            mp4v.write(_views(i)["exterior_1"])
        mp4v.release()
        tag = _video_tag(_viewer_dom(f"{server.url}/?episode={episode['id']}", tmp_path / "profile2"))
        assert "data-error" in tag and "data-duration" not in tag, tag
    finally:
        manager.shutdown()
        server.stop()
