"""TAMP service on the simulated robot and sim perception: contract over both transports, every
failure code provoked, the closed-loop split, look-away / look-back, release and go-home.

The stack is real (MuJoCo robot bridge, perception on the simulator's RGB-D + segmentation,
pinocchio, OMPL, the MuJoCo collision model); only some tests wrap the bridge to inject a
halted motion or a timeout, or pass hand-made detections.
"""

from __future__ import annotations

import threading
import time

import msgspec
import numpy as np
import pytest
from pigey_protocol import Refused
from pigey_protocol.errors import RpcTimeout
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty, FailureCode
from pigey_protocol.messages.perception import PerceiveRequest
from pigey_protocol.messages.tamp import DropAboveRequest, LookAwayRequest, LookBackRequest, MotionRequest, PickRequest
from pigey_protocol.services import robot_bridge, tamp
from tamp_scenes import box_detection

from apps.bench.tamp import SimStack
from pigey.task import Placement
from services.tamp.core import TampCore, TampSettings
from services.tamp.local import InProcessClient
from services.tamp.model import SceneModel
from services.tamp.planner import PlannerSettings

EXTERIOR = {"exterior_1", "exterior_2"}


def placed(pid: str, kind: str, x: float, y: float, yaw: float = 0.0, colour: str = "red") -> Placement:
    return Placement(id=pid, kind=kind, label=pid, colour=colour, size=None, x=x, y=y, z=0.0, yaw=yaw)


def block_and_bowl(images: bool = False) -> SimStack:
    return SimStack(
        [placed("block", "block", 0.5, -0.12, 0.3), placed("bowl", "bowl", 0.55, 0.2, 0.0, "blue")], images=images
    )


@pytest.fixture
def stack():
    s = block_and_bowl()
    yield s
    s.close()


def detections(stack: SimStack):
    return stack.perception.perceive(PerceiveRequest()).detections


# -- contract ---------------------------------------------------------------------------------


def test_contract_over_the_transport(serve):
    s = block_and_bowl(images=True)
    try:
        client = serve(tamp.SPEC, s.tamp)
        health, _ = client.health()
        assert health.backend == "pinocchio-ompl"
        assert {"pick", "drop_above", "release", "go_home", "look_away", "look_back", "cancel"} <= set(health.methods)

        picked = client.call(tamp.PICK, PickRequest(label="block"))
        assert picked.success and picked.failure is None and picked.is_grasped
        assert 0.04 < picked.gripper_width_m < 0.06
        assert {"wrist"} | EXTERIOR <= set(picked.images_after) and picked.images_before["wrist"].shape == (240, 320, 3)
        traj = picked.trajectory
        assert traj is not None and np.all(np.diff(traj.times_s) > 0) and traj.positions_rad.shape[1] == 7

        dropped = client.call(tamp.DROP_ABOVE, DropAboveRequest(target_label="bowl"))
        assert dropped.success and not dropped.is_grasped
        s.bridge.robot.settle_objects(1.0)
        assert s.holds("in(block, bowl)")

        unknown = client.call(tamp.PICK, PickRequest(label="blok"))
        assert not unknown.success and unknown.failure == FailureCode.UNKNOWN_LABEL
        assert "Did you mean 'block'?" in unknown.message
        home = client.call(tamp.GO_HOME)
        assert home.success and s.bridge.robot.state().named_pose == "home"
        assert client.call(tamp.CANCEL).was_running is False
    finally:
        s.close()


# -- the closed-loop split --------------------------------------------------------------------


def test_pick_then_drop_above_into_a_bowl_with_given_detections(stack):
    seen = detections(stack)
    picked = stack.tamp.pick(PickRequest(label="block", detections=seen))
    assert picked.success and picked.is_grasped and stack.bridge.sim_state(Empty()).grasped_object == "block"
    assert stack.tamp.last_plan.planning_ms < 1000
    with pytest.raises(Refused, match="already holds"):
        stack.tamp.pick(PickRequest(label="bowl", detections=seen))
    dropped = stack.tamp.drop_above(DropAboveRequest(target_label="bowl"))
    assert dropped.success, dropped.message
    stack.bridge.robot.settle_objects(1.0)
    assert stack.holds("in(block, bowl)")


def test_drop_above_an_open_container_lowers_the_object_inside_before_releasing():
    s = SimStack([placed("glue", "glue", 0.45, -0.15), placed("basket", "basket", 0.55, 0.18, 0.2, "brown")])
    try:
        assert s.tamp.pick(PickRequest(label="glue")).success
        hang = s.tamp._held.hang_m
        result = s.tamp.drop_above(DropAboveRequest(target_label="basket"))
        assert result.success, result.message
        descent = next(seg for seg in s.tamp.last_plan.segments if seg.name == "descent")
        release_bottom = s.tamp.kin.fk(descent.path[-1]).position[2] - hang
        assert release_bottom < 0.05  # well below the 9 cm rim: it is put down, not dropped
        s.bridge.robot.settle_objects(1.0)
        assert s.holds("in(glue, basket)")
    finally:
        s.close()


