"""Robot bridge on the MuJoCo backend: contract over both transports, limits, grasping, stop."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from pigey_protocol import BadRequest, Refused, Unavailable
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty, Trajectory
from pigey_protocol.services import robot_bridge
from sim_motion import joint_path, solve_ik, top_down

from pigey.task import Placement
from pigey.task.objects import OBJECT_KINDS
from services.robot_bridge.core import RobotBridgeCore, SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import make_robot


def Placed(  # noqa: N802 - reads like the dataclass it builds
    id: str, kind: str, colour: str, size: str, x: float, y: float, z: float = 0.0, yaw: float = 0.0, label: str = ""
) -> Placement:
    return Placement(id=id, kind=kind, label=label or id, colour=colour, size=size, x=x, y=y, z=z, yaw=yaw)


def scene(*objects: Placement) -> SimulatedBridgeCore:
    def no_reset(request):
        raise AssertionError("these tests build their worlds directly")

    return SimulatedBridgeCore(make_robot(list(objects)), no_reset)


@pytest.fixture
def bridge_core():
    return scene(
        Placed("cup", "cup", "white", "medium", 0.5, 0.15, label="cup"),
        Placed("doll", "doll", "pink", "medium", 0.45, -0.05, yaw=0.4, label="doll"),
    )


def _trajectory_to(core: RobotBridgeCore, q_to: np.ndarray, speed: float = 0.8) -> Trajectory:
    q_from = core.robot.state().joint_positions
    times, positions = joint_path(q_from, q_to, speed)
    positions[0] = q_from
    return Trajectory(times_s=times, positions_rad=positions)


def test_contract_over_the_transport(serve, bridge_core):
    client = serve(robot_bridge.SPEC, bridge_core)
    health, _ = client.health()
    assert health.backend == "mujoco"
    assert {"observe", "execute_trajectory", "step_action", "gripper", "move_to_named", "stop"} <= set(health.methods)

    obs = client.call(robot_bridge.OBSERVE, rb.ObserveRequest())
    assert set(obs.cameras) == {"exterior_1", "exterior_2", "wrist"}
    frame = obs.cameras["exterior_1"]
    assert frame.rgb.shape == (240, 320, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.shape == (240, 320) and 0.2 < float(np.median(frame.depth)) < 3.0
    assert obs.robot.joint_positions.shape == (7,) and not obs.robot.is_grasped

    info = client.call(robot_bridge.CAMERA_INFO)
    assert set(info.intrinsics) == {"exterior_1", "exterior_2", "wrist"} and "wrist" not in info.camera_to_base
    limits = client.call(robot_bridge.LIMITS)
    assert limits.control_hz == 15.0 and limits.joint_lower_rad.shape == (7,)

    gt = client.call(robot_bridge.SIM_STATE)
    assert {o.object_id for o in gt.objects} == {"cup", "doll"}
    seg = client.call(robot_bridge.SIM_SEGMENTATION, rb.SegmentationRequest(cameras=["exterior_1"]))
    assert set(np.unique(seg.masks["exterior_1"])) >= {-1, 0, 1}
    with_seg = client.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=["exterior_1"], segmentation=True))
    assert np.array_equal(with_seg.cameras["exterior_1"].segmentation, seg.masks["exterior_1"])
    assert {(s.segment_id, s.label) for s in with_seg.segments} == {(o.segment_id, o.label) for o in seg.objects}
    assert obs.segments == [] and frame.segmentation is None  # only on request
    assert with_seg.without_segmentation().cameras["exterior_1"].segmentation is None

    with pytest.raises(BadRequest, match="unknown camera 'top'"):
        client.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=["top"]))

    moved = client.call(robot_bridge.MOVE_TO_NAMED, rb.MoveToNamedRequest(pose="capture"))
    assert moved.completed and moved.state.named_pose == "capture"
    back = client.call(robot_bridge.MOVE_TO_NAMED, rb.MoveToNamedRequest(pose="home"))
    assert back.completed


def test_camera_depth_back_projects_to_the_table_plane(bridge_core):
    obs = bridge_core.observe(rb.ObserveRequest(cameras=["exterior_1"]))
    frame = obs.cameras["exterior_1"]
    k = frame.intrinsics
    v, u = 200, 40  # a pixel on the bare table near the camera
    z = float(frame.depth[v, u])
    point_cam = np.array([(u + 0.5 - k.cx) * z / k.fx, (v + 0.5 - k.cy) * z / k.fy, z])
    w, x, y, zq = frame.camera_to_base.quaternion_wxyz
    rot = np.array(
        [
            [1 - 2 * (y * y + zq * zq), 2 * (x * y - zq * w), 2 * (x * zq + y * w)],
            [2 * (x * y + zq * w), 1 - 2 * (x * x + zq * zq), 2 * (y * zq - x * w)],
            [2 * (x * zq - y * w), 2 * (y * zq + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    point_base = rot @ point_cam + np.array(frame.camera_to_base.position)
    assert abs(point_base[2]) < 0.01  # on the table top, z = 0


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda t, q: (t, q + np.array([0.3, 0, 0, 0, 0, 0, 0])), "starts 0.300 rad away"),
        (lambda t, q: (t * 0.05, q), "rad/s between waypoints"),
        (lambda t, q: (t[::-1].copy(), q), "strictly increase"),
        (lambda t, q: (t, np.where(np.arange(7) == 3, -0.05, q)), "joint4 = -0.050 rad is outside"),
    ],
    ids=["jump", "too_fast", "time_order", "joint_range"],
)
def test_limit_violations_are_refused_before_anything_moves(bridge_core, mutate, message):
    core = bridge_core
    before = core.robot.state().joint_positions
    target = before + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])
    traj = _trajectory_to(core, target)
    times, positions = traj.times_s, traj.positions_rad.copy()
    if message.startswith("joint4"):
        positions[-1, 3] = -0.05
        times, positions = times, positions
    else:
        times, positions = mutate(times, positions)
    with pytest.raises(Refused, match=message):
        core.execute_trajectory(
            rb.ExecuteTrajectoryRequest(trajectory=Trajectory(times_s=times, positions_rad=positions))
        )
    np.testing.assert_allclose(core.robot.state().joint_positions, before, atol=1e-6)


def test_workspace_and_table_limits_are_refused(bridge_core):
    core = bridge_core
    q_below = solve_ik(core.robot, np.array([0.5, 0.0, -0.05]), top_down(0.0), core.robot.state().joint_positions)
    with pytest.raises(Refused, match="below the table top"):
        core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, q_below, 0.5)))
    q_far = solve_ik(core.robot, np.array([0.5, 0.0, 0.3]), top_down(0.0), core.robot.state().joint_positions)
    q_far[0] = 1.6  # swings the TCP off the side of the table
    with pytest.raises(Refused, match="outside the workspace box"):
        core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, q_far, 0.5)))


def test_step_actions_are_checked_and_applied(bridge_core):
    core = bridge_core
    with pytest.raises(Refused, match=r"\[-1, 1\]"):
        core.step_action(rb.StepActionRequest(action=np.array([1.5, 0, 0, 0, 0, 0, 0, 0.0])))
    with pytest.raises(Refused, match="gripper position"):
        core.step_action(rb.StepActionRequest(action=np.array([0, 0, 0, 0, 0, 0, 0, 2.0])))
    with pytest.raises(Refused, match="NaN"):
        core.step_action(rb.StepActionRequest(action=np.array([np.nan, 0, 0, 0, 0, 0, 0, 0.0])))
    before = core.robot.state().joint_positions
    reply = core.step_action(
        rb.StepActionRequest(action=np.array([0.1, 0, 0, 0, 0, 0, 0, 0.0]), observe=True, cameras=["wrist"])
    )
    assert reply.state.joint_positions[0] > before[0] + 0.005
    assert set(reply.observation.cameras) == {"wrist"}
    reply = core.step_action(
        rb.StepActionRequest(action=np.array([0.0, 0, 0, 0, 0, 0.2, 0, 0.0]), action_space="cartesian_velocity")
    )
    assert reply.applied_action.shape == (8,)


def test_stop_ends_a_running_trajectory_early(serve):
    core = scene(Placed("block", "block", "red", "medium", 0.55, 0.0))
    client = serve(robot_bridge.SPEC, core)
    target = core.robot.state().joint_positions + np.array([1.0, 0, 0, 0, 0, 0, 0])
    traj = _trajectory_to(core, target, speed=0.015)  # 100 s of simulated time
    result = {}
    worker = threading.Thread(
        target=lambda: result.update(
            r=client.call(robot_bridge.EXECUTE_TRAJECTORY, rb.ExecuteTrajectoryRequest(trajectory=traj))
        )
    )
    worker.start()
    time.sleep(0.5)
    stopped = client.call(robot_bridge.STOP)
    worker.join(30)
    assert stopped.was_running
    assert not result["r"].completed and result["r"].stopped_reason == "stopped"
    assert result["r"].elapsed_s < traj.times_s[-1]


TALL_M = 0.12  # taller objects are grasped 4 cm below their top, like a person holds a bottle


def _grasp_plan(kind_name: str):
    kind = OBJECT_KINDS[kind_name]
    h, he = kind.height_m(), kind.half_extents()
    x, y = 0.5, 0.0
    if kind_name == "container":
        return np.array([x, y, h - 0.015]), 0.0
    if kind.container:  # rim grasp on the +x wall, fingers closing radially
        return np.array([x + he[0] - 0.003, y, h - 0.012]), np.pi / 2
    z = h - 0.04 if h > TALL_M else max(0.01, min(h * 0.5, h - 0.02))
    return np.array([x, y, z]), (0.0 if he[0] >= he[1] else np.pi / 2)


GRASPABLE = sorted(k for k, v in OBJECT_KINDS.items() if v.graspable)


@pytest.mark.parametrize("kind_name", GRASPABLE)
def test_each_graspable_object_is_held_while_lifted_10_cm(kind_name):
    kind = OBJECT_KINDS[kind_name]
    core = scene(Placed("o", kind_name, kind.default_colour, kind.default_size, 0.5, 0.0))
    robot = core.robot
    target, yaw = _grasp_plan(kind_name)
    rot = top_down(yaw)
    above = solve_ik(robot, target + np.array([0, 0, 0.12]), rot, robot.state().joint_positions)
    at = solve_ik(robot, target, rot, above)
    lifted = solve_ik(robot, target + np.array([0, 0, 0.10]), rot, at)
    core.gripper(rb.GripperRequest(position=0.0))
    assert core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, above))).completed
    assert core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, at, 0.3))).completed
    z_before = robot.world.data.xpos[robot.world.object_bodies["o"]][2]
    closed = core.gripper(rb.GripperRequest(position=1.0))
    assert closed.state.is_grasped, f"{kind_name}: fingers at {closed.state.gripper_aperture_m * 1000:.1f} mm"
    reply = core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, lifted, 0.5)))
    z_after = robot.world.data.xpos[robot.world.object_bodies["o"]][2]
    assert reply.state.is_grasped
    assert z_after - z_before > 0.09, f"{kind_name} rose only {z_after - z_before:.3f} m"
    assert core.sim_state(Empty()).grasped_object == "o"


def test_closing_on_nothing_is_not_a_grasp():
    core = scene(Placed("block", "block", "red", "medium", 0.6, 0.2))
    reply = core.gripper(rb.GripperRequest(position=1.0))
    assert reply.state.gripper_closed and not reply.state.is_grasped
    assert reply.state.gripper_aperture_m < 0.003


def test_a_real_robot_has_no_simulator_methods(serve):
    class FakeRealRobot:
        backend_name = "fake-real"
        simulated = False

        def limits(self):
            return make_robot([]).limits()

        def tcp_position(self, q):
            return np.array([0.5, 0.0, 0.3])

    client = serve(robot_bridge.SPEC, RobotBridgeCore(FakeRealRobot()))  # type: ignore[arg-type]
    for method in (
        robot_bridge.SIM_STATE,
        robot_bridge.SIM_SEGMENTATION,
        robot_bridge.SIM_EVALUATE,
        robot_bridge.RESET,
    ):
        with pytest.raises(Unavailable, match="not implemented"):
            client.call(method, method.request.example())


def test_scenes_render_to_png_files(tmp_path):
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "pigey", "scenes", "tabletop", "hidden_doll", "--render", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    for name in ("tabletop", "hidden_doll"):
        data = (tmp_path / f"{name}.png").read_bytes()
        assert data.startswith(b"\x89PNG\r\n\x1a\n") and len(data) > 10_000


def test_sim_bench_reports_the_documented_keys():
    from apps.bench.sim import run_sim_bench

    result = run_sim_bench(physics_steps=500, control_steps=5)
    assert result["physics_steps_per_s"] > 0 and result["raw_mujoco_steps_per_s"] > 0
    assert result["control_loop_realtime_factor"] > 0


def test_cartesian_step_actions_leaving_the_workspace_are_refused():
    core = scene(Placed("block", "block", "red", "medium", 0.55, 0.0))
    robot = core.robot
    q = solve_ik(robot, np.array([0.5, 0.0, 0.005]), top_down(0.0), robot.state().joint_positions)
    core.execute_trajectory(rb.ExecuteTrajectoryRequest(trajectory=_trajectory_to(core, q)))
    down = np.array([0, 0, -1.0, 0, 0, 0, 0, 0])
    with pytest.raises(Refused, match="below the table top"):
        core.step_action(rb.StepActionRequest(action=down, action_space="cartesian_velocity"))
