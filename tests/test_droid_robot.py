"""DroidRobot against a fake DROID NUC over real zerorpc: the exact calls, argument shapes and mappings."""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest
from fakes.fake_droid_server import FakeDroidServer, FakeFrankaRobot
from pigey_protocol.errors import Internal, Unavailable
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Pose
from pigey_protocol.testing import free_port

from services.robot_bridge.droid import (
    FR3_JOINT_LOWER_RAD,
    FR3_JOINT_UPPER_RAD,
    TCP_OFFSET_M,
    CameraSource,
    DroidRobot,
    euler_xyz_to_quat_wxyz,
    fr3_flange_transform,
    fr3_tcp_position,
    quat_wxyz_to_matrix,
)
from services.robot_bridge.robot import HOME_Q

PERIOD = 1 / 15
NUC_SIDE_ONLY = {"launch_robot", "launch_controller", "kill_controller"}


class FakeClock:
    """A monotonic clock that only ``sleep`` advances."""

    def __init__(self, start: float = 100.0) -> None:
        self.now = start
        self.sleeps: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.sleeps.append(seconds)
        self.now += seconds


@pytest.fixture
def fake():
    with FakeDroidServer() as server:
        yield server


@pytest.fixture
def clock() -> FakeClock:
    return FakeClock()


@pytest.fixture
def robot(fake: FakeDroidServer, clock: FakeClock):
    droid = DroidRobot(fake.address, timeout_s=3.0, sleep=clock.sleep, clock=clock)
    yield droid
    droid.close()
    assert not {c.method for c in fake.calls()} & NUC_SIDE_ONLY, "the backend must leave launch/kill to the NUC"