def test_drop_above_in_absolute_mode_puts_the_object_at_the_point(stack):
    assert stack.tamp.pick(PickRequest(label="block")).success
    result = stack.tamp.drop_above(DropAboveRequest(abs_x=0.4, abs_y=0.15, abs_z=0.0))
    assert result.success, result.message
    stack.bridge.robot.settle_objects(1.0)
    x, y, _, _ = stack.bridge.robot.object_pose("block")
    assert np.hypot(x - 0.4, y - 0.15) < 0.03
    assert stack.holds("on(block, table)")


def test_pick_from_the_look_away_pose_and_drop_beside_a_target_with_an_offset(stack):
    assert stack.tamp.look_away(LookAwayRequest()).success
    picked = stack.tamp.pick(PickRequest(label="block"))  # turns back to see the table first
    assert picked.success, picked.message
    dropped = stack.tamp.drop_above(DropAboveRequest(target_label="bowl", dy_m=-0.15))
    assert dropped.success and "offset by (+0.00, -0.15) m" in dropped.message
    stack.bridge.robot.settle_objects(1.0)
    x, y, _, _ = stack.bridge.robot.object_pose("block")
    assert np.hypot(x - 0.55, y - 0.05) < 0.03 and stack.holds("on(block, table)")


def test_release_opens_the_gripper_and_forgets_the_held_object(stack):
    assert stack.tamp.pick(PickRequest(label="block")).success
    released = stack.tamp.release(MotionRequest())
    assert released.success and not released.is_grasped and released.gripper_width_m > 0.08
    assert stack.tamp.drop_above(DropAboveRequest(target_label="bowl")).failure == FailureCode.NOT_HOLDING


def test_look_away_hides_the_table_and_look_back_verifies_then_returns():
    s = block_and_bowl(images=True)
    try:
        away = s.tamp.look_away(LookAwayRequest(wait_s=0.5))
        assert away.success and s.bridge.robot.state().named_pose == "look_away"
        assert set(away.images_after) == {"wrist"}  # blind to the table
        peek = s.tamp.look_back(LookBackRequest(verify_only=True, wait_s=0.2))
        assert peek.success and EXTERIOR <= set(peek.images_after)
        assert s.bridge.robot.state().named_pose == "look_away"  # did not move
        back = s.tamp.look_back(LookBackRequest(verify_only=False))
        assert back.success and s.bridge.robot.state().named_pose == "capture"
        assert s.tamp.pick(PickRequest(label="block")).success  # plans from the capture pose
    finally:
        s.close()


# -- every failure code -----------------------------------------------------------------------


def test_unknown_label(stack):
    result = stack.tamp.pick(PickRequest(label="unicorn"))
    assert not result.success and result.failure == FailureCode.UNKNOWN_LABEL
    assert "block" in result.message and "bowl" in result.message
    assert result.trajectory is None
    drop = DropAboveRequest(target_label="unicorn", detections=detections(stack))
    assert stack.tamp.pick(PickRequest(label="block")).success
    assert stack.tamp.drop_above(drop).failure == FailureCode.UNKNOWN_LABEL


def test_not_holding_refuses_without_moving(stack):
    q_before = stack.bridge.robot.state().joint_positions
    result = stack.tamp.drop_above(DropAboveRequest(target_label="bowl"))
    assert not result.success and result.failure == FailureCode.NOT_HOLDING and result.trajectory is None
    assert np.allclose(stack.bridge.robot.state().joint_positions, q_before, atol=1e-3)


def test_no_grasp_found_for_an_object_wider_than_the_jaws(stack):
    board = box_detection("board", (0.5, 0.0, 0.02), (0.22, 0.2, 0.04))
    result = stack.tamp.pick(PickRequest(label="board", detections=[board]))
    assert result.failure == FailureCode.NO_GRASP_FOUND and "85 mm" in result.message


def test_unreachable_outside_the_workspace(stack):
    far = box_detection("far block", (0.97, 0.1, 0.025), (0.05, 0.05, 0.05))
    result = stack.tamp.pick(PickRequest(label="far block", detections=[far]))
    assert result.failure == FailureCode.UNREACHABLE and "workspace" in result.message


