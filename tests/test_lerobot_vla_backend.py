"""The ``lerobot`` VLA backend: a tiny ACT checkpoint written with lerobot's own ``save_pretrained`` is served
by our vla_server (``PIGEY_VLA_BACKEND=lerobot``, the openpi websocket) and queried with the PyPI openpi
client; its action chunk is what the policy itself gives on the same mapped input (lerobot's
``select_action`` called chunk-size times, through the checkpoint's pre- and post-processors).

The exchange: the client sends our openpi DROID observation (``observation/exterior_image_1_left``
(H, W, 3) uint8, ``observation/joint_position`` (7,), ``observation/gripper_position`` (1,),
``prompt``); the backend gives the policy ``observation.images.exterior_1`` (3, 64, 64) float in
[0, 1], ``observation.state`` = joints + gripper (8,) and ``task``; the reply's ``actions`` is
(n_action_steps, 8). Plus the typed errors: no folder, not a checkpoint, lerobot missing, inputs the
observation cannot give, an action width that is not the action space's, an unknown policy type.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from lerobot_checkpoints import tiny_act

from pigey.errors import ConfigError
from services.vla_server.backends.lerobot_policy import LerobotPolicy, parse_image_keys
from services.vla_server.errors import PolicyInputError, PolicyLoadError, VlaError
from services.vla_server.policy import EXTERIOR_KEY, WRIST_KEY

ROOT = Path(__file__).resolve().parents[1]
Q = np.array([0.1, -0.6, 0.0, -2.5, 0.0, 1.9, 0.2])


def observation(image: np.ndarray, joints: np.ndarray = Q, gripper: float = 0.25, **extra) -> dict:
    return {
        EXTERIOR_KEY: image,
        "observation/joint_position": joints,
        "observation/gripper_position": np.array([gripper]),
        "prompt": "pick up the doll",
        **extra,
    }


def direct_actions(policy, preprocessor, postprocessor, image: np.ndarray, joints: np.ndarray, gripper: float):
    """lerobot's own loop on the documented mapping: select_action chunk-size times, each action post-processed."""
    import torch

    batch = {
        "observation.images.exterior_1": torch.from_numpy(image.transpose(2, 0, 1).copy()).float() / 255.0,
        "observation.state": torch.tensor([*joints, gripper], dtype=torch.float32),
        "task": "pick up the doll",
    }
    policy.reset()
    with torch.inference_mode():
        steps = [
            postprocessor(policy.select_action(preprocessor(batch)))[0] for _ in range(policy.config.n_action_steps)
        ]
    return torch.stack(steps).numpy()


@pytest.fixture(scope="module")
def act(tmp_path_factory):
    """A tiny ACT checkpoint (one 64 x 64 exterior_1 camera, 8-D state, chunk 4): (folder, policy, pre, post)."""
    checkpoint = tmp_path_factory.mktemp("act") / "pretrained_model"
    return (checkpoint, *tiny_act(checkpoint, chunk_size=4))


def test_a_checkpoint_served_over_the_openpi_websocket_gives_the_policys_own_actions(act, monkeypatch):
    from openpi_client.websocket_client_policy import WebsocketClientPolicy
    from pigey_protocol.testing import free_port

    from pigey.runtime.config import RuntimeConfig
    from pigey.runtime.registry import ServiceContext
    from services.vla_server.policy import resize_with_pad
    from services.vla_server.service import build

    checkpoint, policy, preprocessor, postprocessor = act
    port = free_port()
    monkeypatch.setenv("PIGEY_VLA_BACKEND", "lerobot")
    monkeypatch.setenv("PIGEY_VLA_LEROBOT_PATH", str(checkpoint))
    monkeypatch.setenv("PIGEY_VLA_WS_PORT", str(port))
    monkeypatch.setenv("PIGEY_VLA_WS_HOST", "127.0.0.1")
    core = build(ServiceContext("vla_server", RuntimeConfig(), connections=None))  # type: ignore[arg-type]
    try:
        assert core.backend_name == "lerobot"
        client = WebsocketClientPolicy("127.0.0.1", port)
        meta = client.get_server_metadata()
        assert (meta["backend"], meta["action_dim"], meta["chunk_size"], meta["control_hz"]) == ("lerobot", 8, 4, 15.0)
        assert meta["image_size"] == [64, 64] and meta["extra"]["policy_type"] == "act"
        assert meta["extra"]["action_space"] == "joint_velocity"
        rng = np.random.default_rng(3)
        image = rng.integers(0, 256, (64, 64, 3), dtype=np.uint8)
        actions = client.infer(observation(image))["actions"]
        assert actions.shape == (4, 8) and actions.dtype == np.float64 and np.all(np.isfinite(actions))
        expected = direct_actions(policy, preprocessor, postprocessor, image, Q, 0.25)
        np.testing.assert_allclose(actions, expected, rtol=1e-5, atol=1e-5)
        assert np.array_equal(client.infer(observation(image))["actions"], actions)  # eval mode: deterministic
        moved = client.infer(observation(image, joints=Q + 0.5, gripper=0.9))["actions"]
        assert not np.allclose(moved, actions, atol=1e-4)  # the state reaches the policy
        np.testing.assert_allclose(
            moved, direct_actions(policy, preprocessor, postprocessor, image, Q + 0.5, 0.9), atol=1e-5
        )
        big = rng.integers(0, 256, (240, 320, 3), dtype=np.uint8)  # resized with padding, as a rollout does
        np.testing.assert_allclose(
            client.infer(observation(big))["actions"],
            direct_actions(policy, preprocessor, postprocessor, resize_with_pad(big, 64, 64), Q, 0.25),
            atol=1e-5,
        )
        client._ws.close()
    finally:
        core.close()


