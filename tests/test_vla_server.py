"""vla_server serving: the openpi websocket protocol (checked with the PyPI openpi-client), the codec,
the RPC contract over both transports, and the service factory.

The websocket exchange the tests exercise (openpi's policy server protocol)::

    client                                   our server
      | -- HTTP upgrade (Authorization?) -->  |
      | <-- binary: metadata dict ----------  |
      | -- binary: observation dict ------->  |   policy.infer(obs)
      | <-- binary: {actions, server_timing}  |
      | -- binary: bad observation -------->  |   raises
      | <-- text: traceback; close 1011 ----  |
"""

from __future__ import annotations

import http.client
import os
import subprocess
import sys

import numpy as np
import pytest
import websockets
from openpi_client import msgpack_numpy
from openpi_client.websocket_client_policy import WebsocketClientPolicy
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty
from pigey_protocol.messages.vla_server import InferRequest, RolloutRequest
from pigey_protocol.services import robot_bridge, vla_server
from websockets.sync.client import connect

from pigey.errors import ConfigError
from pigey.task import Placement
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import make_robot
from services.vla_server import wire
from services.vla_server.backends.scripted import ScriptedPolicy
from services.vla_server.core import VlaServerCore
from services.vla_server.policy import Policy, observation_to_input, resize_with_pad
from services.vla_server.websocket_server import PolicyWebsocketServer


def droid_observation(prompt: str = "pick up the doll") -> dict:
    rng = np.random.default_rng(0)
    return {
        "observation/exterior_image_1_left": rng.integers(0, 255, (224, 224, 3), dtype=np.uint8),
        "observation/wrist_image_left": rng.integers(0, 255, (224, 224, 3), dtype=np.uint8),
        "observation/joint_position": np.array([0.0, -0.63, 0.0, -2.51, 0.0, 1.88, 0.0]),
        "observation/gripper_position": np.array([0.0]),
        "prompt": prompt,
    }


@pytest.fixture(scope="module")
def scripted() -> ScriptedPolicy:
    return ScriptedPolicy()


class ExplodingPolicy(Policy):
    """Raises on every query whose prompt says so."""

    def __init__(self, inner: Policy) -> None:
        self.inner = inner

    @property
    def metadata(self):
        return self.inner.metadata

    def infer(self, obs):
        if "explode" in obs["prompt"]:
            raise ValueError("boom: asked to explode")
        return self.inner.infer(obs)


def test_openpi_client_gets_metadata_then_a_chunk_of_8_wide_actions(scripted):
    with PolicyWebsocketServer(scripted, "127.0.0.1", 0) as server:
        client = WebsocketClientPolicy("127.0.0.1", server.port)
        metadata = client.get_server_metadata()
        assert metadata["backend"] == "scripted" and metadata["action_dim"] == 8 and metadata["chunk_size"] == 15
        first = client.infer(droid_observation())
        actions = first["actions"]
        assert isinstance(actions, np.ndarray) and actions.shape == (15, 8) and actions.dtype.kind == "f"
        assert np.all(np.abs(actions[:, :7]) <= 1.0)
        assert set(first["server_timing"]) == {"infer_ms"}
        second = client.infer(droid_observation())
        assert set(second["server_timing"]) == {"infer_ms", "prev_total_ms"}
        # prev_total_ms is the previous request's whole handling time, so it covers that request's infer
        assert second["server_timing"]["prev_total_ms"] >= first["server_timing"]["infer_ms"]
        client._ws.close()


def test_a_failing_policy_sends_its_traceback_as_text_and_closes_with_internal_error(scripted):
    with PolicyWebsocketServer(ExplodingPolicy(scripted), "127.0.0.1", 0) as server:
        client = WebsocketClientPolicy("127.0.0.1", server.port)
        assert client.infer(droid_observation())["actions"].shape == (15, 8)
        with pytest.raises(RuntimeError, match="boom: asked to explode") as info:
            client.infer(droid_observation("please explode"))
        assert "Traceback (most recent call last)" in str(info.value)
        with pytest.raises(websockets.ConnectionClosed) as closed:
            client._ws.recv(timeout=5)
        assert closed.value.rcvd.code == 1011

        with connect(f"ws://127.0.0.1:{server.port}", compression=None, max_size=None) as raw:
            raw.recv()  # metadata
            raw.send(b"\xc1 not msgpack")
            reply = raw.recv(timeout=5)
            assert isinstance(reply, str) and "not openpi msgpack" in reply


