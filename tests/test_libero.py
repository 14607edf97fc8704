"""LIBERO-PRO through our services: the robot bridge's ``libero`` backend (served from ``.venv-libero``),
perception on its observations and the ``analytic`` TAMP backend, on real zenoh and JSON lines.

One task of each suite family (object_swap in ``make test``, goal_swap and spatial_swap with
``make test-slow``) resets to an official initial state, is observed with both cameras and
the instance channel, has an object grasped and placed by the analytic tools from what perception
reports, and LIBERO's own success check is read (false before, true after).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from pigey_protocol import BadRequest, Refused, ServiceClient
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty
from pigey_protocol.messages.perception import PerceiveRequest
from pigey_protocol.messages.tamp import DropAboveRequest, PickRequest
from pigey_protocol.services import perception, robot_bridge, tamp
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import ZenohClientTransport
from pigey_protocol.transport.jsonl import JsonLinesClientTransport

from apps.up import LocalStack
from pigey.runtime.config import load_config

LIBERO_PYTHON = Path(__file__).resolve().parents[1] / ".venv-libero" / "bin" / "python"
pytestmark = pytest.mark.skipif(
    not LIBERO_PYTHON.exists(), reason="no .venv-libero: scripts/setup.sh --libero (make test installs it)"
)


@dataclasses.dataclass
class LiberoStack:
    bridge: ServiceClient  # over zenoh
    bridge_jsonl: ServiceClient
    perception: ServiceClient
    tamp: ServiceClient


@pytest.fixture(scope="module")
def stack():
    config = dataclasses.replace(load_config(None), namespace=private_namespace("libero"), log_level="warning")
    jsonl_port = free_port()
    env = {
        "PIGEY_ROBOT_BACKEND": "libero",
        "PIGEY_TAMP_BACKEND": "analytic",
        "PIGEY_LIBERO_SCENE": "libero_object_swap/1",
    }
    bridge_args = ["--transport", "zenoh", "--transport", "jsonl", "--jsonl-port", str(jsonl_port)]
    with LocalStack(
        config,
        ["robot_bridge", "perception", "tamp"],
        router_listen=f"tcp/127.0.0.1:{free_port()}",
        extra_env=env,
        service_args={"robot_bridge": bridge_args},
        service_python={"robot_bridge": str(LIBERO_PYTHON)},
    ) as local:
        local.wait_live(300.0)
        transport = ZenohClientTransport(local.session, local.config.namespace)
        yield LiberoStack(
            bridge=ServiceClient(robot_bridge.SPEC, transport),
            bridge_jsonl=ServiceClient(robot_bridge.SPEC, JsonLinesClientTransport("127.0.0.1", jsonl_port)),
            perception=ServiceClient(perception.SPEC, transport),
            tamp=ServiceClient(tamp.SPEC, transport),
        )


@pytest.mark.parametrize("transport", ["zenoh", "jsonl"])
def test_contract_over_both_transports(stack, transport):
    client = stack.bridge if transport == "zenoh" else stack.bridge_jsonl
    health, _ = client.health()
    assert health.backend == "libero"
    assert {"reset", "observe", "step_action", "stop", "libero_task", "libero_success"} <= set(health.methods)

    reply = client.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=2))
    assert (reply.scene, reply.seed, reply.object_count) == ("libero_object_swap/1", 2, 7)
    task = client.call(robot_bridge.LIBERO_TASK, Empty())
    assert task.instruction == "pick the cream cheese and place it in the basket"  # the BDDL's own wording
    assert task.listed_instruction == "pick up the cream cheese and place it in the basket"
    assert (task.init_index, task.init_states, task.horizon) == (2, 50, 280)

    obs = client.call(robot_bridge.OBSERVE, rb.ObserveRequest(segmentation=True))
    assert set(obs.cameras) == {"agentview", "wrist"}
    for frame in obs.cameras.values():
        assert frame.rgb.shape == (224, 224, 3) and frame.rgb.std() > 10  # a rendered scene, not a blank
        assert frame.depth.shape == (224, 224) and 0.05 < float(np.median(frame.depth)) < 3.0
        assert frame.segmentation.shape == (224, 224)
    labels = {s.label for s in obs.segments}
    assert {"cream cheese", "basket", "alphabet soup", "milk"} <= labels
    seen = set(np.unique(obs.cameras["agentview"].segmentation)) - {-1}
    assert len(seen) >= 5  # most instances are in view of the agent camera

    info = client.call(robot_bridge.CAMERA_INFO)
    assert set(info.intrinsics) == {"agentview", "wrist"} and set(info.camera_to_base) == {"agentview"}
    limits = client.call(robot_bridge.LIMITS)
    assert limits.control_hz == 20.0 and limits.cartesian_step_m_s == pytest.approx(1.0)

    with pytest.raises(
        BadRequest, match="unknown LIBERO suite 'libero_object_swpa'.*did you mean 'libero_object_swap'"
    ):
        client.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swpa/1"))
    with pytest.raises(BadRequest, match="initial states 0..49, not 70"):
        client.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=70))
    with pytest.raises(BadRequest, match="resets to a LIBERO task by name"):
        client.call(robot_bridge.RESET, rb.ResetRequest(scene_yaml="scene: {}"))
    with pytest.raises(BadRequest, match="unknown camera 'exterior_1'"):
        client.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=["exterior_1"]))


def test_the_safety_guard_checks_libero_step_actions(stack):
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene="object_swap/1", seed=0))
    down = np.array([0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(Refused, match="below the table top|workspace"):
        for _ in range(40):  # 5 cm per step at most: the TCP reaches the floor of the box well before 40
            stack.bridge.call(
                robot_bridge.STEP_ACTION, rb.StepActionRequest(action=down, action_space="cartesian_velocity")
            )


def _between(detections, label: str, a: str, b: str):
    """The ``label`` detection nearest the midpoint of ``a`` and ``b`` (the test's own reading of 'between')."""
    by_label = {d.label: np.asarray(d.centroid_m) for d in detections}
    mid = (by_label[a] + by_label[b]) / 2
    return min(
        (d for d in detections if label in d.label), key=lambda d: np.linalg.norm(np.asarray(d.centroid_m) - mid)
    )


@pytest.mark.parametrize(
    "scene, obj, target",
    [
        ("libero_object_swap/1", "cream cheese", "basket"),  # pick up the cream cheese and place it in the basket
        # the other two families run with `make test-slow` (~15 s each on 2 cores): the same tools and checks
        pytest.param("libero_goal_swap/8", "black bowl", "plate", marks=pytest.mark.slow),  # the bowl on the plate
        # the akita black bowl between the plate and the ramekin
        pytest.param("libero_spatial_swap/0", None, "plate", marks=pytest.mark.slow),
    ],
)
def test_one_task_of_each_family_is_solved_with_the_analytic_tools(stack, scene, obj, target):
    stack.bridge.call(robot_bridge.RESET, rb.ResetRequest(scene=scene, seed=1))
    assert not stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty()).success
    detections = stack.perception.call(perception.PERCEIVE, PerceiveRequest(include_points=False)).detections
    if obj is None:
        obj = _between(detections, "black bowl", "plate", "ramekin").label
    picked = stack.tamp.call(tamp.PICK, PickRequest(label=obj))
    assert picked.success and picked.is_grasped, picked.message
    placed = stack.tamp.call(tamp.DROP_ABOVE, DropAboveRequest(target_label=target))
    assert placed.success and not placed.is_grasped, placed.message
    check = stack.bridge.call(robot_bridge.LIBERO_SUCCESS, Empty())
    assert check.success and check.scene == scene and check.init_index == 1
