"""The camera contracts: :class:`CameraSource` (what a robot backend reads) and :class:`CameraDevice`
(one physical camera kind: OpenCV, RealSense, ZED), their errors, and the frame maths they share.

Frames: the camera's optical frame is OpenCV's (x right, y down, z forward), as the simulator's.
Units: metres, pixels, seconds (``time.monotonic``, like :class:`~services.robot_bridge.droid.DroidRobot`'s
state). Depth is float32 metres along the optical axis, 0 where unknown.
"""

from __future__ import annotations

import abc
import dataclasses
from typing import ClassVar

import numpy as np
from pigey_protocol.errors import Unavailable
from pigey_protocol.frames import quaternion_matrix
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Pose
from pydantic import BaseModel, ConfigDict

from pigey.errors import ConfigError

# -- errors ----------------------------------------------------------------------------------


class CameraConfigError(ConfigError):
    """The camera configuration (file, calibration, parameters) is invalid; the message names what to fix."""


class CameraDependencyMissing(CameraConfigError):
    """A camera kind's SDK (pyrealsense2, pyzed) is not installed; the message says how to install it."""


class CameraUnavailable(Unavailable):
    """A camera gave no fresh frame in time, dropped, or cannot be opened (an ``unavailable`` reply,
    retryable): the message names the camera and its last error."""


class CameraError(Exception):
    """A device failed to open or read; the reader reopens it (raised by :class:`CameraDevice` only)."""


class CameraEnded(CameraError):
    """A recording reached its end (no ``loop``): the reader stops for good."""


# -- the contracts ---------------------------------------------------------------------------


class CameraSource(abc.ABC):
    """Cameras read on the workstation (DROID's ZED cameras are not on the NUC)."""

    @abc.abstractmethod
    def frames(self, names: list[str] | None, depth: bool) -> dict[str, CameraFrame]:
        """Frames of the named cameras (all when ``names`` is None), depth when asked and the camera has it.

        Raise ``ValueError`` naming the known cameras for an unknown name, and
        :class:`~pigey_protocol.errors.Unavailable` for a named camera that gives no frame in time.
        ``camera_to_base`` of a camera in :meth:`gripper_mounted` is its pose in the *gripper* frame
        (the ``RobotState.ee_pose`` frame); the robot composes it with the gripper pose.
        """

    @abc.abstractmethod
    def info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        """Intrinsics of every camera, and extrinsics (camera in base frame) of the fixed ones."""

    def gripper_mounted(self) -> frozenset[str]:
        """Cameras that move with the gripper (their extrinsic is camera-to-gripper); default none."""
        return frozenset()

    def close(self) -> None:  # noqa: B027 - optional: a source holding nothing need not override
        """Release the cameras (idempotent)."""


@dataclasses.dataclass(frozen=True)
class DeviceFrame:
    """One capture: ``rgb`` (H, W, 3) uint8 and, from a depth camera, ``depth`` (H, W) float32 metres."""

    rgb: np.ndarray
    depth: np.ndarray | None = None


class CameraDevice(abc.ABC):
    """One physical camera of a registered kind, built from its validated ``Params``.

    ``open`` and ``read`` run on the camera's reader thread only. ``read`` may block (a frame
    period, a stalled stream): the reader thread absorbs it and callers time out instead.
    Errors are :class:`CameraError` (the reader closes and reopens the device), :class:`CameraEnded`
    (stop), or :class:`CameraDependencyMissing` from :meth:`check` (a configuration error at build).
    """

    kind: ClassVar[str]
    Params: ClassVar[type[BaseModel]]

    def __init__(self, params: BaseModel) -> None:
        self.params = params

    @classmethod  # noqa: B027 - kinds without an SDK to import need nothing
    def check(cls) -> None:
        """Raise :class:`CameraDependencyMissing` when the kind's SDK cannot be imported (at build)."""

    @abc.abstractmethod
    def describe(self) -> str:
        """What this device is, for messages: ``"opencv /dev/video0"``, ``"realsense serial 123"``."""

    @abc.abstractmethod
    def open(self) -> None:
        """Start streaming; :class:`CameraError` when the device is absent or busy."""

    @abc.abstractmethod
    def read(self) -> DeviceFrame:
        """The next frame (blocks up to about a frame period)."""

    @abc.abstractmethod
    def intrinsics(self) -> CameraIntrinsics | None:
        """The device's own intrinsics after :meth:`open` (RealSense, ZED), or None (OpenCV: from the
        calibration file or a field-of-view default)."""

    @property
    def has_depth(self) -> bool:
        """Whether frames carry depth."""
        return False

    @abc.abstractmethod
    def close(self) -> None:
        """Stop streaming (idempotent, also after a failed open)."""


