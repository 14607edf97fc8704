"""Test-only motion helpers for the simulated arm: damped-least-squares IK and straight-line plans.

The product's planner is the TAMP service (pinocchio + OMPL); these only let robot-bridge tests
move the arm to a pose above an object with a smooth, time-stamped joint trajectory.
"""

from __future__ import annotations

import numpy as np

from services.robot_bridge.sim.world import mujoco

DOWN = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])  # gripper z pointing down


def top_down(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ DOWN


def solve_ik(robot, target_pos, target_rot, q0, iterations: int = 300) -> np.ndarray:
    """Joint positions putting the TCP at ``target_pos`` with orientation ``target_rot`` (DLS)."""
    w = robot.world
    m, d = w.model, mujoco.MjData(w.model)
    q = np.array(q0, dtype=float)
    lower, upper = robot.limits().joint_lower_rad, robot.limits().joint_upper_rad
    for _ in range(iterations):
        d.qpos[w.arm_qpos] = q
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        pos = d.site_xpos[w.tcp_site]
        rot = d.site_xmat[w.tcp_site].reshape(3, 3)
        err_p = target_pos - pos
        err_r_mat = target_rot @ rot.T
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, err_r_mat.flatten())
        err_r = np.zeros(3)
        mujoco.mju_quat2Vel(err_r, quat, 1.0)
        err = np.concatenate([err_p, err_r])
        if np.linalg.norm(err_p) < 1e-4 and np.linalg.norm(err_r) < 1e-3:
            break
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jacp, jacr, w.tcp_site)
        jac = np.vstack([jacp[:, w.arm_dofs], jacr[:, w.arm_dofs]])
        dq = jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), err)
        q = np.clip(q + np.clip(dq, -0.2, 0.2), lower, upper)
    return q


def joint_path(q_from, q_to, speed_rad_s: float = 0.8, hz: float = 50.0):
    """(times, positions) of a smooth (cosine-eased) joint-space move."""
    q_from, q_to = np.asarray(q_from, float), np.asarray(q_to, float)
    duration = max(0.3, float(np.max(np.abs(q_to - q_from))) / speed_rad_s * 1.5)
    times = np.linspace(0.0, duration, max(2, int(duration * hz)))
    s = (1 - np.cos(np.pi * times / duration)) / 2
    return times, q_from + s[:, None] * (q_to - q_from)
