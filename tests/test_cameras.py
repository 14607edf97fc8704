"""Camera sources for the real robot: the CameraSource contract every kind passes (an OpenCV source
replaying a video recorded here, and a fake RealSense/ZED-style depth device), timeouts and drops,
the configuration's one-line errors, and the DROID backend observing through a configured rig."""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml
from fakes import fake_camera_sdks
from fakes.fake_cameras import FakeDepthCamera
from fakes.fake_droid_server import FakeDroidServer
from pigey_protocol.errors import Unavailable
from pigey_protocol.messages.common import CameraFrame
from pigey_protocol.messages.robot_bridge import ObserveRequest

from pigey.errors import ConfigError
from services.robot_bridge.cameras import (
    CameraConfigError,
    CameraDependencyMissing,
    CameraRig,
    CameraUnavailable,
    load_camera_config,
)
from services.robot_bridge.cameras.base import matrix_from_pose
from services.robot_bridge.cameras.realsense import RealSenseParams

VIDEO_SIZE = (64, 48)  # width, height
VIDEO_FRAMES = 12
VIDEO_FPS = 24.0
EXTERIOR = np.array([[0.0, -1.0, 0.0, 0.5], [-1.0, 0.0, 0.0, 0.1], [0.0, 0.0, -1.0, 0.9], [0, 0, 0, 1]])
WRIST = np.array([[1.0, 0.0, 0.0, 0.05], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -0.03], [0, 0, 0, 1]])


def video_colour(k: int) -> tuple[int, int, int]:
    """RGB of recorded frame k."""
    return (20 * k, 255 - 20 * k, 100)


@pytest.fixture(scope="module")
def video(tmp_path_factory) -> Path:
    """A 0.5 s MJPG recording: frame k is a uniform video_colour(k)."""
    path = tmp_path_factory.mktemp("video") / "table.avi"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), VIDEO_FPS, VIDEO_SIZE)
    assert writer.isOpened()
    for k in range(VIDEO_FRAMES):
        rgb = np.full((VIDEO_SIZE[1], VIDEO_SIZE[0], 3), video_colour(k), np.uint8)
        writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    writer.release()
    return path


def write_config(folder: Path, cameras: dict, **top) -> Path:
    path = folder / "cameras.yaml"
    path.write_text(yaml.safe_dump({"cameras": cameras, **top}))
    return path


def calibration(matrix: np.ndarray, mount: str = "base", **extra) -> dict:
    return {"mount": mount, "camera_to_parent": matrix.tolist(), **extra}


def rig_config(tmp_path: Path, video: Path, loop: bool = True, **top) -> Path:
    """exterior_1: the recording (opencv, base-mounted); wrist: a realsense-kind camera (the fake device).

    Reads that succeed return at the next frame whatever the timeout, so the default is generous (a
    loaded machine); tests of a failing read set a shorter one."""
    top.setdefault("read_timeout_s", 3.0)
    (tmp_path / "wrist.calib.yaml").write_text(yaml.safe_dump(calibration(WRIST, "gripper", camera="wrist")))
    return write_config(
        tmp_path,
        {
            "exterior_1": {
                "kind": "opencv",
                "params": {"source": str(video), "loop": loop, "horizontal_fov_deg": 90.0},
                "calibration": calibration(EXTERIOR),
            },
            "wrist": {"kind": "realsense", "params": {"serial": "0"}, "calibration": "wrist.calib.yaml"},
        },
        **top,
    )


@pytest.fixture
def rig(tmp_path, video):
    rig = CameraRig.from_config(load_camera_config(rig_config(tmp_path, video)), devices={"wrist": FakeDepthCamera()})
    yield rig
    rig.close()


# -- the contract every camera kind passes ---------------------------------------------------------


SOURCES = ("opencv_video", "fake_depth_device", "realsense_sdk", "zed_sdk")


