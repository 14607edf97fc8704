"""Hand-eye calibration of a camera's extrinsic with a ChArUco board (``cv2.aruco``), as a pure solver.

Two cases (``mount`` of the calibration file):

- ``gripper`` (eye-in-hand, the wrist camera): the board lies still on the table; the arm shows it to
  the camera from N poses. Unknown X = camera-to-gripper; for every sample
  ``gripper_to_base_i @ X @ board_to_camera_i`` is the same board pose in the base frame.
- ``base`` (eye-to-hand, an exterior camera): the board is fixed to the gripper; the arm shows it to
  the camera from N poses. Unknown X = camera-to-base; ``inverse(gripper_to_base_i) @ X @
  board_to_camera_i`` is the same board pose in the gripper frame.

Both are solved by ``cv2.calibrateHandEye`` (the eye-to-hand case by passing base-to-gripper in
place of gripper-to-base). The residuals are the spread of that constant board pose over the samples.
"gripper" is the frame of ``RobotState.ee_pose`` (what the robot bridge reports), so the result
composes with the same pose the robot later reports.

Units: metres, radians (degrees where named ``_deg``); transforms are (4, 4) ``a_to_b`` = pose of a in b.
"""

from __future__ import annotations

import dataclasses
import datetime
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

import cv2
import numpy as np
import yaml
from pigey_protocol.messages.common import CameraIntrinsics

from pigey.errors import PigeyError

from .base import CameraConfigError

Mount = Literal["base", "gripper"]
METHODS = {
    "tsai": cv2.CALIB_HAND_EYE_TSAI,
    "park": cv2.CALIB_HAND_EYE_PARK,
    "horaud": cv2.CALIB_HAND_EYE_HORAUD,
    "andreff": cv2.CALIB_HAND_EYE_ANDREFF,
    "daniilidis": cv2.CALIB_HAND_EYE_DANIILIDIS,
}
MIN_SAMPLES = 3
MIN_ROTATION_SPREAD_DEG = 10.0  # the samples' orientations must differ this much about two axes


class CalibrationError(PigeyError, ValueError):
    """The samples cannot determine the extrinsic (too few, too alike, board not seen); the message says
    what to collect instead."""


@dataclasses.dataclass(frozen=True)
class Board:
    """A ChArUco board: ``squares_x`` x ``squares_y`` chessboard squares of ``square_m`` metres, ArUco
    markers of ``marker_m`` metres from ``dictionary`` (a ``cv2.aruco.DICT_*`` name)."""

    squares_x: int = 7
    squares_y: int = 5
    square_m: float = 0.04
    marker_m: float = 0.03
    dictionary: str = "DICT_5X5_100"

    @classmethod
    def parse(cls, text: str) -> Board:
        """``"7x5:0.04:0.03[:DICT_5X5_100]"`` (squares, square and marker sides in metres)."""
        try:
            parts = text.split(":")
            sx, sy = (int(v) for v in parts[0].lower().split("x"))
            board = cls(sx, sy, float(parts[1]), float(parts[2]), *(parts[3:4] or []))
        except (ValueError, IndexError, TypeError):
            raise CameraConfigError(
                f"board {text!r}: write SQUARESxSQUARES:SQUARE_M:MARKER_M[:DICTIONARY], e.g. 7x5:0.04:0.03:DICT_5X5_100"
            ) from None
        board.cv_board()  # validates the rest
        return board

    def cv_board(self) -> cv2.aruco.CharucoBoard:
        if self.squares_x < 2 or self.squares_y < 2 or not 0 < self.marker_m < self.square_m:
            raise CameraConfigError(f"board {self}: needs at least 2x2 squares and 0 < marker_m < square_m (metres)")
        if not self.dictionary.startswith("DICT_") or not hasattr(cv2.aruco, self.dictionary):
            raise CameraConfigError(f"board dictionary {self.dictionary!r} is not a cv2.aruco DICT_* name")
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, self.dictionary))
        return cv2.aruco.CharucoBoard((self.squares_x, self.squares_y), self.square_m, self.marker_m, dictionary)

    def image(self, pixels_per_square: int = 100) -> np.ndarray:
        """The board to print, (H, W) uint8, no margin: print it at ``square_m`` per square."""
        size = (self.squares_x * pixels_per_square, self.squares_y * pixels_per_square)
        return self.cv_board().generateImage(size, marginSize=0)