def test_a_checkpoint_without_saved_processors_runs_unnormalised(act, tmp_path):
    checkpoint, policy, _, _ = act
    (tmp_path / "ckpt").mkdir()
    for name in ("config.json", "model.safetensors"):  # what policy.save_pretrained alone writes
        shutil.copy(checkpoint / name, tmp_path / "ckpt" / name)
    served = LerobotPolicy(tmp_path / "ckpt")
    image = np.full((64, 64, 3), 200, np.uint8)
    import torch

    batch = {
        "observation.images.exterior_1": torch.full((1, 3, 64, 64), 200 / 255.0),
        "observation.state": torch.tensor([[*Q, 0.25]], dtype=torch.float32),
    }
    with torch.inference_mode():
        raw = policy.predict_action_chunk(batch)[0].numpy()
    np.testing.assert_allclose(served.infer(observation(image))["actions"], raw, atol=1e-5)


def test_a_checkpoint_trained_on_a_gpu_serves_on_the_configured_device(act, tmp_path):
    checkpoint, policy, preprocessor, postprocessor = act
    trained = shutil.copytree(checkpoint, tmp_path / "trained")
    for name in ("config.json", "policy_preprocessor.json"):  # as lerobot-train on a GPU saves them
        text = (trained / name).read_text()
        assert '"device": "cpu"' in text
        (trained / name).write_text(text.replace('"device": "cpu"', '"device": "cuda"'))
    served = LerobotPolicy(trained, device="cpu")
    image = np.full((64, 64, 3), 90, np.uint8)
    np.testing.assert_allclose(
        served.infer(observation(image))["actions"],
        direct_actions(policy, preprocessor, postprocessor, image, Q, 0.25),
        atol=1e-5,
    )


def test_cameras_map_by_name_or_by_the_setting_and_a_missing_image_is_named(tmp_path):
    tiny_act(tmp_path / "ckpt", cameras={"front": (32, 48), "wrist": (32, 48)}, chunk_size=3)
    with pytest.raises(PolicyLoadError, match=r"observation\.images\.front \(3, 32, 48\)") as raised:
        LerobotPolicy(tmp_path / "ckpt")
    message = str(raised.value)
    assert "observation.images.wrist" in message and EXTERIOR_KEY in message and "PIGEY_VLA_LEROBOT_IMAGES" in message
    served = LerobotPolicy(tmp_path / "ckpt", image_keys="observation.images.front=exterior_image_1_left")
    assert served.metadata.chunk_size == 3 and served.metadata.image_size == (32, 48)
    assert served.needs.images == {EXTERIOR_KEY: "exterior_1", WRIST_KEY: "wrist"}
    image = np.zeros((224, 224, 3), np.uint8)
    assert served.infer(observation(image, **{WRIST_KEY: image}))["actions"].shape == (3, 8)
    with pytest.raises(PolicyInputError, match=r"observation\.images\.wrist from observation/wrist_image_left"):
        served.infer(observation(image))
    served.reset()


