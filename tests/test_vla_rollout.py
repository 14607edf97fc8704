"""Server-side rollouts in the MuJoCo simulator with the scripted policy: put subgoals succeed, abstract
instructions are not solved by reasoning, cancellation, frames, refusals; the prompt parser.

Each rollout serves a real robot_bridge core (MuJoCo) and the vla_server core over real transports;
success is judged by the simulator's predicates (ground truth the policy never sees).
"""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty
from pigey_protocol.messages.vla_server import PolicyMetadata, RolloutRequest
from pigey_protocol.services import robot_bridge, vla_server

from pigey.task import Placement, load_scene, place
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import make_robot
from services.vla_server.backends.scripted import ScriptedPolicy
from services.vla_server.backends.scripted_language import Intent, parse
from services.vla_server.core import VlaServerCore
from services.vla_server.errors import PolicyOutputError
from services.vla_server.policy import APERTURE_KEY, DONE_KEY, TCP_POSE_KEY, Policy
from services.vla_server.rollout import IDLE_STEPS, bridge_action, libero_to_cartesian, prepare_action


def _placed(id: str, kind: str, x: float, y: float, yaw: float = 0.0, colour: str = "red") -> Placement:
    return Placement(id=id, kind=kind, label=id, colour=colour, size="medium", x=x, y=y, z=0.0, yaw=yaw)


def _bridge(placements: list[Placement]) -> SimulatedBridgeCore:
    return SimulatedBridgeCore(make_robot(placements), lambda request: None)


@pytest.fixture(scope="module")
def policy() -> ScriptedPolicy:
    return ScriptedPolicy()


def _serve_pair(serve, bridge: SimulatedBridgeCore, policy: Policy):
    robot = serve(robot_bridge.SPEC, bridge)
    return serve(vla_server.SPEC, VlaServerCore(policy, robot)), robot


@pytest.mark.parametrize("transport", ["zenoh"], indirect=True)
def test_put_subgoal_succeeds_in_simulation(serve, policy):
    block = _placed("block", "block", 0.42, -0.15, yaw=0.5)
    bridge = _bridge([_placed("bowl", "bowl", 0.55, 0.2, colour="blue"), block])  # the target is segment 0
    client, _ = _serve_pair(serve, bridge, policy)
    request = RolloutRequest(subgoal="Put the red block in the blue bowl.", max_steps=300)
    reply = client.call(vla_server.ROLLOUT, request)
    assert reply.failure is None, reply.detail  # the policy reported done before the budget ran out
    assert 0 < reply.steps < 300
    assert bridge.sim_evaluate(rb.EvaluateRequest(predicate="in(block, bowl)")).holds
    assert not reply.observation.robot.is_grasped


@pytest.mark.parametrize("transport", ["jsonl"], indirect=True)
def test_an_abstract_instruction_is_not_solved_by_reasoning(serve, policy):
    """No label word in the prompt: the policy cannot know which object is meant, so it holds still."""
    placements = place(load_scene("kitchen"), seed=0)
    bridge = _bridge(placements)
    client, robot = _serve_pair(serve, bridge, policy)
    before = robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=["wrist"])).robot.joint_positions
    reply = client.call(
        vla_server.ROLLOUT, RolloutRequest(subgoal="pick up something you would put in ratatouille", max_steps=60)
    )
    assert reply.failure == "step_budget_exhausted" and reply.steps == IDLE_STEPS  # bounded: standing still ends it
    assert "stood still" in reply.detail
    assert not reply.observation.robot.is_grasped
    assert bridge.sim_state(Empty()).grasped_object is None
    assert np.max(np.abs(reply.observation.robot.joint_positions - before)) < 0.02  # it did not act at all
    # The same policy, told the object by name, does it: the failure above is understanding, not ability.
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the eggplant", max_steps=200))
    assert reply.failure is None and bridge.sim_state(Empty()).grasped_object == "eggplant"


