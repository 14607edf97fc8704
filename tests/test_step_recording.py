"""Per-step recording: robot_bridge samples motions at a steady rate of robot time, VLA rollouts
record the observation before every action, and the trace appends both to ``steps.jsonl`` (images
on disk first) and plays them in the video in real time."""

from __future__ import annotations

import json

import av
import numpy as np
import pytest
from pigey_protocol import JSON, MSGPACK
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import RecordRequest, StepLog, Trajectory
from pigey_protocol.messages.vla_server import RolloutRequest
from pigey_protocol.services import robot_bridge, vla_server
from pigey_protocol.testing import messages_equal
from sim_motion import joint_path

from pigey.task import Placement
from services.orchestrator.trace import VIDEO_FPS, TraceWriter
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.robot import downscale_rgb
from services.robot_bridge.sim.mujoco_robot import make_robot
from services.vla_server.backends.scripted import ScriptedPolicy
from services.vla_server.core import VlaServerCore

RECORD = RecordRequest(cameras=["exterior_1", "wrist"], hz=15.0, downscale=2)


def _bridge() -> SimulatedBridgeCore:
    block = Placement(
        id="block", kind="block", label="block", colour="red", size="medium", x=0.5, y=0.1, z=0.0, yaw=0.0
    )
    bowl = Placement(id="bowl", kind="bowl", label="bowl", colour="blue", size="medium", x=0.5, y=-0.15, z=0.0, yaw=0.0)
    return SimulatedBridgeCore(make_robot([block, bowl]), lambda request: None)


def _log(n: int, hz: float = 10.0) -> StepLog:
    images = {name: np.full((n, 6, 8, 3), i * 80, np.uint8) for i, name in enumerate(("exterior_1", "wrist"))}
    for t in range(n):
        images["exterior_1"][t, :, t % 8] = 255  # a bar that moves, so rows differ
    return StepLog(
        times_s=np.arange(n) / hz,
        state=np.tile(np.arange(8.0), (n, 1)) + np.arange(n)[:, None],
        action=np.tile(np.arange(8.0), (n, 1)) + np.arange(n)[:, None] + 0.5,
        action_space="joint_position",
        images=images,
    )


@pytest.mark.parametrize("codec", [MSGPACK, JSON], ids=lambda c: c.name)
def test_a_step_log_round_trips_and_its_rows_must_agree(codec):
    log = _log(3)
    assert messages_equal(codec.decode(codec.encode(log), StepLog), log)
    with pytest.raises(ValueError, match="3 times, 2 states"):
        StepLog(times_s=np.zeros(3), state=np.zeros((2, 8)), action=np.zeros((3, 8)), action_space="joint_position")
    with pytest.raises(ValueError, match="'wrist' images"):
        StepLog(
            times_s=np.zeros(2),
            state=np.zeros((2, 8)),
            action=np.zeros((2, 8)),
            action_space="joint_velocity",
            images={"wrist": np.zeros((3, 2, 2, 3), np.uint8)},
        )
    joined = StepLog.concatenate([_log(2), _log(3)])
    assert joined is not None and len(joined) == 5 and joined.images["wrist"].shape == (5, 6, 8, 3)
    assert StepLog.concatenate([]) is None


