"""A fake depth camera device (RealSense/ZED-style) for the camera contract tests: no hardware.

``FakeDepthCamera`` follows :class:`~services.robot_bridge.cameras.base.CameraDevice`: it reports
its own intrinsics after ``open`` (as RealSense and ZED do) and gives RGB + depth in metres at
``fps``. Frame ``k`` is a uniform image of grey level ``k % 256`` over a depth ramp from
``near_m`` (left column) to ``far_m`` (right), with one NaN pixel (an unknown depth) at (0, 0).

Faults, for the drop/stall tests: ``fail_opens`` (the first N opens raise ``CameraError``),
``drop_after`` (the read after N frames raises ``CameraError`` once: an unplugged cable), and
``stall`` (a ``threading.Event``: while set, ``read`` blocks, as a stalled stream does).
"""

from __future__ import annotations

import threading
import time

import numpy as np
from pigey_protocol.messages.common import CameraIntrinsics

from services.robot_bridge.cameras.base import CameraDevice, CameraError, DeviceFrame, Params


class FakeDepthParams(Params):
    width: int = 32
    height: int = 24
    fps: float = 50.0


class FakeDepthCamera(CameraDevice):
    kind = "fake_depth"
    Params = FakeDepthParams

    def __init__(
        self,
        width: int = 32,
        height: int = 24,
        fps: float = 50.0,
        *,
        near_m: float = 0.5,
        far_m: float = 1.5,
        fail_opens: int = 0,
        drop_after: int | None = None,
    ) -> None:
        super().__init__(FakeDepthParams(width=width, height=height, fps=fps))
        self.width, self.height, self.period_s = width, height, 1.0 / fps
        self.near_m, self.far_m = near_m, far_m
        self.fail_opens = fail_opens
        self.drop_after = drop_after
        self.stall = threading.Event()
        self.opens = 0
        self.frames = 0
        self.is_open = False

    def describe(self) -> str:
        return "fake depth camera"

    @property
    def has_depth(self) -> bool:
        return True

    def open(self) -> None:
        self.opens += 1
        if self.opens <= self.fail_opens:
            raise CameraError(f"fake open failure {self.opens}")
        self.is_open = True

    def read(self) -> DeviceFrame:
        if not self.is_open:
            raise CameraError("not open")
        time.sleep(self.period_s)
        while self.stall.is_set():
            time.sleep(0.01)
        if self.drop_after is not None and self.frames == self.drop_after:
            self.drop_after = None
            raise CameraError("fake cable pulled")
        rgb = np.full((self.height, self.width, 3), self.frames % 256, np.uint8)
        depth = np.tile(np.linspace(self.near_m, self.far_m, self.width, dtype=np.float32), (self.height, 1))
        depth[0, 0] = np.nan
        self.frames += 1
        return DeviceFrame(rgb=rgb, depth=depth)

    def intrinsics(self) -> CameraIntrinsics | None:
        if not self.is_open:
            return None
        return CameraIntrinsics(width=self.width, height=self.height, fx=30.0, fy=31.0, cx=15.5, cy=11.5)

    def close(self) -> None:
        self.is_open = False
