"""The camera kinds a camera config may name: one explicit registry, ``kind`` -> device class.

A new kind is a :class:`~.base.CameraDevice` subclass with its ``Params`` model, added here. Its SDK
is imported when a camera of that kind is built (``check``/``open``), never at import.
"""

from __future__ import annotations

from .base import CameraDevice
from .opencv import OpenCVCamera
from .realsense import RealSenseCamera
from .zed import ZedCamera

CAMERA_KINDS: dict[str, type[CameraDevice]] = {
    OpenCVCamera.kind: OpenCVCamera,
    RealSenseCamera.kind: RealSenseCamera,
    ZedCamera.kind: ZedCamera,
}