def rot(axis: str, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return {
        "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


# -- kinematics ------------------------------------------------------------------------------


def urdf_flange(q: np.ndarray) -> np.ndarray:
    """FR3 FK from the URDF's joint origins (xyz, rpy; each joint turns about its own z): an independent check."""
    origins = [
        ((0, 0, 0.333), (0, 0, 0)),
        ((0, 0, 0), (-math.pi / 2, 0, 0)),
        ((0, -0.316, 0), (math.pi / 2, 0, 0)),
        ((0.0825, 0, 0), (math.pi / 2, 0, 0)),
        ((-0.0825, 0.384, 0), (-math.pi / 2, 0, 0)),
        ((0, 0, 0), (math.pi / 2, 0, 0)),
        ((0.088, 0, 0), (math.pi / 2, 0, 0)),
    ]
    transform = np.eye(4)
    for (xyz, (roll, pitch, yaw)), angle in zip(origins, q, strict=True):
        joint = np.eye(4)
        joint[:3, :3] = rot("z", yaw) @ rot("y", pitch) @ rot("x", roll) @ rot("z", angle)
        joint[:3, 3] = xyz
        transform = transform @ joint
    flange = np.eye(4)
    flange[2, 3] = 0.107
    return transform @ flange


def test_fk_at_zero_is_the_hand_computed_tcp():
    # q = 0: links 1-5 stack up 0.333 + 0.316 + 0.384 m, a4 and a5 cancel (+0.0825 - 0.0825), a7 moves
    # 0.088 m forward, and joint 7's frame points the flange down: -0.107 m flange, -0.1493 m to the pads.
    expected = np.array([0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107 - 0.1493])
    np.testing.assert_allclose(fr3_tcp_position(np.zeros(7)), expected, atol=1e-12)
    np.testing.assert_allclose(fr3_flange_transform(np.zeros(7))[:3, 2], [0, 0, -1], atol=1e-12)


def test_fk_matches_the_urdf_chain_and_is_continuous():
    rng = np.random.default_rng(7)
    for _ in range(25):
        q = rng.uniform(FR3_JOINT_LOWER_RAD, FR3_JOINT_UPPER_RAD)
        np.testing.assert_allclose(fr3_flange_transform(q), urdf_flange(q), atol=1e-12)
        dq = rng.uniform(-1e-4, 1e-4, 7)
        # every joint axis is within ~1.3 m of the TCP, so a small joint step moves it little
        assert np.linalg.norm(fr3_tcp_position(q + dq) - fr3_tcp_position(q)) <= 1.3 * np.abs(dq).sum()


def test_home_tcp_points_down_inside_the_droid_workspace(robot):
    flange = fr3_flange_transform(HOME_Q)
    np.testing.assert_allclose(flange[:3, 2], [0, 0, -1], atol=1e-9)
    tcp = robot.tcp_position(HOME_Q)
    np.testing.assert_allclose(tcp, [0.3597, 0.0, 0.4899 - TCP_OFFSET_M], atol=2e-4)
    limits = robot.limits()
    assert np.all(np.array(limits.workspace_min_m) <= tcp) and np.all(tcp <= np.array(limits.workspace_max_m))


def test_quaternion_from_droid_euler_rotates_like_extrinsic_xyz():
    np.testing.assert_allclose(euler_xyz_to_quat_wxyz([math.pi, 0, 0]), [0, 1, 0, 0], atol=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(25):
        ex, ey, ez = rng.uniform(-math.pi, math.pi, 3)
        quat = euler_xyz_to_quat_wxyz([ex, ey, ez])
        assert quat[0] >= 0 and math.isclose(np.linalg.norm(quat), 1.0)
        np.testing.assert_allclose(quat_wxyz_to_matrix(quat), rot("z", ez) @ rot("y", ey) @ rot("x", ex), atol=1e-12)


# -- limits and named poses --------------------------------------------------------------------


def test_limits_are_the_fr3_and_droid_workspace(robot):
    limits = robot.limits()
    np.testing.assert_array_equal(
        limits.joint_lower_rad, [-2.7437, -1.7837, -2.9007, -3.0421, -2.8065, 0.5445, -3.0159]
    )
    np.testing.assert_array_equal(limits.joint_upper_rad, [2.7437, 1.7837, 2.9007, -0.1518, 2.8065, 4.5169, 3.0159])
    np.testing.assert_array_equal(limits.joint_velocity_max_rad_s, [2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])
    assert limits.workspace_min_m == (0.2, -0.55, 0.0) and limits.workspace_max_m == (0.85, 0.55, 0.7)
    assert limits.control_hz == 15.0


def test_named_poses_are_home_variants_inside_the_joint_limits(robot):
    np.testing.assert_array_equal(robot.named_pose("home"), HOME_Q)
    look_away = robot.named_pose("look_away")
    assert 2.6 < look_away[0] < FR3_JOINT_UPPER_RAD[0]  # as far as the FR3 turns (it cannot turn pi)
    np.testing.assert_array_equal(look_away[1:], HOME_Q[1:])
    capture = robot.named_pose("capture")
    assert capture[5] > HOME_Q[5]
    axis = fr3_flange_transform(capture)[:3, 2]
    assert axis[2] < -0.9 and axis[0] > 0.1  # looks down, tilted forward over the table
    for name in ("home", "capture", "look_away"):
        q = robot.named_pose(name)
        assert np.all(FR3_JOINT_LOWER_RAD < q) and np.all(q < FR3_JOINT_UPPER_RAD)
    robot.named_pose("home")[0] = 9.0  # a copy
    np.testing.assert_array_equal(robot.named_pose("home"), HOME_Q)


def test_reset_is_refused_on_the_real_robot(robot):
    with pytest.raises(NotImplementedError):
        robot.reset(None, "tabletop", 0)


# -- state ------------------------------------------------------------------------------------


def test_state_maps_droid_fields_and_converts_flange_euler_to_tcp_quaternion(fake, robot, clock):
    joints = [0.1, -0.2, 0.3, -2.0, 0.5, 1.9, -0.7]
    fake.set_state(
        cartesian_position=[0.4, 0.1, 0.3, math.pi, 0.0, math.pi / 2],
        gripper_position=0.25,
        joint_positions=joints,
        joint_velocities=[0.01 * i for i in range(7)],
    )
    clock.now = 123.5
    state = robot.state()
    assert [c.method for c in fake.calls()] == ["get_robot_state"]
    assert fake.calls()[0].args == ()
    assert state.joint_positions.dtype == np.float64 and state.joint_positions.shape == (7,)
    np.testing.assert_array_equal(state.joint_positions, joints)
    np.testing.assert_allclose(state.joint_velocities, [0.01 * i for i in range(7)])
    assert state.gripper_aperture_m == pytest.approx(0.75 * 0.085)
    # Rx(pi) then Rz(pi/2): q = (cos 45, 0, 0, sin 45) * (0, 1, 0, 0) = (0, 1/sqrt2, 1/sqrt2, 0)
    np.testing.assert_allclose(state.ee_pose.quaternion_wxyz, [0, math.sqrt(0.5), math.sqrt(0.5), 0], atol=1e-12)
    # the flange z axis points down, so the pinch point is TCP_OFFSET_M below the flange
    np.testing.assert_allclose(state.ee_pose.position, [0.4, 0.1, 0.3 - TCP_OFFSET_M], atol=1e-12)
    assert state.time_s == 123.5
    assert not state.gripper_closed and not state.is_grasped and state.named_pose is None


def test_is_grasped_needs_a_close_command_and_fingers_stopped_on_an_object(fake, robot):
    fake.set_state(gripper_position=0.6)  # before any command: the measured position stands in
    assert robot.state().gripper_closed
    robot.set_gripper(0.0, wait=False)
    state = robot.state()
    assert not state.gripper_closed and not state.is_grasped
    robot.set_gripper(1.0, wait=True)
    fake.set_state(gripper_position=0.6)  # fingers stopped 34 mm apart: on an object
    state = robot.state()
    assert state.gripper_closed and state.is_grasped
    assert state.gripper_aperture_m == pytest.approx(0.4 * 0.085)
    fake.set_state(gripper_position=0.99)  # closed on nothing
    assert not robot.state().is_grasped
    fake.set_state(gripper_position=1.02)  # sensor noise past the end: aperture stays >= 0
    assert robot.state().gripper_aperture_m == 0.0


def test_state_reports_a_named_pose_when_resting_at_it(fake, robot):
    fake.set_state(joint_positions=(HOME_Q + 0.005).tolist())
    assert robot.state().named_pose == "home"
    fake.set_state(joint_positions=robot.named_pose("look_away").tolist())
    assert robot.state().named_pose == "look_away"


def test_observe_without_a_camera_source_returns_robot_state_only(fake, robot):
    observation = robot.observe(None, depth=True)
    assert observation.cameras == {}
    np.testing.assert_allclose(observation.robot.joint_positions, HOME_Q, atol=1e-4)
    assert robot.camera_info() == ({}, {})
    with pytest.raises(ValueError, match="no camera source"):
        robot.observe(["wrist"], depth=False)
    with pytest.raises(ValueError, match="simulator channel"):
        robot.observe(None, depth=True, segmentation=True)


def test_observe_passes_the_camera_source_frames_through(fake, clock):
    class OneCamera(CameraSource):
        def __init__(self) -> None:
            self.asked: list[tuple] = []

        def frames(self, names, depth):
            self.asked.append((names, depth))
            return {"exterior_1": CameraFrame.example()}

        def info(self):
            return {"exterior_1": CameraIntrinsics(width=6, height=4, fx=5, fy=5, cx=3, cy=2)}, {
                "exterior_1": Pose(position=(0.1, -0.4, 0.6))
            }

    source = OneCamera()
    droid = DroidRobot(fake.address, timeout_s=3.0, cameras=source, sleep=clock.sleep, clock=clock)
    try:
        observation = droid.observe(["exterior_1"], depth=False)
        assert list(observation.cameras) == ["exterior_1"] and source.asked == [(["exterior_1"], False)]
        intrinsics, extrinsics = droid.camera_info()
        assert list(intrinsics) == ["exterior_1"] and extrinsics["exterior_1"].position == (0.1, -0.4, 0.6)
    finally:
        droid.close()


# -- step actions ------------------------------------------------------------------------------


def test_step_action_clips_and_sends_joint_velocity_command(fake, robot):
    applied = robot.step_action(np.array([2.0, -3.0, 0.5, 0.0, 0.0, 0.1, -0.2, 1.7], np.float32), "joint_velocity")
    expected = [1.0, -1.0, 0.5, 0.0, 0.0, 0.1, -0.2, 1.0]
    assert applied.dtype == np.float64 and applied.shape == (8,)
    np.testing.assert_allclose(applied, expected, atol=1e-7)
    (call,) = fake.calls("update_command")
    command, action_space, gripper_action_space, blocking = call.args
    np.testing.assert_allclose(command, expected, atol=1e-7)
    assert len(command) == 8 and all(type(v) is float for v in command)
    assert (action_space, gripper_action_space, blocking) == ("joint_velocity", "position", False)
    assert robot.state().gripper_closed


def test_step_action_sends_six_cartesian_velocities_and_gripper(fake, robot):
    applied = robot.step_action(np.array([0.3, 0.4, 0.0, 3.0, 4.0, 0.0, 0.9, 0.2]), "cartesian_velocity")
    # linear part kept (norm 0.5); angular clipped to (1, 1, 0), then scaled to norm 1 as DROID does; pad -> 0
    s = math.sqrt(0.5)
    np.testing.assert_allclose(applied, [0.3, 0.4, 0.0, s, s, 0.0, 0.0, 0.2], atol=1e-12)
    (call,) = fake.calls("update_command")
    assert len(call.args[0]) == 7
    np.testing.assert_allclose(call.args[0], [0.3, 0.4, 0.0, s, s, 0.0, 0.2], atol=1e-12)
    assert call.args[1:] == ("cartesian_velocity", "position", False)
    assert not robot.state().gripper_closed


def test_step_action_refuses_malformed_actions_without_sending(fake, robot):
    with pytest.raises(ValueError, match="8 finite values"):
        robot.step_action(np.zeros(7), "joint_velocity")
    with pytest.raises(ValueError, match="8 finite values"):
        robot.step_action(np.array([np.nan] + [0.0] * 7), "joint_velocity")
    with pytest.raises(ValueError, match="action space"):
        robot.step_action(np.zeros(8), "joint_position")  # type: ignore[arg-type]
    assert fake.calls("update_command") == []


def test_step_actions_are_rate_limited_to_15_hz(fake, robot, clock):
    robot.step_action(np.zeros(8), "joint_velocity")
    assert clock.sleeps == []
    clock.now += 0.02  # the caller spent 20 ms (inference)
    robot.step_action(np.zeros(8), "joint_velocity")
    assert clock.sleeps == [pytest.approx(PERIOD - 0.02)]
    clock.now += 0.5  # a slow caller is not delayed further
    robot.step_action(np.zeros(8), "joint_velocity")
    assert len(clock.sleeps) == 1 and len(fake.calls("update_command")) == 3


# -- trajectories ------------------------------------------------------------------------------


def ramp(duration: float, n: int = 3) -> tuple[np.ndarray, np.ndarray]:
    times = np.linspace(0.0, duration, n)
    positions = np.tile(HOME_Q, (n, 1))
    positions[:, 0] = np.linspace(0.0, 0.3, n)
    positions[:, 3] = np.linspace(HOME_Q[3], HOME_Q[3] + 0.2, n)
    return times, positions


def test_trajectory_streams_update_joints_at_15_hz_from_first_to_last_waypoint(fake, robot, clock):
    times, positions = ramp(2.0)
    outcome = robot.execute_trajectory(times + 5.0, positions, lambda: False)  # times need not start at 0
    assert outcome.completed and outcome.stopped_reason is None
    assert outcome.elapsed_s == pytest.approx(2.0 + PERIOD)
    calls = fake.calls("update_joints")
    assert len(calls) == 31  # 2 s x 15 Hz + the start
    for call in calls:
        command, velocity, blocking, cartesian_noise = call.args
        assert len(command) == 7 and velocity is False and blocking is False and cartesian_noise is None
    np.testing.assert_allclose(calls[0].args[0], positions[0], atol=1e-12)
    np.testing.assert_allclose(calls[15].args[0], positions[1], atol=1e-12)  # t = 1 s
    np.testing.assert_allclose(calls[-1].args[0], positions[-1], atol=1e-12)
    np.testing.assert_allclose(calls[1].args[0][0], 0.3 * PERIOD / 2.0, atol=1e-12)  # linear interpolation
    assert [c.method for c in fake.calls()] == ["update_joints"] * 31
    np.testing.assert_allclose(robot.state().joint_positions, positions[-1], atol=1e-12)


def test_trajectory_ending_between_periods_still_sends_the_last_waypoint(fake, robot):
    times, positions = ramp(1.03)
    assert robot.execute_trajectory(times, positions, lambda: False).completed
    calls = fake.calls("update_joints")
    assert len(calls) == 17  # t = 0, 1/15, ..., 1.0, then 1.03
    np.testing.assert_allclose(calls[-1].args[0], positions[-1], atol=1e-12)


def test_trajectory_is_paced_in_real_time(fake):
    robot = DroidRobot(fake.address, timeout_s=3.0)
    try:
        times, positions = ramp(1.0)
        started = time.monotonic()
        outcome = robot.execute_trajectory(times, positions, lambda: False)
        took = time.monotonic() - started
    finally:
        robot.close()
    calls = fake.calls("update_joints")
    assert len(calls) == 16 and outcome.completed
    assert 0.9 < calls[-1].time_s - calls[0].time_s < 1.2
    assert 1.0 <= took < 1.5 and outcome.elapsed_s == pytest.approx(took, abs=0.05)


def test_request_stop_from_another_thread_ends_early_and_holds_position(fake):
    robot = DroidRobot(fake.address, timeout_s=3.0)
    try:
        times, positions = ramp(3.0)
        timer = threading.Timer(0.4, robot.request_stop)
        timer.start()
        outcome = robot.execute_trajectory(times, positions, lambda: False)
        timer.join()
    finally:
        robot.close()
    assert not outcome.completed and outcome.stopped_reason == "stopped"
    assert 0.35 < outcome.elapsed_s < 0.8
    methods = [c.method for c in fake.calls()]
    assert methods[-2:] == ["get_joint_positions", "update_joints"]
    streamed = fake.calls("update_joints")[:-1]
    assert 5 <= len(streamed) <= 10  # ~0.4 s x 15 Hz
    hold = fake.calls("update_joints")[-1]
    assert hold.args[1:] == (False, False, None)
    np.testing.assert_allclose(hold.args[0], streamed[-1].args[0], atol=1e-12)  # where the arm is now


def test_hold_position_commands_the_measured_joints_after_streamed_steps(fake, robot):
    robot.step_action(np.array([0.5, 0, 0, 0, 0, 0, 0, 0.0]), "joint_velocity")
    robot.hold_position()  # the lease lapsed: the last step's target must not be chased
    assert [c.method for c in fake.calls()][-2:] == ["get_joint_positions", "update_joints"]
    hold = fake.calls("update_joints")[-1]
    assert hold.args[1:] == (False, False, None) and len(hold.args[0]) == 7


def test_should_stop_cancels_the_trajectory_and_holds(fake, robot):
    polls = []

    def should_stop() -> bool:
        polls.append(1)
        return len(polls) > 5

    outcome = robot.execute_trajectory(*ramp(2.0), should_stop)
    assert not outcome.completed and outcome.stopped_reason == "cancelled"
    assert outcome.elapsed_s == pytest.approx(5 * PERIOD)
    assert len(fake.calls("update_joints")) == 6  # five waypoints, then the hold
    assert [c.method for c in fake.calls()][-2:] == ["get_joint_positions", "update_joints"]


def test_a_stop_requested_between_motions_does_not_cancel_the_next(fake, robot):
    robot.request_stop()
    assert robot.execute_trajectory(*ramp(0.5), lambda: False).completed


def test_malformed_trajectories_are_refused_before_moving(fake, robot):
    with pytest.raises(ValueError, match="increase"):
        robot.execute_trajectory(np.array([0.0, 0.0]), np.tile(HOME_Q, (2, 1)), lambda: False)
    with pytest.raises(ValueError, match=r"\(N, 7\)"):
        robot.execute_trajectory(np.array([0.0, 1.0]), np.zeros((2, 6)), lambda: False)
    assert fake.calls() == []


# -- gripper -----------------------------------------------------------------------------------


def test_set_gripper_sends_position_command_blocking_when_waiting(fake, robot):
    robot.set_gripper(0.7, wait=False)
    robot.set_gripper(1.4, wait=True)
    assert [c.args for c in fake.calls("update_gripper")] == [(0.7, False, False), (1.0, False, True)]


def test_waiting_gripper_command_may_outlast_the_normal_timeout(clock):
    with FakeDroidServer(FakeFrankaRobot(gripper_settle_s=0.6)) as fake:
        droid = DroidRobot(fake.address, timeout_s=0.3, blocking_timeout_s=5.0, sleep=clock.sleep, clock=clock)
        try:
            droid.set_gripper(1.0, wait=True)
        finally:
            droid.close()
        assert fake.calls("update_gripper")[0].args == (1.0, False, True)


# -- threads and failures ----------------------------------------------------------------------


def test_calls_from_plain_threads_share_one_connection(fake, robot):
    results: list[int] = []
    errors: list[Exception] = []

    def read_states() -> None:
        try:
            for _ in range(10):
                results.append(robot.state().joint_positions.shape[0])
        except Exception as exc:  # reported below, in the test thread
            errors.append(exc)

    threads = [threading.Thread(target=read_states) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(10)
    assert not errors and results == [7] * 40
    assert len(fake.calls("get_robot_state")) == 40


def test_nothing_listening_raises_unavailable_quickly():
    address = f"tcp://127.0.0.1:{free_port()}"
    droid = DroidRobot(address, timeout_s=0.5)
    try:
        started = time.monotonic()
        with pytest.raises(Unavailable) as caught:
            droid.state()
        assert time.monotonic() - started < 3.0
    finally:
        droid.close()
    assert address in caught.value.message and "NUC server" in caught.value.message
    assert caught.value.retryable


def test_commands_sent_while_the_nuc_was_down_never_run_late():
    port = free_port()
    droid = DroidRobot(f"tcp://127.0.0.1:{port}", timeout_s=0.5)
    try:
        with pytest.raises(Unavailable):
            droid.set_gripper(1.0, wait=False)
        with FakeDroidServer(port=port) as fake:
            assert droid.state().gripper_aperture_m == pytest.approx(0.085)
            time.sleep(0.1)
            assert [c.method for c in fake.calls()] == ["get_robot_state"]
    finally:
        droid.close()


def test_remote_exceptions_become_internal_errors_with_the_nuc_message(fake, robot):
    fake.fail("get_robot_state", "robot not launched: run launch_robot on the NUC")
    with pytest.raises(Internal, match="robot not launched") as caught:
        robot.state()
    assert fake.address in caught.value.message
    fake.fail("get_robot_state", None)
    assert robot.state().joint_positions.shape == (7,)


def test_a_closed_robot_answers_unavailable(fake, robot):
    robot.close()
    robot.close()  # idempotent
    with pytest.raises(Unavailable, match="closed"):
        robot.state()


def test_a_malformed_address_is_refused_at_construction():
    with pytest.raises(ValueError, match="tcp://HOST:PORT"):
        DroidRobot("nuc.local:4242")


def test_hold_waits_without_commanding_and_can_be_stopped(fake, robot, clock):
    before = len(fake.calls())
    outcome = robot.hold(1.0, lambda: False)
    assert outcome.completed and outcome.elapsed_s == pytest.approx(1.0)
    assert len(fake.calls()) == before  # the controller keeps the last commanded pose
    stopped = robot.hold(5.0, lambda: clock.now > 100.5 + 1.0)
    assert not stopped.completed and stopped.stopped_reason == "stopped" and stopped.elapsed_s < 1.0
