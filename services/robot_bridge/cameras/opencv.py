"""``opencv`` cameras: ``cv2.VideoCapture`` over a V4L2 device, an RTSP/HTTP stream or a video file.

RGB only (no depth). Intrinsics come from the calibration file when it has them, else a pinhole
guess from the frame size and ``horizontal_fov_deg`` (:func:`~.base.default_intrinsics`). A video
file replays at its own frame rate (``realtime``), once or in a loop (``loop``).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Literal

import cv2
import numpy as np
from pydantic import Field, model_validator

from .base import CameraDevice, CameraEnded, CameraError, DeviceFrame, Params

_BACKENDS = {"any": cv2.CAP_ANY, "v4l2": cv2.CAP_V4L2, "ffmpeg": cv2.CAP_FFMPEG, "gstreamer": cv2.CAP_GSTREAMER}
_STREAM_PREFIXES = ("rtsp://", "rtsps://", "http://", "https://", "udp://", "tcp://", "/dev/")
_DEFAULT_FILE_FPS = 30.0


class OpenCVParams(Params):
    """``source``: a V4L2 index (``0``) or path (``/dev/video2``), a stream URL (``rtsp://…``,
    ``http://…``) or a video file. ``width``/``height``/``fps``/``fourcc`` are requests to a device
    or stream (it may deliver another size; intrinsics follow what it delivers)."""

    source: int | str
    width: Annotated[int, Field(gt=0)] | None = None
    height: Annotated[int, Field(gt=0)] | None = None
    fps: Annotated[float, Field(gt=0)] | None = None
    fourcc: Annotated[str, Field(min_length=4, max_length=4)] | None = None  # e.g. MJPG for USB cameras
    backend: Literal["any", "v4l2", "ffmpeg", "gstreamer"] = "any"
    loop: bool = False  # a video file starts again at its end (else the camera ends there)
    realtime: bool = True  # a video file is paced at its frame rate (else as fast as it decodes)
    horizontal_fov_deg: Annotated[float, Field(gt=0, lt=180)] = 60.0  # for the intrinsics guess (degrees)

    @model_validator(mode="after")
    def _file_exists(self) -> OpenCVParams:
        if self.is_file and not Path(str(self.source)).expanduser().is_file():
            raise ValueError(
                f"source {self.source!r} is neither a device (index, /dev/videoN), a stream URL nor an existing "
                "video file; give one of those"
            )
        return self

    @property
    def is_file(self) -> bool:
        return isinstance(self.source, str) and not self.source.startswith(_STREAM_PREFIXES)


class OpenCVCamera(CameraDevice):
    kind = "opencv"
    Params = OpenCVParams

    def __init__(self, params: OpenCVParams) -> None:
        super().__init__(params)
        self.params: OpenCVParams = params
        self._capture: cv2.VideoCapture | None = None
        self._period_s = 0.0
        self._next_at = 0.0

    def describe(self) -> str:
        return f"opencv {self.params.source}"

    def open(self) -> None:
        p = self.params
        source = str(Path(p.source).expanduser()) if p.is_file else p.source
        capture = cv2.VideoCapture(source, _BACKENDS[p.backend])
        if not capture.isOpened():
            capture.release()
            raise CameraError(f"cv2.VideoCapture cannot open {p.source!r} (absent, busy, or no codec for it)")
        if not p.is_file:
            if p.fourcc:
                capture.set(cv2.CAP_PROP_FOURCC, cv2.VideoWriter_fourcc(*p.fourcc))
            for prop, value in ((cv2.CAP_PROP_FRAME_WIDTH, p.width), (cv2.CAP_PROP_FRAME_HEIGHT, p.height)):
                if value is not None:
                    capture.set(prop, value)
            if p.fps is not None:
                capture.set(cv2.CAP_PROP_FPS, p.fps)
            self._period_s = 0.0
        else:
            fps = capture.get(cv2.CAP_PROP_FPS)
            fps = fps if np.isfinite(fps) and fps > 0 else _DEFAULT_FILE_FPS
            self._period_s = 1.0 / fps if p.realtime else 0.0
        self._next_at = time.monotonic()
        self._capture = capture

    def _grab(self) -> np.ndarray | None:
        assert self._capture is not None
        ok, bgr = self._capture.read()
        return bgr if ok and bgr is not None else None

    def read(self) -> DeviceFrame:
        if self._capture is None:
            raise CameraError("the camera is not open")
        if self._period_s:
            wait = self._next_at - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            self._next_at = max(self._next_at + self._period_s, time.monotonic() - self._period_s)
        bgr = self._grab()
        if bgr is None and self.params.is_file:
            if not self.params.loop:
                raise CameraEnded(f"the video file {self.params.source} ended (set loop: true to replay it)")
            self._capture.set(cv2.CAP_PROP_POS_FRAMES, 0)
            bgr = self._grab()
        if bgr is None:
            raise CameraError(f"no frame from {self.params.source!r} (the device or stream stopped)")
        if bgr.ndim == 2:
            return DeviceFrame(rgb=cv2.cvtColor(bgr, cv2.COLOR_GRAY2RGB))
        return DeviceFrame(rgb=cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))

    def intrinsics(self) -> None:
        return None

    def close(self) -> None:
        if self._capture is not None:
            self._capture.release()
            self._capture = None
