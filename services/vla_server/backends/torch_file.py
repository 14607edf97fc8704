"""``torch`` backend: a frozen local PyTorch policy file, so a user's own checkpoint can serve.

``torch`` is imported only when this backend is built (it is an optional dependency:
``pip install torch``). Two file formats (a registry keyed by suffix):

* **TorchScript** (``.pt``, ``.ts``, ``.torchscript``; ``torch.jit.save``): called as
  ``module(inputs)`` with ``inputs: Dict[str, Tensor]``, one entry per numeric observation key
  (``observation/...``; images (1, H, W, 3) uint8, vectors (1, n) float32), and returning the
  actions as (1, chunk, action_dim) or (chunk, action_dim).
* **safetensors + JSON config** (``.safetensors``): an MLP whose weights are
  ``layers.{i}.weight`` (out, in) and ``layers.{i}.bias`` (out,) for i = 0 .. n-1; layer sizes come
  from the weights. Input: the config's ``inputs`` keys flattened and concatenated (uint8 images
  scaled to [0, 1]); hidden layers use ``activation``; the last layer's output is reshaped to
  (chunk_size, action_dim), with ``tanh`` on the velocity columns when ``squash`` is true.

The JSON config sits next to the file (same name, ``.json``) or is named explicitly; for
TorchScript it is optional. Keys (all optional but ``inputs`` for safetensors)::

    {"inputs": ["observation/joint_position", "observation/gripper_position"],
     "chunk_size": 15, "action_dim": 8, "control_hz": 15.0, "image_size": [224, 224],
     "action_space": "joint_velocity", "activation": "relu", "squash": false}

At load the policy is called once on a zero observation: a file that does not run, or whose
output does not fit ``chunk_size`` x ``action_dim``, is refused then, not at the first query.
The prompt is not given to the model (these files have no language input).
"""

from __future__ import annotations

import json
import struct
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from pigey_protocol.messages.vla_server import PolicyMetadata

from ..errors import PolicyInputError, PolicyLoadError, PolicyOutputError
from ..policy import EXTERIOR_KEY, GRIPPER_KEY, JOINT_KEY, WRIST_KEY, Policy

CONFIG_KEYS = {
    "inputs",
    "chunk_size",
    "action_dim",
    "control_hz",
    "image_size",
    "action_space",
    "activation",
    "squash",
    "architecture",
}
SAFETENSORS_DTYPES = {
    "F64": "float64",
    "F32": "float32",
    "F16": "float16",
    "BF16": "bfloat16",
    "I64": "int64",
    "I32": "int32",
    "I16": "int16",
    "I8": "int8",
    "U8": "uint8",
    "BOOL": "bool",
}


def _import_torch() -> Any:
    try:  # optional dependency (requirements-torch.lock): a clear error when it is missing
        import torch
    except ImportError:
        raise PolicyLoadError(
            "the torch backend needs PyTorch; install it (pip install torch, or the project's torch extra)"
        ) from None
    return torch


def read_safetensors(path: Path) -> dict[str, Any]:
    """The tensors of a safetensors file as CPU torch tensors (the format, read without the safetensors package)."""
    torch = _import_torch()
    data = path.read_bytes()
    if len(data) < 8:
        raise PolicyLoadError(f"{path} is not a safetensors file (too short)")
    (header_len,) = struct.unpack("<Q", data[:8])
    try:
        header = json.loads(data[8 : 8 + header_len])
    except ValueError as exc:
        raise PolicyLoadError(f"{path} is not a safetensors file: bad header ({exc})") from None
    body = memoryview(data)[8 + header_len :]
    tensors = {}
    for name, info in header.items():
        if name == "__metadata__":
            continue
        dtype_name = SAFETENSORS_DTYPES.get(info.get("dtype"))
        if dtype_name is None:
            raise PolicyLoadError(f"{path}: tensor {name!r} has unsupported dtype {info.get('dtype')!r}")
        begin, end = info["data_offsets"]
        dtype = getattr(torch, dtype_name)
        raw = bytearray(body[begin:end])
        tensor = torch.frombuffer(raw, dtype=dtype) if raw else torch.empty(0, dtype=dtype)
        tensors[name] = tensor.reshape(info["shape"])
    return tensors