@pytest.mark.parametrize(("shape", "factor"), [((240, 320, 3), 2), ((7, 9, 3), 2), ((31, 25, 3), 3), ((16, 16, 3), 4)])
def test_a_recorded_frame_is_the_rounded_mean_of_each_block(shape, factor):
    rng = np.random.default_rng(factor)
    rgb = rng.integers(0, 256, shape, dtype=np.uint8)
    rgb[:factor, :factor] = 0
    rgb[0, :2] = [1, 3, 5]  # with factor 2 the block's means are 0.5, 1.5 and 2.5: rounded half to even, 0, 2, 2
    h, w = shape[0] // factor * factor, shape[1] // factor * factor
    blocks = rgb[:h, :w].reshape(h // factor, factor, w // factor, factor, 3).astype(np.float64)
    expected = np.round(blocks.mean(axis=(1, 3))).astype(np.uint8)
    small = downscale_rgb(rgb, factor)
    assert small.dtype == np.uint8 and small.shape == (shape[0] // factor, shape[1] // factor, 3)
    np.testing.assert_array_equal(small, expected)
    if factor == 2:
        assert small[0, 0].tolist() == [0, 2, 2]
    assert downscale_rgb(rgb, 1) is rgb


def test_a_named_move_records_rows_at_15_hz_of_robot_time_with_the_commanded_targets():
    core = _bridge()
    start = core.robot.state().joint_positions.copy()
    assert core.move_to_named(rb.MoveToNamedRequest(pose="look_away")).recorded is None  # only when asked
    start = core.robot.state().joint_positions.copy()
    reply = core.move_to_named(rb.MoveToNamedRequest(pose="home", record=RECORD))
    log = reply.recorded
    assert log is not None and log.action_space == "joint_position"
    n = len(log)
    assert n >= 10
    assert abs(n - (reply.elapsed_s - 0.15) * 15) <= 3  # the motion (less its 0.15 s settle) at 15 Hz
    assert np.allclose(np.diff(log.times_s), 1 / 15, atol=0.003)  # steady: on the 15 Hz ticks
    assert np.allclose(log.state[0, :7], start, atol=1e-3)
    assert np.allclose(log.action[-1, :7], core.robot.named_pose("home"), atol=0.05)  # the target, not the state
    assert np.max(np.abs(log.action[:, :7] - log.state[:, :7])) < 0.2  # the servo tracks its target
    assert set(log.images) == {"exterior_1", "wrist"}
    assert log.images["wrist"].shape == (n, 120, 160, 3)
    assert len({frame.tobytes() for frame in log.images["exterior_1"]}) > n // 2  # the arm moves in view
    # cameras the robot does not have are skipped (one request serves the simulator, LIBERO, a real arm)
    other = core.move_to_named(rb.MoveToNamedRequest(pose="capture", record=RecordRequest(cameras=["top", "wrist"])))
    assert other.recorded is not None and set(other.recorded.images) == {"wrist"} and len(other.recorded) > 3


def test_a_gripper_command_is_recorded_as_a_row_commanding_it():
    core = _bridge()
    q = core.robot.state().joint_positions
    times, positions = joint_path(q, q + np.array([0.2, 0, 0, 0, 0, 0, 0]), 0.5)
    positions[0] = q
    request = rb.ExecuteTrajectoryRequest(
        trajectory=Trajectory(times_s=times, positions_rad=positions), gripper="close", record=RECORD
    )
    log = core.execute_trajectory(request).recorded
    assert log is not None and log.action[-1, 7] == 1.0 and np.all(log.action[:-1, 7] == 0.0)
    opened = core.gripper(rb.GripperRequest(position=0.0, record=RECORD)).recorded
    assert opened is not None and len(opened) == 1 and opened.action[0, 7] == 0.0
    assert opened.state[0, 7] > 0.5  # observed closed, before the opening


@pytest.mark.parametrize("transport", ["zenoh"], indirect=True)
def test_a_rollout_records_every_step_from_the_observation_before_its_action(serve):
    robot = serve(robot_bridge.SPEC, _bridge())
    client = serve(vla_server.SPEC, VlaServerCore(ScriptedPolicy(), robot))
    before = robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=[], depth=False)).robot
    request = RolloutRequest(subgoal="Put the red block in the blue bowl.", max_steps=40, record=RECORD)
    reply = client.call(vla_server.ROLLOUT, request)
    log = reply.recorded
    assert log is not None and len(log) == reply.steps == 40
    assert np.allclose(log.state[0, :7], before.joint_positions, atol=1e-9)  # row 0: before any action
    assert log.times_s[0] == pytest.approx(before.time_s)
    assert log.action_space == "joint_velocity"
    assert np.allclose(np.diff(log.times_s), 1 / 15, atol=0.002)  # one row per 15 Hz control step (2 ms physics)
    assert np.all(np.abs(log.action[:, :7]) <= 1.0) and set(np.unique(log.action[:, 7])) <= {0.0, 1.0}
    # row t + 1 starts where action t left the arm: the state moves the way the velocity pointed
    moved = np.sign(np.diff(log.state[:, :7], axis=0))
    pushed = np.sign(log.action[:-1, :7])
    strong = np.abs(log.action[:-1, :7]) > 0.05
    assert strong.sum() >= 5 and np.mean(moved[strong] == pushed[strong]) > 0.9
    assert log.images["exterior_1"].shape == (40, 120, 160, 3)
    assert reply.frames == {}  # frames only when record_frames asks for them


def test_the_trace_appends_steps_with_their_images_and_plays_them_in_real_time(tmp_path):
    trace = TraceWriter(tmp_path, "ep")
    first = trace.steps(2, "Pick", _log(10, hz=10.0))
    trace.steps(3, "VLARollout", _log(4, hz=15.0))
    trace.finish({"final_status": "done"})
    rows = [json.loads(line) for line in (tmp_path / "ep" / "steps.jsonl").read_text().splitlines()]
    assert [r["index"] for r in rows] == list(range(14))
    assert [r["step"] for r in rows] == [2] * 10 + [3] * 4 and rows[10]["tool"] == "VLARollout"
    assert rows[3]["state"] == [3.0 + i for i in range(8)] and rows[3]["action"][0] == 3.5
    assert rows[0]["t"] == 0.0 and rows[9]["t"] == pytest.approx(0.9)
    assert len(first) == 20
    for row in rows:  # every image a line names is there
        assert all((tmp_path / "ep" / path).is_file() for path in row["images"].values())
    with av.open(str(tmp_path / "ep" / "video.mp4")) as container:
        frames = sum(1 for _ in container.decode(container.streams.video[0]))
    # 0.9 s of 10 Hz rows at 15 fps (+ its last frame), then 4 rows at 15 Hz: real time, not one frame a row
    assert frames == round(0.9 * VIDEO_FPS) + 1 + 4
