"""Simulated episodes: each perturbation fires from its condition, predicates on real physics,
hollow containers, and covers that hide what is under them."""

from __future__ import annotations

import numpy as np
import pytest
from pigey_protocol import BadRequest
from pigey_protocol.messages import robot_bridge as rb
from sim_motion import joint_path, solve_ik, top_down

from pigey.task import load_task, place
from pigey.task.predicates import evaluate
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import MujocoRobot
from services.robot_bridge.sim.world import build_world


def robot_for(objects: list[dict], perturbations: list[dict] = (), seed: int = 0) -> MujocoRobot:
    task = load_task({"scene": {"name": "t", "objects": objects}, "perturbations": list(perturbations)})
    placements = place(task.scene, seed)
    return MujocoRobot(build_world(placements), placements, perturbations=task.perturbations, seed=seed)


def move_to(robot: MujocoRobot, xyz, yaw: float = 0.0, speed: float = 0.8) -> None:
    q_from = robot.state().joint_positions
    q_to = solve_ik(robot, np.asarray(xyz, dtype=float), top_down(yaw), q_from)
    times, positions = joint_path(q_from, q_to, speed)
    positions[0] = q_from
    assert robot.execute_trajectory(times, positions, lambda: False).completed


def pick(robot: MujocoRobot, oid: str, grasp_z: float, yaw: float = 0.0) -> None:
    x, y, _, _ = robot.object_pose(oid)
    robot.set_gripper(0.0, wait=True)
    move_to(robot, (x, y, grasp_z + 0.12), yaw)
    move_to(robot, (x, y, grasp_z), yaw, speed=0.3)
    robot.set_gripper(1.0, wait=True)
    move_to(robot, (x, y, grasp_z + 0.15), yaw, speed=0.5)
    assert robot.grasped_object() == oid


def kinds(robot: MujocoRobot, kind: str) -> list[dict]:
    return [e for e in robot.episode.events if e.kind == kind]


def fired(robot: MujocoRobot, detail: str) -> list:
    return [e for e in robot.episode.events if e.kind == "perturbation" and e.detail == detail]


def holds(robot: MujocoRobot, expr: str) -> bool:
    return evaluate(expr, robot.episode.record(robot))


def test_relocate_moves_the_target_while_the_gripper_approaches():
    robot = robot_for(
        [{"id": "tape", "kind": "tape", "pose": {"x": 0.5, "y": 0.0}}],
        [{"kind": "relocate", "object": "tape", "distance_m": 0.15}],
    )
    before = np.array(robot.object_pose("tape")[:2])
    move_to(robot, (0.5, 0.0, 0.25))
    assert not fired(robot, "relocate")  # still high above it
    move_to(robot, (0.5, 0.0, 0.04), speed=0.3)
    assert len(fired(robot, "relocate")) == 1
    moved = np.linalg.norm(np.array(robot.object_pose("tape")[:2]) - before)
    assert 0.12 < moved < 0.18
    robot.set_gripper(1.0, wait=True)
    assert robot.grasped_object() is None  # the grasp at the old pose closes on nothing


def test_remove_on_contact_takes_away_whichever_object_the_gripper_touches():
    robot = robot_for(
        [
            {"id": "cup_a", "kind": "cup", "colour": "red", "pose": {"x": 0.5, "y": 0.0}},
            {"id": "cup_b", "kind": "cup", "colour": "blue", "pose": {"x": 0.5, "y": 0.25}},
        ],
        [{"kind": "remove_on_contact", "object": "any"}],
    )
    x, y, _, _ = robot.object_pose("cup_a")
    robot.set_gripper(0.0, wait=True)
    move_to(robot, (x + 0.037, y, 0.2), np.pi / 2)
    move_to(robot, (x + 0.037, y, 0.075), np.pi / 2, speed=0.3)  # fingers around the rim
    robot.set_gripper(1.0, wait=True)
    assert [e.objects for e in fired(robot, "remove_on_contact")] == [["cup_a"]]
    assert robot.is_parked("cup_a") and robot.grasped_object() is None
    assert {o.object_id for o in robot.ground_truth().objects} == {"cup_b"}
    assert holds(robot, "unmoved(cup_b)")


