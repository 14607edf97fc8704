"""``openpi`` backend: forwards every query to a real openpi policy server (pi0.5-DROID, pi0.5-LIBERO, ...).

Uses the PyPI ``openpi-client`` package (``WebsocketClientPolicy``), imported when this backend
is built. The connection is opened on first use and re-opened once after it drops. Pigey
extras (``pigey/...`` keys) are stripped before sending: openpi servers do not read them.

``observation_format`` adapts our DROID-style observation to what the server's policy expects:

* ``droid`` (default): sent as is; actions (chunk, 8) are DROID joint velocities + gripper.
* ``libero`` (pi0.5-LIBERO; the robot_bridge ``libero`` backend's cameras ``agentview`` and
  ``wrist``): keys ``observation/image`` (agentview RGB), ``observation/wrist_image``,
  ``observation/state`` and ``prompt``. Images are turned to the training convention: openpi's
  LIBERO client rotates robosuite's bottom-row-first renders by 180 degrees, which is our
  top-row-first image mirrored left-right (``img[:, ::-1]``), then resized with padding to 224.
  The state (8) is the TCP position (3, m) and axis-angle (3, rad, angle in [0, pi]) from the
  ``pigey/tcp_pose`` extra, and the two finger joints ``(+a/2, -a/2)`` from the aperture ``a``
  (``pigey/gripper_aperture_m``). The TCP pose is taken into the simulator's world frame with
  ``pigey/base_in_world`` when the bridge reports it (the libero backend does): openpi's client
  sends robosuite's world-frame ``robot0_eef_pos``, and LIBERO mounts the base off the world
  origin. The (chunk, 7) actions are LIBERO's own (action space ``libero``,
  :class:`~services.vla_server.policy.Policy`): passed through, the rollout maps them.
"""

from __future__ import annotations

import dataclasses
import logging
import threading
from collections.abc import Callable
from typing import Any
from urllib.parse import urlparse

import numpy as np
from pigey_protocol.messages.vla_server import PolicyMetadata

from ..errors import PolicyLoadError, PolicyUnavailable, VlaError
from ..policy import (
    BASE_IN_WORLD_KEY,
    EXTERIOR_KEY,
    EXTRA_PREFIX,
    PROMPT_KEY,
    WRIST_KEY,
    ObservationNeeds,
    Policy,
    resize_with_pad,
    rotation_vector,
    tcp_and_aperture,
)

log = logging.getLogger("pigey.vla_server.openpi")

DROID_CAMERAS = {EXTERIOR_KEY: "exterior_1", WRIST_KEY: "wrist"}  # observation-dict image key -> robot_bridge camera


@dataclasses.dataclass(frozen=True)
class ObservationFormat:
    """How one kind of openpi policy reads observations and what its actions mean."""

    name: str
    to_server: Callable[[dict[str, Any]], dict[str, Any]]
    from_server: Callable[[np.ndarray], np.ndarray]
    action_space: str
    chunk_size: int
    action_dim: int  # of the actions infer returns
    control_hz: float  # unless the server's metadata says
    cameras: dict[str, str] = dataclasses.field(default_factory=lambda: dict(DROID_CAMERAS))


def _droid_in(obs: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in obs.items() if not k.startswith(EXTRA_PREFIX)}


def _droid_out(actions: np.ndarray) -> np.ndarray:
    return actions[:, :8]


def _libero_in(obs: dict[str, Any]) -> dict[str, Any]:
    pose, aperture = tcp_and_aperture(obs, "the LIBERO format")
    if BASE_IN_WORLD_KEY in obs:
        pose = np.asarray(obs[BASE_IN_WORLD_KEY], dtype=np.float64).reshape(4, 4) @ pose
    fingers = [aperture / 2, -aperture / 2]
    state = np.concatenate([pose[:3, 3], rotation_vector(pose[:3, :3]), fingers]).astype(np.float32)
    return {
        "observation/image": resize_with_pad(np.asarray(obs[EXTERIOR_KEY])[:, ::-1], 224, 224),
        "observation/wrist_image": resize_with_pad(np.asarray(obs[WRIST_KEY])[:, ::-1], 224, 224),
        "observation/state": state,
        PROMPT_KEY: obs[PROMPT_KEY],
    }


def _libero_out(actions: np.ndarray) -> np.ndarray:
    return actions[:, :7]


FORMATS: dict[str, ObservationFormat] = {
    "droid": ObservationFormat("droid", _droid_in, _droid_out, "joint_velocity", 15, 8, 15.0),
    "libero": ObservationFormat(
        "libero", _libero_in, _libero_out, "libero", 10, 7, 20.0, {EXTERIOR_KEY: "agentview", WRIST_KEY: "wrist"}
    ),
}


