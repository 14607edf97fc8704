"""``lerobot`` backend: a local LeRobot policy checkpoint served as an openpi DROID policy.

The checkpoint is a ``pretrained_model`` folder as ``lerobot==0.4.4`` writes it
(``policy.save_pretrained``: ``config.json`` with the policy ``type`` and its input/output
features, ``model.safetensors``; ``lerobot-train`` adds ``policy_preprocessor.json`` /
``policy_postprocessor.json`` and their normaliser statistics). It is loaded with lerobot's own
API: the policy class of ``config.json``'s ``type`` (``lerobot.policies.<type>.modeling_<type>``,
``PreTrainedPolicy.from_pretrained``, strict: every weight must be in the file) and its saved
processor pipelines (``PolicyProcessorPipeline.from_pretrained``; without them, the policy's
``make_<type>_pre_post_processors`` with no statistics, i.e. no normalisation). ACT is the
policy this is tested with; the others load when their own dependencies import.

Observation mapping (our openpi DROID observation -> the checkpoint's ``input_features``):

* ``observation.images.<name>`` (VISUAL, (3, H, W) float in [0, 1]) <- an image of the
  observation dict, resized with padding to (H, W) and scaled from uint8. By name (the cameras of
  ``pigey export lerobot`` datasets and of LeRobot's DROID datasets), unless
  ``PIGEY_VLA_LEROBOT_IMAGES`` maps them (``front=exterior_image_1_left,hand=wrist``):

  - ``exterior_1``, ``exterior_1_left``, ``exterior_image_1_left`` <- ``observation/exterior_image_1_left``
  - ``exterior_2``, ``exterior_2_left``, ``exterior_image_2_left`` <- ``observation/exterior_image_2_left``
  - ``wrist``, ``wrist_left``, ``wrist_image_left`` <- ``observation/wrist_image_left``

* ``observation.state`` (STATE) <- ``observation/joint_position`` (7, rad) followed by
  ``observation/gripper_position`` (1, 0 open ... 1 closed) when the checkpoint takes 8 values
  (the layout of ``pigey export lerobot``), the joints alone when it takes 7;
* ``task`` <- ``prompt`` (policies without language input ignore it).

Any other input feature, or a state of another size, is refused at load, naming what the
checkpoint wants and what the observation has.

Actions: the policy's ``predict_action_chunk`` (what ``select_action`` queues), cut to the
config's ``n_action_steps`` when it has one (the actions ``select_action`` would return one by
one), each un-normalised by the post-processor as lerobot's own policy server does; the reply's
``actions`` is (chunk, action_dim) float32 in ``PIGEY_VLA_LEROBOT_ACTION_SPACE`` (default
``joint_velocity``; its width must be that space's, :data:`~services.vla_server.policy.ACTION_SPACES`),
at ``PIGEY_VLA_LEROBOT_CONTROL_HZ`` (default 15). The metadata's ``image_size`` is the first
camera's (H, W), so a rollout resizes its frames once. At load the policy runs once on a zero
observation, so a checkpoint that does not run is refused then, not at the first query.

lerobot is optional (``requirements-torch.lock``, installed by ``scripts/setup.sh --test``) and
imported only when this backend is built.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.util
import io
import json
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from pigey_protocol.messages.vla_server import PolicyMetadata

from pigey.torch_compat import tolerate_cpu_torch

from ..errors import PolicyInputError, PolicyLoadError, PolicyOutputError
from ..policy import (
    ACTION_SPACES,
    EXTERIOR_KEY,
    GRIPPER_KEY,
    JOINT_KEY,
    PROMPT_KEY,
    WRIST_KEY,
    ObservationNeeds,
    Policy,
    resize_with_pad,
)

EXTERIOR_2_KEY = "observation/exterior_image_2_left"
IMAGE_PREFIX = "observation.images."
STATE_FEATURE = "observation.state"
ACTION_FEATURE = "action"
CONFIG_FILE = "config.json"
WEIGHTS_FILE = "model.safetensors"
PREPROCESSOR_FILE = "policy_preprocessor.json"
POSTPROCESSOR_FILE = "policy_postprocessor.json"
# observation-dict image key -> the robot_bridge camera a rollout observes for it
IMAGE_CAMERAS = {EXTERIOR_KEY: "exterior_1", EXTERIOR_2_KEY: "exterior_2", WRIST_KEY: "wrist"}
# LeRobot camera name (after ``observation.images.``) -> observation-dict image key
DEFAULT_IMAGE_KEYS = {
    **dict.fromkeys(("exterior_1", "exterior_1_left", "exterior_image_1_left"), EXTERIOR_KEY),
    **dict.fromkeys(("exterior_2", "exterior_2_left", "exterior_image_2_left"), EXTERIOR_2_KEY),
    **dict.fromkeys(("wrist", "wrist_left", "wrist_image_left"), WRIST_KEY),
}
INSTALL_HINT = "install it with scripts/setup.sh --test (lerobot==0.4.4 and torch, from requirements-torch.lock)"


def parse_image_keys(text: str | Mapping[str, str] | None) -> dict[str, str]:
    """LeRobot camera name -> observation-dict image key, from ``FEATURE=KEY,...`` (or a mapping).

    ``FEATURE`` may carry its ``observation.images.`` prefix and ``KEY`` its ``observation/``
    prefix; each key must be one of :data:`IMAGE_CAMERAS`. The built-in names
    (:data:`DEFAULT_IMAGE_KEYS`) apply to the cameras not named."""
    pairs: dict[str, str] = {}
    if isinstance(text, Mapping):
        pairs = dict(text)
    elif text:
        for item in text.split(","):
            if not item.strip():
                continue
            feature, sep, key = item.partition("=")
            if not sep or not feature.strip() or not key.strip():
                raise PolicyLoadError(
                    f"PIGEY_VLA_LEROBOT_IMAGES: {item.strip()!r} is not FEATURE=KEY "
                    "(e.g. front=exterior_image_1_left,hand=wrist_image_left)"
                )
            pairs[feature.strip()] = key.strip()
    mapping = dict(DEFAULT_IMAGE_KEYS)
    for feature, key in pairs.items():
        key = key if key.startswith("observation/") else f"observation/{key}"
        if key not in IMAGE_CAMERAS:
            raise PolicyLoadError(
                f"PIGEY_VLA_LEROBOT_IMAGES: {feature}={key} names no image of the observation; use one of "
                f"{sorted(IMAGE_CAMERAS)}"
            )
        mapping[feature.removeprefix(IMAGE_PREFIX)] = key
    return mapping


def import_lerobot_policy(policy_type: str) -> tuple[Any, Any]:
    """``(torch, the PreTrainedPolicy subclass of policy_type)``; :class:`PolicyLoadError` saying how to install.

    ``lerobot/policies/__init__.py`` imports the configuration of every policy lerobot ships, and
    GR00T's pulls in ``diffusers`` and a dataclass that our transformers 5 refuses
    (``non-default argument 'backbone_cfg' follows default argument``), so that package does not
    import here. Its module is therefore created from its own import spec (its real ``__path__``)
    without running that file; ``lerobot.policies.<type>`` and its modules import as they are.
    Where the package has been imported already, it is used as it is.
    """
    try:  # optional dependencies (requirements-torch.lock)
        import torch
    except ImportError as exc:
        raise PolicyLoadError(f"the lerobot backend needs torch ({exc}); {INSTALL_HINT}") from None
    tolerate_cpu_torch()  # PyPI's torchvision (lerobot's image backbones) beside our CPU torch
    try:
        if "lerobot.policies" not in sys.modules:
            spec = importlib.util.find_spec("lerobot.policies")
            if spec is None:
                raise ImportError("lerobot.policies is not installed")
            sys.modules["lerobot.policies"] = importlib.util.module_from_spec(spec)
        modeling = importlib.import_module(f"lerobot.policies.{policy_type}.modeling_{policy_type}")
        from lerobot.policies.pretrained import PreTrainedPolicy
    except ModuleNotFoundError as exc:
        if exc.name and exc.name.startswith(f"lerobot.policies.{policy_type}"):
            raise PolicyLoadError(
                f"unknown LeRobot policy type {policy_type!r} (config.json 'type'); "
                "lerobot 0.4.4 ships act, diffusion, pi0, pi05, smolvla, tdmpc, vqbet, ..."
            ) from None
        raise PolicyLoadError(f"the lerobot backend cannot import {exc.name!r}; {INSTALL_HINT}") from None
    except Exception as exc:  # noqa: BLE001 - a policy module that does not import with our packages
        raise PolicyLoadError(
            f"lerobot's {policy_type} policy does not import here: {type(exc).__name__}: {exc}; "
            "ACT is the policy this backend is tested with"
        ) from None
    classes = [
        value
        for value in vars(modeling).values()
        if isinstance(value, type)
        and issubclass(value, PreTrainedPolicy)
        and getattr(value, "name", None) == policy_type
    ]
    if not classes:
        raise PolicyLoadError(f"lerobot.policies.{policy_type} defines no policy class named {policy_type!r}")
    return torch, classes[0]


def _features_text(features: Mapping[str, Any]) -> str:
    return ", ".join(f"{name} {tuple(feature.shape)}" for name, feature in features.items())


class LerobotPolicy(Policy):
    """A LeRobot checkpoint folder ``path`` served behind :class:`Policy` (module docstring).

    ``device``: torch device (``cpu``, ``cuda``); ``image_keys``: ``FEATURE=KEY,...`` or a mapping
    (:func:`parse_image_keys`); ``action_space``: one of :data:`ACTION_SPACES`; ``control_hz``:
    the rate of the actions (Hz).
    """

    def __init__(
        self,
        path: str | Path,
        *,
        device: str = "cpu",
        image_keys: str | Mapping[str, str] | None = None,
        action_space: str = "joint_velocity",
        control_hz: float = 15.0,
    ) -> None:
        self.path = Path(path)
        if not self.path.is_dir():
            raise PolicyLoadError(
                f"no LeRobot checkpoint folder at {self.path}; set PIGEY_VLA_LEROBOT_PATH to a pretrained_model "
                f"folder ({CONFIG_FILE} and {WEIGHTS_FILE}, as lerobot's policy.save_pretrained writes)"
            )
        missing = [name for name in (CONFIG_FILE, WEIGHTS_FILE) if not (self.path / name).is_file()]
        if missing:
            raise PolicyLoadError(
                f"{self.path} lacks {' and '.join(missing)}: not a LeRobot checkpoint folder "
                "(give the pretrained_model folder that policy.save_pretrained writes)"
            )
        if action_space not in ACTION_SPACES:
            raise PolicyLoadError(
                f"PIGEY_VLA_LEROBOT_ACTION_SPACE={action_space!r}: use one of {sorted(ACTION_SPACES)}"
            )
        try:
            raw_config = json.loads((self.path / CONFIG_FILE).read_text())
            policy_type = str(raw_config["type"])
        except (ValueError, KeyError, TypeError) as exc:
            raise PolicyLoadError(
                f"{self.path / CONFIG_FILE} is not a LeRobot policy config (no 'type'): {exc}"
            ) from None
        self.policy_type = policy_type
        self.image_keys = parse_image_keys(image_keys)
        self.torch, policy_class = import_lerobot_policy(policy_type)
        self.device = device
        config = self._load_config()
        self.images, self.state_size = self._map_inputs(config.input_features)  # refused before the weights load
        action = config.output_features.get(ACTION_FEATURE)
        action_dim = int(action.shape[0]) if action is not None else -1
        if action_dim != ACTION_SPACES[action_space]:
            raise PolicyLoadError(
                f"{self.path} outputs {ACTION_FEATURE} {tuple(action.shape) if action else 'none'}; the "
                f"{action_space} action space has {ACTION_SPACES[action_space]} values "
                "(set PIGEY_VLA_LEROBOT_ACTION_SPACE to what the checkpoint was trained on)"
            )
        self.policy = self._load_policy(policy_class, config)
        self.preprocessor, self.postprocessor = self._load_processors(config)
        self.n_action_steps = getattr(config, "n_action_steps", None)
        first = next(iter(self.images.values()), None)
        self.image_size = (int(first[1][1]), int(first[1][2])) if first else (224, 224)
        try:
            probe = self._run(self._zero_observation())
        except (PolicyInputError, PolicyOutputError) as exc:
            raise PolicyLoadError(f"{self.path} does not run on a zero observation: {exc}") from None
        self._metadata = PolicyMetadata(
            backend="lerobot",
            action_dim=action_dim,
            chunk_size=int(probe.shape[0]),
            control_hz=float(control_hz),
            image_size=self.image_size,
            extra={"action_space": action_space, "policy_type": policy_type, "checkpoint": self.path.name},
        )

    @property
    def metadata(self) -> PolicyMetadata:
        return self._metadata

    @property
    def needs(self) -> ObservationNeeds:
        return ObservationNeeds(images={key: IMAGE_CAMERAS[key] for key, _ in self.images.values()})

    # -- loading -------------------------------------------------------------------------------

    def _load_config(self) -> Any:
        from lerobot.configs.policies import PreTrainedConfig

        try:
            with contextlib.redirect_stdout(io.StringIO()):
                config = PreTrainedConfig.from_pretrained(self.path)
        except Exception as exc:  # noqa: BLE001 - draccus raises many kinds for a config it cannot parse
            raise PolicyLoadError(
                f"{self.path / CONFIG_FILE} is not a LeRobot {self.policy_type} config: {exc}"
            ) from None
        config.device = self.device
        return config

    def _load_policy(self, policy_class: Any, config: Any) -> Any:
        try:
            with contextlib.redirect_stdout(io.StringIO()):  # lerobot prints "Loading weights from ..."
                policy = policy_class.from_pretrained(self.path, config=config, strict=True)
        except Exception as exc:  # noqa: BLE001 - safetensors and torch raise many kinds
            raise PolicyLoadError(f"{self.path} does not load as a LeRobot {self.policy_type} policy: {exc}") from None
        policy.eval()
        return policy

    def _load_processors(self, config: Any) -> tuple[Any, Any]:
        from lerobot.processor import PolicyProcessorPipeline
        from lerobot.processor.converters import (
            batch_to_transition,
            policy_action_to_transition,
            transition_to_batch,
            transition_to_policy_action,
        )

        files = (self.path / PREPROCESSOR_FILE, self.path / POSTPROCESSOR_FILE)
        if not all(file.is_file() for file in files):
            try:
                module = importlib.import_module(f"lerobot.policies.{self.policy_type}.processor_{self.policy_type}")
                make = getattr(module, f"make_{self.policy_type}_pre_post_processors")
                return make(config, dataset_stats=None)  # no statistics: inputs and actions as they are
            except (ImportError, AttributeError) as exc:
                raise PolicyLoadError(
                    f"{self.path} has no {PREPROCESSOR_FILE}/{POSTPROCESSOR_FILE} and lerobot has no default "
                    f"processors for {self.policy_type!r} ({exc})"
                ) from None
        converters = (
            (batch_to_transition, transition_to_batch),
            (policy_action_to_transition, transition_to_policy_action),
        )
        pipelines = []
        for file, (to_transition, to_output) in zip(files, converters, strict=True):
            try:
                steps = {step.get("registry_name") for step in json.loads(file.read_text()).get("steps", [])}
                # inputs go to our device (lerobot-train saves its own, often cuda); actions come back to the CPU
                moves = file.name == PREPROCESSOR_FILE and "device_processor" in steps
                overrides = {"device_processor": {"device": self.device}} if moves else {}
                pipelines.append(
                    PolicyProcessorPipeline.from_pretrained(
                        self.path,
                        config_filename=file.name,
                        overrides=overrides,
                        to_transition=to_transition,
                        to_output=to_output,
                    )
                )
            except Exception as exc:  # noqa: BLE001 - json, safetensors and the step registry raise many kinds
                raise PolicyLoadError(f"{file} does not load as a LeRobot processor pipeline: {exc}") from None
        return pipelines[0], pipelines[1]

    def _map_inputs(self, features: Mapping[str, Any]) -> tuple[dict[str, tuple[str, tuple[int, ...]]], int]:
        """feature -> (observation key, shape) of the images, and the state size (0: no state)."""
        images: dict[str, tuple[str, tuple[int, ...]]] = {}
        state_size, unmapped = 0, []
        for name, feature in features.items():
            shape = tuple(int(v) for v in feature.shape)
            if name.startswith(IMAGE_PREFIX) and len(shape) == 3 and name.removeprefix(IMAGE_PREFIX) in self.image_keys:
                images[name] = (self.image_keys[name.removeprefix(IMAGE_PREFIX)], shape)
            elif name == STATE_FEATURE and shape in ((7,), (8,)):
                state_size = shape[0]
            else:
                unmapped.append(f"{name} {shape}")
        if unmapped:
            raise PolicyLoadError(
                f"{self.path} wants inputs our observation cannot give: {', '.join(unmapped)}. The checkpoint "
                f"wants {_features_text(features)}; the observation has {EXTERIOR_KEY}, {EXTERIOR_2_KEY}, {WRIST_KEY} "
                f"(images), {JOINT_KEY} (7) + {GRIPPER_KEY} (1) as {STATE_FEATURE} (7 or 8) and {PROMPT_KEY}. Map "
                "cameras with PIGEY_VLA_LEROBOT_IMAGES=FEATURE=KEY,... (e.g. front=exterior_image_1_left)"
            )
        return images, state_size

    # -- inference -----------------------------------------------------------------------------

    def _zero_observation(self) -> dict[str, Any]:
        obs: dict[str, Any] = {JOINT_KEY: np.zeros(7), GRIPPER_KEY: np.zeros(1), PROMPT_KEY: ""}
        for key, (_, height, width) in self.images.values():
            obs[key] = np.zeros((height, width, 3), np.uint8)
        return obs

    def lerobot_input(self, obs: dict[str, Any]) -> dict[str, Any]:
        """The checkpoint's input (before its pre-processor) for an observation dict: images (3, H, W)
        float32 in [0, 1], ``observation.state`` float32, ``task``; :class:`PolicyInputError` naming
        what is missing."""
        torch = self.torch
        batch: dict[str, Any] = {}
        for name, (key, (_, height, width)) in self.images.items():
            if key not in obs:
                present = sorted(k for k in obs if k.startswith("observation/"))
                raise PolicyInputError(f"{self.path} wants {name} from {key}; the observation has {present}")
            image = np.asarray(obs[key])
            if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
                raise PolicyInputError(f"{key} must be (H, W, 3) uint8; got {image.shape} {image.dtype}")
            image = resize_with_pad(image, height, width)
            batch[name] = torch.from_numpy(np.ascontiguousarray(image.transpose(2, 0, 1))).to(torch.float32) / 255.0
        if self.state_size:
            try:
                joints = np.asarray(obs[JOINT_KEY], dtype=np.float32).reshape(-1)
                gripper = np.asarray(obs.get(GRIPPER_KEY, np.zeros(1)), dtype=np.float32).reshape(-1)
            except KeyError:
                raise PolicyInputError(
                    f"{self.path} wants {STATE_FEATURE} from {JOINT_KEY}, which is missing"
                ) from None
            except (TypeError, ValueError) as exc:
                raise PolicyInputError(f"{JOINT_KEY} and {GRIPPER_KEY} must be numbers: {exc}") from None
            state = joints if self.state_size == 7 else np.concatenate([joints, gripper[:1]])
            if state.shape != (self.state_size,):
                raise PolicyInputError(
                    f"{self.path} wants {STATE_FEATURE} ({self.state_size},); {JOINT_KEY} has {joints.shape[0]} values"
                )
            batch[STATE_FEATURE] = torch.from_numpy(state)
        batch["task"] = str(obs.get(PROMPT_KEY, ""))
        return batch

    def _run(self, obs: dict[str, Any]) -> np.ndarray:
        torch = self.torch
        batch = self.lerobot_input(obs)
        with torch.inference_mode():
            try:
                chunk = self.policy.predict_action_chunk(self.preprocessor(batch))
                if chunk.ndim == 2:
                    chunk = chunk.unsqueeze(0)
                if self.n_action_steps:
                    chunk = chunk[:, : self.n_action_steps]
                steps = [self.postprocessor(chunk[:, i]) for i in range(chunk.shape[1])]
            except Exception as exc:  # noqa: BLE001 - the checkpoint failed
                raise PolicyOutputError(f"{self.path} failed: {type(exc).__name__}: {exc}") from None
        actions = torch.stack(steps, dim=1)[0].detach().to("cpu", torch.float32).numpy()
        if actions.ndim != 2:
            raise PolicyOutputError(f"{self.path} returned shape {actions.shape}; expected (chunk, action_dim)")
        return actions

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        return {"actions": self._run(obs)}

    def reset(self) -> None:
        self.policy.reset()
        self.preprocessor.reset()
        self.postprocessor.reset()