@pytest.fixture(params=SOURCES)
def one_camera(request, tmp_path, video, monkeypatch):
    """(rig, name, has_depth, mount, extrinsic): one camera of each implementation behind the contract.

    realsense_sdk / zed_sdk run our realsense and zed kinds over stand-ins of their SDKs
    (tests/fakes/fake_camera_sdks.py); fake_depth_device replaces the device itself."""
    source = request.param
    devices = {}
    if source == "opencv_video":
        entry = {"kind": "opencv", "params": {"source": str(video), "loop": True}}
        mount, extrinsic, has_depth = "base", EXTERIOR, False
    else:
        mount, extrinsic, has_depth = "gripper", WRIST, True
        if source == "fake_depth_device":
            entry = {"kind": "realsense"}
            devices["cam"] = FakeDepthCamera()
        elif source == "realsense_sdk":
            fake_camera_sdks.install(monkeypatch, "pyrealsense2")
            entry = {"kind": "realsense", "params": {"serial": "8421", "width": 32, "height": 24}}
        else:
            fake_camera_sdks.install(monkeypatch, "pyzed")
            entry = {"kind": "zed", "params": {"serial": 24285872, "resolution": "VGA"}}
    entry["calibration"] = calibration(extrinsic, mount)
    rig = CameraRig.from_config(load_camera_config(write_config(tmp_path, {"cam": entry})), devices=devices)
    yield rig, "cam", has_depth, mount, extrinsic
    rig.close()


def test_every_camera_passes_the_camera_source_contract(one_camera):
    """RGB uint8 matching its intrinsics, depth (float32 metres, 0 = unknown) only when asked and the
    camera has one, the calibrated extrinsic, a fresh frame per read (later capture time), unknown
    names refused, info() and the mount."""
    rig, name, has_depth, mount, extrinsic = one_camera
    first = rig.frames([name], depth=True)[name]
    assert isinstance(first, CameraFrame) and first.rgb.dtype == np.uint8 and first.rgb.ndim == 3
    assert first.rgb.shape[:2] == (first.intrinsics.height, first.intrinsics.width)
    assert (first.depth is not None) == has_depth
    if has_depth:
        assert first.depth.dtype == np.float32 and first.depth.shape == first.rgb.shape[:2]
        assert first.depth[0, 0] == 0.0  # unknown (NaN or 0 from the device) reads 0
        assert first.depth[1, 0] == pytest.approx(0.5) and first.depth[1, -1] == pytest.approx(1.5)
        # the device's own intrinsics (stream profile / SDK calibration), not a guess
        assert (first.intrinsics.fx, first.intrinsics.fy, first.intrinsics.cx) == (30.0, 31.0, 15.5)
    assert rig.frames([name], depth=False)[name].depth is None
    second = rig.frames([name], depth=False)[name]
    assert second.time_s > first.time_s, "each read returns a frame captured after the request"
    if has_depth:
        assert not np.array_equal(second.rgb, first.rgb), "a new capture, not the same image again"
    np.testing.assert_allclose(matrix_from_pose(first.camera_to_base), extrinsic, atol=1e-9)
    intrinsics, extrinsics = rig.info()
    assert intrinsics[name] == first.intrinsics
    assert (name in extrinsics) == (mount == "base"), "only fixed cameras have a fixed extrinsic"
    assert (name in rig.gripper_mounted()) == (mount == "gripper")
    with pytest.raises(ValueError, match="unknown camera 'exterior_9'; cameras: cam"):
        rig.frames(["exterior_9"], depth=False)


def test_the_sdk_kinds_open_the_configured_device(tmp_path, monkeypatch):
    rs = fake_camera_sdks.install(monkeypatch, "pyrealsense2")
    sl = fake_camera_sdks.install(monkeypatch, "pyzed")
    path = write_config(
        tmp_path,
        {
            "a": {"kind": "realsense", "params": {"serial": "8421", "width": 32, "height": 24, "fps": 15}},
            "b": {"kind": "zed", "params": {"serial": 77, "resolution": "VGA", "fps": 30, "depth_mode": "NEURAL"}},
        },
    )
    rig = CameraRig.from_config(load_camera_config(path))
    try:
        rig.frames(None, depth=True)
        assert rs.opened[0] == ("8421", [("color", 32, 24, "rgb8", 15), ("depth", 32, 24, "z16", 15)])
        init = sl.opened[0]
        assert (init.serial, init.camera_resolution, init.camera_fps, init.depth_mode) == (77, "VGA", 30, "NEURAL")
    finally:
        rig.close()