def test_healthz_and_api_key(scripted, monkeypatch):
    with PolicyWebsocketServer(scripted, "127.0.0.1", 0, api_key="s3cret") as server:
        conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=5)
        conn.request("GET", "/healthz")
        response = conn.getresponse()
        assert response.status == 200 and response.read() == b"OK\n"
        with pytest.raises(websockets.InvalidStatus, match="401"):
            WebsocketClientPolicy("127.0.0.1", server.port)
        with pytest.raises(websockets.InvalidStatus, match="401"):
            WebsocketClientPolicy("127.0.0.1", server.port, api_key="wrong")
        client = WebsocketClientPolicy("127.0.0.1", server.port, api_key="s3cret")
        assert client.infer(droid_observation())["actions"].shape == (15, 8)
        client._ws.close()


def test_a_frame_over_16_mib_closes_the_connection_with_1009_and_the_server_serves_on(scripted):
    with PolicyWebsocketServer(scripted, "127.0.0.1", 0) as server:
        with connect(f"ws://127.0.0.1:{server.port}", compression=None, max_size=None) as raw:
            raw.recv()  # metadata
            raw.send(b"\x00" * (32 * 1024 * 1024))
            with pytest.raises(websockets.ConnectionClosed) as closed:
                raw.recv(timeout=20)
            assert closed.value.rcvd is not None and closed.value.rcvd.code == 1009
        client = WebsocketClientPolicy("127.0.0.1", server.port)
        assert client.infer(droid_observation())["actions"].shape == (15, 8)
        client._ws.close()


@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.20", "::"])
def test_the_websocket_off_loopback_needs_an_api_key(scripted, host):
    from services.vla_server.websocket_server import InsecureWebsocket

    with pytest.raises(InsecureWebsocket, match="PIGEY_VLA_API_KEY"):
        PolicyWebsocketServer(scripted, host, 0)


@pytest.mark.parametrize(
    "value",
    [
        np.zeros((224, 224, 3), np.uint8),
        np.arange(7, dtype=np.float64),
        np.arange(6, dtype=np.float32).reshape(2, 3),
        np.array([], dtype=np.int32),
        np.array(True),
        np.float32(1.5),
        np.int64(-3),
        {"nested": [np.ones(2, np.int16), "text", 3, None]},
    ],
    ids=["image", "vector", "matrix", "empty", "bool0d", "f32scalar", "i64scalar", "nested"],
)
def test_wire_codec_is_byte_compatible_with_openpi_msgpack_numpy(value):
    ours = wire.packb({"v": value})
    theirs = msgpack_numpy.packb({"v": value})
    assert ours == theirs
    back = wire.unpackb(theirs)["v"]
    expected = msgpack_numpy.unpackb(ours)["v"]
    if isinstance(expected, np.ndarray):
        assert back.dtype == expected.dtype and back.shape == expected.shape and np.array_equal(back, expected)
    else:
        assert repr(back) == repr(expected)


def test_wire_refuses_object_arrays():
    with pytest.raises(ValueError, match="cannot travel"):
        wire.packb({"v": np.array([object()], dtype=object)})


def test_resize_with_pad_keeps_the_aspect_ratio():
    image = np.full((240, 320, 3), 200, np.uint8)
    out = resize_with_pad(image, 224, 224)
    assert out.shape == (224, 224, 3)
    assert out[0, 112].tolist() == [0, 0, 0] and out[112, 112].tolist() == [200, 200, 200]  # bars top and bottom
    assert out[27, 112].tolist() == [0, 0, 0] and out[29, 112].tolist() == [200, 200, 200]


def _bridge() -> SimulatedBridgeCore:
    objects = [
        Placement(id="doll", kind="doll", label="doll", colour="pink", size="medium", x=0.45, y=-0.1, z=0.0, yaw=0.3),
        Placement(id="plate", kind="plate", label="plate", colour="white", size="medium", x=0.5, y=0.2, z=0, yaw=0),
    ]
    return SimulatedBridgeCore(make_robot(objects), lambda request: None)


def test_contract_over_the_transport(serve, scripted):
    bridge = _bridge()
    robot = serve(robot_bridge.SPEC, bridge)
    client = serve(vla_server.SPEC, VlaServerCore(scripted, robot))
    health, _ = client.health()
    assert health.backend == "scripted"
    assert {"infer", "rollout", "reset", "metadata", "cancel"} <= set(health.methods)
    metadata = client.call(vla_server.METADATA)
    assert metadata.action_dim == 8 and metadata.chunk_size == 15 and metadata.image_size == (224, 224)

    observation = robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(segmentation=True))
    obs = observation_to_input(observation, "pick up the doll", scripted.needs, (224, 224))
    request = InferRequest(
        images={"exterior_image_1_left": obs["observation/exterior_image_1_left"]},
        joint_position=observation.robot.joint_positions,
        gripper_position=np.array([0.0]),
        prompt="pick up the doll",
        observation=observation,
    )
    reply = client.call(vla_server.INFER, request)
    assert reply.actions.shape == (15, 8) and "infer_ms" in reply.server_timing
    assert np.max(np.abs(reply.actions[:, :7])) > 0.05  # it sees the doll and moves towards it
    assert client.call(vla_server.RESET) == Empty()
    assert client.call(vla_server.CANCEL).was_running is False

    rollout = client.call(vla_server.ROLLOUT, RolloutRequest(subgoal="pick up the doll", max_steps=12))
    assert rollout.steps == 12 and rollout.failure == "step_budget_exhausted"
    assert set(rollout.observation.cameras) == {"exterior_1", "exterior_2", "wrist"}
    assert rollout.observation.segments == []  # the post-rollout observation has no segmentation channel
    moved = np.abs(rollout.observation.robot.joint_positions - observation.robot.joint_positions)
    assert np.max(moved) > 0.05


