"""Cameras for a real robot: configured kinds (OpenCV, RealSense, ZED), a rig read on the
workstation, and hand-eye calibration. See docs/cameras.md."""

from .base import (
    CameraConfigError,
    CameraDependencyMissing,
    CameraDevice,
    CameraError,
    CameraSource,
    CameraUnavailable,
    DeviceFrame,
)
from .config import CameraConfig, load_calibration, load_camera_config
from .kinds import CAMERA_KINDS
from .rig import Camera, CameraRig

__all__ = [
    "CAMERA_KINDS",
    "Camera",
    "CameraConfig",
    "CameraConfigError",
    "CameraDependencyMissing",
    "CameraDevice",
    "CameraError",
    "CameraRig",
    "CameraSource",
    "CameraUnavailable",
    "DeviceFrame",
    "load_calibration",
    "load_camera_config",
]