def test_all_cameras_at_once(rig):
    frames = rig.frames(None, depth=True)
    assert list(frames) == ["exterior_1", "wrist"]
    assert frames["exterior_1"].depth is None and frames["wrist"].depth is not None


# -- opencv ------------------------------------------------------------------------------------


def test_opencv_replays_the_recorded_video_in_order_and_loops(rig):
    intrinsics = rig.frames(["exterior_1"], depth=False)["exterior_1"].intrinsics
    # no calibrated intrinsics: the documented guess, f = (w / 2) / tan(fov / 2), centred
    assert (intrinsics.width, intrinsics.height) == VIDEO_SIZE
    assert intrinsics.fx == pytest.approx(32.0 / math.tan(math.radians(45.0))) == intrinsics.fy
    assert (intrinsics.cx, intrinsics.cy) == (32.0, 24.0)
    indices = []
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline and len(indices) < VIDEO_FRAMES + 6:
        rgb = rig.frames(["exterior_1"], depth=False)["exterior_1"].rgb
        colour = rgb.reshape(-1, 3).mean(axis=0)
        k = int(round(colour[0] / 20))
        np.testing.assert_allclose(colour, video_colour(k), atol=8)  # the recorded content, decoded
        indices.append(k)
    assert len(indices) == VIDEO_FRAMES + 6
    steps = np.diff(indices)
    assert np.all((steps > 0) | (indices[1:] < np.array(indices[:-1]))), f"frames in order: {indices}"
    assert any(later < earlier for earlier, later in zip(indices, indices[1:], strict=False)), "it loops"


def test_opencv_video_without_loop_ends_as_unavailable_not_a_crash(tmp_path, video):
    rig = CameraRig.from_config(
        load_camera_config(rig_config(tmp_path, video, loop=False, read_timeout_s=1.5)),
        devices={"wrist": FakeDepthCamera()},
    )
    try:
        deadline = time.monotonic() + 10.0
        with pytest.raises(CameraUnavailable, match="ended .*set loop: true"):
            while time.monotonic() < deadline:
                rig.frames(["exterior_1"], depth=False)
        assert rig.status()["exterior_1"] and rig.status()["wrist"] is None
        assert list(rig.frames(None, depth=False)) == ["wrist"], "with every camera asked, a dead one is left out"
    finally:
        rig.close()


def test_opencv_uses_calibrated_intrinsics_and_refuses_another_size(tmp_path, video):
    k = {"width": 64, "height": 48, "fx": 50.0, "fy": 51.0, "cx": 31.0, "cy": 23.0}
    path = write_config(
        tmp_path,
        {
            "exterior_1": {
                "kind": "opencv",
                "params": {"source": str(video), "loop": True},
                "calibration": calibration(EXTERIOR, intrinsics=k, distortion=[0.01, 0, 0, 0, 0]),
            }
        },
        read_timeout_s=3.0,
    )
    rig = CameraRig.from_config(load_camera_config(path))
    try:
        frame = rig.frames(["exterior_1"], depth=False)["exterior_1"]
        assert (frame.intrinsics.fx, frame.intrinsics.fy, frame.intrinsics.cx) == (50.0, 51.0, 31.0)
    finally:
        rig.close()
    path = write_config(
        tmp_path,
        {
            "exterior_1": {
                "kind": "opencv",
                "params": {"source": str(video), "loop": True},
                "calibration": calibration(EXTERIOR, intrinsics={**k, "width": 640, "height": 480}),
            }
        },
        read_timeout_s=1.5,
    )
    rig = CameraRig.from_config(load_camera_config(path))
    try:
        with pytest.raises(CameraUnavailable, match="intrinsics are for 640x480 but it delivers 64x48"):
            rig.frames(["exterior_1"], depth=False)
    finally:
        rig.close()


# -- timeouts and drops -------------------------------------------------------------------------


def fake_rig(tmp_path: Path, device: FakeDepthCamera, read_timeout_s: float = 3.0) -> CameraRig:
    path = write_config(
        tmp_path,
        {"wrist": {"kind": "zed", "calibration": calibration(WRIST, "gripper")}},
        read_timeout_s=read_timeout_s,
        reconnect_s=0.05,
    )
    return CameraRig.from_config(load_camera_config(path), devices={"wrist": device})


