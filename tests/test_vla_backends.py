"""The openpi proxy against a fake openpi server (real websockets, openpi's own codec), the torch
backend with tiny models written by the test (TorchScript, safetensors + JSON config), and the lerobot
backend with a tiny ACT checkpoint (tests/test_lerobot_vla_backend.py tests it further).

Every backend meets the Policy contract: ``infer`` returns ``actions`` of (chunk_size, action_dim)
as its metadata declares, also when served by our websocket server to a PyPI openpi client.
"""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest
from fakes.fake_openpi_server import FakeOpenpiServer
from openpi_client.websocket_client_policy import WebsocketClientPolicy
from pigey_protocol.errors import Internal, Unavailable
from pigey_protocol.messages.vla_server import InferRequest
from pigey_protocol.services import vla_server
from pigey_protocol.testing import free_port

from services.vla_server.backends.openpi_proxy import OpenpiPolicy, parse_address
from services.vla_server.core import VlaServerCore
from services.vla_server.errors import PolicyInputError, PolicyLoadError, PolicyUnavailable, VlaError
from services.vla_server.policy import Policy, check_actions
from services.vla_server.websocket_server import PolicyWebsocketServer

Q = np.array([0.1, -0.6, 0.0, -2.5, 0.0, 1.9, 0.2])


def observation(prompt: str = "pick up the doll", **extra) -> dict:
    return {
        "observation/exterior_image_1_left": np.zeros((224, 224, 3), np.uint8),
        "observation/wrist_image_left": np.full((224, 224, 3), 9, np.uint8),
        "observation/joint_position": Q,
        "observation/gripper_position": np.array([0.25]),
        "prompt": prompt,
        **extra,
    }


def assert_policy_contract(policy: Policy) -> None:
    """What every backend promises: metadata, a chunk of the declared shape, reset."""
    meta = policy.metadata
    actions = check_actions(policy.infer(observation()), meta)
    assert actions.shape == (meta.chunk_size, meta.action_dim) and meta.action_dim == 8
    policy.reset()


def _tiny_torchscript(path) -> None:
    torch = pytest.importorskip("torch")

    class Tiny(torch.nn.Module):
        def forward(self, inputs: dict[str, torch.Tensor]) -> torch.Tensor:
            return torch.tanh(inputs["observation/joint_position"]).mean() * torch.ones(12, 8)

    torch.jit.script(Tiny()).save(str(path))


@pytest.fixture(params=["scripted", "openpi", "torch", "lerobot"])
def backend(request, tmp_path):
    """Each backend behind the Policy interface (openpi against the fake server, torch with a tiny file,
    lerobot with a tiny ACT checkpoint: one 224 x 224 exterior camera, 8-D state)."""
    if request.param == "scripted":
        from services.vla_server.backends.scripted import ScriptedPolicy

        yield ScriptedPolicy()
    elif request.param == "openpi":
        with FakeOpenpiServer() as fake:
            policy = OpenpiPolicy(fake.url)
            yield policy
            policy.close()
    elif request.param == "torch":
        from services.vla_server.backends.torch_file import TorchPolicy

        _tiny_torchscript(tmp_path / "tiny.pt")
        yield TorchPolicy(tmp_path / "tiny.pt")
    else:
        from lerobot_checkpoints import tiny_act

        tiny_act(tmp_path / "act", cameras={"exterior_1": (224, 224)}, chunk_size=6)
        from services.vla_server.backends.lerobot_policy import LerobotPolicy

        yield LerobotPolicy(tmp_path / "act")


