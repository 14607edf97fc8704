"""Tiny LeRobot ACT checkpoints written by the tests: random weights, small dimensions, saved with lerobot's own
``save_pretrained`` (policy, pre- and post-processor with normaliser statistics), as ``lerobot-train`` leaves
a ``pretrained_model`` folder. Needs lerobot (``scripts/setup.sh --test``); callers skip without it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest


def tiny_act(
    path: Path,
    *,
    cameras: dict[str, tuple[int, int]] | None = None,
    state_dim: int = 8,
    action_dim: int = 8,
    chunk_size: int = 4,
    processors: bool = True,
    config_only: bool = False,
    seed: int = 0,
) -> Any:
    """Write a tiny ACT checkpoint to ``path``; returns ``(policy, preprocessor, postprocessor)`` as built.

    ``cameras``: LeRobot camera name -> (H, W) (default one 64 x 64 ``exterior_1``). The statistics
    are not the identity, so a backend that skipped the processors would give other actions.
    ``config_only``: write ``config.json`` and an empty ``model.safetensors`` (for checkpoints refused
    from their config, before any weight is read); returns None.
    """
    pytest.importorskip("lerobot", reason="lerobot (requirements-torch.lock) is installed by scripts/setup.sh --test")
    from services.vla_server.backends.lerobot_policy import import_lerobot_policy

    torch, act_policy = import_lerobot_policy("act")
    from lerobot.configs.types import FeatureType, PolicyFeature
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.act.processor_act import make_act_pre_post_processors

    cameras = {"exterior_1": (64, 64)} if cameras is None else cameras
    inputs = {
        f"observation.images.{name}": PolicyFeature(FeatureType.VISUAL, (3, h, w)) for name, (h, w) in cameras.items()
    }
    if state_dim:
        inputs["observation.state"] = PolicyFeature(FeatureType.STATE, (state_dim,))
    config = ACTConfig(
        input_features=inputs,
        output_features={"action": PolicyFeature(FeatureType.ACTION, (action_dim,))},
        chunk_size=chunk_size,
        n_action_steps=chunk_size,
        dim_model=32,
        n_heads=2,
        dim_feedforward=64,
        n_encoder_layers=1,
        n_decoder_layers=1,
        use_vae=False,
        pretrained_backbone_weights=None,  # no download: a random ResNet-18
        device="cpu",
    )
    path.mkdir(parents=True, exist_ok=True)
    if config_only:
        config.save_pretrained(path)
        (path / "model.safetensors").write_bytes(b"")
        return None
    torch.manual_seed(seed)
    policy = act_policy(config)
    policy.eval()
    stats = {
        "action": {"mean": torch.linspace(-0.2, 0.2, action_dim), "std": torch.full((action_dim,), 0.5)},
        **{
            name: {"mean": torch.full((3, 1, 1), 0.4), "std": torch.full((3, 1, 1), 0.25)}
            for name in inputs
            if "images" in name
        },
    }
    if state_dim:
        stats["observation.state"] = {"mean": torch.zeros(state_dim), "std": torch.full((state_dim,), 2.0)}
    preprocessor, postprocessor = make_act_pre_post_processors(config, dataset_stats=stats)
    policy.save_pretrained(path)
    if processors:
        preprocessor.save_pretrained(path)
        postprocessor.save_pretrained(path)
    return policy, preprocessor, postprocessor
