"""Stand-ins for the camera SDKs ``pyrealsense2`` and ``pyzed.sl``: the calls our realsense and zed
kinds make, with the shapes and units the real SDKs document, and no hardware.

Each serves 32x24 frames: RGB grey level ``k % 256`` for frame k, and depth from 0.5 m (left column)
to 1.5 m (right), unknown at pixel (0, 0) (RealSense: z16 value 0; ZED: NaN). RealSense depth is
z16 in depth units of ``DEPTH_SCALE`` metres; ZED depth is float32 metres (``UNIT.METER``) and its
image is BGRA. ``install(monkeypatch, name)`` puts one into ``sys.modules``; ``opened`` records the
arguments it was opened with.
"""

from __future__ import annotations

import sys
import time
import types
from types import SimpleNamespace

import numpy as np

WIDTH, HEIGHT = 32, 24
DEPTH_SCALE = 0.001  # metres per z16 unit (the D4xx default)
PERIOD_S = 0.02


def _depth_m() -> np.ndarray:
    depth = np.tile(np.linspace(0.5, 1.5, WIDTH, dtype=np.float32), (HEIGHT, 1))
    return depth


class _Frame:
    def __init__(self, data: np.ndarray) -> None:
        self._data = data

    def get_data(self) -> np.ndarray:
        return self._data

    def __bool__(self) -> bool:
        return True


class _FrameSet:
    def __init__(self, k: int, aligned: bool) -> None:
        self.k, self.aligned = k, aligned

    def get_color_frame(self) -> _Frame:
        return _Frame(np.full((HEIGHT, WIDTH, 3), self.k % 256, np.uint8))

    def get_depth_frame(self) -> _Frame | None:
        if not self.aligned:
            raise AssertionError("depth must be aligned to colour before it is read")
        z16 = np.round(_depth_m() / DEPTH_SCALE).astype(np.uint16)
        z16[0, 0] = 0
        return _Frame(z16)


def make_pyrealsense2() -> types.ModuleType:
    rs = types.ModuleType("pyrealsense2")
    rs.stream = SimpleNamespace(color="color", depth="depth")
    rs.format = SimpleNamespace(rgb8="rgb8", z16="z16")
    rs.opened = []

    class config:
        def __init__(self) -> None:
            self.device, self.streams = None, []

        def enable_device(self, serial: str) -> None:
            self.device = serial

        def enable_stream(self, stream, width, height, fmt, fps) -> None:
            self.streams.append((stream, width, height, fmt, fps))

    intrinsics = SimpleNamespace(width=WIDTH, height=HEIGHT, fx=30.0, fy=31.0, ppx=15.5, ppy=11.5)
    profile = SimpleNamespace(
        get_device=lambda: SimpleNamespace(
            first_depth_sensor=lambda: SimpleNamespace(get_depth_scale=lambda: DEPTH_SCALE)
        ),
        get_stream=lambda stream: SimpleNamespace(
            as_video_stream_profile=lambda: SimpleNamespace(get_intrinsics=lambda: intrinsics)
        ),
    )

    class pipeline:
        def __init__(self) -> None:
            self.k, self.running = 0, False

        def start(self, cfg: config):
            rs.opened.append((cfg.device, list(cfg.streams)))
            self.running = True
            return profile

        def wait_for_frames(self, timeout_ms: int) -> _FrameSet:
            if not self.running:
                raise RuntimeError("wait_for_frames cannot be called before start()")
            time.sleep(PERIOD_S)
            self.k += 1
            return _FrameSet(self.k, aligned=False)

        def stop(self) -> None:
            self.running = False

    class align:
        def __init__(self, to) -> None:
            assert to == rs.stream.color

        def process(self, frames: _FrameSet) -> _FrameSet:
            return _FrameSet(frames.k, aligned=True)

    rs.config, rs.pipeline, rs.align = config, pipeline, align
    return rs


def make_pyzed_sl() -> types.ModuleType:
    sl = types.ModuleType("pyzed.sl")
    names = ("HD2K", "HD1080", "HD1200", "HD720", "SVGA", "VGA", "AUTO")
    sl.RESOLUTION = SimpleNamespace(**{n: n for n in names})
    modes = ("NONE", "PERFORMANCE", "QUALITY", "ULTRA", "NEURAL", "NEURAL_PLUS")
    sl.DEPTH_MODE = SimpleNamespace(**{n: n for n in modes})
    sl.UNIT = SimpleNamespace(METER="METER", MILLIMETER="MILLIMETER")
    sl.ERROR_CODE = SimpleNamespace(SUCCESS="SUCCESS", END_OF_SVOFILE_REACHED="END", CAMERA_NOT_DETECTED="NODEV")
    sl.VIEW = SimpleNamespace(LEFT="LEFT", RIGHT="RIGHT")
    sl.MEASURE = SimpleNamespace(DEPTH="DEPTH")
    sl.opened = []

    class InitParameters:
        def __init__(self) -> None:
            self.camera_resolution = self.camera_fps = self.depth_mode = self.coordinate_units = None
            self.serial = self.svo = None

        def set_from_serial_number(self, serial: int) -> None:
            self.serial = serial

        def set_from_svo_file(self, path: str) -> None:
            self.svo = path

    class Mat:
        def __init__(self) -> None:
            self.data = None

        def get_data(self) -> np.ndarray:
            return self.data

    class Camera:
        def __init__(self) -> None:
            self.k, self.is_open = 0, False
            self.init: InitParameters | None = None

        def open(self, init: InitParameters) -> str:
            sl.opened.append(init)
            self.init, self.is_open = init, True
            return sl.ERROR_CODE.SUCCESS

        def get_camera_information(self):
            left = SimpleNamespace(fx=30.0, fy=31.0, cx=15.5, cy=11.5)
            return SimpleNamespace(
                camera_configuration=SimpleNamespace(
                    calibration_parameters=SimpleNamespace(left_cam=left),
                    resolution=SimpleNamespace(width=WIDTH, height=HEIGHT),
                )
            )

        def grab(self, runtime) -> str:
            time.sleep(PERIOD_S)
            self.k += 1
            return sl.ERROR_CODE.SUCCESS

        def retrieve_image(self, mat: Mat, view) -> str:
            assert view == sl.VIEW.LEFT
            bgra = np.full((HEIGHT, WIDTH, 4), self.k % 256, np.uint8)
            bgra[..., 3] = 255
            mat.data = bgra
            return sl.ERROR_CODE.SUCCESS

        def retrieve_measure(self, mat: Mat, measure) -> str:
            assert measure == sl.MEASURE.DEPTH and self.init.coordinate_units == sl.UNIT.METER
            depth = _depth_m()
            depth[0, 0] = np.nan
            mat.data = depth
            return sl.ERROR_CODE.SUCCESS

        def close(self) -> None:
            self.is_open = False

    sl.InitParameters, sl.Mat, sl.Camera = InitParameters, Mat, Camera
    sl.RuntimeParameters = lambda: SimpleNamespace()
    return sl


def install(monkeypatch, name: str) -> types.ModuleType:
    """Put the fake ``pyrealsense2`` or ``pyzed.sl`` into ``sys.modules`` for this test."""
    if name == "pyrealsense2":
        module = make_pyrealsense2()
        monkeypatch.setitem(sys.modules, "pyrealsense2", module)
        return module
    module = make_pyzed_sl()
    package = types.ModuleType("pyzed")
    package.sl = module
    monkeypatch.setitem(sys.modules, "pyzed", package)
    monkeypatch.setitem(sys.modules, "pyzed.sl", module)
    return module