def test_every_backend_meets_the_policy_contract(backend):
    meta = backend.metadata
    assert meta.action_dim == 8 and meta.chunk_size >= 1 and meta.control_hz == 15.0 and meta.image_size == (224, 224)
    assert meta.extra["action_space"] == "joint_velocity"
    for prompt in ("pick up the doll", "pick up something you would put in ratatouille", "?"):
        actions = check_actions(backend.infer(observation(prompt)), meta)  # never an error for a prompt
        assert actions.shape == (meta.chunk_size, 8) and np.all(np.isfinite(actions))
    backend.reset()
    reply = VlaServerCore(backend).infer(
        InferRequest(
            images={"exterior_image_1_left": np.zeros((240, 320, 3), np.uint8)},
            joint_position=Q,
            gripper_position=np.array([0.0]),
            prompt="open the gripper",
        )
    )
    assert reply.actions.shape == (meta.chunk_size, 8)
    with PolicyWebsocketServer(backend, "127.0.0.1", 0) as server:
        client = WebsocketClientPolicy("127.0.0.1", server.port)
        assert client.get_server_metadata()["chunk_size"] == meta.chunk_size
        assert client.infer(observation())["actions"].shape == (meta.chunk_size, 8)
        client._ws.close()


# --- openpi -------------------------------------------------------------------------------------


def test_openpi_proxy_forwards_to_the_openpi_server_and_strips_pigey_extras():
    with FakeOpenpiServer() as fake:
        policy = OpenpiPolicy(fake.url)
        assert_policy_contract(policy)
        meta = policy.metadata
        assert meta.backend == "openpi" and meta.chunk_size == 15
        assert meta.extra["server/policy"] == "fake-pi05-droid" and meta.extra["action_space"] == "joint_velocity"
        result = policy.infer(observation(**{"pigey/exterior_1/depth": np.zeros((4, 4), np.float32)}))
        np.testing.assert_allclose(result["actions"][0], [*Q, 0.25], atol=1e-6)
        np.testing.assert_allclose(result["actions"][3, 0], Q[0] + 0.03, atol=1e-6)
        assert "infer_ms" in result["server_timing"]
        sent = fake.observations[-1]
        assert not any(k.startswith("pigey/") for k in sent) and sent["prompt"] == "pick up the doll"
        assert sent["observation/wrist_image_left"].shape == (224, 224, 3)
        request = InferRequest(
            images={"exterior_image_1_left": np.zeros((240, 320, 3), np.uint8)},
            joint_position=Q,
            gripper_position=np.array([0.0]),
            prompt="pick up the doll",
        )
        assert VlaServerCore(policy).infer(request).actions.shape == (15, 8)
        assert fake.observations[-1]["observation/exterior_image_1_left"].shape == (224, 224, 3)  # resized
        policy.close()


def test_openpi_proxy_errors_are_typed():
    with FakeOpenpiServer() as fake:
        policy = OpenpiPolicy(fake.url)
        with pytest.raises(VlaError, match="the fake policy was asked to fail"):
            policy.infer(observation("please fail"))
        assert policy.infer(observation())["actions"].shape == (15, 8)  # reconnects after the text frame
        core = VlaServerCore(policy)
        request = InferRequest(
            images={"exterior_image_1_left": np.zeros((8, 8, 3), np.uint8)},
            joint_position=Q,
            gripper_position=np.array([0.0]),
            prompt="fail now",
        )
        with pytest.raises(Internal, match="asked to fail"):
            core.infer(request)
    down = OpenpiPolicy(f"ws://127.0.0.1:{free_port()}")
    assert down.metadata.chunk_size == 15  # metadata answers with defaults while the server is down
    with pytest.raises(PolicyUnavailable, match="cannot reach the openpi server"):
        down.infer(observation())
    with pytest.raises(Unavailable, match="cannot reach"):
        VlaServerCore(down).infer(request)
    with pytest.raises(PolicyLoadError, match="PIGEY_OPENPI_URL"):
        parse_address("http://example")
    assert parse_address("gpu-box:9000") == ("gpu-box", 9000) and parse_address("ws://h") == ("h", 8000)


def test_openpi_client_through_our_server_through_the_proxy_to_an_openpi_server():
    with FakeOpenpiServer(api_key="k1") as fake:
        proxy = OpenpiPolicy(fake.url, api_key="k1")
        with PolicyWebsocketServer(proxy, "127.0.0.1", 0) as ours:
            client = WebsocketClientPolicy("127.0.0.1", ours.port)
            assert client.get_server_metadata()["backend"] == "openpi"
            actions = client.infer(observation())["actions"]
            assert actions.shape == (15, 8)
            np.testing.assert_allclose(actions[0, :7], Q, atol=1e-6)
            client._ws.close()