def test_a_stalled_camera_fails_the_read_after_its_timeout_instead_of_blocking(tmp_path):
    device = FakeDepthCamera()
    rig = fake_rig(tmp_path, device, read_timeout_s=1.0)
    try:
        rig.frames(["wrist"], depth=True)
        device.stall.set()
        start = time.monotonic()
        with pytest.raises(CameraUnavailable, match="'wrist' .*gave no frame within 1 s") as caught:
            rig.frames(["wrist"], depth=True)
        assert 0.95 <= time.monotonic() - start < 5.0
        assert isinstance(caught.value, Unavailable) and caught.value.retryable  # an `unavailable` reply
        device.stall.clear()
        assert rig.frames(["wrist"], depth=True)["wrist"].depth is not None
    finally:
        device.stall.clear()
        rig.close()


def test_a_camera_that_drops_is_reopened_and_reported_meanwhile(tmp_path, caplog):
    device = FakeDepthCamera(fail_opens=2, drop_after=3)
    rig = fake_rig(tmp_path, device)
    try:
        deadline = time.monotonic() + 10.0
        while device.frames < 6 and time.monotonic() < deadline:
            rig.frames(["wrist"], depth=False)
        assert device.frames >= 6 and device.opens == 4  # two failed opens, one open, one reopen after the drop
        assert rig.status() == {"wrist": None}
        assert "fake open failure" in caplog.text and "fake cable pulled" in caplog.text
    finally:
        rig.close()
    assert not device.is_open, "close stops the reader and closes the device"


# -- configuration errors: one line naming what to fix ------------------------------------------


@pytest.mark.parametrize(
    ("cameras", "message"),
    [
        ({"wrist": {"kind": "realsens"}}, r"unknown camera kind .*'realsens'.* Did you mean 'realsense'\?"),
        ({"wrist": {"kind": "realsense", "params": {"seriall": "1"}}}, r"cameras\.wrist\.params\.seriall: Extra"),
        ({"wrist": {"kind": "opencv", "params": {}}}, r"cameras\.wrist\.params\.source: Field required"),
        ({"wrist": {"kind": "opencv", "params": {"source": "/nope/table.mp4"}}}, r"neither a device .* video file"),
        (
            {"wrist": {"kind": "opencv", "params": {"source": 0}, "calibration": "missing.yaml"}},
            r"missing.yaml does not",
        ),
        (
            {
                "wrist": {
                    "kind": "opencv",
                    "params": {"source": 0},
                    "calibration": {"camera_to_parent": [[1, 0], [0, 1]]},
                }
            },
            r"camera_to_parent must be a 4x4",
        ),
        (
            {"wrist": {"kind": "opencv", "params": {"source": 0}, "calibration": calibration(2 * np.eye(4))}},
            r"not a rigid transform",
        ),
        (
            {"wrist": {"kind": "opencv", "params": {"source": 0}, "calibration": calibration(WRIST, "hand")}},
            r"cameras\.wrist\.calibration\..*mount",
        ),
        (
            {
                "wrist": {
                    "kind": "opencv",
                    "params": {"source": 0},
                    "calibration": calibration(WRIST, camera="exterior_1"),
                }
            },
            r"calibration of camera 'exterior_1'",
        ),
        ({"wrist cam": {"kind": "opencv", "params": {"source": 0}}}, r"camera name 'wrist cam'"),
        ({}, r"cameras is empty"),
    ],
)
def test_a_bad_camera_config_is_one_typed_line_naming_what_to_fix(tmp_path, cameras, message):
    with pytest.raises(CameraConfigError, match=message) as caught:
        load_camera_config(write_config(tmp_path, cameras))
    assert isinstance(caught.value, ConfigError) and "\n" not in str(caught.value)
    assert str(tmp_path / "cameras.yaml") in str(caught.value) or "missing.yaml" in str(caught.value)


