"""Hand-eye calibration: the solver recovers a known extrinsic from synthetic poses (both mounts),
refuses degenerate samples, and `pigey calibrate` goes from board images to a calibration file the
camera config reads (images rendered here from known poses through a pinhole camera)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import yaml
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Observation, Pose, RobotState

from apps.calibrate import Sample, collect, save_samples
from apps.cli import main
from services.robot_bridge.cameras import load_calibration, load_camera_config
from services.robot_bridge.cameras.base import pose_from_matrix
from services.robot_bridge.cameras.calibration import (
    Board,
    CalibrationError,
    camera_matrix,
    detect_board,
    invert,
    solve_hand_eye,
    solve_intrinsics,
    transform,
)

K = CameraIntrinsics(width=640, height=480, fx=600.0, fy=600.0, cx=320.0, cy=240.0)
BOARD = Board(7, 5, 0.04, 0.03, "DICT_5X5_100")
PIXELS_PER_SQUARE = 100


def rotation(rotvec) -> np.ndarray:
    return cv2.Rodrigues(np.asarray(rotvec, dtype=np.float64))[0]


def angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.degrees(np.linalg.norm(cv2.Rodrigues(a[:3, :3].T @ b[:3, :3])[0])))


def noisy(matrix: np.ndarray, rng: np.random.Generator, metres: float, radians: float) -> np.ndarray:
    return transform(rotation(rng.normal(0, radians, 3)) @ matrix[:3, :3], matrix[:3, 3] + rng.normal(0, metres, 3))


def random_gripper_poses(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    """Gripper poses over the table: pointing down, tilted up to ~25 degrees about every axis."""
    down = rotation([np.pi, 0, 0])
    return [
        transform(down @ rotation(rng.uniform(-0.45, 0.45, 3)), rng.uniform([0.35, -0.2, 0.3], [0.6, 0.2, 0.5]))
        for _ in range(n)
    ]


# camera-to-gripper of a wrist camera: 6 cm off the flange axis, looking along the gripper, tilted 10 degrees
WRIST_X = transform(rotation([0.0, 0.0, np.pi / 2]) @ rotation([0.17, 0.0, 0.0]), [0.06, 0.0, -0.08])
# camera-to-base of an exterior camera at the table's side, looking at its middle
EXTERIOR_X = transform(rotation([-2.2, 0.0, 0.0]), [0.5, 0.65, 0.55])


def test_solver_recovers_a_wrist_camera_from_noisy_synthetic_poses():
    rng = np.random.default_rng(3)
    board_in_base = transform(rotation([0.0, 0.0, 0.3]), [0.5, -0.05, 0.0])
    grippers = random_gripper_poses(rng, 15)
    boards = [noisy(invert(g @ WRIST_X) @ board_in_base, rng, 0.0005, 0.002) for g in grippers]
    result = solve_hand_eye(grippers, boards, "gripper")
    assert np.linalg.norm(result.camera_to_parent[:3, 3] - WRIST_X[:3, 3]) < 0.003
    assert angle_deg(result.camera_to_parent, WRIST_X) < 0.5
    assert np.linalg.norm(result.board_pose[:3, 3] - board_in_base[:3, 3]) < 0.003
    assert 0 < result.residual_m < 0.003 and result.residual_deg < 0.5 and result.samples == 15


def test_solver_recovers_an_exterior_camera_with_the_board_in_the_gripper():
    rng = np.random.default_rng(4)
    board_in_gripper = transform(rotation([np.pi, 0.0, 0.0]), [0.0, 0.0, 0.02])
    grippers = random_gripper_poses(rng, 12)
    boards = [noisy(invert(EXTERIOR_X) @ g @ board_in_gripper, rng, 0.0005, 0.002) for g in grippers]
    for method in ("park", "tsai", "daniilidis"):
        result = solve_hand_eye(grippers, boards, "base", method)
        assert np.linalg.norm(result.camera_to_parent[:3, 3] - EXTERIOR_X[:3, 3]) < 0.005, method
        assert angle_deg(result.camera_to_parent, EXTERIOR_X) < 0.5, method


def test_solver_refuses_too_few_or_degenerate_samples():
    rng = np.random.default_rng(5)
    grippers = random_gripper_poses(rng, 6)
    boards = [invert(g @ WRIST_X) for g in grippers]
    with pytest.raises(CalibrationError, match="too few: collect at least 3"):
        solve_hand_eye(grippers[:2], boards[:2], "gripper")
    with pytest.raises(CalibrationError, match="6 robot poses but 5 board detections"):
        solve_hand_eye(grippers, boards[:5], "gripper")
    about_z = [transform(rotation([np.pi, 0, 0]) @ rotation([0, 0, a]), [0.5, 0, 0.4]) for a in (0, 0.4, 0.8, 1.2)]
    with pytest.raises(CalibrationError, match="about two different axes"):
        solve_hand_eye(about_z, [invert(g @ WRIST_X) for g in about_z], "gripper")
    with pytest.raises(CalibrationError, match="mount 'hand'"):
        solve_hand_eye(grippers, boards, "hand")  # type: ignore[arg-type]


# -- from images -----------------------------------------------------------------------------------


def render(board_to_camera: np.ndarray) -> np.ndarray:
    """The board seen by the pinhole K from ``board_to_camera`` (RGB), by a homography of its image."""
    image = BOARD.image(PIXELS_PER_SQUARE)
    s = BOARD.square_m / PIXELS_PER_SQUARE
    r, t = board_to_camera[:3, :3], board_to_camera[:3, 3]
    homography = camera_matrix(K) @ np.column_stack([r[:, 0], r[:, 1], t]) @ np.diag([s, s, 1.0])
    gray = cv2.warpPerspective(image, homography, (K.width, K.height), flags=cv2.INTER_AREA, borderValue=255)
    return cv2.cvtColor(gray, cv2.COLOR_GRAY2RGB)


def board_views(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    """board-to-camera poses that show the whole board, 0.45-0.65 m away, tilted up to ~25 degrees."""
    views = []
    for _ in range(n):
        r = rotation(rng.uniform(-0.4, 0.4, 3))
        centre = np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.04, 0.04), rng.uniform(0.45, 0.65)])
        views.append(transform(r, centre - r @ np.array([0.14, 0.10, 0.0])))  # the board's middle at `centre`
    return views


def test_detect_board_recovers_the_board_pose_from_an_image():
    pose = board_views(np.random.default_rng(6), 1)[0]
    found = detect_board(render(pose), BOARD, K)
    assert found is not None
    assert np.linalg.norm(found[:3, 3] - pose[:3, 3]) < 0.005 and angle_deg(found, pose) < 1.0
    assert detect_board(np.full((480, 640, 3), 255, np.uint8), BOARD, K) is None


def test_solve_intrinsics_from_board_images():
    images = [render(p) for p in board_views(np.random.default_rng(7), 10)]
    intrinsics, distortion, rms = solve_intrinsics(images, BOARD)
    assert intrinsics.fx == pytest.approx(600.0, rel=0.02) and intrinsics.fy == pytest.approx(600.0, rel=0.02)
    assert intrinsics.cx == pytest.approx(320.0, abs=8) and intrinsics.cy == pytest.approx(240.0, abs=8)
    assert rms < 1.0 and len(distortion) == 5


def exterior_samples(n: int = 10) -> tuple[list[Sample], np.ndarray]:
    """An exterior camera (EXTERIOR_X) watching a board held by the gripper: images and gripper poses."""
    board_in_gripper = transform(rotation([0.0, 0.0, 0.2]), [0.01, -0.02, 0.03])
    samples = []
    for view in board_views(np.random.default_rng(8), n):  # board_to_camera = inv(X) @ G @ P
        gripper = EXTERIOR_X @ view @ invert(board_in_gripper)
        samples.append(Sample(render(view), gripper, K))
    return samples, board_in_gripper


def test_pigey_calibrate_from_saved_samples_writes_a_calibration_the_config_reads(tmp_path, capsys):
    samples, _ = exterior_samples()
    save_samples(tmp_path / "samples", "exterior_1", samples)
    out = tmp_path / "exterior_1.calib.yaml"
    code = main(
        ["calibrate", "--camera", "exterior_1", "--mount", "base", "--from-samples", str(tmp_path / "samples"),
         "--out", str(out), "--board", "7x5:0.04:0.03:DICT_5X5_100"]
    )  # fmt: skip
    assert code == 0, capsys.readouterr().err
    assert "wrote" in capsys.readouterr().out
    calibration = load_calibration(out)
    assert calibration.camera == "exterior_1" and calibration.mount == "base"
    assert np.linalg.norm(calibration.matrix()[:3, 3] - EXTERIOR_X[:3, 3]) < 0.005  # measured 1.2 mm
    assert angle_deg(calibration.matrix(), EXTERIOR_X) < 0.5  # measured 0.08 degrees
    assert calibration.info["samples"] == 10 and calibration.info["residual_mm"] < 5
    config = tmp_path / "cameras.yaml"
    config.write_text(
        yaml.safe_dump(
            {"cameras": {"exterior_1": {"kind": "opencv", "params": {"source": 0}, "calibration": out.name}}}
        )
    )
    assert load_camera_config(config).cameras[0].calibration == calibration


def test_collect_keeps_only_captures_that_show_the_board_and_stops_on_q():
    samples, _ = exterior_samples(3)
    images = [samples[0].rgb, np.full((480, 640, 3), 255, np.uint8), samples[1].rgb, samples[2].rgb]
    poses = [samples[0].gripper_to_base, np.eye(4), samples[1].gripper_to_base, samples[2].gripper_to_base]
    state = {"i": 0}

    def observe() -> Observation:
        i = state["i"]
        state["i"] += 1
        frame = CameraFrame(rgb=images[i], intrinsics=K, camera_to_base=Pose(position=(0.0, 0.0, 0.0)))
        robot = RobotState(
            joint_positions=np.zeros(7),
            joint_velocities=np.zeros(7),
            gripper_aperture_m=0.0,
            gripper_closed=True,
            is_grasped=False,
            ee_pose=pose_from_matrix(poses[i]),
        )
        return Observation(cameras={"exterior_1": frame}, robot=robot)

    answers = iter(["", "", "", "q"])
    taken = collect(observe, "exterior_1", BOARD, 5, ask=lambda _: next(answers))
    assert len(taken) == 2 and state["i"] == 3  # the blank capture was dropped, then q stopped it
    np.testing.assert_allclose(taken[1].gripper_to_base, samples[1].gripper_to_base, atol=1e-9)


def test_pigey_calibrate_usage_errors_are_one_line_exit_2(tmp_path, capsys):
    assert main(["calibrate", "--print-board", str(tmp_path / "board.png")]) == 0
    assert cv2.imread(str(tmp_path / "board.png")).shape[:2] == (500, 700)
    capsys.readouterr()
    for argv, message in (
        (["calibrate", "--out", "x.yaml"], "give --camera NAME and --out FILE"),
        (["calibrate", "--board", "7x5:big", "--print-board", "b.png"], "board '7x5:big': write SQUARESxSQUARES"),
        (["calibrate", "--camera", "wrist", "--out", "x.yaml", "--from-samples", str(tmp_path)], "samples.json does"),
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