def test_ik_failed_when_the_joint_limits_forbid_the_grasp(stack):
    limits = stack.bridge.limits(Empty())
    lower, upper = limits.joint_lower_rad.copy(), limits.joint_upper_rad.copy()
    for j in (0, 2, 4, 6):  # only the pitch joints may move: the arm stays in its x-z plane
        lower[j], upper[j] = -0.05, 0.05
    narrow = msgspec.structs.replace(limits, joint_lower_rad=lower, joint_upper_rad=upper)
    core = TampCore(
        InProcessClient(robot_bridge.SPEC, stack.bridge), limits=narrow, settings=TampSettings(images=False)
    )
    side = box_detection("side block", (0.45, 0.3, 0.025), (0.05, 0.05, 0.05))
    result = core.pick(PickRequest(label="side block", detections=[side]))
    assert result.failure == FailureCode.IK_FAILED, result.message


def test_collision_when_every_grasp_is_blocked_from_above(stack):
    block = box_detection("block", (0.5, -0.12, 0.025), (0.05, 0.05, 0.05))
    shelf = box_detection("shelf", (0.5, -0.12, 0.14), (0.3, 0.3, 0.02))
    result = stack.tamp.pick(PickRequest(label="block", detections=[block, shelf]))
    assert result.failure == FailureCode.COLLISION, result.message


def test_plan_failed_when_no_path_is_found_in_time(stack):
    block = box_detection("block", (0.55, -0.25, 0.025), (0.05, 0.05, 0.05))
    column = box_detection("column", (0.486, -0.1, 0.118), (0.06, 0.06, 0.237))  # across the straight path
    scene = [block, column]
    q0 = stack.bridge.robot.state().joint_positions
    plan = stack.tamp.tasks.plan_pick(SceneModel.from_detections(scene), "block", q0)
    assert len(plan.segments[0].path) > 2  # the straight move is blocked; RRTConnect finds a way round
    starved = TampSettings(images=False, planner=PlannerSettings(time_limit_s=1e-6, simplify_time_s=0.0))
    limits = stack.bridge.limits(Empty())
    core = TampCore(InProcessClient(robot_bridge.SPEC, stack.bridge), limits=limits, settings=starved)
    result = core.pick(PickRequest(label="block", detections=scene))
    assert result.failure == FailureCode.PLAN_FAILED, result.message
    assert result.trajectory is None  # nothing moved


def test_grasp_empty_when_the_fingers_close_on_nothing(stack):
    phantom = box_detection("phantom", (0.4, 0.0, 0.025), (0.05, 0.05, 0.05))  # nothing is there
    result = stack.tamp.pick(PickRequest(label="phantom", detections=[phantom]))
    assert not result.success and result.failure == FailureCode.GRASP_EMPTY
    assert not result.is_grasped and result.trajectory is not None  # it did move and close


class _Wrapped(InProcessClient):
    """A bridge client whose execute_trajectory misbehaves."""

    def __init__(self, core, mode: str) -> None:
        super().__init__(robot_bridge.SPEC, core)
        self.mode = mode

    def call(self, method, request=None, *, timeout_s=None):
        if method is robot_bridge.EXECUTE_TRAJECTORY:
            if self.mode == "timeout":
                raise RpcTimeout("robot_bridge.execute_trajectory: no reply within 120.0 s")
            if self.mode == "slow":
                time.sleep(0.3)
            if self.mode == "halt":
                state = self.core.robot.state()
                return rb.MotionReply(completed=False, stopped_reason="contact", elapsed_s=0.1, state=state)
        return super().call(method, request, timeout_s=timeout_s)


@pytest.mark.parametrize(("mode", "code"), [("halt", FailureCode.COLLISION), ("timeout", FailureCode.TIMEOUT)])
def test_halted_motion_is_a_collision_and_a_silent_bridge_a_timeout(stack, mode, code):
    core = TampCore(_Wrapped(stack.bridge, mode), stack.tamp.perception, settings=TampSettings(images=False))
    result = core.pick(PickRequest(label="block"))
    assert not result.success and result.failure == code, result.message


def test_cancel_aborts_a_running_pick(stack):
    core = TampCore(_Wrapped(stack.bridge, "slow"), stack.tamp.perception, settings=TampSettings(images=False))
    box: dict = {}
    worker = threading.Thread(target=lambda: box.setdefault("r", core.pick(PickRequest(label="block"))))
    worker.start()
    deadline = time.monotonic() + 10
    while not core._busy.is_set() and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.1)
    assert core.cancel(Empty()).was_running
    worker.join(timeout=30)
    assert box["r"].failure == FailureCode.CANCELLED and not box["r"].success


def test_results_encode_as_protocol_messages(stack):
    result = stack.tamp.pick(PickRequest(label="unicorn"))
    assert msgspec.msgpack.decode(msgspec.msgpack.encode(result.failure)) == "unknown_label"