def test_openpi_libero_format_speaks_pi05_libero_keys():
    """pi0.5-LIBERO's keys: agentview and wrist images mirrored left-right (openpi's LIBERO client turns
    robosuite's bottom-row-first renders by 180 degrees; ours are top-row-first), the 8-value state
    from the TCP pose and the aperture, and its (chunk, 7) actions passed through in action space ``libero``."""
    with FakeOpenpiServer(chunk=10, action_dim=7, metadata={"policy": "fake-pi05-libero"}) as fake:
        original_infer = fake.infer

        def libero_infer(obs):
            assert set(obs) == {"observation/image", "observation/wrist_image", "observation/state", "prompt"}
            assert obs["observation/state"].shape == (8,) and obs["observation/image"].shape == (224, 224, 3)
            actions = np.zeros((10, 7), np.float32)
            actions[:, 0], actions[:, 6] = 0.5, 1.0  # forward, gripper closed
            return {"actions": actions}

        fake.infer = libero_infer
        policy = OpenpiPolicy(fake.url, observation_format="libero")
        meta = policy.metadata
        assert (meta.action_dim, meta.chunk_size, meta.control_hz) == (7, 10, 20.0)
        assert meta.extra["action_space"] == "libero" and meta.extra["observation_format"] == "libero"
        assert policy.needs.images == {
            "observation/exterior_image_1_left": "agentview",
            "observation/wrist_image_left": "wrist",
        }
        tcp = np.eye(4)
        tcp[:3, :3] = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]  # pointing down: pi about x
        tcp[:3, 3] = [0.45, -0.1, 0.26]
        agentview = np.arange(224 * 224 * 3, dtype=np.uint8).reshape(224, 224, 3)
        obs = observation(
            "pick the cream cheese and place it in the basket",
            **{"pigey/tcp_pose": tcp, "pigey/gripper_aperture_m": np.array([0.06])},
        )
        obs["observation/exterior_image_1_left"] = agentview
        obs["observation/wrist_image_left"] = agentview[::2, ::2]  # resized with padding to 224
        actions = check_actions(policy.infer(obs), meta)
        assert actions.shape == (10, 7)
        np.testing.assert_allclose(actions[0], [0.5, 0, 0, 0, 0, 0, 1.0])
        sent = fake.observations[-1]
        np.testing.assert_allclose(sent["observation/state"], [0.45, -0.1, 0.26, np.pi, 0, 0, 0.03, -0.03], atol=1e-6)
        assert np.array_equal(sent["observation/image"], agentview[:, ::-1])  # mirrored left-right
        assert sent["observation/wrist_image"].shape == (224, 224, 3)
        assert sent["prompt"] == "pick the cream cheese and place it in the basket"
        base = np.eye(4)
        base[:3, 3] = [-0.66, 0.0, 0.912]  # LIBERO's table scenes mount the base off the world origin
        policy.infer({**obs, "pigey/base_in_world": base})
        world = fake.observations[-1]["observation/state"]
        np.testing.assert_allclose(world[:3], [-0.21, -0.1, 1.172], atol=1e-6)  # robosuite's robot0_eef_pos
        np.testing.assert_allclose(world[3:], sent["observation/state"][3:], atol=1e-6)
        with pytest.raises(PolicyInputError, match="pigey/tcp_pose"):
            policy.infer(observation())  # no TCP pose: a DROID-style observation cannot be sent as LIBERO's
        fake.infer = original_infer
    with pytest.raises(PolicyLoadError, match="unknown openpi observation format"):
        OpenpiPolicy(fake.url, observation_format="aloha")


# --- torch --------------------------------------------------------------------------------------


