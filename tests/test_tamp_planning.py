"""TAMP pieces on constructed detections: grasp synthesis, the collision model, OMPL plans, timing."""

from __future__ import annotations

import msgspec
import numpy as np
import pytest
from tamp_scenes import box_detection, ring_detection

from pigey.kinematics import ArmKinematics, Transform, top_down_rotation
from services.tamp.collision import Box, CollisionChecker
from services.tamp.grasps import MAX_WIDTH_M, synthesize, tip_beyond_tcp
from services.tamp.model import SceneModel, object_model
from services.tamp.planner import MotionPlanner, PlannerSettings, PlanningFailed
from services.tamp.plans import READY_Q
from services.tamp.timing import time_parameterize

VMAX = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])


def test_top_down_grasps_of_a_box_close_across_its_narrow_side_at_mid_height():
    det = box_detection("block", (0.5, 0.0, 0.025), (0.09, 0.05, 0.05))
    grasps = synthesize(object_model(det), [])
    assert grasps, "a 5 cm wide box must be graspable"
    best = grasps[0]
    closing = best.rotation[:, 1]
    assert abs(closing[1]) > 0.95  # closes along y, the 5 cm side
    assert best.width_m == pytest.approx(0.05, abs=0.004)
    assert np.allclose(best.position[:2], (0.5, 0.0), atol=0.01)
    assert best.position[2] >= tip_beyond_tcp(best.width_m)  # the closed tips clear the table
    assert best.approach[2] < -0.99


def test_angled_candidates_tilt_the_approach_about_the_closing_axis():
    det = box_detection("bottle", (0.6, 0.2, 0.08), (0.06, 0.06, 0.16))
    grasps = synthesize(object_model(det), [])
    top = [g for g in grasps if g.kind == "top_down"]
    angled = [g for g in grasps if g.kind == "angled"]
    assert top and angled and top[0].score > angled[0].score  # straight down is preferred
    for g in angled:
        tilt = np.degrees(np.arccos(-g.approach[2]))
        assert 15 < tilt < 25
        assert abs(g.rotation[2, 1]) < 1e-9  # the jaws still close horizontally
    assert top[0].position[2] == pytest.approx(0.16 - 0.04, abs=0.005)  # tall: held 4 cm below the top


def test_objects_wider_than_the_jaws_and_not_hollow_have_no_grasp():
    det = box_detection("board", (0.5, 0.0, 0.02), (0.2, 0.2, 0.04))
    assert 0.2 > MAX_WIDTH_M
    assert synthesize(object_model(det), []) == []


def test_hollow_objects_get_rim_grasps_closing_along_the_wall_normal():
    det = ring_detection("mug", (0.5, 0.1), 0.045, 0.09)
    grasps = [g for g in synthesize(object_model(det), []) if g.kind == "rim"]
    assert len(grasps) >= 8
    for g in grasps:
        radial = g.position[:2] - np.array([0.5, 0.1])
        assert 0.035 < np.linalg.norm(radial) < 0.046  # on the wall
        closing = g.rotation[:, 1][:2]
        assert abs(np.dot(closing, radial / np.linalg.norm(radial))) > 0.9
        assert g.position[2] == pytest.approx(0.09 - 0.012, abs=0.004)


def test_a_neighbour_inside_the_fingers_footprint_rules_a_grasp_out():
    target = object_model(box_detection("block", (0.5, 0.0, 0.025), (0.05, 0.05, 0.05)))
    alone = synthesize(target, [])
    neighbour = object_model(box_detection("wall", (0.5, 0.07, 0.04), (0.1, 0.02, 0.08)))
    crowded = synthesize(target, [neighbour])
    assert any(abs(g.rotation[1, 1]) > 0.95 for g in alone)  # closing along y exists alone
    assert all(abs(g.rotation[1, 1]) < 0.95 for g in crowded)  # not with a wall 2.5 cm beside a finger


