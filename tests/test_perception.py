"""Perception on the simulator: contract over both transports, geometry against ground truth,
occlusion, colour names, stable and distinct labels, look-away, verification, label noise.

Ground truth (object AABBs) is read here, in the test, only to score what perception measured.
"""

from __future__ import annotations

import numpy as np
import pytest
from pigey_protocol import BadRequest, NotFound
from pigey_protocol.codec import MSGPACK
from pigey_protocol.errors import ErrorReply
from pigey_protocol.messages.perception import PerceiveRequest, VerifyCandidateRequest
from pigey_protocol.messages.robot_bridge import ObserveRequest
from pigey_protocol.services import perception

from pigey.task import load_scene, place
from pigey.task.objects import COLOURS
from services.perception.core import PerceptionCore
from services.perception.noise import SynonymDrift
from services.perception.sim_detector import SimDetector
from services.robot_bridge.sim.mujoco_robot import MujocoRobot
from services.robot_bridge.sim.world import build_world


def sim(scene) -> MujocoRobot:
    placements = place(load_scene(scene), 0)
    return MujocoRobot(build_world(placements), placements)


def core_for(robot: MujocoRobot, detector=None) -> PerceptionCore:
    def observe(request: ObserveRequest):
        return robot.observe(request.cameras, request.depth, request.segmentation)

    return PerceptionCore(detector or SimDetector(), observe)


def ground_truth_centre(robot: MujocoRobot, label: str) -> np.ndarray:
    oid = {v: k for k, v in robot.labels.items()}[label]
    lo, hi = robot.object_aabb(oid)
    return (lo + hi) / 2


def test_contract_over_the_transport(serve):
    robot = sim("tabletop")
    client = serve(perception.SPEC, core_for(robot))
    reply = client.call(perception.PERCEIVE, PerceiveRequest())
    assert {d.label for d in reply.detections} == {"cup", "plate", "doll", "blue bowl"}
    assert set(reply.observation.cameras) == {"exterior_1", "exterior_2", "wrist"}
    assert reply.observation.segments == [] and reply.observation.cameras["wrist"].segmentation is None
    doll = next(d for d in reply.detections if d.label == "doll")
    assert doll.points_m.shape[1] == 3 and 50 < len(doll.points_m) <= 600 and doll.points_m.dtype == np.float32
    assert doll.colour == "pink" and doll.visible_fraction > 0.9 and "exterior_1" in doll.bboxes
    assert {"observe_ms", "detect_ms", "geometry_ms", "total_ms"} <= set(reply.timing_ms)

    verdict = client.call(
        perception.VERIFY_CANDIDATE, VerifyCandidateRequest(label="blue bowl", query="the blue bowl?")
    )
    assert verdict.answer == "yes" and verdict.crop is not None and verdict.crop.shape[2] == 3
    with pytest.raises(NotFound, match=r"unknown label 'cupp'; known: blue bowl, cup, doll, plate"):
        client.call(perception.VERIFY_CANDIDATE, VerifyCandidateRequest(label="cupp", query="is it a cup?"))
    with pytest.raises(BadRequest, match="unknown camera 'top'"):
        client.call(perception.PERCEIVE, PerceiveRequest(cameras=["top"]))

    codec = client.transport.codec
    for method, body in [("verify_candidate", {"label": 5, "query": "x"}), ("perceive", {"cameras": "wrist"})]:
        ok, data = client.transport.call("perception", method, codec.encode(body), 5.0)
        assert not ok and codec.decode(data, ErrorReply).code == "bad_request"
    assert client.call(perception.PERCEIVE, PerceiveRequest(include_points=False)).detections[0].points_m is None


def test_an_observation_without_segmentation_is_refused_by_the_sim_detector():
    robot = sim("tabletop")
    core = core_for(robot)
    plain = robot.observe(None, depth=True)
    with pytest.raises(BadRequest, match="segmentation=True"):
        core.perceive(PerceiveRequest(observation=plain))
    no_depth = robot.observe(None, depth=False, segmentation=True)
    with pytest.raises(BadRequest, match="no depth image"):
        core.perceive(PerceiveRequest(observation=no_depth))