def test_a_missing_or_malformed_config_file_says_so(tmp_path):
    with pytest.raises(CameraConfigError, match="does not exist"):
        load_camera_config(tmp_path / "nope.yaml")
    (tmp_path / "bad.yaml").write_text("cameras: [unclosed\n")
    with pytest.raises(CameraConfigError, match="not valid YAML/JSON at line"):
        load_camera_config(tmp_path / "bad.yaml")
    (tmp_path / "cams.json").write_text('{"cameras": {"exterior_1": {"kind": "opencv", "params": {"source": 2}}}}')
    assert load_camera_config(tmp_path / "cams.json").cameras[0].params.source == 2  # JSON works too


@pytest.mark.parametrize(
    ("kind", "module", "hint"),
    [("realsense", "pyrealsense2", "pip install pyrealsense2=="), ("zed", "pyzed", "install the ZED SDK")],
)
def test_a_kind_whose_sdk_is_missing_fails_at_build_saying_how_to_install(tmp_path, monkeypatch, kind, module, hint):
    monkeypatch.setitem(sys.modules, module, None)  # `import` raises ImportError
    if module == "pyzed":
        monkeypatch.setitem(sys.modules, "pyzed.sl", None)
    config = load_camera_config(write_config(tmp_path, {"wrist": {"kind": kind}}))  # the import is lazy
    with pytest.raises(CameraDependencyMissing, match=hint) as caught:
        CameraRig.from_config(config)
    assert "\n" not in str(caught.value)


# -- the DROID backend --------------------------------------------------------------------------


def test_the_droid_backend_builds_with_a_camera_config_and_observes_its_cameras(tmp_path, video, monkeypatch):
    """build_droid wires PIGEY_CAMERA_CONFIG; observe carries each camera as the simulator does, the
    wrist camera's camera_to_base composed from the gripper pose the same observation reports."""
    from pigey.runtime.config import RuntimeConfig
    from pigey.runtime.registry import ServiceContext
    from services.robot_bridge import cameras as cameras_package
    from services.robot_bridge.service import build_droid

    fake_device = FakeDepthCamera()
    real_kinds = dict(cameras_package.kinds.CAMERA_KINDS)

    class FakeRealSense(FakeDepthCamera):  # the wrist is a realsense-kind camera; no hardware here
        kind = "realsense"
        Params = RealSenseParams

        def __new__(cls, params):
            return fake_device

        @classmethod
        def check(cls) -> None:
            pass

    monkeypatch.setitem(cameras_package.kinds.CAMERA_KINDS, "realsense", FakeRealSense)
    with FakeDroidServer() as nuc:
        monkeypatch.setenv("PIGEY_DROID_ADDRESS", nuc.address)
        monkeypatch.setenv("PIGEY_CAMERA_CONFIG", str(rig_config(tmp_path, video, read_timeout_s=1.5)))
        core = build_droid(ServiceContext("robot_bridge", RuntimeConfig(), connections=None))  # type: ignore[arg-type]
        try:
            observation = core.observe(ObserveRequest(depth=True))
            assert set(observation.cameras) == {"exterior_1", "wrist"}
            exterior, wrist = observation.cameras["exterior_1"], observation.cameras["wrist"]
            assert exterior.rgb.shape == (48, 64, 3) and exterior.depth is None
            assert wrist.depth is not None and wrist.depth.dtype == np.float32
            np.testing.assert_allclose(matrix_from_pose(exterior.camera_to_base), EXTERIOR, atol=1e-9)
            gripper = matrix_from_pose(observation.robot.ee_pose)
            np.testing.assert_allclose(matrix_from_pose(wrist.camera_to_base), gripper @ WRIST, atol=1e-9)
            assert not np.allclose(gripper @ WRIST, WRIST)
            info = core.camera_info(None)  # type: ignore[arg-type]
            assert set(info.intrinsics) == {"exterior_1", "wrist"} and set(info.camera_to_base) == {"exterior_1"}
            fake_device.stall.set()  # the wrist camera hangs: the bridge answers `unavailable`, then goes on
            with pytest.raises(Unavailable, match="camera 'wrist'"):
                core.observe(ObserveRequest(cameras=["wrist"], depth=False))
            assert set(core.observe(ObserveRequest(depth=False)).cameras) == {"exterior_1"}
            fake_device.stall.clear()
        finally:
            core.robot.close()
    assert not fake_device.is_open, "closing the robot closes its cameras"
    assert cameras_package.kinds.CAMERA_KINDS == {**real_kinds, "realsense": FakeRealSense}
