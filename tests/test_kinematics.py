"""pigey.kinematics: the pinocchio FR3 + 2F-85 model agrees with the simulator, IK respects limits."""

from __future__ import annotations

import numpy as np
import pytest

from pigey.kinematics import ArmKinematics, KinematicsError, Transform, fk, solve_ik, top_down_rotation
from services.robot_bridge.robot import HOME_Q
from services.robot_bridge.sim.mujoco_robot import make_robot, mujoco


@pytest.fixture(scope="module")
def kin() -> ArmKinematics:
    return ArmKinematics()


def _quat_distance(a, b) -> float:
    return 1.0 - abs(float(np.dot(a, b)))


def test_fk_matches_the_simulators_ee_pose_for_many_configurations(kin):
    robot = make_robot([])
    rng = np.random.default_rng(7)
    configurations = [HOME_Q, robot.named_pose("capture"), robot.named_pose("look_away")]
    configurations += [rng.uniform(kin.lower, kin.upper) for _ in range(20)]
    for q in configurations:
        robot.world.data.qpos[robot.world.arm_qpos] = q
        mujoco.mj_kinematics(robot.world.model, robot.world.data)
        reported = robot.state().ee_pose
        ours = kin.fk(q)
        assert np.allclose(ours.position, reported.position, atol=1e-9)
        assert _quat_distance(ours.quaternion_wxyz, reported.quaternion_wxyz) < 1e-12


def test_jacobian_matches_finite_differences(kin):
    q = HOME_Q + 0.1
    jac = kin.jacobian(q)
    eps = 1e-6
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = eps
        dp = (kin.fk(q + dq).position - kin.fk(q - dq).position) / (2 * eps)
        assert np.allclose(jac[:3, j], dp, atol=1e-6)


@pytest.mark.parametrize("seed", range(5))
def test_ik_reaches_top_down_poses_over_the_table_within_limits(kin, seed):
    rng = np.random.default_rng(seed)
    position = np.array([rng.uniform(0.3, 0.7), rng.uniform(-0.35, 0.35), rng.uniform(0.03, 0.35)])
    target = Transform(position, top_down_rotation(rng.uniform(-1.5, 1.5)))
    result = kin.solve_ik(target, HOME_Q)
    assert result.success and result.position_error_m < 1e-3
    assert kin.within_limits(result.q)
    reached = kin.fk(result.q)
    assert np.linalg.norm(reached.position - position) < 1e-3
    assert np.allclose(reached.rotation, target.rotation, atol=2e-2)


def test_ik_of_an_unreachable_target_fails_softly_within_limits(kin):
    result = kin.solve_ik(Transform(np.array([2.0, 0.0, 0.3]), top_down_rotation(0.0)), HOME_Q)
    assert not result.success and result.position_error_m > 0.5
    assert kin.within_limits(result.q)


def test_module_functions_take_protocol_poses():
    from pigey_protocol.messages.common import Pose

    pose = fk(HOME_Q)
    result = solve_ik(Pose(position=tuple(pose.position), quaternion_wxyz=pose.quaternion_wxyz), HOME_Q + 0.05)
    assert result.success


def test_bad_joint_vectors_are_refused_with_the_expected_shape(kin):
    with pytest.raises(KinematicsError, match=r"shape \(7,\)"):
        kin.fk(np.zeros(6))