@pytest.mark.parametrize("transport", ["zenoh"], indirect=True)
def test_cancel_ends_a_running_rollout_and_frames_are_recorded(serve, policy):
    # paced at real time: "wave hello" is not understood, so the arm stands still and the rollout would
    # end by itself after IDLE_STEPS (2 s); the cancel comes before that
    bridge = SimulatedBridgeCore(
        make_robot([_placed("doll", "doll", 0.45, 0.0, colour="pink")]), None, realtime_factor=1.0
    )
    client, _ = _serve_pair(serve, bridge, policy)
    result: dict = {}
    request = RolloutRequest(subgoal="wave hello", max_steps=10_000, record_frames=True, frame_stride=50)
    worker = threading.Thread(target=lambda: result.update(reply=client.call(vla_server.ROLLOUT, request)))
    worker.start()
    time.sleep(1.5)
    cancel = client.call(vla_server.CANCEL)
    worker.join(30)
    assert cancel.was_running
    reply = result["reply"]
    assert reply.failure == "cancelled" and 0 < reply.steps < 10_000
    frames = reply.frames["exterior_1"]
    assert frames.shape[1:] == (120, 160, 3) and frames.dtype == np.uint8
    assert len(frames) == (reply.steps + 49) // 50
    assert set(reply.frames) == {"exterior_1", "wrist"}


@pytest.mark.parametrize("transport", ["jsonl"], indirect=True)
def test_push_pick_put_what_is_held_and_open_the_gripper(serve, policy):
    plate = _placed("plate", "plate", 0.6, -0.3, colour="white")
    bridge = _bridge([_placed("block", "block", 0.5, -0.05, yaw=0.3), _placed("bottle", "bottle", 0.45, 0.25), plate])
    client, _ = _serve_pair(serve, bridge, policy)

    def where(oid: str) -> np.ndarray:
        return np.array(next(o.pose.position for o in bridge.sim_state(Empty()).objects if o.object_id == oid))

    before = where("block")
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="push the block to the left", max_steps=200))
    moved = where("block") - before
    assert reply.failure is None and moved[1] > 0.08 and abs(moved[0]) < 0.04  # left is +y in the base frame
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the bottle", max_steps=200))
    assert reply.failure is None and reply.observation.robot.is_grasped and where("bottle")[2] > 0.1
    # Already holding it: the policy carries it over instead of letting go to grasp it again.
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="put the bottle on the plate", max_steps=200))
    assert reply.failure is None and bridge.sim_evaluate(rb.EvaluateRequest(predicate="on(bottle, plate)")).holds
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the block", max_steps=200))
    assert reply.failure is None and reply.observation.robot.is_grasped
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="open the gripper", max_steps=100))
    assert reply.failure is None and reply.steps < 60 and not reply.observation.robot.gripper_closed
    assert bridge.sim_state(Empty()).grasped_object is None


class _RunAwayPolicy(Policy):
    """Turns joint 1 at full speed forever (the robot bridge must refuse it at the workspace edge)."""

    @property
    def metadata(self) -> PolicyMetadata:
        return PolicyMetadata(backend="runaway", action_dim=8, chunk_size=10, control_hz=15.0, image_size=(224, 224))

    def infer(self, obs):
        actions = np.zeros((10, 8))
        actions[:, 0] = 3.0  # clipped to 1.0 by the rollout
        actions[:, 7] = 0.7  # binarised to 1.0
        return {"actions": actions}


@pytest.mark.parametrize("transport", ["jsonl"], indirect=True)
def test_a_refused_action_ends_the_rollout_with_limit_violation(serve):
    bridge = _bridge([])
    client, _ = _serve_pair(serve, bridge, _RunAwayPolicy())
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="spin", max_steps=300))
    assert reply.failure == "limit_violation" and "refused" in reply.detail and reply.steps < 300
    assert reply.observation.robot.gripper_closed


def test_prepare_action_binarises_the_gripper_and_clips():
    out = prepare_action(np.array([2.0, -3.0, 0.5, 0, 0, 0, 0, 0.49]))
    assert out.tolist() == [1.0, -1.0, 0.5, 0, 0, 0, 0, 0.0]
    assert prepare_action(np.array([0, 0, 0, 0, 0, 0, 0, 0.5]))[7] == 1.0


LABELS = {0: "blue bowl", 1: "doll", 2: "red cube", 3: "plate", 4: "eggplant", 5: "large bowl"}