def camera_matrix(intrinsics: CameraIntrinsics) -> np.ndarray:
    return np.array([[intrinsics.fx, 0.0, intrinsics.cx], [0.0, intrinsics.fy, intrinsics.cy], [0.0, 0.0, 1.0]])


def transform(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = rotation
    out[:3, 3] = np.ravel(translation)
    return out


def invert(matrix: np.ndarray) -> np.ndarray:
    """The inverse of a (4, 4) rigid transform."""
    rotation = matrix[:3, :3]
    return transform(rotation.T, -rotation.T @ matrix[:3, 3])


def detect_board(
    rgb: np.ndarray,
    board: Board,
    intrinsics: CameraIntrinsics,
    distortion: Sequence[float] | None = None,
    min_corners: int = 6,
) -> np.ndarray | None:
    """board-to-camera (4, 4) from one RGB image, or None when fewer than ``min_corners`` ChArUco
    corners are found. The board frame: origin at a corner of the board, x along its squares_x
    side, z out of the printed face (OpenCV's ChArUco convention)."""
    points = board_points(rgb, board, min_corners)
    if points is None:
        return None
    object_points, image_points = points
    dist = np.zeros(5) if distortion is None else np.asarray(distortion, dtype=np.float64)
    ok, rvec, tvec = cv2.solvePnP(object_points, image_points, camera_matrix(intrinsics), dist)
    if not ok:
        return None
    return transform(cv2.Rodrigues(rvec)[0], tvec)


@dataclasses.dataclass(frozen=True)
class HandEyeResult:
    """``camera_to_parent`` (4, 4): camera-to-gripper (mount gripper) or camera-to-base (mount base);
    ``board_pose`` (4, 4): the board in the base (mount gripper) or gripper (mount base) frame;
    residuals: RMS spread of that board pose over the samples (metres, degrees)."""

    mount: Mount
    camera_to_parent: np.ndarray
    board_pose: np.ndarray
    residual_m: float
    residual_deg: float
    samples: int
    method: str


def _rotation_angle_deg(rotation: np.ndarray) -> float:
    return float(np.degrees(np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0))))


def _check_spread(gripper_to_base: list[np.ndarray]) -> None:
    """Refuse samples whose orientations barely differ, or differ about one axis only (degenerate)."""
    first = gripper_to_base[0][:3, :3]
    vectors = [cv2.Rodrigues(first.T @ g[:3, :3])[0].ravel() for g in gripper_to_base[1:]]
    big = [v for v in vectors if np.degrees(np.linalg.norm(v)) >= MIN_ROTATION_SPREAD_DEG]
    axes = np.array([v / np.linalg.norm(v) for v in big]) if big else np.zeros((0, 3))
    spans_two_axes = len(axes) >= 2 and np.linalg.matrix_rank(axes, tol=np.sin(np.radians(10))) >= 2
    if not spans_two_axes:
        raise CalibrationError(
            f"the {len(gripper_to_base)} samples do not turn the gripper enough: tilt it at least "
            f"{MIN_ROTATION_SPREAD_DEG:g} degrees about two different axes between samples"
        )