def parse_address(url: str) -> tuple[str, int]:
    """(host, port) of ``ws://host:port``, ``host:port`` or ``host`` (port 8000, openpi's default)."""
    parsed = urlparse(url if "://" in url else f"ws://{url}")
    if parsed.scheme not in ("ws", "wss") or not parsed.hostname:
        raise PolicyLoadError(f"openpi server address {url!r} is not ws://HOST:PORT; set PIGEY_OPENPI_URL")
    return parsed.hostname, parsed.port or 8000


class OpenpiPolicy(Policy):
    """A remote openpi policy (module docstring). ``url``: ``ws://host:port``; ``api_key``: optional."""

    def __init__(self, url: str, *, api_key: str | None = None, observation_format: str = "droid") -> None:
        try:  # start-up cost and an optional client: loaded only when this backend is chosen
            from openpi_client import websocket_client_policy
        except ImportError as exc:
            raise PolicyLoadError(
                f"the openpi backend needs the openpi-client package ({exc}); pip install openpi-client==0.1.2"
            ) from None
        if observation_format not in FORMATS:
            raise PolicyLoadError(
                f"unknown openpi observation format {observation_format!r}; use one of {', '.join(FORMATS)}"
            )
        self._client_class = websocket_client_policy.WebsocketClientPolicy
        self.url = url
        self.host, self.port = parse_address(url)
        self.api_key = api_key or None
        self.format = FORMATS[observation_format]
        self._client: Any = None
        self._server_metadata: dict[str, Any] = {}
        self._lock = threading.Lock()

    # -- connection ----------------------------------------------------------------------------

    def _connect(self) -> Any:
        if self._client is None:
            try:
                self._client = self._client_class(f"ws://{self.host}", self.port, api_key=self.api_key)
            except Exception as exc:  # noqa: BLE001 - refused, DNS, handshake: all mean "not reachable"
                raise PolicyUnavailable(
                    f"cannot reach the openpi server at ws://{self.host}:{self.port} ({type(exc).__name__}: {exc}); "
                    "start it (openpi scripts/serve_policy.py) or fix PIGEY_OPENPI_URL"
                ) from None
            metadata = self._client.get_server_metadata()
            self._server_metadata = metadata if isinstance(metadata, dict) else {}
        return self._client

    def _drop(self) -> None:
        client, self._client = self._client, None
        ws = getattr(client, "_ws", None)
        if ws is not None:
            try:
                ws.close()
            except Exception:  # noqa: BLE001 - closing a dead connection
                pass

    # -- Policy --------------------------------------------------------------------------------

    @property
    def metadata(self) -> PolicyMetadata:
        with self._lock:
            try:
                self._connect()
            except PolicyUnavailable:
                pass  # metadata must answer even while the server is down: report the defaults
            server = self._server_metadata
        extra = {"action_space": self.format.action_space, "url": f"ws://{self.host}:{self.port}"}
        extra["observation_format"] = self.format.name
        extra.update({f"server/{k}": str(v) for k, v in server.items() if isinstance(v, (str, int, float, bool))})
        return PolicyMetadata(
            backend="openpi",
            action_dim=self.format.action_dim,
            chunk_size=int(server.get("chunk_size", server.get("action_horizon", self.format.chunk_size))),
            control_hz=float(server.get("control_hz", self.format.control_hz)),
            image_size=(224, 224),
            extra=extra,
        )

    @property
    def needs(self) -> ObservationNeeds:
        return ObservationNeeds(images=dict(self.format.cameras))

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        request = self.format.to_server(obs)
        with self._lock:
            for attempt in (1, 2):
                client = self._connect()
                try:
                    result = client.infer(request)
                    break
                except RuntimeError as exc:  # a text frame: the server's traceback; its policy failed
                    self._drop()
                    raise VlaError(f"the openpi server at ws://{self.host}:{self.port} failed: {exc}") from None
                except Exception as exc:  # noqa: BLE001 - connection dropped: reconnect once
                    self._drop()
                    if attempt == 2:
                        raise PolicyUnavailable(
                            f"the openpi server at ws://{self.host}:{self.port} dropped the connection "
                            f"({type(exc).__name__}: {exc}); is it still running?"
                        ) from None
        out = dict(result)
        out["actions"] = self.format.from_server(np.asarray(result["actions"], dtype=np.float64))
        return out

    def reset(self) -> None:
        pass  # openpi policies are stateless between queries; the client's reset does nothing

    def close(self) -> None:
        with self._lock:
            self._drop()
