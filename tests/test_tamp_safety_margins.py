"""TAMP within the limits the bridge enforces (its 0.1 rad joint margins and the FR3's acceleration and
jerk limits): objects close to the base are still grasped (an angled grasp leaning towards the base comes
first there), and trajectories are timed so that the safety guard's finite-difference checks pass."""

from __future__ import annotations

import numpy as np
from tamp_scenes import box_detection

from pigey.kinematics import ArmKinematics
from pigey.kinematics.model import Transform
from services.robot_bridge.robot import FR3_ACCELERATION_MAX_RAD_S2, FR3_JERK_MAX_RAD_S3
from services.robot_bridge.safety import JOINT_MARGIN_RAD
from services.tamp.grasps import synthesize
from services.tamp.model import object_model
from services.tamp.plans import READY_Q
from services.tamp.timing import time_parameterize

VMAX = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])


def _margined_kinematics() -> ArmKinematics:
    kin = ArmKinematics()
    kin.lower, kin.upper = kin.lower + JOINT_MARGIN_RAD, kin.upper - JOINT_MARGIN_RAD
    return kin


def _reachable(kin: ArmKinematics, grasp) -> bool:
    return bool(kin.solve_ik(Transform(grasp.position, grasp.rotation), READY_Q, posture_gain=0.05).success)


def test_an_object_near_the_base_is_reachable_by_one_of_its_first_grasps_within_the_margins():
    kin = _margined_kinematics()
    for x in (0.28, 0.30, 0.32):
        grasps = synthesize(object_model(box_detection("doll", (x, 0.02, 0.025), (0.06, 0.04, 0.05))), [])
        first = grasps[:4]
        assert any(_reachable(kin, g) for g in first), f"no reachable grasp among the first four at x = {x}"
        if x <= 0.30:  # straight down is out of reach there: the grasp leaning towards the base comes first
            assert first[0].kind == "angled" and first[0].approach[0] < 0


def test_far_from_the_base_straight_down_still_comes_first():
    grasps = synthesize(object_model(box_detection("block", (0.5, 0.0, 0.025), (0.09, 0.05, 0.05))), [])
    assert grasps[0].kind == "top_down"
    assert _reachable(_margined_kinematics(), grasps[0])


def _derivative(times, positions, order):
    t, v = np.asarray(times), np.asarray(positions)
    for _ in range(order):
        v = np.diff(v, axis=0) / np.diff(t)[:, None]
        t = (t[:-1] + t[1:]) / 2
    return v


def test_a_path_with_corners_is_timed_within_the_acceleration_and_jerk_limits():
    corner = READY_Q + np.array([0.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    path = np.array([READY_Q, corner, corner + np.array([0.0, 0.4, 0.0, 0.0, 0.8, 0.0, 0.0]), READY_Q])
    free_t, free_q = time_parameterize(path, VMAX)
    assert np.max(np.abs(_derivative(free_t, free_q, 2)) / FR3_ACCELERATION_MAX_RAD_S2) > 1  # the corners
    times, positions = time_parameterize(
        path, VMAX, acceleration_max=FR3_ACCELERATION_MAX_RAD_S2, jerk_max=FR3_JERK_MAX_RAD_S3
    )
    assert np.all(np.abs(_derivative(times, positions, 2)) <= FR3_ACCELERATION_MAX_RAD_S2 * 1.000001)
    assert np.all(np.abs(_derivative(times, positions, 3)) <= FR3_JERK_MAX_RAD_S3 * 1.000001)
    assert np.array_equal(positions, free_q) and times[-1] > free_t[-1]  # the same samples, later
