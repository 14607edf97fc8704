"""The camera configuration file (``PIGEY_CAMERA_CONFIG``) and calibration files, validated.

A camera config is YAML (or JSON) naming each camera, its kind (a key of
:data:`~services.robot_bridge.cameras.kinds.CAMERA_KINDS`), the kind's parameters and a
calibration (a file path relative to the config file, or the same mapping inline)::

    read_timeout_s: 1.0           # a read waits this long for a fresh frame, then fails (unavailable)
    cameras:
      exterior_1:
        kind: opencv
        params: {source: /dev/video0, width: 640, height: 480}
        calibration: exterior_1.calib.yaml
      wrist:
        kind: realsense
        params: {serial: "128422270000"}
        calibration: wrist.calib.yaml

A calibration file (what ``pigey calibrate`` writes)::

    camera: wrist                 # optional; must match the camera's name when given
    mount: gripper                # base: fixed camera; gripper: moves with the arm (ee_pose frame)
    camera_to_parent:             # 4x4, metres: the optical frame (x right, y down, z forward) in the parent
      - [1, 0, 0, 0.05]
      - [0, 1, 0, 0.0]
      - [0, 0, 1, 0.02]
      - [0, 0, 0, 1]
    intrinsics: {width: 640, height: 480, fx: 600, fy: 600, cx: 320, cy: 240}   # optional (opencv)
    distortion: [k1, k2, p1, p2, k3]                                            # optional (opencv)

Every error is one :class:`~services.robot_bridge.cameras.base.CameraConfigError` line naming the
file, the key and what to write instead.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import Field, ValidationError

from pigey.runtime.registry import choose

from .base import CameraConfigError, CameraDevice, Params, check_rigid
from .kinds import CAMERA_KINDS

Mount = Literal["base", "gripper"]
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class IntrinsicsModel(Params):
    """Pinhole intrinsics in pixels."""

    width: Annotated[int, Field(gt=0)]
    height: Annotated[int, Field(gt=0)]
    fx: Annotated[float, Field(gt=0)]
    fy: Annotated[float, Field(gt=0)]
    cx: float
    cy: float


class Calibration(Params):
    """One camera's calibration: its extrinsic, and optionally intrinsics and distortion (OpenCV kind)."""

    camera: str | None = None
    mount: Mount = "base"
    camera_to_parent: list[list[float]]  # (4, 4) metres; parent = robot base (base) or ee_pose frame (gripper)
    intrinsics: IntrinsicsModel | None = None
    distortion: list[float] | None = None  # OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6]])
    info: dict[str, Any] = {}  # provenance written by pigey calibrate (method, samples, residuals)

    def matrix(self) -> np.ndarray:
        return np.asarray(self.camera_to_parent, dtype=np.float64)


class CameraEntry(Params):
    kind: str
    params: dict[str, Any] = {}
    calibration: str | dict[str, Any] | None = None  # a file (relative to the config's folder) or inline


class RigFile(Params):
    cameras: dict[str, CameraEntry]
    read_timeout_s: Annotated[float, Field(gt=0)] = 1.0
    reconnect_s: Annotated[float, Field(gt=0)] = 1.0


@dataclasses.dataclass(frozen=True)
class CameraSpec:
    """One configured camera, validated: its device class and parameters, and its calibration."""

    name: str
    kind: str
    device: type[CameraDevice]
    params: Params
    calibration: Calibration | None  # None: uncalibrated (identity extrinsic; only for pigey calibrate)


@dataclasses.dataclass(frozen=True)
class CameraConfig:
    """A validated camera config: the cameras in file order and the read timing (seconds)."""

    cameras: tuple[CameraSpec, ...]
    read_timeout_s: float = 1.0
    reconnect_s: float = 1.0
    path: Path | None = None


def _where(loc: tuple) -> str:
    return ".".join(str(p) for p in loc) or "(top level)"


def _first_error(exc: ValidationError, prefix: str = "") -> str:
    error = exc.errors()[0]
    where = _where((*((prefix,) if prefix else ()), *error["loc"]))
    return f"{where}: {error['msg']}"


def _read_mapping(path: Path, what: str) -> dict:
    if not path.is_file():
        raise CameraConfigError(f"{what} {path} does not exist; give a YAML or JSON file (see docs/cameras.md)")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" at line {mark.line + 1}" if mark is not None else ""
        raise CameraConfigError(f"{what} {path} is not valid YAML/JSON{line}; fix its syntax") from None
    if not isinstance(data, dict):
        raise CameraConfigError(f"{what} {path} must be a mapping, not {type(data).__name__}; see docs/cameras.md")
    return data


def load_calibration(path: str | Path) -> Calibration:
    """A calibration file, validated (a rigid 4x4, a known mount)."""
    path = Path(path).expanduser()
    data = _read_mapping(path, "calibration file")
    try:
        calibration = Calibration.model_validate(data)
    except ValidationError as exc:
        raise CameraConfigError(f"calibration file {path}: {_first_error(exc)}") from None
    check_rigid(calibration.camera_to_parent, f"calibration file {path}: camera_to_parent")
    return calibration


def parse_camera_config(data: dict, base_dir: Path, source: str = "camera config") -> CameraConfig:
    """A camera config from its parsed mapping; relative calibration paths are relative to ``base_dir``."""
    try:
        rig = RigFile.model_validate(data)
    except ValidationError as exc:
        raise CameraConfigError(f"{source}: {_first_error(exc)}") from None
    if not rig.cameras:
        raise CameraConfigError(f"{source}: cameras is empty; name at least one camera (e.g. exterior_1, wrist)")
    specs = []
    for name, entry in rig.cameras.items():
        if not _NAME.match(name):
            raise CameraConfigError(
                f"{source}: camera name {name!r} must be a letter then letters, digits or _ (e.g. exterior_1)"
            )
        device = choose(CAMERA_KINDS, entry.kind, f"camera kind (cameras.{name}.kind in {source})", CameraConfigError)
        try:
            params = device.Params.model_validate(entry.params)
        except ValidationError as exc:
            raise CameraConfigError(f"{source}: {_first_error(exc, f'cameras.{name}.params')}") from None
        calibration = entry.calibration
        if isinstance(calibration, str):
            path = Path(calibration).expanduser()
            calibration = load_calibration(path if path.is_absolute() else base_dir / path)
        elif calibration is not None:
            try:
                calibration = Calibration.model_validate(calibration)
            except ValidationError as exc:
                raise CameraConfigError(f"{source}: {_first_error(exc, f'cameras.{name}.calibration')}") from None
            check_rigid(calibration.camera_to_parent, f"{source}: cameras.{name}.calibration.camera_to_parent")
        if calibration is not None and calibration.camera not in (None, name):
            raise CameraConfigError(
                f"{source}: cameras.{name}.calibration is the calibration of camera {calibration.camera!r}; "
                f"give {name}'s own calibration file"
            )
        specs.append(CameraSpec(name=name, kind=entry.kind, device=device, params=params, calibration=calibration))
    return CameraConfig(cameras=tuple(specs), read_timeout_s=rig.read_timeout_s, reconnect_s=rig.reconnect_s)


def load_camera_config(path: str | Path) -> CameraConfig:
    """The camera config at ``path`` (YAML or JSON), validated; :class:`CameraConfigError` names what to fix."""
    path = Path(path).expanduser()
    data = _read_mapping(path, "camera config")
    config = parse_camera_config(data, path.parent, f"camera config {path}")
    return dataclasses.replace(config, path=path)