def test_the_image_setting_is_checked():
    assert parse_image_keys("front=exterior_image_1_left, hand=observation/wrist_image_left")["hand"] == WRIST_KEY
    assert parse_image_keys(None)["exterior_1"] == EXTERIOR_KEY
    with pytest.raises(PolicyLoadError, match="is not FEATURE=KEY"):
        parse_image_keys("front")
    with pytest.raises(PolicyLoadError, match="names no image of the observation"):
        parse_image_keys("front=depth")


def test_inputs_or_actions_the_observation_cannot_serve_are_refused_naming_both_sides(tmp_path):
    tiny_act(tmp_path / "wide", state_dim=14, config_only=True)
    with pytest.raises(PolicyLoadError, match=r"cannot give: observation\.state \(14,\)") as raised:
        LerobotPolicy(tmp_path / "wide")
    assert "observation/joint_position (7)" in str(raised.value)
    tiny_act(tmp_path / "seven", action_dim=7, state_dim=7)
    with pytest.raises(PolicyLoadError, match=r"outputs action \(7,\); the joint_velocity action space has 8"):
        LerobotPolicy(tmp_path / "seven")
    libero = LerobotPolicy(tmp_path / "seven", action_space="libero", control_hz=20.0)
    assert (libero.metadata.action_dim, libero.metadata.control_hz) == (7, 20.0)
    assert libero.infer(observation(np.zeros((64, 64, 3), np.uint8)))["actions"].shape == (4, 7)
    with pytest.raises(PolicyLoadError, match="use one of"):
        LerobotPolicy(tmp_path / "seven", action_space="joint_position")


def test_a_missing_or_foreign_folder_is_a_typed_error(tmp_path, monkeypatch):
    with pytest.raises(VlaError, match="no LeRobot checkpoint folder at .*PIGEY_VLA_LEROBOT_PATH"):
        LerobotPolicy(tmp_path / "absent")
    (tmp_path / "half").mkdir()
    (tmp_path / "half" / "config.json").write_text('{"type": "act"}')
    with pytest.raises(PolicyLoadError, match="lacks model.safetensors"):
        LerobotPolicy(tmp_path / "half")
    (tmp_path / "half" / "model.safetensors").write_bytes(b"")
    (tmp_path / "half" / "config.json").write_text(json.dumps({"type": "no_such_policy"}))
    pytest.importorskip("lerobot", reason="lerobot (requirements-torch.lock) is installed by scripts/setup.sh --test")
    with pytest.raises(PolicyLoadError, match="unknown LeRobot policy type 'no_such_policy'"):
        LerobotPolicy(tmp_path / "half")

    from pigey.runtime.config import RuntimeConfig
    from pigey.runtime.registry import ServiceContext
    from services.vla_server.service import build

    monkeypatch.setenv("PIGEY_VLA_BACKEND", "lerobot")
    monkeypatch.delenv("PIGEY_VLA_LEROBOT_PATH", raising=False)
    with pytest.raises(ConfigError, match="PIGEY_VLA_LEROBOT_PATH"):
        build(ServiceContext("vla_server", RuntimeConfig(), connections=None, options={"ws_port": 0}))  # type: ignore[arg-type]


def _foreign_folder(path: Path) -> Path:
    path.mkdir()
    (path / "config.json").write_text('{"type": "act"}')
    (path / "model.safetensors").write_bytes(b"")
    return path


def test_without_lerobot_the_backend_says_how_to_install(tmp_path, monkeypatch):
    for name in [n for n in sys.modules if n == "lerobot" or n.startswith("lerobot.")]:
        monkeypatch.delitem(sys.modules, name)  # restored after the test
    monkeypatch.setitem(sys.modules, "lerobot", None)  # as if it were not installed
    with pytest.raises(PolicyLoadError, match=r"cannot import 'lerobot'; install it with scripts/setup\.sh --test"):
        LerobotPolicy(_foreign_folder(tmp_path / "ckpt"))


def test_the_backend_module_imports_without_torch_or_lerobot_and_building_it_says_how_to_install(tmp_path):
    code = (
        "import sys; sys.modules['torch'] = sys.modules['lerobot'] = None\n"
        "from services.vla_server.backends.lerobot_policy import LerobotPolicy\n"
        "from services.vla_server.errors import PolicyLoadError\n"
        "try:\n"
        f"    LerobotPolicy({str(_foreign_folder(tmp_path / 'ckpt'))!r})\n"
        "except PolicyLoadError as exc:\n"
        "    print(exc)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120, env=os.environ
    )
    assert done.returncode == 0, done.stderr
    assert "the lerobot backend needs torch" in done.stdout and "install it with scripts/setup.sh --test" in done.stdout
