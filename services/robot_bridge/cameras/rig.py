"""A camera rig: the configured cameras, each read continuously by its own thread, as one :class:`CameraSource`.

Why a thread per camera: a device read blocks (a frame period; a stalled RTSP stream for
seconds), and V4L2/RTSP buffers go stale when nobody reads them. The thread keeps the newest frame;
a caller asks for a frame captured *after* its request (a fresh one, at most about one frame period
away) and waits at most ``read_timeout_s``, then gets :class:`~.base.CameraUnavailable` naming the
camera and its last error. The control path never waits longer than that on a camera.

A camera that drops (unplugged, stream lost, SDK error) is closed and reopened every
``reconnect_s`` by its thread; the drop and the recovery are logged once each, and reads fail with
``unavailable`` (retryable) meanwhile. Nothing a camera does ends the bridge.

Extrinsics: a ``mount: base`` camera's frames carry camera-to-base from its calibration; a
``mount: gripper`` camera's carry camera-to-gripper (:meth:`CameraSource.gripper_mounted`), and
the robot composes it with ``ee_pose``. Uncalibrated cameras (allowed for ``pigey calibrate``)
carry the identity, and a warning is logged when the rig starts.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Mapping

import cv2
import numpy as np
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Pose

from .base import (
    CameraDevice,
    CameraEnded,
    CameraSource,
    CameraUnavailable,
    DeviceFrame,
    default_intrinsics,
    frame_of,
    pose_from_matrix,
)
from .config import CameraConfig, CameraSpec, load_camera_config

log = logging.getLogger("pigey.robot_bridge.cameras")

_JOIN_S = 3.0
_NOT_STARTED = "not opened yet"


class Camera:
    """One camera: its device read on a daemon thread, the newest frame kept, reads bounded by ``read_timeout_s``."""

    def __init__(
        self,
        spec: CameraSpec,
        device: CameraDevice,
        *,
        read_timeout_s: float = 1.0,
        reconnect_s: float = 1.0,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.spec = spec
        self.name = spec.name
        self.device = device
        self.read_timeout_s = float(read_timeout_s)
        self._reconnect_s = float(reconnect_s)
        self._clock = clock
        calibration = spec.calibration
        self.mount = calibration.mount if calibration is not None else "base"
        self.extrinsic: Pose = (
            pose_from_matrix(calibration.matrix()) if calibration is not None else Pose(position=(0.0, 0.0, 0.0))
        )
        self._cond = threading.Condition()
        self._seq = 0
        self._latest: tuple[DeviceFrame, float] | None = None
        self._intrinsics: CameraIntrinsics | None = None
        self._undistort: tuple[np.ndarray, np.ndarray] | None = None
        self._error: str | None = _NOT_STARTED
        self._ended = False
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"camera {self.name}", daemon=True)

    # -- reader thread -----------------------------------------------------------------------

    def start(self) -> Camera:
        self._thread.start()
        return self

    def _set_error(self, message: str, ended: bool = False) -> None:
        with self._cond:
            previous = self._error
            self._error, self._ended = message, self._ended or ended
            self._cond.notify_all()
        if message != previous:  # each drop and each new failure once, not every reconnect attempt
            log.warning("camera %s (%s) is down: %s", self.name, self.device.describe(), message)

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self.device.open()
                while not self._stop.is_set():
                    self._publish(self.device.read())
            except CameraEnded as exc:
                self._set_error(str(exc), ended=True)
                return
            except Exception as exc:  # any SDK failure: report it, reopen; a camera never ends the bridge
                self._set_error(f"{type(exc).__name__}: {exc}")
            finally:
                try:
                    self.device.close()
                except Exception as exc:  # a failing close must not stop the reconnects
                    log.debug("camera %s: close failed: %s", self.name, exc)
            self._stop.wait(self._reconnect_s)

    def _resolve_intrinsics(self, width: int, height: int) -> CameraIntrinsics:
        """The device's intrinsics, else the calibration's (sizes must match), else the FOV guess."""
        own = self.device.intrinsics()
        if own is not None:
            return own
        calibration = self.spec.calibration
        if calibration is not None and calibration.intrinsics is not None:
            k = calibration.intrinsics
            if (k.width, k.height) != (width, height):
                raise ValueError(
                    f"its calibration's intrinsics are for {k.width}x{k.height} but it delivers {width}x{height}; "
                    "set params width/height to the calibrated size or recalibrate"
                )
            intrinsics = CameraIntrinsics(width=width, height=height, fx=k.fx, fy=k.fy, cx=k.cx, cy=k.cy)
            if calibration.distortion and any(calibration.distortion):
                matrix = np.array([[k.fx, 0, k.cx], [0, k.fy, k.cy], [0, 0, 1]], dtype=np.float64)
                self._undistort = cv2.initUndistortRectifyMap(
                    matrix, np.asarray(calibration.distortion), None, matrix, (width, height), cv2.CV_32FC1
                )
            return intrinsics
        fov = getattr(self.spec.params, "horizontal_fov_deg", 60.0)
        return default_intrinsics(width, height, fov)

    def _publish(self, frame: DeviceFrame) -> None:
        now = self._clock()
        height, width = frame.rgb.shape[:2]
        if self._intrinsics is None or (self._intrinsics.width, self._intrinsics.height) != (width, height):
            self._intrinsics = self._resolve_intrinsics(width, height)
        if self._undistort is not None:
            map_x, map_y = self._undistort
            rgb = cv2.remap(frame.rgb, map_x, map_y, cv2.INTER_LINEAR)
            depth = None if frame.depth is None else cv2.remap(frame.depth, map_x, map_y, cv2.INTER_NEAREST)
            frame = DeviceFrame(rgb=rgb, depth=depth)
        with self._cond:
            recovered = self._error is not None and self._seq > 0
            self._latest, self._error = (frame, now), None
            self._seq += 1
            self._cond.notify_all()
        if recovered:
            log.info("camera %s (%s) is back", self.name, self.device.describe())

    # -- callers -----------------------------------------------------------------------------

    def mark(self) -> int:
        """The frame counter now: :meth:`frame_after` waits for a frame newer than this."""
        with self._cond:
            return self._seq

    def frame_after(self, mark: int, depth: bool, deadline: float) -> CameraFrame:
        """The first frame captured after ``mark``, waiting until ``deadline`` (``clock`` seconds)."""
        with self._cond:
            while self._seq == mark and not self._ended:
                remaining = deadline - self._clock()
                if remaining <= 0:
                    break
                self._cond.wait(remaining)
            if self._seq == mark or self._latest is None:
                reason = self._error or "no frame yet"
                raise CameraUnavailable(
                    f"camera {self.name!r} ({self.device.describe()}) gave no frame within {self.read_timeout_s:g} s"
                    f" ({reason}); check that it is connected and not used by another program"
                )
            frame, captured = self._latest
            intrinsics = self._intrinsics
        assert intrinsics is not None
        return frame_of(frame.rgb, frame.depth if depth else None, intrinsics, self.extrinsic, captured)

    def read(self, depth: bool = False, timeout_s: float | None = None) -> CameraFrame:
        """A fresh frame, waiting at most ``timeout_s`` (default ``read_timeout_s``)."""
        timeout = self.read_timeout_s if timeout_s is None else timeout_s
        return self.frame_after(self.mark(), depth, self._clock() + timeout)

    def intrinsics(self) -> CameraIntrinsics | None:
        """Known once a frame arrived."""
        with self._cond:
            return self._intrinsics

    def status(self) -> str | None:
        """None while frames arrive, else the last error."""
        with self._cond:
            return self._error

    def is_down(self) -> bool:
        """It failed (opening, reading or ended) and has delivered nothing since; False while it is still starting."""
        with self._cond:
            return self._error not in (None, _NOT_STARTED)

    def close(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(_JOIN_S)


class CameraRig(CameraSource):
    """Configured cameras as one :class:`CameraSource` (see the module docstring)."""

    def __init__(self, cameras: list[Camera]) -> None:
        if len({c.name for c in cameras}) != len(cameras):
            raise ValueError("camera names must be unique")
        self.cameras: dict[str, Camera] = {c.name: c for c in cameras}

    @classmethod
    def from_config(
        cls,
        config: CameraConfig,
        devices: Mapping[str, CameraDevice] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> CameraRig:
        """Start every camera of ``config``; ``devices`` replaces a camera's device (tests).

        Raises :class:`~.base.CameraDependencyMissing` for a kind whose SDK is missing. A camera
        that cannot be opened does not stop the rig: its reads fail until it opens.
        """
        devices = dict(devices or {})
        built = []
        for spec in config.cameras:
            if spec.name not in devices:
                spec.device.check()
                devices[spec.name] = spec.device(spec.params)
            if spec.calibration is None:
                log.warning(
                    "camera %s has no calibration: its frames carry an identity extrinsic; run pigey calibrate",
                    spec.name,
                )
            built.append(
                Camera(
                    spec,
                    devices[spec.name],
                    read_timeout_s=config.read_timeout_s,
                    reconnect_s=config.reconnect_s,
                    clock=clock,
                )
            )
        for camera in built:
            camera.start()
        return cls(built)

    @classmethod
    def from_file(cls, path: str) -> CameraRig:
        return cls.from_config(load_camera_config(path))

    def names(self) -> list[str]:
        return list(self.cameras)

    def frames(self, names: list[str] | None, depth: bool) -> dict[str, CameraFrame]:
        """Fresh frames. Named cameras must all answer (else ``unavailable``); with ``names=None`` the
        cameras that are down are left out at once (logged by their thread), and only none answering fails."""
        strict = names is not None
        wanted = list(self.cameras) if names is None else list(names)
        unknown = [n for n in wanted if n not in self.cameras]
        if unknown:
            raise ValueError(f"unknown camera {unknown[0]!r}; cameras: {', '.join(self.cameras)}")
        marks = {n: self.cameras[n].mark() for n in wanted}  # one instant for every camera
        out: dict[str, CameraFrame] = {}
        failures: list[CameraUnavailable] = []
        for name in wanted:
            camera = self.cameras[name]
            if not strict and camera.is_down():  # known down: do not make every observation wait for it
                failures.append(CameraUnavailable(f"camera {name!r} is down ({camera.status()})"))
                continue
            try:
                out[name] = camera.frame_after(marks[name], depth, camera._clock() + camera.read_timeout_s)
            except CameraUnavailable as exc:
                if strict:
                    raise
                failures.append(exc)
        if wanted and not out and failures:
            raise failures[0]
        return out

    def info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        """Intrinsics of the cameras that delivered a frame (each waits up to its read timeout for a
        first one), and the extrinsics of the base-mounted cameras."""
        intrinsics: dict[str, CameraIntrinsics] = {}
        for name, camera in self.cameras.items():
            known = camera.intrinsics()
            if known is None:
                try:
                    known = camera.read().intrinsics
                except CameraUnavailable:
                    continue
            intrinsics[name] = known
        fixed = {n: c.extrinsic for n, c in self.cameras.items() if c.mount == "base"}
        return intrinsics, fixed

    def gripper_mounted(self) -> frozenset[str]:
        return frozenset(n for n, c in self.cameras.items() if c.mount == "gripper")

    def status(self) -> dict[str, str | None]:
        """Per camera: None while it delivers frames, else its last error."""
        return {n: c.status() for n, c in self.cameras.items()}

    def close(self) -> None:
        for camera in self.cameras.values():
            camera.close()