def test_drop_onto_fills_the_destination_during_placement():
    robot = robot_for(
        [
            {"id": "block", "kind": "block", "pose": {"x": 0.45, "y": -0.2}},
            {"id": "plate", "kind": "plate", "pose": {"x": 0.55, "y": 0.2}},
            {"id": "glue", "kind": "glue", "pose": {"x": 0.35, "y": 0.3}},
        ],
        [{"kind": "drop_onto", "object": "glue", "target": "plate"}],
    )
    pick(robot, "block", 0.025)
    assert not fired(robot, "drop_onto")
    move_to(robot, (0.55, 0.2, 0.2))
    assert len(fired(robot, "drop_onto")) == 1
    robot.settle_objects(0.8)
    assert holds(robot, "on(glue, plate)")
    assert robot.grasped_object() == "block"


def test_displace_after_release_moves_the_receptacle_from_under_the_falling_object():
    robot = robot_for(
        [
            {"id": "block", "kind": "block", "pose": {"x": 0.45, "y": -0.2}},
            {"id": "bowl", "kind": "bowl", "colour": "green", "pose": {"x": 0.55, "y": 0.15}},
        ],
        [{"kind": "displace_after_release", "object": "bowl", "distance_m": 0.15}],
    )
    bowl_before = np.array(robot.object_pose("bowl")[:2])
    pick(robot, "block", 0.025)
    move_to(robot, (0.55, 0.15, 0.12))
    robot.set_gripper(0.0, wait=True)
    robot.settle_objects(0.8)
    assert [e.kind for e in robot.episode.events if e.kind in ("grasp", "release")] == ["grasp", "release"]
    assert len(fired(robot, "displace_after_release")) == 1
    assert np.linalg.norm(np.array(robot.object_pose("bowl")[:2]) - bowl_before) > 0.12
    assert not holds(robot, "in(block, bowl)") and holds(robot, "on(block, table)")


def test_shuffle_while_blind_covers_the_cameras_moves_everything_then_clears():
    robot = robot_for(
        [
            {"id": "cup", "kind": "cup", "pose": {"x": 0.45, "y": 0.2}},
            {"id": "block", "kind": "block", "pose": {"x": 0.55, "y": -0.2}},
            {"id": "doll", "kind": "doll", "pose": {"x": 0.6, "y": 0.05}},
        ],
        [{"kind": "shuffle_while_blind", "objects": "all"}],
    )
    core = SimulatedBridgeCore(robot, lambda request: ("t", 3))
    clear_view = robot.render("exterior_1").astype(float)
    core.move_to_named(rb.MoveToNamedRequest(pose="look_away"))
    assert robot.state().named_pose == "look_away"
    assert len(fired(robot, "shuffle_while_blind")) == 1
    covered = robot.render("exterior_1").astype(float)
    assert np.abs(covered - clear_view).mean() > 40  # the view is occluded
    assert holds(robot, "not(pose_near(cup, initial))") and holds(robot, "not(unmoved(*))")
    core.hold(rb.HoldRequest(seconds=2.5))
    assert kinds(robot, "hands_free")
    assert np.abs(robot.render("exterior_1").astype(float) - clear_view).mean() < 25  # clear again


def test_demonstration_shows_one_move_per_observation_then_resets_and_clears():
    robot = robot_for(
        [
            {"id": "block", "kind": "block", "pose": {"x": 0.45, "y": -0.2}},
            {"id": "plate", "kind": "plate", "pose": {"x": 0.55, "y": 0.2}},
            {"id": "cup", "kind": "cup", "pose": {"x": 0.35, "y": 0.35}},
        ],
        [{"kind": "demonstrate", "moves": [{"object": "block", "to": "plate"}, {"object": "cup", "to": [0.6, -0.25]}]}],
    )
    robot.observe(["exterior_1"], depth=False)
    assert holds(robot, "on(block, plate)") and holds(robot, "pose_near(cup, initial)")
    robot.observe(["exterior_1"], depth=False)
    assert holds(robot, "near(cup, [0.6, -0.25], 0.02)")
    robot.observe(["exterior_1"], depth=False)
    assert holds(robot, "unmoved(*)")  # the demonstrator reset the scene
    assert not kinds(robot, "hands_free")
    robot.observe(["exterior_1"], depth=False)
    assert [e.objects for e in kinds(robot, "demo_move")] == [["block", "plate"], ["cup"]]
    assert kinds(robot, "demo_reset") and kinds(robot, "hands_free")


