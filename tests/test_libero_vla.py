"""The VLA on LIBERO-PRO: a server-side rollout of the ``scripted_libero`` policy (LIBERO's 7-D delta
end-effector actions) on the robot bridge's ``libero`` backend (served from ``.venv-libero``), over
real zenoh; LIBERO's own success check judges it (ground truth the policy never sees). And the
openpi proxy in its LIBERO format, against a fake openpi server, in a rollout on the same bridge.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import numpy as np
import pytest
from fakes.fake_openpi_server import FakeOpenpiServer
from pigey_protocol import ServiceClient
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty
from pigey_protocol.messages.vla_server import RolloutRequest
from pigey_protocol.services import robot_bridge, vla_server
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import ZenohClientTransport

from apps.up import LocalStack
from pigey.runtime.config import load_config
from services.vla_server.backends.openpi_proxy import OpenpiPolicy
from services.vla_server.policy import pose_matrix
from services.vla_server.rollout import run_rollout

LIBERO_PYTHON = Path(__file__).resolve().parents[1] / ".venv-libero" / "bin" / "python"
pytestmark = pytest.mark.skipif(
    not LIBERO_PYTHON.exists(), reason="no .venv-libero: scripts/setup.sh --libero (make test installs it)"
)
HORIZON = 280  # LIBERO's object suites' standard horizon (openpi's LIBERO client)


@dataclasses.dataclass
class Stack:
    bridge: ServiceClient
    vla: ServiceClient


@pytest.fixture(scope="module")
def stack():
    config = dataclasses.replace(load_config(None), namespace=private_namespace("libero-vla"), log_level="warning")
    env = {
        "PIGEY_ROBOT_BACKEND": "libero",
        "PIGEY_LIBERO_SCENE": "libero_object_swap/1",
        "PIGEY_VLA_BACKEND": "scripted_libero",
        "PIGEY_VLA_WS_PORT": "0",
    }
    with LocalStack(
        config,
        ["robot_bridge", "vla_server"],
        router_listen=f"tcp/127.0.0.1:{free_port()}",
        extra_env=env,
        service_python={"robot_bridge": str(LIBERO_PYTHON)},
    ) as local:
        local.wait_live(300.0)
        transport = ZenohClientTransport(local.session, local.config.namespace)
        yield Stack(ServiceClient(robot_bridge.SPEC, transport), ServiceClient(vla_server.SPEC, transport))


@pytest.mark.parametrize(
    "scene, horizon",
    [
        ("object_swap/1", 280),  # pick the cream cheese and place it in the basket
        # put the bowl on the plate; the other two families run with `make test-slow` (~20 s each here)
        pytest.param("goal_swap/8", 300, marks=pytest.mark.slow),
        # pick the akita black bowl between the plate and the ramekin and place it on the plate
        pytest.param("spatial_swap/0", 220, marks=pytest.mark.slow),
    ],
)
def test_scripted_libero_rollout_solves_one_task_of_each_family(stack, scene, horizon):
    meta = stack.vla.call(vla_server.METADATA, Empty())
    assert (meta.backend, meta.action_dim, meta.extra["action_space"]) == ("scripted_libero", 7, "libero")
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene=scene, seed=1))
    assert not stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty()).success
    task = stack.bridge.call(robot_bridge.LIBERO_TASK, Empty())
    assert task.horizon == horizon  # the suite's standard horizon (openpi's LIBERO client)
    started = time.monotonic()
    reply = stack.vla.call(vla_server.ROLLOUT, RolloutRequest(subgoal=task.instruction, max_steps=horizon))
    print(f"{scene}: {reply.steps} steps, {time.monotonic() - started:.1f} s, {reply.failure}: {reply.detail}")
    assert reply.failure is None, reply.detail  # the policy said done within LIBERO's horizon
    assert 0 < reply.steps < horizon
    check = stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty())
    assert check.success and check.init_index == 1  # LIBERO's own check of the task's goal
    assert not reply.observation.robot.is_grasped


@pytest.mark.slow
def test_pick_then_place_it_in_the_basket(stack):
    """Two subgoals, as an agent would send them: the second names only the destination ("it")."""
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=1))
    reply = stack.vla.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the cream cheese", max_steps=HORIZON))
    assert reply.failure is None and reply.observation.robot.is_grasped, reply.detail
    assert not stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty()).success
    reply = stack.vla.call(vla_server.ROLLOUT, RolloutRequest(subgoal="place it in the basket", max_steps=HORIZON))
    assert reply.failure is None and not reply.observation.robot.is_grasped, reply.detail
    assert stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty()).success


def test_a_prompt_naming_nothing_in_view_holds_still(stack):
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=1))
    before = np.asarray(stack.bridge.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=[])).robot.ee_pose.position)
    reply = stack.vla.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the ketchup", max_steps=HORIZON))
    assert reply.failure == "step_budget_exhausted" and "stood still" in reply.detail
    after = np.asarray(reply.observation.robot.ee_pose.position)
    assert float(np.linalg.norm(after - before)) < 0.01
    assert not stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty()).success


def test_the_openpi_proxy_drives_libero_with_pi05_libero_keys(stack):
    """A (fake) pi0.5-LIBERO server behind the openpi proxy in a rollout on the LIBERO bridge: it gets
    agentview and wrist images mirrored left-right and the 8-value state; its 7-D actions move the arm."""
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=1))
    seen = stack.bridge.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=["agentview"]))
    with FakeOpenpiServer(chunk=10, action_dim=7, metadata={"policy": "fake-pi05-libero"}) as fake:

        def forward(obs):
            actions = np.zeros((10, 7), np.float32)
            actions[:, 0], actions[:, 6] = 0.4, -1.0  # +x, gripper open
            return {"actions": actions}

        fake.infer = forward
        policy = OpenpiPolicy(fake.url, observation_format="libero")
        try:
            reply = run_rollout(
                policy, stack.bridge, RolloutRequest(subgoal="go forward", max_steps=20, open_loop_horizon=5)
            )
        finally:
            policy.close()
    assert reply.failure == "step_budget_exhausted" and reply.steps == 20  # openpi policies never say done
    first = fake.observations[0]
    assert first["prompt"] == "go forward" and len(fake.observations) == 4
    assert np.array_equal(first["observation/image"], seen.cameras["agentview"].rgb[:, ::-1])
    assert first["observation/wrist_image"].shape == (224, 224, 3)
    state = first["observation/state"]
    base = seen.robot.base_in_world  # openpi's client sends robosuite's world-frame robot0_eef_pos
    assert base is not None and abs(base.position[0]) > 0.1  # LIBERO mounts the base off the world origin
    world = pose_matrix(base.position, base.quaternion_wxyz) @ pose_matrix(
        seen.robot.ee_pose.position, seen.robot.ee_pose.quaternion_wxyz
    )
    np.testing.assert_allclose(state[:3], world[:3, 3], atol=1e-4)
    np.testing.assert_allclose(
        state[6:], [seen.robot.gripper_aperture_m / 2, -seen.robot.gripper_aperture_m / 2], atol=1e-4
    )
    assert abs(np.linalg.norm(state[3:6]) - np.pi) < 0.2  # the gripper points down: about pi about a horizontal axis
    moved = np.asarray(reply.observation.robot.ee_pose.position) - np.asarray(seen.robot.ee_pose.position)
    assert moved[0] > 0.03 and abs(moved[1]) < moved[0] / 3, moved
