"""The bridge's safety guard on generated trajectories at and past its limits (hypothesis).

The guard is pure: these tests give it the FR3 limits and, where a check should be isolated, a
stand-in TCP (a point always inside the workspace) so that only the limit under test can refuse.
Margins are polymetis-style: 0.1 rad inside each joint limit, 0.1 rad/s under each velocity limit.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from pigey_protocol import Refused

from pigey.kinematics import ArmKinematics
from services.robot_bridge.robot import HOME_Q, RobotLimits
from services.robot_bridge.safety import (
    JOINT_MARGIN_RAD,
    LINK_FRAMES,
    MAX_TILT_RAD,
    VELOCITY_MARGIN_RAD_S,
    SafetyGuard,
    _tilt,
)

LOWER = np.array([-2.7437, -1.7837, -2.9007, -3.0421, -2.8065, 0.5445, -3.0159])
UPPER = np.array([2.7437, 1.7837, 2.9007, -0.1518, 2.8065, 4.5169, 3.0159])
VMAX = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])
LIMITS = RobotLimits(LOWER, UPPER, VMAX, (0.15, -0.6, -0.005), (0.9, 0.6, 0.75))
SAFE_TCP = np.array([0.5, 0.0, 0.3])
KIN = ArmKinematics()

examples = settings(max_examples=60, deadline=None)


def joints_only() -> SafetyGuard:
    return SafetyGuard(LIMITS, lambda q: SAFE_TCP)


def eased(q_from: np.ndarray, q_to: np.ndarray, duration_s: float = 20.0, hz: float = 50.0):
    """A slow cosine-eased move (velocity, acceleration and jerk far below the limits)."""
    t = np.linspace(0.0, duration_s, int(duration_s * hz))
    s = (1 - np.cos(np.pi * t / duration_s)) / 2
    return t, q_from + s[:, None] * (q_to - q_from)


joint = st.integers(0, 6)
side = st.sampled_from(["lower", "upper"])


def near_limit(j: int, which: str, distance: float) -> np.ndarray:
    """HOME with joint ``j`` ``distance`` rad inside its ``which`` limit."""
    q = HOME_Q.copy()
    q[j] = LOWER[j] + distance if which == "lower" else UPPER[j] - distance
    return q


@examples
@given(j=joint, which=side, fraction=st.floats(0.0, 0.999))
def test_a_waypoint_closer_than_the_margin_to_a_joint_limit_is_refused(j, which, fraction):
    target = near_limit(j, which, JOINT_MARGIN_RAD * fraction)
    times, path = eased(HOME_Q, target)
    with pytest.raises(Refused, match="safety margin"):
        joints_only().check_trajectory(times, path, HOME_Q)


@examples
@given(j=joint, which=side, extra=st.floats(0.0, 0.3))
def test_a_waypoint_at_or_outside_the_margin_is_allowed(j, which, extra):
    target = near_limit(j, which, JOINT_MARGIN_RAD + extra)
    times, path = eased(HOME_Q, target)
    joints_only().check_trajectory(times, path, HOME_Q)


@examples
@given(j=joint, which=side, past=st.floats(1e-4, 0.5))
def test_a_waypoint_past_the_hard_limit_is_refused(j, which, past):
    target = near_limit(j, which, -past)
    times, path = eased(HOME_Q, target)
    with pytest.raises(Refused, match="outside its range"):
        joints_only().check_trajectory(times, path, HOME_Q)


@examples
@given(j=joint, ratio=st.floats(0.05, 1.0), sign=st.sampled_from([-1.0, 1.0]))
def test_velocities_up_to_the_limit_less_the_margin_are_allowed(j, ratio, sign):
    v = (VMAX[j] - VELOCITY_MARGIN_RAD_S) * ratio * sign
    target = HOME_Q.copy()
    target[j] += v * 0.05
    joints_only().check_trajectory(np.array([0.0, 0.05]), np.stack([HOME_Q, target]), HOME_Q)


@examples
@given(j=joint, ratio=st.floats(1.001, 1.5), sign=st.sampled_from([-1.0, 1.0]))
def test_velocities_past_the_limit_less_the_margin_are_refused(j, ratio, sign):
    v = (VMAX[j] - VELOCITY_MARGIN_RAD_S) * ratio * sign
    target = HOME_Q.copy()
    target[j] += v * 0.02
    with pytest.raises(Refused, match="rad/s margin"):
        joints_only().check_trajectory(np.array([0.0, 0.02]), np.stack([HOME_Q, target]), HOME_Q)


def _accelerating(j: int, acceleration: float, dt: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """Three waypoints: at rest for one period, then moving at ``acceleration * dt`` rad/s."""
    q = np.stack([HOME_Q, HOME_Q, HOME_Q])
    q[2, j] += acceleration * dt * dt
    return np.array([0.0, dt, 2 * dt]), q


@examples
@given(j=joint, ratio=st.floats(0.05, 0.999))
def test_accelerations_within_the_limit_are_allowed(j, ratio):
    times, q = _accelerating(j, LIMITS.joint_acceleration_max_rad_s2[j] * ratio)
    joints_only().check_trajectory(times, q, HOME_Q)


@examples
@given(j=joint, ratio=st.floats(1.001, 3.0))
def test_accelerations_past_the_limit_are_refused(j, ratio):
    times, q = _accelerating(j, LIMITS.joint_acceleration_max_rad_s2[j] * ratio)
    with pytest.raises(Refused, match="accelerate"):
        joints_only().check_trajectory(times, q, HOME_Q)


@examples
@given(j=joint, ratio=st.floats(1.01, 3.0))
def test_jerks_past_the_limit_are_refused(j, ratio):
    # four waypoints 2 ms apart: rest, rest, then a step in acceleration (within the acceleration limit)
    dt, jerk = 0.002, LIMITS.joint_jerk_max_rad_s3[j] * ratio
    acceleration = jerk * dt  # reached in one period (the acceleration limit is lifted for this test)
    q = np.stack([HOME_Q] * 4)
    q[3, j] += acceleration * dt * dt
    times = np.arange(4) * dt
    guard = SafetyGuard(
        RobotLimits(
            LOWER,
            UPPER,
            VMAX,
            LIMITS.workspace_min_m,
            LIMITS.workspace_max_m,
            joint_acceleration_max_rad_s2=np.full(7, 1e6),
        ),
        lambda q: SAFE_TCP,
    )
    with pytest.raises(Refused, match="change its acceleration"):
        guard.check_trajectory(times, q, HOME_Q)


@examples
@given(j=joint, which=side, start=st.floats(0.01, 0.09), step=st.floats(0.005, 0.3))
def test_an_arm_inside_a_margin_may_leave_it_but_not_go_deeper(j, which, start, step):
    current = near_limit(j, which, start)
    inward = 1.0 if which == "lower" else -1.0  # towards the middle of the range
    away = current.copy()
    away[j] += inward * step
    times, path = eased(current, away)
    joints_only().check_trajectory(times, path, current)
    deeper = current.copy()
    deeper[j] -= inward * min(step, start - 1e-3)
    times, path = eased(current, deeper)
    with pytest.raises(Refused, match="safety margin"):
        joints_only().check_trajectory(times, path, current)


@examples
@given(j=joint, which=side, fraction=st.floats(0.0, 0.999), speed=st.floats(0.1, 1.0))
def test_a_step_action_whose_target_enters_a_margin_is_refused(j, which, fraction, speed):
    dt_rad = VMAX[j] * speed / LIMITS.control_hz  # how far this action moves joint j
    target = near_limit(j, which, JOINT_MARGIN_RAD * fraction)
    current = target.copy()
    current[j] += dt_rad if which == "lower" else -dt_rad
    # the arm starts outside the margin (an arm already inside it is covered above)
    assume(LOWER[j] + JOINT_MARGIN_RAD <= current[j] <= UPPER[j] - JOINT_MARGIN_RAD)
    action = np.zeros(8)
    action[j] = -speed if which == "lower" else speed
    with pytest.raises(Refused, match="safety margin"):
        joints_only().check_step_action(action, "joint_velocity", current)


def test_the_elbow_and_wrist_links_may_not_reach_the_table():
    guard = SafetyGuard(LIMITS, lambda q: SAFE_TCP, link_positions=lambda q: KIN.frame_positions(q, LINK_FRAMES))
    low = HOME_Q + np.array([0.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0])  # leaning forward: the wrist at the table
    times, path = eased(HOME_Q, low)
    with pytest.raises(Refused, match="link would be at z"):
        guard.check_trajectory(times, path, HOME_Q)
    action = np.zeros(8)
    action[1] = 1.0
    near = HOME_Q + np.array([0.0, 1.4, 0.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(Refused, match="link would be at z"):
        guard.check_step_action(action, "joint_velocity", near)
    guard.check_trajectory(*eased(HOME_Q, HOME_Q + np.array([0.0, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0])), HOME_Q)


def test_cartesian_rotation_is_bounded_per_step_and_in_tilt():
    fast = RobotLimits(
        LOWER, UPPER, VMAX, LIMITS.workspace_min_m, LIMITS.workspace_max_m, cartesian_angular_step_rad_s=3.0
    )
    guard = SafetyGuard(fast, lambda q: KIN.fk(q).position, tcp_rotation=lambda q: KIN.fk(q).rotation)
    with pytest.raises(Refused, match="rotate the tool"):
        guard.check_step_action(np.array([0, 0, 0, 1.0, 1.0, 1.0, 0, 0]), "cartesian_velocity", HOME_Q)

    guard = SafetyGuard(LIMITS, lambda q: KIN.fk(q).position, tcp_rotation=lambda q: KIN.fk(q).rotation)
    tilted = HOME_Q + np.array([0, 0, 0, 0, 0, 1.735, 0])  # the tool about 99.5 deg from pointing down
    assert MAX_TILT_RAD - np.deg2rad(2) < _tilt(KIN.fk(tilted).rotation[:, 2]) < MAX_TILT_RAD
    outcomes = []
    for sign in (-1.0, 1.0):
        try:
            guard.check_step_action(np.array([0, 0, 0, 0, sign, 0, 0, 0]), "cartesian_velocity", tilted)
            outcomes.append("allowed")
        except Refused as exc:
            assert "tilt" in exc.message
            outcomes.append("refused")
    assert sorted(outcomes) == ["allowed", "refused"]  # tilting further is refused, back is allowed


def test_named_moves_stay_inside_the_sweep_envelope():
    # the box's heights and the cylinder around the base containing it (radius ~1.08 m)
    for tcp, ok in [((-0.43, 0.2, 0.35), True), ((0.5, 0.0, 0.8), False), ((1.1, 0.3, 0.3), False)]:
        guard = SafetyGuard(LIMITS, lambda q, p=np.array(tcp): p)
        times, path = eased(HOME_Q, HOME_Q + 0.1)
        if ok:
            guard.check_trajectory(times, path, HOME_Q, workspace=False)
            with pytest.raises(Refused, match="workspace box"):
                guard.check_trajectory(times, path, HOME_Q, workspace=True)
        else:
            with pytest.raises(Refused, match="named-move envelope"):
                guard.check_trajectory(times, path, HOME_Q, workspace=False)


def test_a_vetted_named_pose_inside_a_margin_is_reachable_but_not_beyond():
    look_away = HOME_Q.copy()
    look_away[0] = UPPER[0] - 0.044  # where the simulator's look_away sits
    times, path = eased(HOME_Q, look_away)
    joints_only().check_trajectory(times, path, HOME_Q, workspace=False, vetted=look_away)
    with pytest.raises(Refused, match="safety margin"):
        joints_only().check_trajectory(times, path, HOME_Q, workspace=False)