@pytest.mark.parametrize("container", ["cup", "bowl", "basket"])
def test_containers_are_hollow(container):
    robot = robot_for(
        [
            {"id": "c", "kind": container, "pose": {"x": 0.5, "y": 0.1}},
            {"id": "block", "kind": "block", "size": "small", "pose": {"x": 0.5, "y": -0.2}},
        ]
    )
    x, y, _, _ = robot.object_pose("c")
    robot.teleport("block", x, y, robot.object_aabb("c")[1][2] + 0.02, 0.0)
    robot.settle_objects(1.0)
    assert holds(robot, "in(block, c)")
    assert robot.object_aabb("block")[0][2] < robot.object_aabb("c")[1][2] - 0.01  # below the rim


def test_a_cover_hides_the_doll_until_it_is_lifted_off():
    robot = robot_for(
        [
            {"id": "container", "kind": "container", "pose": {"x": 0.5, "y": 0.0}},
            {"id": "doll", "kind": "doll", "size": "small", "pose": {"under": "container", "yaw_deg": 45}},
        ]
    )
    doll = robot.world.object_ids.index("doll")
    assert holds(robot, "under(doll, container)")
    assert not any((robot.segmentation(c) == doll).any() for c in ("exterior_1", "exterior_2"))
    pick(robot, "container", robot.object_aabb("container")[1][2] - 0.015)
    move_to(robot, (0.5, 0.3, 0.35))
    assert not holds(robot, "under(doll, container)")
    assert any((robot.segmentation(c) == doll).sum() > 50 for c in ("exterior_1", "exterior_2"))


def test_sim_evaluate_checks_predicates_on_the_episode():
    robot = robot_for([{"id": "block", "kind": "block", "pose": {"x": 0.5, "y": 0.0}}])
    core = SimulatedBridgeCore(robot, lambda request: ("t", 1))
    assert core.sim_evaluate(rb.EvaluateRequest(predicate="on(block, table)")).holds
    assert not core.sim_evaluate(rb.EvaluateRequest(predicate="grasped(block)")).holds
    with pytest.raises(BadRequest, match="invalid predicate"):
        core.sim_evaluate(rb.EvaluateRequest(predicate="on(block, plate"))
    with pytest.raises(BadRequest, match="plate"):
        core.sim_evaluate(rb.EvaluateRequest(predicate="on(block, plate)"))
    pick(robot, "block", 0.025)
    reply = core.sim_evaluate(rb.EvaluateRequest(predicate="grasped(block)"))
    assert reply.holds and reply.snapshots == 3  # initial, just before the pick, now


def test_sequence_is_judged_on_the_snapshots_taken_at_each_release():
    robot = robot_for(
        [
            {"id": "block", "kind": "block", "pose": {"x": 0.45, "y": -0.25}},
            {"id": "plate", "kind": "plate", "pose": {"x": 0.5, "y": 0.05}},
            {"id": "basket", "kind": "basket", "pose": {"x": 0.45, "y": 0.35}},
        ]
    )
    pick(robot, "block", 0.025)
    move_to(robot, (0.5, 0.05, 0.07))
    robot.set_gripper(0.0, wait=True)
    move_to(robot, (0.5, 0.05, 0.2))
    robot.settle_objects(0.5)
    assert holds(robot, "on(block, plate)")
    pick(robot, "block", 0.012 + 0.025)
    move_to(robot, (0.45, 0.35, 0.15))
    robot.set_gripper(0.0, wait=True)
    move_to(robot, (0.45, 0.35, 0.3))
    robot.settle_objects(0.5)
    assert holds(robot, "in(block, basket)")
    assert holds(robot, "sequence(on(block, plate), in(block, basket))")
    assert not holds(robot, "sequence(in(block, basket), on(block, plate))")