@pytest.mark.parametrize("scene", ["tabletop", "kitchen", "hidden_doll"])
def test_centroids_of_unoccluded_objects_are_within_2_cm(scene):
    robot = sim(scene)
    detections = core_for(robot).perceive(PerceiveRequest()).detections
    assert len(detections) == len(robot.labels) - (1 if scene == "hidden_doll" else 0)
    for d in detections:
        error = np.linalg.norm(np.array(d.centroid_m) - ground_truth_centre(robot, d.label))
        assert error < 0.02, f"{d.label}: {error * 100:.1f} cm"
        assert d.visible_fraction > 0.75  # the gripper fingers cut into the wrist view


def test_extents_and_orientation_follow_the_object():
    robot = sim({"name": "t", "objects": [{"id": "k", "kind": "knife", "pose": {"x": 0.5, "y": 0.1, "yaw_deg": 30}}]})
    (knife,) = core_for(robot).perceive(PerceiveRequest()).detections
    assert knife.extents_m[0] == pytest.approx(0.21, abs=0.02) and knife.extents_m[1] < 0.04
    w, _, _, z = knife.orientation_wxyz
    yaw = np.degrees(2 * np.arctan2(z, w))
    assert min(abs(yaw - 30), abs(yaw + 150)) < 6


def test_a_hidden_doll_is_not_detected_until_its_cover_is_lifted():
    robot = sim("hidden_doll")
    core = core_for(robot)
    assert "doll" not in {d.label for d in core.perceive(PerceiveRequest()).detections}
    robot.teleport("container", 0.5, 0.4, 0.0, 0.0)
    labels = {d.label: d for d in core.perceive(PerceiveRequest()).detections}
    assert "doll" in labels
    error = np.linalg.norm(np.array(labels["doll"].centroid_m) - ground_truth_centre(robot, "doll"))
    assert error < 0.02


def test_a_partly_covered_object_reports_its_visible_fraction():
    scene = {
        "name": "t",
        "objects": [
            {"id": "b", "kind": "banana", "pose": {"x": 0.5, "y": 0.0, "yaw_deg": 90}},
            {"id": "c", "kind": "container", "pose": {"x": 0.75, "y": 0.4}},
        ],
    }
    robot = sim(scene)
    core = core_for(robot)
    full = {d.label: d for d in core.perceive(PerceiveRequest()).detections}["banana"].visible_fraction
    robot.teleport("c", 0.5, 0.04, 0.0, 0.0)  # the cover now sits over most of the banana
    part = {d.label: d for d in core.perceive(PerceiveRequest()).detections}
    assert full > 0.9 and "banana" in part and part["banana"].visible_fraction < 0.8, part["banana"].visible_fraction


