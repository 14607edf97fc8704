"""``pigey calibrate``: a camera's extrinsic (and optionally its intrinsics) by hand-eye calibration
with a ChArUco board, written as the calibration file the camera config names (docs/cameras.md).

Collection goes through the running robot bridge (``observe`` with the one camera, which also gives
the gripper pose ``ee_pose``), so it works wherever the bridge runs and never opens a camera the
bridge holds. The operator moves the arm (hand guiding, or DROID's teleoperation) and presses Enter
at each pose; ``--from-samples DIR`` solves again from the images and poses saved by ``--save-samples``.
The solver is :func:`services.robot_bridge.cameras.calibration.solve_hand_eye`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np
from pigey_protocol.messages.common import CameraIntrinsics, Observation

from services.robot_bridge.cameras.base import matrix_from_pose
from services.robot_bridge.cameras.calibration import (
    Board,
    CalibrationError,
    calibration_document,
    detect_board,
    solve_hand_eye,
    solve_intrinsics,
    write_calibration,
)

SAMPLES_FILE = "samples.json"


@dataclasses.dataclass(frozen=True)
class Sample:
    """One capture: the camera image (H, W, 3) uint8 RGB, the gripper pose (4, 4) metres, the intrinsics then."""

    rgb: np.ndarray
    gripper_to_base: np.ndarray
    intrinsics: CameraIntrinsics


def _say(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def collect(
    observe: Callable[[], Observation],
    camera: str,
    board: Board,
    count: int,
    ask: Callable[[str], str] = input,
) -> list[Sample]:
    """Up to ``count`` samples in which the board is seen; ``ask`` prompts the operator (Enter captures,
    ``q`` stops early). A capture without the board is discarded and asked for again."""
    samples: list[Sample] = []
    while len(samples) < count:
        answer = ask(
            f"sample {len(samples) + 1}/{count}: move the arm so {camera} sees the whole board from a new angle, "
            "then Enter (q = solve with what we have): "
        )
        if answer.strip().lower() == "q":
            break
        observation = observe()
        frame = observation.cameras.get(camera)
        if frame is None:
            raise CalibrationError(
                f"the robot bridge returned no frame of camera {camera!r}; check PIGEY_CAMERA_CONFIG"
            )
        if detect_board(frame.rgb, board, frame.intrinsics) is None:
            _say("  the board was not found in that image: show more of it, closer, without glare")
            continue
        samples.append(Sample(frame.rgb, matrix_from_pose(observation.robot.ee_pose), frame.intrinsics))
        _say(f"  sample {len(samples)} taken")
    return samples


def save_samples(folder: Path, camera: str, samples: list[Sample]) -> None:
    """Images as PNG and poses as ``samples.json`` in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    entries = []
    for i, sample in enumerate(samples):
        name = f"{i:03d}.png"
        cv2.imwrite(str(folder / name), cv2.cvtColor(sample.rgb, cv2.COLOR_RGB2BGR))
        k = sample.intrinsics
        entries.append(
            {
                "image": name,
                "gripper_to_base": np.asarray(sample.gripper_to_base).tolist(),
                "intrinsics": {"width": k.width, "height": k.height, "fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy},
            }
        )
    (folder / SAMPLES_FILE).write_text(json.dumps({"camera": camera, "samples": entries}, indent=1))


def load_samples(folder: Path) -> tuple[str | None, list[Sample]]:
    """(camera name, samples) saved by :func:`save_samples`."""
    index = folder / SAMPLES_FILE
    if not index.is_file():
        raise CalibrationError(f"{index} does not exist; give the folder --save-samples wrote")
    try:
        data = json.loads(index.read_text())
        samples = []
        for entry in data["samples"]:
            bgr = cv2.imread(str(folder / entry["image"]), cv2.IMREAD_COLOR)
            if bgr is None:
                raise CalibrationError(f"cannot read image {folder / entry['image']}")
            samples.append(
                Sample(
                    cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB),
                    np.asarray(entry["gripper_to_base"], dtype=np.float64),
                    CameraIntrinsics(**entry["intrinsics"]),
                )
            )
    except (KeyError, TypeError, ValueError) as exc:
        raise CalibrationError(f"{index} is not a samples file pigey calibrate wrote ({exc!r})") from None
    return data.get("camera"), samples


def solve(
    camera: str, samples: list[Sample], board: Board, mount: str, method: str = "park", intrinsics: bool = False
) -> dict:
    """The calibration file's mapping from samples; with ``intrinsics`` the camera's intrinsics and
    distortion are solved from the same images first (and written)."""
    if not samples:
        raise CalibrationError("no samples: the board must be seen in at least 3 captures")
    camera_intrinsics, distortion = samples[0].intrinsics, None
    if intrinsics:
        camera_intrinsics, distortion, rms = solve_intrinsics([s.rgb for s in samples], board)
        _say(f"intrinsics: fx {camera_intrinsics.fx:.1f} fy {camera_intrinsics.fy:.1f} px, reprojection {rms:.2f} px")
    grippers, boards = [], []
    for sample in samples:
        k = camera_intrinsics if intrinsics else sample.intrinsics
        found = detect_board(sample.rgb, board, k, distortion)
        if found is not None:
            grippers.append(sample.gripper_to_base)
            boards.append(found)
    result = solve_hand_eye(grippers, boards, mount, method)  # type: ignore[arg-type]
    document = calibration_document(camera, result, camera_intrinsics if intrinsics else None, board)
    if distortion is not None:
        document["distortion"] = distortion
    return document


def run(args: argparse.Namespace) -> int:
    """The ``pigey calibrate`` command (exit 0 with the file written, 2 on a typed error)."""
    board = Board.parse(args.board)
    if args.print_board:
        path = Path(args.print_board)
        cv2.imwrite(str(path), board.image())
        print(f"wrote {path}: print it flat at {board.square_m * 100:g} cm per square and measure that")
        return 0
    if not args.camera or not args.out:
        raise CalibrationError("give --camera NAME and --out FILE (or --print-board FILE)")
    if args.from_samples:
        saved_camera, samples = load_samples(Path(args.from_samples))
        if saved_camera not in (None, args.camera):
            raise CalibrationError(f"{args.from_samples} holds samples of camera {saved_camera!r}, not {args.camera!r}")
    else:
        from pigey_protocol.messages.robot_bridge import ObserveRequest
        from pigey_protocol.services import robot_bridge

        from pigey.runtime.config import load_config
        from pigey.runtime.connections import ServiceConnections

        connections = ServiceConnections(load_config(args))
        try:
            client = connections.client(robot_bridge.SPEC)

            def observe() -> Observation:
                return client.call(robot_bridge.OBSERVE, ObserveRequest(cameras=[args.camera], depth=False))

            samples = collect(observe, args.camera, board, args.samples)
        finally:
            connections.close()
        if args.save_samples:
            save_samples(Path(args.save_samples), args.camera, samples)
    document = solve(args.camera, samples, board, args.mount, args.method, args.intrinsics)
    path = write_calibration(args.out, document)
    info = document["info"]
    print(
        f"wrote {path}: {args.camera} ({args.mount}-mounted) from {info['samples']} samples, board pose spread "
        f"{info['residual_mm']} mm / {info['residual_deg']} deg (a good calibration stays under ~5 mm / 1 deg)"
    )
    return 0