@pytest.mark.parametrize(
    "prompt, intent",
    [
        ("pick up the doll", Intent("pick", obj=1)),
        ("Please grab the red cube.", Intent("pick", obj=2)),
        ("put the doll in the blue bowl", Intent("put", obj=1, target=0, relation="in")),
        ("place the red cube on the plate", Intent("put", obj=2, target=3, relation="on")),
        ("put the eggplant into the large bowl", Intent("put", obj=4, target=5, relation="in")),
        ("Pick up the doll and put it in the blue bowl.", Intent("put", obj=1, target=0, relation="in")),
        ("grab the red cube then place it on the plate", Intent("put", obj=2, target=3, relation="on")),
        ("push the doll to the left", Intent("push", obj=1, direction="left")),
        ("open the gripper", Intent("open")),
        ("pick up something you would put in ratatouille", Intent("hold")),
        ("clean up the table", Intent("hold")),
        ("the doll, I think, and then the plate", Intent("pick", obj=1)),
        ("move eggplant plate", Intent("put", obj=4, target=3, relation="on")),
        ("a child is coming over, put the toys on the plate", Intent("hold")),  # "toys" names no label
        ("the doll goes into the large bowl", Intent("put", obj=1, target=5, relation="in")),
    ],
)
def test_prompt_parser_knows_only_label_words_and_a_few_verbs(prompt, intent):
    assert parse(prompt, LABELS) == intent


def test_vla_bench_reports_the_documented_keys():
    from apps.bench.vla import run_vla_bench

    result = run_vla_bench(iterations=10, trials=1)
    for key in ("infer_median_ms", "echo_median_ms", "overhead_ratio", "rollout_realtime_factor"):
        assert result[key] > 0, key
    assert result["overhead_ratio"] == pytest.approx(result["infer_median_ms"] / result["echo_median_ms"], rel=0.02)
    assert result["scripted_put_success_rate"] in (0.0, 1.0) and result["setup"]["trials"] == 1


# --- LIBERO's action space ----------------------------------------------------------------------


def test_libero_actions_map_to_cartesian_velocity():
    row = np.array([0.5, -0.2, 1.5, 0.1, 0.0, -0.1, -1.0])
    np.testing.assert_allclose(libero_to_cartesian(row), [0.5, -0.2, 1.5, 0.1, 0.0, -0.1, 0.0, 0.0])
    action, space = bridge_action(row, "libero")
    assert space == "cartesian_velocity"
    np.testing.assert_allclose(action, [0.5, -0.2, 1.0, 0.1, 0.0, -0.1, 0.0, 0.0])  # clipped, gripper open
    for gripper, closed in [(1.0, 1.0), (0.2, 1.0), (-0.2, 0.0), (3.0, 1.0)]:  # LIBERO -1 open ... +1 closed
        assert bridge_action(np.array([0, 0, 0, 0, 0, 0, gripper]), "libero")[0][7] == closed
    droid = np.array([0.3, -2.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.7])
    action, space = bridge_action(droid, "joint_velocity")  # DROID rows: unchanged behaviour
    assert space == "joint_velocity" and np.array_equal(action, prepare_action(droid))
    with pytest.raises(PolicyOutputError, match="action space 'ee_pose'"):
        bridge_action(droid, "ee_pose")


class _ConstantLibero(Policy):
    """Forward (+x) at 0.3 with the gripper closed, in LIBERO's 7-D action space; done at the third query."""

    def __init__(self) -> None:
        self.queries = 0

    @property
    def metadata(self) -> PolicyMetadata:
        return PolicyMetadata(
            backend="fake-libero", action_dim=7, chunk_size=10, control_hz=15.0, image_size=(224, 224),
            extra={"action_space": "libero"},
        )  # fmt: skip

    def infer(self, obs):
        self.queries += 1
        assert obs[TCP_POSE_KEY].shape == (4, 4) and obs[APERTURE_KEY].shape == (1,)
        return {"actions": np.tile([0.3, 0, 0, 0, 0, 0, 1.0], (10, 1)), DONE_KEY: self.queries > 2}


@pytest.mark.parametrize("transport", ["zenoh"], indirect=True)
def test_a_rollout_drives_libero_actions_as_cartesian_velocity(serve):
    bridge = _bridge([_placed("doll", "doll", 0.6, 0.3, colour="pink")])
    client, robot = _serve_pair(serve, bridge, _ConstantLibero())
    before = np.asarray(robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=[])).robot.ee_pose.position)
    reply = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="forward", max_steps=100, open_loop_horizon=8))
    assert reply.failure is None and reply.steps == 16
    moved = np.asarray(reply.observation.robot.ee_pose.position) - before
    assert moved[0] > 0.03 and abs(moved[1]) < moved[0] / 3 and abs(moved[2]) < moved[0] / 3, moved
    assert reply.observation.robot.gripper_closed  # LIBERO's +1 is closed
