"""``zed`` cameras: Stereolabs ZED 2 / ZED Mini / ZED X (DROID's cameras) through ``pyzed`` (imported lazily).

The left rectified image as RGB, depth (``MEASURE.DEPTH``) in metres, 0 where unknown, and the
left camera's intrinsics from ``get_camera_information()``. ``svo_file`` replays a ZED recording.

Install: ``pyzed`` is not on PyPI. Install the ZED SDK (stereolabs.com/developers, needs CUDA),
then its Python wrapper into this venv: ``.venv/bin/python /usr/local/zed/get_python_api.py``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pigey_protocol.messages.common import CameraIntrinsics
from pydantic import Field

from .base import CameraDependencyMissing, CameraDevice, CameraEnded, CameraError, DeviceFrame, Params

INSTALL = (
    "pyzed is not on PyPI: install the ZED SDK (https://www.stereolabs.com/developers, needs CUDA), then its Python "
    "wrapper into this venv with `.venv/bin/python /usr/local/zed/get_python_api.py`, or use another camera kind"
)


def import_pyzed() -> Any:
    """The ``pyzed.sl`` module, or :class:`CameraDependencyMissing` saying how to install it."""
    try:
        import pyzed.sl as sl
    except ImportError as exc:
        raise CameraDependencyMissing(
            f"camera kind zed needs pyzed, the ZED SDK's Python API ({exc}); {INSTALL}"
        ) from None
    return sl


class ZedParams(Params):
    serial: int | None = None  # the camera's serial number; None: the first one
    svo_file: str | None = None  # replay a .svo recording instead of a live camera
    resolution: Literal["HD2K", "HD1080", "HD1200", "HD720", "SVGA", "VGA", "AUTO"] = "HD720"
    fps: Annotated[int, Field(gt=0)] = 15
    depth_mode: Literal["NONE", "PERFORMANCE", "QUALITY", "ULTRA", "NEURAL", "NEURAL_PLUS"] = "PERFORMANCE"


class ZedCamera(CameraDevice):
    kind = "zed"
    Params = ZedParams

    def __init__(self, params: ZedParams) -> None:
        super().__init__(params)
        self.params: ZedParams = params
        self._sl: Any = None
        self._camera: Any = None
        self._intrinsics: CameraIntrinsics | None = None

    @classmethod
    def check(cls) -> None:
        import_pyzed()

    def describe(self) -> str:
        p = self.params
        return (
            f"zed {'svo ' + p.svo_file if p.svo_file else 'serial ' + str(p.serial) if p.serial else '(first found)'}"
        )

    @property
    def has_depth(self) -> bool:
        return self.params.depth_mode != "NONE"

    def open(self) -> None:
        sl = self._sl = import_pyzed()
        p = self.params
        init = sl.InitParameters()
        init.camera_resolution = getattr(sl.RESOLUTION, p.resolution)
        init.camera_fps = p.fps
        init.depth_mode = getattr(sl.DEPTH_MODE, p.depth_mode)
        init.coordinate_units = sl.UNIT.METER
        if p.svo_file:
            init.set_from_svo_file(p.svo_file)
        elif p.serial is not None:
            init.set_from_serial_number(p.serial)
        camera = sl.Camera()
        status = camera.open(init)
        if status != sl.ERROR_CODE.SUCCESS:
            camera.close()
            raise CameraError(f"the ZED camera did not open ({status}); is it plugged in and not in use?")
        info = camera.get_camera_information()
        configuration = getattr(info, "camera_configuration", info)  # SDK 4+ / SDK 3
        left = configuration.calibration_parameters.left_cam
        resolution = getattr(configuration, "resolution", None) or info.camera_resolution
        self._intrinsics = CameraIntrinsics(
            width=int(resolution.width),
            height=int(resolution.height),
            fx=float(left.fx),
            fy=float(left.fy),
            cx=float(left.cx),
            cy=float(left.cy),
        )
        self._runtime, self._image, self._depth = sl.RuntimeParameters(), sl.Mat(), sl.Mat()
        self._camera = camera

    def read(self) -> DeviceFrame:
        if self._camera is None:
            raise CameraError("the camera is not open")
        sl = self._sl
        status = self._camera.grab(self._runtime)
        if status == getattr(sl.ERROR_CODE, "END_OF_SVOFILE_REACHED", object()):
            raise CameraEnded(f"the ZED recording {self.params.svo_file} ended")
        if status != sl.ERROR_CODE.SUCCESS:
            raise CameraError(f"ZED grab failed ({status})")
        self._camera.retrieve_image(self._image, sl.VIEW.LEFT)
        bgra = np.asarray(self._image.get_data())
        rgb = np.ascontiguousarray(bgra[:, :, 2::-1])
        depth = None
        if self.has_depth:
            self._camera.retrieve_measure(self._depth, sl.MEASURE.DEPTH)
            depth = np.array(self._depth.get_data(), dtype=np.float32)
        return DeviceFrame(rgb=rgb, depth=depth)

    def intrinsics(self) -> CameraIntrinsics | None:
        return self._intrinsics

    def close(self) -> None:
        if self._camera is not None:
            self._camera.close()
            self._camera = None