def _load_config(path: Path, config_path: Path | None, required: bool) -> dict[str, Any]:
    config_path = config_path or path.with_suffix(".json")
    if not config_path.exists():
        if required:
            raise PolicyLoadError(
                f"{path.name} needs a JSON config at {config_path} (inputs, chunk_size, action_dim); "
                "see services/vla_server/backends/torch_file.py"
            )
        return {}
    try:
        config = json.loads(config_path.read_text())
    except ValueError as exc:
        raise PolicyLoadError(f"{config_path} is not valid JSON: {exc}") from None
    if not isinstance(config, dict):
        raise PolicyLoadError(f"{config_path} must hold a JSON object")
    unknown = set(config) - CONFIG_KEYS
    if unknown:
        raise PolicyLoadError(f"{config_path}: unknown keys {sorted(unknown)}; known: {sorted(CONFIG_KEYS)}")
    return config


class TorchPolicy(Policy):
    """A frozen PyTorch policy from ``path`` (module docstring); ``device``: ``cpu`` or ``cuda``."""

    def __init__(self, path: str | Path, *, config_path: str | Path | None = None, device: str = "cpu") -> None:
        self.torch = _import_torch()
        self.path = Path(path)
        if not self.path.is_file():
            raise PolicyLoadError(
                f"no policy file at {self.path}; set PIGEY_VLA_TORCH_PATH to a .pt or .safetensors file"
            )
        suffix = self.path.suffix.lower()
        loader = LOADERS.get(suffix)
        if loader is None:
            raise PolicyLoadError(
                f"{self.path.name}: unknown policy file type {suffix!r}; use one of {sorted(LOADERS)}"
            )
        self.device = device
        self.config = _load_config(self.path, Path(config_path) if config_path else None, suffix == ".safetensors")
        self.image_size = tuple(int(v) for v in self.config.get("image_size", (224, 224)))
        self.inputs: list[str] | None = self.config.get("inputs")
        self._model = loader(self)
        try:
            probe = self._run(self._zero_observation())
        except (PolicyInputError, PolicyOutputError) as exc:
            raise PolicyLoadError(f"{self.path.name} does not run on a zero observation: {exc}") from None
        chunk = int(self.config.get("chunk_size", probe.shape[0]))
        action_dim = int(self.config.get("action_dim", probe.shape[1]))
        if probe.shape != (chunk, action_dim):
            raise PolicyLoadError(
                f"{self.path.name} returns actions of shape {probe.shape}; its config says ({chunk}, {action_dim})"
            )
        self._metadata = PolicyMetadata(
            backend="torch",
            action_dim=action_dim,
            chunk_size=chunk,
            control_hz=float(self.config.get("control_hz", 15.0)),
            image_size=(self.image_size[0], self.image_size[1]),
            extra={"action_space": str(self.config.get("action_space", "joint_velocity")), "file": self.path.name},
        )

    @property
    def metadata(self) -> PolicyMetadata:
        return self._metadata

    # -- loading -------------------------------------------------------------------------------

    def _load_torchscript(self) -> Callable[[dict[str, Any]], Any]:
        try:
            module = self.torch.jit.load(str(self.path), map_location=self.device)
        except Exception as exc:  # noqa: BLE001 - torch raises many kinds for a bad file
            raise PolicyLoadError(f"{self.path.name} is not a TorchScript file: {type(exc).__name__}: {exc}") from None
        module.eval()
        return lambda tensors: module(tensors)

    def _load_mlp(self) -> Callable[[dict[str, Any]], Any]:
        torch = self.torch
        if not self.inputs:
            raise PolicyLoadError(f"the config of {self.path.name} must list 'inputs' (observation keys)")
        tensors = read_safetensors(self.path)
        layers = []
        i = 0
        while f"layers.{i}.weight" in tensors:
            weight = tensors[f"layers.{i}.weight"].to(self.device, torch.float32)
            bias = tensors.get(f"layers.{i}.bias")
            layers.append((weight, None if bias is None else bias.to(self.device, torch.float32)))
            i += 1
        if not layers:
            raise PolicyLoadError(f"{self.path.name} has no tensors named layers.0.weight, layers.1.weight, ...")
        activations = {"relu": torch.relu, "tanh": torch.tanh, "gelu": torch.nn.functional.gelu}
        name = self.config.get("activation", "relu")
        if name not in activations:
            raise PolicyLoadError(f"unknown activation {name!r}; use one of {sorted(activations)}")
        act = activations[name]
        chunk, action_dim = int(self.config.get("chunk_size", 15)), int(self.config.get("action_dim", 8))
        outputs = layers[-1][0].shape[0]
        if outputs != chunk * action_dim:
            raise PolicyLoadError(
                f"{self.path.name}: the last layer gives {outputs} outputs; the config's chunk_size x action_dim "
                f"is {chunk} x {action_dim} = {chunk * action_dim}"
            )
        squash = bool(self.config.get("squash", False))
        keys = list(self.inputs)

        def forward(inputs: dict[str, Any]) -> Any:
            parts = [
                inputs[k].reshape(1, -1).to(torch.float32) / (255.0 if inputs[k].dtype == torch.uint8 else 1.0)
                for k in keys
            ]
            x = torch.cat(parts, dim=1)
            if x.shape[1] != layers[0][0].shape[1]:
                raise PolicyInputError(
                    f"the inputs {keys} give {x.shape[1]} features; layer 0 takes {layers[0][0].shape[1]}"
                )
            for j, (weight, bias) in enumerate(layers):
                x = torch.nn.functional.linear(x, weight, bias)
                if j < len(layers) - 1:
                    x = act(x)
            out = x.reshape(chunk, action_dim)
            if squash:
                out = torch.cat([torch.tanh(out[:, :-1]), torch.sigmoid(out[:, -1:])], dim=1)
            return out

        return forward

    # -- inference -----------------------------------------------------------------------------

    def _zero_observation(self) -> dict[str, Any]:
        h, w = self.image_size
        return {
            EXTERIOR_KEY: np.zeros((h, w, 3), np.uint8),
            WRIST_KEY: np.zeros((h, w, 3), np.uint8),
            JOINT_KEY: np.zeros(7),
            GRIPPER_KEY: np.zeros(1),
        }

    def _tensors(self, obs: dict[str, Any]) -> dict[str, Any]:
        torch = self.torch
        keys = self.inputs or [k for k in obs if k.startswith("observation/")]
        tensors = {}
        for key in keys:
            if key not in obs:
                raise PolicyInputError(f"the observation lacks {key!r}, which {self.path.name} reads")
            value = np.asarray(obs[key])
            if value.dtype.kind not in "fiub":
                raise PolicyInputError(f"{key} has dtype {value.dtype}; the torch policy takes numbers")
            if value.dtype != np.uint8:
                value = value.astype(np.float32)
            tensors[key] = torch.from_numpy(np.ascontiguousarray(value)).unsqueeze(0).to(self.device)
        return tensors

    def _run(self, obs: dict[str, Any]) -> np.ndarray:
        with self.torch.inference_mode():
            try:
                out = self._model(self._tensors(obs))
            except PolicyInputError:
                raise
            except Exception as exc:  # noqa: BLE001 - the user's model failed
                raise PolicyOutputError(f"{self.path.name} failed: {type(exc).__name__}: {exc}") from None
        if isinstance(out, (tuple, list)):
            out = out[0]
        actions = out.detach().to("cpu", self.torch.float32).numpy()
        if actions.ndim == 3 and actions.shape[0] == 1:
            actions = actions[0]
        if actions.ndim != 2:
            raise PolicyOutputError(f"{self.path.name} returned shape {actions.shape}; expected (chunk, action_dim)")
        return actions

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        return {"actions": self._run(obs)}


LOADERS: dict[str, Callable[[TorchPolicy], Callable[[dict[str, Any]], Any]]] = {
    ".pt": TorchPolicy._load_torchscript,
    ".ts": TorchPolicy._load_torchscript,
    ".torchscript": TorchPolicy._load_torchscript,
    ".safetensors": TorchPolicy._load_mlp,
}
