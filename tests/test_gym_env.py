"""The Gymnasium env over the MuJoCo world and the task files (``apps.envs``)."""

from __future__ import annotations

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import apps.envs
from pigey.errors import ConfigError

SMALL = (64, 48)  # (width, height): rendering is most of the cost; the spaces do not depend on it

TASK = """
id: GYM1
instruction: "Leave the cup on the table."
scene:
  objects:
    - {{id: cup, kind: cup, pose: {{x: 0.45, y: -0.2}}}}
    - {{id: basket, kind: basket, pose: {{x: 0.55, y: 0.2}}}}
success: {success}
"""


def _task(tmp_path, success: str):
    path = tmp_path / f"task_{abs(hash(success))}.yaml"
    path.write_text(TASK.format(success=success))
    return path


def test_the_env_passes_gymnasiums_env_checker_without_a_warning():
    env = apps.envs.make("PP3", image_size=SMALL)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # the checker reports most problems as warnings
            check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_suite_tasks_are_registered_ids_with_droid_keys_and_joint_velocity_actions():
    assert {"pigey/PP3-v0", "pigey/LM1-v0"} <= set(apps.envs.register_envs())
    env = gymnasium.make("pigey/PP3-v0", image_size=SMALL, render_mode="rgb_array")
    try:
        obs, info = env.reset(seed=0)
        assert set(obs) == {
            "observation/exterior_image_1_left",
            "observation/wrist_image_left",
            "observation/joint_position",
            "observation/gripper_position",
            "prompt",
        }
        assert obs["observation/exterior_image_1_left"].shape == (48, 64, 3) and obs["prompt"].startswith("Pick up")
        assert env.action_space.shape == (8,) and info["success"] is False and info["seed"] == 0
        q0 = obs["observation/joint_position"].copy()
        action = np.zeros(8, np.float32)
        action[0] = 0.5  # half the FR3's joint-1 velocity limit (2.62 rad/s), for 1/3 s
        for _ in range(5):
            obs, reward, terminated, truncated, _ = env.step(action)
        moved = obs["observation/joint_position"] - q0
        # at most 1/3 s at 1.31 rad/s plus the servo's 0.1 s velocity feed-forward; the other joints hold
        assert 0.3 < moved[0] < 0.5 * 2.62 * (5 / 15 + 0.1) + 0.02 and np.abs(moved[1:]).max() < 0.05
        assert (reward, terminated, truncated) == (0.0, False, False)
        frame = env.render()
        assert frame.shape == (48, 128, 3) and frame.dtype == np.uint8
    finally:
        env.close()


def test_the_predicate_is_the_terminal_reward_and_the_budget_truncates(tmp_path):
    holds = apps.envs.make(_task(tmp_path, "on(cup, table)"), image_size=SMALL)
    never = apps.envs.make(_task(tmp_path, "in(cup, basket)"), image_size=SMALL, max_episode_steps=3)
    try:
        _, info = holds.reset(seed=0)
        assert info["success"] is True
        _, reward, terminated, truncated, info = holds.step(np.zeros(8, np.float32))
        assert (reward, terminated, truncated, info["success"]) == (1.0, True, False, True)
        never.reset(seed=0)
        outcomes = [never.step(np.zeros(8, np.float32))[1:4] for _ in range(3)]
        assert outcomes == [(0.0, False, False), (0.0, False, False), (0.0, False, True)]
    finally:
        holds.close()
        never.close()


def test_an_unknown_task_says_what_exists():
    with pytest.raises(ConfigError, match="unknown task 'PP33'; did you mean 'PP3'"):
        apps.envs.make("PP33")