class Params(BaseModel):
    """Base of each kind's parameters: unknown keys are refused."""

    model_config = ConfigDict(extra="forbid", frozen=True)


# -- frame maths -----------------------------------------------------------------------------


def default_intrinsics(width: int, height: int, horizontal_fov_deg: float) -> CameraIntrinsics:
    """A pinhole guess for an uncalibrated camera: square pixels, centred principal point,
    fx = fy = (width / 2) / tan(fov / 2)."""
    f = (width / 2) / np.tan(np.deg2rad(horizontal_fov_deg) / 2)
    return CameraIntrinsics(width=width, height=height, fx=float(f), fy=float(f), cx=width / 2, cy=height / 2)


def matrix_quaternion(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z), w >= 0, of a (3, 3) rotation matrix (Shepperd's method)."""
    m = np.asarray(rotation, dtype=np.float64)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = np.array([0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s])
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = np.zeros(4)
        q[0] = (m[k, j] - m[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + k] = (m[k, i] + m[i, k]) / s
    q /= np.linalg.norm(q)
    if q[0] < 0:
        q = -q
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


def pose_from_matrix(matrix: np.ndarray) -> Pose:
    """A (4, 4) rigid transform (metres) as a :class:`Pose`."""
    matrix = np.asarray(matrix, dtype=np.float64)
    return Pose(position=tuple(float(v) for v in matrix[:3, 3]), quaternion_wxyz=matrix_quaternion(matrix[:3, :3]))


def matrix_from_pose(pose: Pose) -> np.ndarray:
    """A :class:`Pose` as a (4, 4) rigid transform (metres)."""
    out = np.eye(4)
    out[:3, :3] = quaternion_matrix(pose.quaternion_wxyz)
    out[:3, 3] = pose.position
    return out


def check_rigid(matrix: object, what: str, tolerance: float = 1e-3) -> np.ndarray:
    """``matrix`` as a (4, 4) float array if it is a rigid transform (orthonormal rotation, det +1,
    last row 0 0 0 1, within ``tolerance``), else :class:`CameraConfigError` naming ``what``."""
    try:
        m = np.asarray(matrix, dtype=np.float64)
    except (TypeError, ValueError):
        raise CameraConfigError(f"{what} must be a 4x4 matrix of numbers (metres)") from None
    if m.shape != (4, 4) or not np.all(np.isfinite(m)):
        raise CameraConfigError(f"{what} must be a 4x4 matrix of finite numbers (metres); got shape {m.shape}")
    rotation = m[:3, :3]
    if (
        np.max(np.abs(rotation.T @ rotation - np.eye(3))) > tolerance
        or abs(np.linalg.det(rotation) - 1.0) > tolerance
        or np.max(np.abs(m[3] - [0.0, 0.0, 0.0, 1.0])) > tolerance
    ):
        raise CameraConfigError(
            f"{what} is not a rigid transform (its 3x3 rotation must be orthonormal with det +1 and its last "
            "row 0 0 0 1); write camera-to-parent in metres, as pigey calibrate does"
        )
    return m


def frame_of(
    rgb: np.ndarray,
    depth: np.ndarray | None,
    intrinsics: CameraIntrinsics,
    camera_to_parent: Pose,
    time_s: float,
) -> CameraFrame:
    """A :class:`CameraFrame` with contiguous uint8 RGB and float32 depth (NaN and negatives -> 0 = unknown)."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    if depth is not None:
        depth = np.nan_to_num(np.asarray(depth, dtype=np.float32), nan=0.0, posinf=0.0, neginf=0.0)
        depth[depth < 0] = 0.0
        depth = np.ascontiguousarray(depth)
    return CameraFrame(
        rgb=rgb, depth=depth, intrinsics=intrinsics, camera_to_base=camera_to_parent, time_s=max(0.0, time_s)
    )