@pytest.mark.parametrize("kind", ["block", "bowl"])
def test_colour_names_are_right_for_every_library_colour(kind):
    names = list(COLOURS)
    objects = [
        {
            "id": f"o{i}",
            "kind": kind,
            "colour": c,
            "label": f"thing {i}",
            "pose": {"x": 0.3 + 0.2 * (i % 4), "y": -0.42 + 0.28 * (i // 4)},
        }
        for i, c in enumerate(names)
    ]
    if kind == "bowl":  # bowls are wide: a few at a time
        results = {}
        for start in range(0, len(objects), 4):
            chunk = [
                dict(o, pose={"x": 0.35 + 0.3 * (j % 2), "y": -0.25 + 0.5 * (j // 2)})
                for j, o in enumerate(objects[start : start + 4])
            ]
            robot = sim({"name": "c", "objects": chunk})
            results |= {d.label: d.colour for d in core_for(robot).perceive(PerceiveRequest()).detections}
    else:
        robot = sim({"name": "c", "objects": objects})
        results = {d.label: d.colour for d in core_for(robot).perceive(PerceiveRequest()).detections}
    assert {f"thing {i}": c for i, c in enumerate(names)} == results


def test_duplicate_categories_get_distinct_labels_that_stay_stable():
    scene = {
        "name": "dups",
        "objects": [
            {"id": "b1", "kind": "bowl", "colour": "green", "pose": {"x": 0.45, "y": 0.25}},
            {"id": "b2", "kind": "bowl", "colour": "blue", "pose": {"x": 0.45, "y": -0.25}},
            {"id": "c1", "kind": "cup", "size": "small", "colour": "red", "pose": {"x": 0.7, "y": 0.2}},
            {"id": "c2", "kind": "cup", "size": "large", "colour": "red", "pose": {"x": 0.7, "y": -0.2}},
            {
                "id": "k1",
                "kind": "block",
                "colour": "yellow",
                "label": "yellow toy block",
                "pose": {"x": 0.3, "y": 0.0},
            },
            {
                "id": "k2",
                "kind": "block",
                "colour": "yellow",
                "label": "yellow wooden block",
                "pose": {"x": 0.6, "y": 0.0},
            },
        ],
    }
    robot = sim(scene)
    core = core_for(robot, SimDetector(naming="category"))
    first = core.perceive(PerceiveRequest()).detections
    labels = {d.label: d for d in first}
    assert set(labels) == {
        "green bowl",
        "blue bowl",
        "small red cup",
        "large red cup",
        "left yellow block",
        "right yellow block",
    }
    assert labels["green bowl"].centroid_m[1] > 0 and labels["large red cup"].centroid_m[1] < 0
    for _ in range(3):
        again = core.perceive(PerceiveRequest()).detections
        assert [(d.label, np.round(d.centroid_m, 2).tolist()) for d in again] == [
            (d.label, np.round(d.centroid_m, 2).tolist()) for d in first
        ]
    # the left block moves to the right of the other: it keeps its name while the same blocks are seen
    robot.teleport("k1", 0.6, -0.3, 0.0, 0.0)
    moved = {d.label: d for d in core.perceive(PerceiveRequest()).detections}
    assert moved["left yellow block"].centroid_m[1] < moved["right yellow block"].centroid_m[1]


def test_look_away_perceives_with_the_wrist_camera_only():
    robot = sim("tabletop")
    core = core_for(robot)
    q = robot.named_pose("look_away")
    robot.world.data.qpos[robot.world.arm_qpos] = q
    robot.world.data.ctrl[robot.world.arm_actuators] = q
    assert robot.state().named_pose == "look_away"
    reply = core.perceive(PerceiveRequest())
    assert list(reply.observation.cameras) == ["wrist"]
    assert all(set(d.bboxes) <= {"wrist"} for d in reply.detections)


@pytest.mark.parametrize(
    ("label", "query", "answer"),
    [
        ("blue bowl", "is this the blue bowl?", "yes"),
        ("blue bowl", "is it green?", "no"),
        ("cup", "is the cup empty?", "yes"),
        ("plate", "is it a cup?", "no"),
        ("doll", "would a child like it?", "unsure"),
    ],
)
def test_verify_candidate_checks_attributes(label, query, answer):
    robot = sim("tabletop")
    core = core_for(robot)
    core.perceive(PerceiveRequest())
    reply = core.verify_candidate(VerifyCandidateRequest(label=label, query=query))
    assert reply.answer == answer, reply.reason


def test_verify_candidate_sees_what_is_inside_a_container():
    scene = {
        "name": "t",
        "objects": [
            {"id": "bowl", "kind": "bowl", "pose": {"x": 0.5, "y": 0.0}},
            {"id": "blk", "kind": "block", "size": "small", "pose": {"on": "bowl"}},
        ],
    }
    robot = sim(scene)
    for _ in range(300):
        robot._physics_step()  # let the block settle inside
    core = core_for(robot)
    core.perceive(PerceiveRequest())
    reply = core.verify_candidate(VerifyCandidateRequest(label="bowl", query="is the bowl empty?"))
    assert reply.answer == "no" and "block" in reply.reason


def test_label_noise_drifts_names_between_perceives_and_is_off_by_default():
    robot = sim("tabletop")
    plain = core_for(robot)
    assert {d.label for d in plain.perceive(PerceiveRequest()).detections} == {"cup", "plate", "doll", "blue bowl"}
    noisy = core_for(robot, SynonymDrift(SimDetector(), rate=0.5, seed=3))
    seen = [frozenset(d.label for d in noisy.perceive(PerceiveRequest()).detections) for _ in range(6)]
    assert len(set(seen)) > 1  # names change from one perceive to the next
    assert all(len(s) == 4 for s in seen)


def test_perceive_of_a_passed_observation_does_not_call_the_robot():
    robot = sim("tabletop")
    observation = robot.observe(None, depth=True, segmentation=True)
    core = PerceptionCore(SimDetector(), observe=None)
    assert len(core.perceive(PerceiveRequest(observation=observation)).detections) == 4
    with pytest.raises(BadRequest, match="pass an observation"):
        core.perceive(PerceiveRequest())
    encoded = MSGPACK.encode(PerceiveRequest(observation=observation))
    assert len(encoded) > 100_000  # observations travel whole, segmentation included