def test_service_factory_picks_backends_from_the_registry(monkeypatch):
    from pigey.runtime.config import RuntimeConfig
    from pigey.runtime.registry import ServiceContext
    from services.vla_server.service import build

    context = ServiceContext("vla_server", RuntimeConfig(), connections=None, options={"ws_port": 0})  # type: ignore[arg-type]
    monkeypatch.setenv("PIGEY_VLA_BACKEND", "scriptd")
    with pytest.raises(ConfigError, match="Did you mean 'scripted'"):
        build(context)
    monkeypatch.setenv("PIGEY_VLA_BACKEND", "torch")
    monkeypatch.delenv("PIGEY_VLA_TORCH_PATH", raising=False)
    with pytest.raises(ConfigError, match="PIGEY_VLA_TORCH_PATH"):
        build(context)
    monkeypatch.delenv("PIGEY_VLA_BACKEND")
    core = build(context)
    try:
        assert core.backend_name == "scripted" and core.websocket is None
    finally:
        core.close()
    core = build(ServiceContext("vla_server", RuntimeConfig(), connections=None, options={"ws_port": 0}))  # type: ignore[arg-type]
    core.close()


def test_service_serves_the_websocket_beside_zenoh(monkeypatch):
    from pigey_protocol.testing import free_port

    from pigey.runtime.config import RuntimeConfig
    from pigey.runtime.registry import ServiceContext
    from services.vla_server.service import build

    port = free_port()
    monkeypatch.setenv("PIGEY_VLA_WS_PORT", str(port))
    monkeypatch.setenv("PIGEY_VLA_WS_HOST", "127.0.0.1")
    core = build(ServiceContext("vla_server", RuntimeConfig(), connections=None))  # type: ignore[arg-type]
    try:
        client = WebsocketClientPolicy("127.0.0.1", port)
        assert client.infer(droid_observation("open the gripper"))["actions"].shape == (15, 8)
        client._ws.close()
        with pytest.raises(ConfigError, match="cannot serve the openpi websocket"):
            build(ServiceContext("vla_server", RuntimeConfig(), connections=None))  # type: ignore[arg-type]
    finally:
        core.close()


def test_importing_the_service_does_not_import_torch_or_openpi_client():
    code = (
        "import sys; import services.vla_server.service, services.vla_server.core; "
        "import services.vla_server.backends.torch_file, services.vla_server.backends.lerobot_policy; "
        "eager = [m for m in ('torch', 'openpi_client', 'lerobot') if m in sys.modules]; "
        "assert not eager, f'eager import of {eager}'"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=os.getcwd(), timeout=60)
    assert result.returncode == 0, result.stderr


def test_pigey_serve_vla_server_answers_over_zenoh_and_the_openpi_websocket(router_endpoint):
    import signal
    import time

    from pigey_protocol import ServiceClient
    from pigey_protocol.testing import client_session, free_port, private_namespace
    from pigey_protocol.transport import ZenohClientTransport, live_services

    namespace, port = private_namespace(), free_port()
    env = {**os.environ, "PIGEY_NAMESPACE": namespace, "PIGEY_ZENOH_CONNECT": router_endpoint}
    command = [sys.executable, "-m", "pigey", "serve", "vla_server", "--ws-port", str(port)]
    proc = subprocess.Popen(command, env=env, stderr=subprocess.PIPE, text=True)
    session = client_session(router_endpoint)
    try:
        deadline = time.monotonic() + 30
        while "vla_server" not in live_services(session, namespace, 0.5):
            assert time.monotonic() < deadline and proc.poll() is None, "vla_server did not come up"
        client = ServiceClient(vla_server.SPEC, ZenohClientTransport(session, namespace))
        health, _ = client.health()
        assert health.backend == "scripted" and "rollout" in health.methods
        policy = WebsocketClientPolicy("127.0.0.1", port)  # listening before the service is live
        assert policy.get_server_metadata()["backend"] == "scripted"
        assert policy.infer(droid_observation())["actions"].shape == (15, 8)
        policy._ws.close()
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=15) == 0
    finally:
        session.close()
        proc.kill()
        proc.communicate()
