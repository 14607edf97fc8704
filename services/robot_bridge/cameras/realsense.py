"""``realsense`` cameras: Intel RealSense D4xx through ``pyrealsense2`` (imported lazily).

RGB (``rgb8``) with depth aligned to the colour stream (``rs.align``), in metres
(``z16 * depth_scale``), 0 where unknown; intrinsics from the colour stream profile.

Install: ``.venv/bin/python -m pip install pyrealsense2==2.59.1.11053`` (Linux also needs libusb-1.0:
``apt-get install libusb-1.0-0``) and Intel's udev rules for non-root access.
"""

from __future__ import annotations

from typing import Annotated, Any

import numpy as np
from pigey_protocol.messages.common import CameraIntrinsics
from pydantic import Field

from .base import CameraDependencyMissing, CameraDevice, CameraError, DeviceFrame, Params

INSTALL = (
    "install it with `.venv/bin/python -m pip install pyrealsense2==2.59.1.11053` (Linux also needs libusb-1.0: "
    "`apt-get install libusb-1.0-0`), or use another camera kind"
)


def import_pyrealsense2() -> Any:
    """The ``pyrealsense2`` module, or :class:`CameraDependencyMissing` saying how to install it."""
    try:
        import pyrealsense2
    except ImportError as exc:
        raise CameraDependencyMissing(f"camera kind realsense needs pyrealsense2 ({exc}); {INSTALL}") from None
    return pyrealsense2


class RealSenseParams(Params):
    serial: str | None = None  # the camera's serial number (rs-enumerate-devices); None: the first one
    width: Annotated[int, Field(gt=0)] = 640
    height: Annotated[int, Field(gt=0)] = 480
    fps: Annotated[int, Field(gt=0)] = 30
    depth: bool = True  # stream depth (aligned to colour)
    timeout_ms: Annotated[int, Field(gt=0)] = 1000  # one wait_for_frames


class RealSenseCamera(CameraDevice):
    kind = "realsense"
    Params = RealSenseParams

    def __init__(self, params: RealSenseParams) -> None:
        super().__init__(params)
        self.params: RealSenseParams = params
        self._pipeline: Any = None
        self._align: Any = None
        self._depth_scale = 0.001
        self._intrinsics: CameraIntrinsics | None = None

    @classmethod
    def check(cls) -> None:
        import_pyrealsense2()

    def describe(self) -> str:
        return f"realsense {'serial ' + self.params.serial if self.params.serial else '(first found)'}"

    @property
    def has_depth(self) -> bool:
        return self.params.depth

    def open(self) -> None:
        rs = import_pyrealsense2()
        p = self.params
        pipeline, config = rs.pipeline(), rs.config()
        if p.serial:
            config.enable_device(p.serial)
        config.enable_stream(rs.stream.color, p.width, p.height, rs.format.rgb8, p.fps)
        if p.depth:
            config.enable_stream(rs.stream.depth, p.width, p.height, rs.format.z16, p.fps)
        try:
            profile = pipeline.start(config)
            if p.depth:
                self._depth_scale = float(profile.get_device().first_depth_sensor().get_depth_scale())
            stream = profile.get_stream(rs.stream.color).as_video_stream_profile().get_intrinsics()
        except RuntimeError as exc:
            raise CameraError(f"RealSense did not start ({exc}); is it plugged in (USB 3) and not in use?") from None
        self._intrinsics = CameraIntrinsics(
            width=int(stream.width),
            height=int(stream.height),
            fx=float(stream.fx),
            fy=float(stream.fy),
            cx=float(stream.ppx),
            cy=float(stream.ppy),
        )
        self._align = rs.align(rs.stream.color) if p.depth else None
        self._pipeline = pipeline

    def read(self) -> DeviceFrame:
        if self._pipeline is None:
            raise CameraError("the camera is not open")
        try:
            frames = self._pipeline.wait_for_frames(self.params.timeout_ms)
            if self._align is not None:
                frames = self._align.process(frames)
            color = frames.get_color_frame()
            depth = frames.get_depth_frame() if self._align is not None else None
            if not color or (self._align is not None and not depth):
                raise CameraError("RealSense gave a frame set without colour or depth")
            rgb = np.asanyarray(color.get_data()).copy()
            metres = None
            if depth is not None:
                metres = np.asanyarray(depth.get_data()).astype(np.float32) * np.float32(self._depth_scale)
        except RuntimeError as exc:
            raise CameraError(f"RealSense read failed ({exc})") from None
        return DeviceFrame(rgb=rgb, depth=metres)

    def intrinsics(self) -> CameraIntrinsics | None:
        return self._intrinsics

    def close(self) -> None:
        if self._pipeline is not None:
            try:
                self._pipeline.stop()
            except RuntimeError:
                pass
            self._pipeline = None