def solve_hand_eye(
    gripper_to_base: Sequence[np.ndarray],
    board_to_camera: Sequence[np.ndarray],
    mount: Mount,
    method: str = "park",
) -> HandEyeResult:
    """The camera's extrinsic from N paired samples (each a (4, 4) in metres); see the module docstring.

    Raises :class:`CalibrationError` for fewer than ``MIN_SAMPLES`` pairs, unequal counts, or
    orientations that do not spread over two axes.
    """
    if mount not in ("base", "gripper"):
        raise CalibrationError(f"mount {mount!r}: use gripper (wrist camera) or base (exterior camera)")
    if method not in METHODS:
        raise CalibrationError(f"method {method!r}: use one of {', '.join(METHODS)}")
    grippers = [np.asarray(g, dtype=np.float64) for g in gripper_to_base]
    boards = [np.asarray(b, dtype=np.float64) for b in board_to_camera]
    if len(grippers) != len(boards):
        raise CalibrationError(f"{len(grippers)} robot poses but {len(boards)} board detections; pair each")
    if len(grippers) < MIN_SAMPLES:
        raise CalibrationError(
            f"{len(grippers)} samples are too few: collect at least {MIN_SAMPLES} (10-20 recommended)"
        )
    _check_spread(grippers)
    moving = grippers if mount == "gripper" else [invert(g) for g in grippers]  # eye-to-hand: base-to-gripper
    rotation, translation = cv2.calibrateHandEye(
        [m[:3, :3] for m in moving],
        [m[:3, 3] for m in moving],
        [b[:3, :3] for b in boards],
        [b[:3, 3] for b in boards],
        method=METHODS[method],
    )
    x = transform(rotation, translation)
    poses = [m @ x @ b for m, b in zip(moving, boards, strict=True)]
    mean_t = np.mean([p[:3, 3] for p in poses], axis=0)
    u, _, vt = np.linalg.svd(np.sum([p[:3, :3] for p in poses], axis=0))
    mean_r = u @ np.diag([1.0, 1.0, np.linalg.det(u @ vt)]) @ vt
    residual_m = float(np.sqrt(np.mean([np.sum((p[:3, 3] - mean_t) ** 2) for p in poses])))
    residual_deg = float(np.sqrt(np.mean([_rotation_angle_deg(mean_r.T @ p[:3, :3]) ** 2 for p in poses])))
    return HandEyeResult(
        mount=mount,
        camera_to_parent=x,
        board_pose=transform(mean_r, mean_t),
        residual_m=residual_m,
        residual_deg=residual_deg,
        samples=len(grippers),
        method=method,
    )


def calibration_document(
    camera: str, result: HandEyeResult, intrinsics: CameraIntrinsics | None = None, board: Board | None = None
) -> dict:
    """The calibration file's mapping (see :mod:`~.config`) for ``result``."""
    document: dict = {
        "camera": camera,
        "mount": result.mount,
        "camera_to_parent": [[round(float(v), 6) for v in row] for row in result.camera_to_parent],
    }
    if intrinsics is not None:
        document["intrinsics"] = {
            "width": intrinsics.width,
            "height": intrinsics.height,
            "fx": float(intrinsics.fx),
            "fy": float(intrinsics.fy),
            "cx": float(intrinsics.cx),
            "cy": float(intrinsics.cy),
        }
    document["info"] = {
        "solver": f"cv2.calibrateHandEye ({result.method})",
        "samples": result.samples,
        "residual_mm": round(result.residual_m * 1e3, 2),
        "residual_deg": round(result.residual_deg, 3),
        "board": dataclasses.asdict(board) if board is not None else None,
        "written": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }
    return document


def write_calibration(path: str | Path, document: dict) -> Path:
    """Write a calibration mapping as YAML (creating folders); returns the path."""
    path = Path(path).expanduser()
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    return path


def board_points(rgb: np.ndarray, board: Board, min_corners: int = 6) -> tuple[np.ndarray, np.ndarray] | None:
    """(object points (N, 1, 3) metres, image points (N, 1, 2) pixels) of the ChArUco corners found, or None."""
    gray = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY) if rgb.ndim == 3 else rgb
    cv_board = board.cv_board()
    corners, ids, _, _ = cv2.aruco.CharucoDetector(cv_board).detectBoard(gray)
    if corners is None or ids is None or len(ids) < min_corners:
        return None
    return cv_board.matchImagePoints(corners, ids)


def solve_intrinsics(images: Sequence[np.ndarray], board: Board) -> tuple[CameraIntrinsics, list[float], float]:
    """Pinhole intrinsics, distortion (k1, k2, p1, p2, k3) and the RMS reprojection error (pixels) from
    images of the board (``cv2.calibrateCamera``); for OpenCV cameras, whose intrinsics are otherwise a guess."""
    found = [p for p in (board_points(image, board) for image in images) if p is not None]
    if len(found) < MIN_SAMPLES:
        raise CalibrationError(
            f"the board was found in {len(found)} images; intrinsics need at least {MIN_SAMPLES} (10-20 recommended)"
        )
    height, width = images[0].shape[:2]
    rms, matrix, distortion, _, _ = cv2.calibrateCamera(
        [p[0] for p in found], [p[1] for p in found], (width, height), None, None
    )
    intrinsics = CameraIntrinsics(
        width=width, height=height, fx=matrix[0, 0], fy=matrix[1, 1], cx=matrix[0, 2], cy=matrix[1, 2]
    )
    return intrinsics, [float(v) for v in np.ravel(distortion)[:5]], float(rms)