def test_a_rim_seen_all_around_is_hollow_and_becomes_walls_and_a_floor():
    ring = object_model(ring_detection("thing", (0.5, 0.1), 0.045, 0.09))
    solid = object_model(box_detection("thing", (0.5, 0.1, 0.045), (0.09, 0.09, 0.09)))
    assert ring.looks_hollow() and not solid.looks_hollow()
    jar = object_model(box_detection("jar", (0.5, 0.1, 0.08), (0.06, 0.06, 0.16)))
    assert not jar.looks_hollow()  # a bottle a detector calls "jar": its points say closed
    unseen = box_detection("mug", (0.5, 0.1, 0.045), (0.09, 0.09, 0.09))
    assert object_model(msgspec.structs.replace(unseen, points_m=None)).looks_hollow()  # no points: the name
    assert len(solid.obstacles()) == 1
    boxes = ring.obstacles()
    walls, floor = boxes[:-1], boxes[-1]
    assert len(walls) == 16 and all(b.name == "thing" for b in boxes)
    for wall in walls:
        outer = np.linalg.norm(wall.centre[:2] - (0.5, 0.1)) + wall.half_extents[0]
        assert outer == pytest.approx(0.045, abs=0.004)
        assert wall.centre[2] + wall.half_extents[2] == pytest.approx(0.09, abs=0.002)
    assert floor.centre[2] + floor.half_extents[2] == pytest.approx(ring.floor_z(), abs=1e-6) and ring.floor_z() < 0.01
    gaps = [np.linalg.norm(a.centre[:2] - b.centre[:2]) for a, b in zip(walls, walls[1:] + walls[:1], strict=True)]
    assert max(gaps) < 2 * min(w.half_extents[1] for w in walls)  # neighbouring walls overlap: no gap


def test_obstacle_boxes_reach_down_to_the_table():
    det = box_detection("box", (0.5, 0.0, 0.1), (0.05, 0.05, 0.04))  # points seen 8-12 cm up
    box = object_model(det).obstacle(0.0)
    assert box.centre[2] - box.half_extents[2] == pytest.approx(0.0, abs=1e-6)
    assert box.centre[2] + box.half_extents[2] == pytest.approx(0.12, abs=1e-3)


@pytest.fixture(scope="module")
def checker() -> CollisionChecker:
    return CollisionChecker(workspace_min=(0.16, -0.59, 0.005), workspace_max=(0.89, 0.59, 0.74))


def test_collision_model_sees_obstacles_the_table_and_the_held_object(checker):
    kin = ArmKinematics()
    q = kin.solve_ik(Transform(np.array([0.5, 0.0, 0.15]), top_down_rotation(0.0)), READY_Q).q
    checker.set_obstacles([])
    checker.detach()
    assert checker.is_valid(q)
    checker.set_obstacles([Box("block", np.array([0.5, 0.0, 0.1]), np.array([0.03, 0.03, 0.1]))])
    assert not checker.is_valid(q)
    assert any("block" in pair for pair in checker.contacts(q))
    with checker.ignoring(["block"]):
        assert checker.is_valid(q)
    assert not checker.is_valid(q)
    checker.set_obstacles([])
    low = kin.solve_ik(Transform(np.array([0.5, 0.0, 0.01]), top_down_rotation(0.0)), q).q
    assert checker.is_valid(low)  # open fingertips ~1 cm above the table: valid only...
    checker.attach(np.array([0.03, 0.03, 0.05]), np.array([0.0, 0.0, 0.03]), np.eye(3))  # hangs 8 cm down
    assert not checker.is_valid(low)  # ...until a held object pokes into the table
    assert any("held object" in pair for pair in checker.contacts(low))
    lower = kin.solve_ik(Transform(np.array([0.5, 0.0, -0.005]), top_down_rotation(0.0)), q).q
    checker.detach()
    assert not checker.is_valid(lower)  # the fingers themselves in the table
    assert checker.is_valid(q)
    checker.detach()


def test_closed_fingers_clear_what_open_fingers_would_hit(checker):
    kin = ArmKinematics()
    q = kin.solve_ik(Transform(np.array([0.5, 0.0, 0.15]), top_down_rotation(0.0)), READY_Q).q
    post = Box("post", np.array([0.5, 0.06, 0.15]), np.array([0.01, 0.01, 0.01]))  # beside a finger (closing along y)
    checker.set_obstacles([post])
    checker.set_finger_gap(None)
    assert not checker.is_valid(q)
    checker.set_finger_gap(0.02)
    assert checker.is_valid(q)
    checker.detach()  # opens the fingers again
    assert not checker.is_valid(q)
    checker.set_obstacles([])