def _write_safetensors(path, tensors: dict[str, np.ndarray]) -> None:
    header, blobs, offset = {}, [], 0
    for name, array in tensors.items():
        data = np.ascontiguousarray(array, dtype=np.float32).tobytes()
        header[name] = {"dtype": "F32", "shape": list(array.shape), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    encoded = json.dumps(header).encode()
    path.write_bytes(struct.pack("<Q", len(encoded)) + encoded + b"".join(blobs))


def test_torch_backend_serves_a_torchscript_policy(tmp_path):
    torch = pytest.importorskip("torch")
    from services.vla_server.backends.torch_file import TorchPolicy

    class Tiny(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.head = torch.nn.Linear(8, 15 * 8)

        def forward(self, inputs: dict[str, torch.Tensor]) -> torch.Tensor:
            state = torch.cat([inputs["observation/joint_position"], inputs["observation/gripper_position"]], dim=1)
            brightness = inputs["observation/wrist_image_left"].float().mean()
            return torch.tanh(self.head(state)).reshape(1, 15, 8) * 0.0 + brightness / 255.0

    path = tmp_path / "tiny.pt"
    torch.jit.script(Tiny()).save(str(path))
    policy = TorchPolicy(path)
    assert policy.metadata.backend == "torch" and policy.metadata.chunk_size == 15
    assert_policy_contract(policy)
    np.testing.assert_allclose(policy.infer(observation())["actions"], 9 / 255.0, atol=1e-6)

    with PolicyWebsocketServer(policy, "127.0.0.1", 0) as server:
        client = WebsocketClientPolicy("127.0.0.1", server.port)
        assert client.infer(observation())["actions"].shape == (15, 8)
        client._ws.close()


def test_torch_backend_serves_safetensors_with_a_json_config(tmp_path):
    pytest.importorskip("torch")
    from services.vla_server.backends.torch_file import TorchPolicy

    rng = np.random.default_rng(0)
    w0, b0 = rng.normal(size=(16, 8)), rng.normal(size=16)
    w1, b1 = rng.normal(size=(10 * 8, 16)) * 0.1, rng.normal(size=80) * 0.1
    _write_safetensors(
        tmp_path / "mlp.safetensors",
        {"layers.0.weight": w0, "layers.0.bias": b0, "layers.1.weight": w1, "layers.1.bias": b1},
    )
    config = {
        "inputs": ["observation/joint_position", "observation/gripper_position"],
        "chunk_size": 10,
        "action_dim": 8,
        "activation": "tanh",
    }
    (tmp_path / "mlp.json").write_text(json.dumps(config))
    policy = TorchPolicy(tmp_path / "mlp.safetensors")
    assert_policy_contract(policy)
    x = np.concatenate([Q, [0.25]])
    expected = (w1 @ np.tanh(w0 @ x + b0) + b1).reshape(10, 8)
    np.testing.assert_allclose(policy.infer(observation())["actions"], expected, rtol=1e-4, atol=1e-5)
    with pytest.raises(PolicyInputError, match="lacks 'observation/joint_position'"):
        policy.infer({"prompt": "x"})

    (tmp_path / "mlp.json").write_text(json.dumps({**config, "chunk_size": 12}))
    with pytest.raises(PolicyLoadError, match=r"the last layer gives 80 outputs; .* is 12 x 8 = 96"):
        TorchPolicy(tmp_path / "mlp.safetensors")
    (tmp_path / "mlp.json").write_text(json.dumps({**config, "layers": 3}))
    with pytest.raises(PolicyLoadError, match="unknown keys"):
        TorchPolicy(tmp_path / "mlp.safetensors")
    (tmp_path / "mlp.json").unlink()
    with pytest.raises(PolicyLoadError, match="needs a JSON config"):
        TorchPolicy(tmp_path / "mlp.safetensors")
    with pytest.raises(PolicyLoadError, match="no policy file"):
        TorchPolicy(tmp_path / "missing.pt")
    (tmp_path / "junk.pt").write_bytes(b"not a model")
    with pytest.raises(PolicyLoadError, match="not a TorchScript file"):
        TorchPolicy(tmp_path / "junk.pt")


def test_torch_backend_over_zenoh_infer(tmp_path, serve):
    torch = pytest.importorskip("torch")
    from services.vla_server.backends.torch_file import TorchPolicy

    class Zero(torch.nn.Module):
        def forward(self, inputs: dict[str, torch.Tensor]) -> torch.Tensor:
            return torch.zeros(15, 8) + inputs["observation/gripper_position"].sum()

    torch.jit.script(Zero()).save(str(tmp_path / "zero.pt"))
    client = serve(vla_server.SPEC, VlaServerCore(TorchPolicy(tmp_path / "zero.pt")))
    assert client.call(vla_server.METADATA).backend == "torch"
    reply = client.call(
        vla_server.INFER,
        InferRequest(
            images={"exterior_image_1_left": np.zeros((224, 224, 3), np.uint8)},
            joint_position=Q,
            gripper_position=np.array([0.5]),
            prompt="anything",
        ),
    )
    np.testing.assert_allclose(reply.actions, 0.5)


# --- scripted_libero ------------------------------------------------------------------------------


def _top_down_scene() -> dict:
    """A synthetic agentview: a pinhole camera 1 m above the floor looking down, and one small box
    (segment 0, "cream cheese", top 5 cm above the floor) centred at base (0.6, 0.1)."""
    depth = np.full((224, 224), 1.0, np.float32)
    seg = np.full((224, 224), -1, np.int32)
    u, v = 133, 91  # (0.6, 0.1) through fx = fy = 200 px at 0.95 m
    depth[v - 5 : v + 5, u - 5 : u + 5], seg[v - 5 : v + 5, u - 5 : u + 5] = 0.95, 0
    camera = np.eye(4)
    camera[:3, :3] = np.diag([1.0, -1.0, -1.0])  # optical z down, x along base x
    camera[:3, 3] = [0.5, 0.0, 1.0]
    tcp = np.eye(4)
    tcp[:3, :3], tcp[:3, 3] = np.diag([1.0, -1.0, -1.0]), [0.45, 0.0, 0.26]
    return {
        "observation/exterior_image_1_left": np.zeros((224, 224, 3), np.uint8),
        "observation/wrist_image_left": np.zeros((224, 224, 3), np.uint8),
        "prompt": "pick up the cream cheese",
        "pigey/tcp_pose": tcp,
        "pigey/gripper_aperture_m": np.array([0.078]),
        "pigey/agentview/depth": depth,
        "pigey/agentview/segmentation": seg,
        "pigey/agentview/intrinsics": np.array([200.0, 200.0, 112.0, 112.0]),
        "pigey/agentview/camera_to_base": camera,
        "pigey/segments": {"0": "cream cheese"},
    }


def test_scripted_libero_reads_the_observation_and_answers_in_libero_actions():
    from services.vla_server.backends.scripted_libero import ScriptedLiberoPolicy

    policy = ScriptedLiberoPolicy()
    meta = policy.metadata
    assert (meta.action_dim, meta.control_hz, meta.extra["action_space"]) == (7, 20.0, "libero")
    assert set(policy.needs.cameras()) == {"agentview", "wrist"} and policy.needs.segmentation
    result = policy.infer(_top_down_scene())
    actions = check_actions(result, meta)
    assert actions.shape == (meta.chunk_size, 7) and result["pigey/phase"] == "approach" and not result["pigey/done"]
    first = actions[0]
    assert first[0] > 0 and first[1] > 0 and first[2] < 0  # towards (0.6, 0.1), down to above its top
    assert np.all(np.abs(actions[:, :6]) <= 1.0) and np.all(actions[:, 6] == -1.0)  # open while approaching
    np.testing.assert_allclose(first[1] / first[0], 0.1 / 0.15, rtol=0.15)  # a straight line in xy
    hidden = _top_down_scene()
    hidden["pigey/agentview/segmentation"][:] = -1  # the cream cheese out of view: hold still
    policy.reset()
    held = check_actions(policy.infer(hidden), meta)
    assert np.allclose(held[:, :6], 0.0, atol=1e-6) and policy.infer(hidden)["pigey/phase"] == "idle"
    with pytest.raises(PolicyInputError, match="pigey/tcp_pose"):
        policy.infer(observation())  # a DROID observation has no TCP pose