def test_collision_model_refuses_tcp_outside_the_workspace(checker):
    kin = ArmKinematics()
    checker.set_obstacles([])
    turned_away = np.array([2.7, -0.3, 0.0, -2.2, 0.0, 1.95, 0.0])  # the TCP behind the robot
    assert kin.fk(turned_away).position[0] < 0
    assert not checker.is_valid(turned_away)
    assert checker.is_valid(READY_Q)


def test_planner_finds_a_collision_free_path_around_a_wall(checker):
    kin = ArmKinematics()
    planner = MotionPlanner(checker, kin.lower, kin.upper, PlannerSettings(time_limit_s=5.0))
    left = kin.solve_ik(Transform(np.array([0.5, 0.3, 0.1]), top_down_rotation(0.0)), READY_Q).q
    right = kin.solve_ik(Transform(np.array([0.5, -0.3, 0.1]), top_down_rotation(0.0)), READY_Q).q
    wall = Box("wall", np.array([0.5, 0.0, 0.15]), np.array([0.15, 0.02, 0.15]))
    checker.set_obstacles([wall])
    assert not planner.segment_valid(left, right)
    path = planner.plan(left, right)
    assert len(path) > 2 and planner.path_valid(path)
    assert np.allclose(path[0], left) and np.allclose(path[-1], right)
    with pytest.raises(PlanningFailed) as info:
        planner.plan(left, kin.solve_ik(Transform(np.array([0.5, 0.0, 0.15]), top_down_rotation(0)), READY_Q).q)
    assert info.value.reason == "goal_invalid"
    checker.set_obstacles([])


def test_time_parameterisation_stays_within_velocity_limits_and_keeps_the_path():
    path = np.array([READY_Q, READY_Q + 0.5, READY_Q + np.array([0.5, -0.3, 0.8, 0.2, 1.5, 0.1, -1.0])])
    for fraction in (0.1, 0.5, 1.0):
        times, positions = time_parameterize(path, VMAX, speed_fraction=fraction)
        assert np.all(np.diff(times) > 0)
        velocity = np.abs(np.diff(positions, axis=0)) / np.diff(times)[:, None]
        assert np.all(velocity <= VMAX * fraction * 1.001)
        assert np.allclose(positions[0], path[0]) and np.allclose(positions[-1], path[-1])
    short = time_parameterize(path[:2] * 0 + READY_Q, VMAX)[1]
    assert np.allclose(short, READY_Q)


def test_scene_model_keeps_every_detection_by_label():
    scene = SceneModel.from_detections(
        [box_detection("a", (0.5, 0.0, 0.02), (0.04, 0.04, 0.04)), box_detection("b", (0.4, 0.2, 0.02), (0.04,) * 3)]
    )
    assert set(scene.objects) == {"a", "b"}
    assert [o.label for o in scene.others("a")] == ["b"]
    assert len(scene.obstacles(exclude=("a",))) == 1


def test_a_path_that_fails_the_dense_re_check_is_never_returned(checker):
    """OMPL samples segments at other points than ours: the planner retries rather than fail or
    return a path that grazes the wall (this once failed 4 runs in 100)."""
    kin = ArmKinematics()
    rejected: list[np.ndarray] = []

    class Suspicious(MotionPlanner):
        def path_valid(self, path: np.ndarray) -> bool:
            if len(rejected) < 3:  # the first search's simplified and raw path, then the second's simplified one
                rejected.append(path)
                return False
            return super().path_valid(path)

    planner = Suspicious(checker, kin.lower, kin.upper, PlannerSettings(time_limit_s=5.0))
    left = kin.solve_ik(Transform(np.array([0.5, 0.3, 0.1]), top_down_rotation(0.0)), READY_Q).q
    right = kin.solve_ik(Transform(np.array([0.5, -0.3, 0.1]), top_down_rotation(0.0)), READY_Q).q
    checker.set_obstacles([Box("wall", np.array([0.5, 0.0, 0.15]), np.array([0.15, 0.02, 0.15]))])
    try:
        path = planner.plan(left, right)
        assert len(rejected) == 3 and MotionPlanner.path_valid(planner, path)
        assert not any(r is path for r in rejected)
        always = Suspicious(checker, kin.lower, kin.upper, PlannerSettings(time_limit_s=0.5))
        rejected.clear()
        always.path_valid = lambda path: False  # type: ignore[method-assign]
        with pytest.raises(PlanningFailed, match="failed the dense re-check") as info:
            always.plan(left, right)
        assert info.value.reason == "no_path"
    finally:
        checker.set_obstacles([])
