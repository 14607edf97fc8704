"""The ``Policy`` interface, the observation dict it reads, and conversions into that dict.

A policy maps one observation dict (openpi's DROID keys, below) to a dict whose ``"actions"`` is
an action chunk ``(chunk, action_dim)``; it is what an openpi policy server serves, so the same
object is served over the openpi websocket protocol and over zenoh ``infer``, and drives the
server-side rollout.

Observation dict (openpi DROID keys):

* ``observation/exterior_image_1_left``: (H, W, 3) uint8, H x W = the policy's ``image_size``
* ``observation/wrist_image_left``: (H, W, 3) uint8
* ``observation/joint_position``: (7,) float, radians
* ``observation/gripper_position``: (1,) float, 0 open ... 1 closed
* ``prompt``: str, the instruction

Pigey extras (optional keys; the simulator's channels and camera parameters, for policies that
localise objects in 3-D, such as the scripted sim policy). ``<cam>`` is a robot_bridge camera
name (``exterior_1``, ``exterior_2``, ``wrist``); all at the camera's native resolution:

* ``pigey/<cam>/depth``: (h, w) float32 metres along the optical axis, 0 = unknown
* ``pigey/<cam>/segmentation``: (h, w) int32 instance ids, -1 = no object (simulator only)
* ``pigey/<cam>/intrinsics``: (4,) float64 ``fx, fy, cx, cy`` in pixels (pixel centres at u + 0.5)
* ``pigey/<cam>/camera_to_base``: (4, 4) float64, the OpenCV optical frame in the robot base frame
* ``pigey/segments``: dict ``str(segment_id) -> label`` naming the segmentation ids

Robot extras (every rollout observation; from the bridge's ``RobotState``, robot base frame):

* ``pigey/tcp_pose``: (4, 4) float64, the tool centre point's pose (m)
* ``pigey/gripper_aperture_m``: (1,) float64, the distance between the fingers (m)
* ``pigey/base_in_world``: (4, 4) float64, the robot base in a simulated benchmark's world frame
  (only where the bridge reports one: LIBERO)

Reply extras: ``pigey/done`` (bool) says the policy considers the instruction finished (the
rollout then stops early); ``pigey/phase`` (str, scripted policy) names what it is doing
(``approach``, ``descend``, ``close``, ``lift``, ``carry``, ``lower``, ``release``, ``retreat``,
``push``, ``open``, ``idle``, ``done``). Real openpi servers send neither.
"""

from __future__ import annotations

import abc
import dataclasses
import threading
from typing import Any

import numpy as np
from pigey_protocol.messages.common import CameraFrame, Observation
from pigey_protocol.messages.vla_server import InferRequest, PolicyMetadata

from .errors import PolicyInputError, PolicyOutputError

EXTERIOR_KEY = "observation/exterior_image_1_left"
WRIST_KEY = "observation/wrist_image_left"
JOINT_KEY = "observation/joint_position"
GRIPPER_KEY = "observation/gripper_position"
PROMPT_KEY = "prompt"
SEGMENTS_KEY = "pigey/segments"
TCP_POSE_KEY = "pigey/tcp_pose"
APERTURE_KEY = "pigey/gripper_aperture_m"
BASE_IN_WORLD_KEY = "pigey/base_in_world"
DONE_KEY = "pigey/done"
EXTRA_PREFIX = "pigey/"
ACTION_SPACES = {"joint_velocity": 8, "cartesian_velocity": 8, "libero": 7}  # action space -> action_dim

# DROID gripper_position is the closure of a Robotiq 2F-85: 0 at 85 mm between the pads, 1 shut.
GRIPPER_OPEN_APERTURE_M = 0.085


def extra_key(camera: str, channel: str) -> str:
    """The extras key of ``channel`` (depth, segmentation, intrinsics, camera_to_base) of ``camera``."""
    return f"{EXTRA_PREFIX}{camera}/{channel}"


@dataclasses.dataclass(frozen=True)
class ObservationNeeds:
    """What a policy reads, so a rollout observes no more than that.

    ``images`` maps observation-dict image keys to robot_bridge cameras. ``depth`` and
    ``segmentation`` ask for those channels (with camera parameters) of ``extra_cameras``.
    """

    images: dict[str, str] = dataclasses.field(default_factory=lambda: {EXTERIOR_KEY: "exterior_1", WRIST_KEY: "wrist"})
    depth: bool = False
    segmentation: bool = False
    extra_cameras: tuple[str, ...] = ()

    def cameras(self) -> list[str]:
        """Every robot_bridge camera to observe, in a stable order."""
        return list(dict.fromkeys([*self.images.values(), *self.extra_cameras]))


class Policy(abc.ABC):
    """A language-conditioned visuomotor policy (the contract every backend meets).

    ``infer(obs)`` takes one observation dict (module docstring) and returns a dict with
    ``"actions"``: a float array ``(metadata.chunk_size, metadata.action_dim)``, one row per control
    period (``metadata.control_hz``), in the action space ``metadata.extra["action_space"]``
    declares (:data:`ACTION_SPACES`; default ``joint_velocity``):

    * ``joint_velocity`` (DROID, 8 columns): 7 joint velocities in [-1, 1] (scaled by the robot's
      joint velocity limits) and a gripper position (0 open ... 1 closed);
    * ``cartesian_velocity`` (8 columns): TCP linear and angular velocity in [-1, 1] (scaled by the
      bridge's ``cartesian_step_m_s``), a zero pad, the gripper position 0 ... 1;
    * ``libero`` (7 columns): LIBERO's own delta end-effector action, ``a[:3]`` position and
      ``a[3:6]`` axis-angle deltas in [-1, 1] (robosuite OSC_POSE: 1.0 = 5 cm / 0.5 rad per 20 Hz
      step), ``a[6]`` the gripper -1 open ... +1 closed; the rollout sends it as
      ``cartesian_velocity`` ``[*a[:6], 0, (a[6] + 1) / 2]``.

    It may
    add other keys (``pigey/done``). It never raises for an instruction it does not understand;
    it raises :class:`~services.vla_server.errors.PolicyInputError` for a malformed observation.

    ``reset()`` forgets any episode state (call it between episodes). ``metadata`` describes
    the policy; ``needs`` says which observation channels it reads.
    """

    @property
    @abc.abstractmethod
    def metadata(self) -> PolicyMetadata: ...

    @property
    def needs(self) -> ObservationNeeds:
        return ObservationNeeds()

    @abc.abstractmethod
    def infer(self, obs: dict[str, Any]) -> dict[str, Any]: ...

    def reset(self) -> None:  # noqa: B027 - stateless policies need not override
        """Forget episode state."""

    def close(self) -> None:  # noqa: B027 - optional
        """Release resources (connections, files); idempotent."""


class LockedPolicy(Policy):
    """Wraps a policy so calls from several threads (zenoh worker, websocket connections) take turns."""

    def __init__(self, policy: Policy) -> None:
        self.inner = policy
        self._lock = threading.Lock()

    @property
    def metadata(self) -> PolicyMetadata:
        return self.inner.metadata

    @property
    def needs(self) -> ObservationNeeds:
        return self.inner.needs

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        with self._lock:
            return self.inner.infer(obs)

    def reset(self) -> None:
        with self._lock:
            self.inner.reset()

    def close(self) -> None:
        self.inner.close()


# --- checks -------------------------------------------------------------------------------------


def check_actions(result: Any, metadata: PolicyMetadata) -> np.ndarray:
    """The ``actions`` of a policy result as a float (chunk, action_dim) array, or PolicyOutputError."""
    if not isinstance(result, dict) or "actions" not in result:
        raise PolicyOutputError(f"a policy must return a dict with 'actions'; got {type(result).__name__}")
    actions = np.asarray(result["actions"])
    if actions.ndim == 1:
        actions = actions[None, :]
    if actions.ndim != 2 or actions.shape[0] < 1 or actions.shape[1] != metadata.action_dim:
        raise PolicyOutputError(
            f"actions have shape {actions.shape}; "
            f"expected (chunk, {metadata.action_dim}) for the {metadata.backend} policy"
        )
    if actions.dtype.kind not in "fiu" or not np.all(np.isfinite(actions)):
        raise PolicyOutputError("actions must be finite numbers")
    return actions.astype(np.float64, copy=False)


# --- images ------------------------------------------------------------------------------------


def resize_with_pad(image: np.ndarray, height: int, width: int) -> np.ndarray:
    """Resize an (H, W, 3) uint8 image to (height, width) keeping its aspect ratio, padding with black.

    The same geometry as openpi's ``image_tools.resize_with_pad`` (centred, zero padding); the
    resampling is bilinear, in numpy.
    """
    image = np.asarray(image)
    h, w = image.shape[:2]
    if (h, w) == (height, width):
        return np.ascontiguousarray(image, dtype=np.uint8)
    scale = min(height / h, width / w)
    new_h, new_w = max(1, int(round(h * scale))), max(1, int(round(w * scale)))
    ys = np.clip((np.arange(new_h) + 0.5) / scale - 0.5, 0, h - 1)
    xs = np.clip((np.arange(new_w) + 0.5) / scale - 0.5, 0, w - 1)
    y0, x0 = np.floor(ys).astype(int), np.floor(xs).astype(int)
    y1, x1 = np.minimum(y0 + 1, h - 1), np.minimum(x0 + 1, w - 1)
    fy, fx = (ys - y0)[:, None, None], (xs - x0)[None, :, None]
    img = image.astype(np.float32)
    top = img[y0][:, x0] * (1 - fx) + img[y0][:, x1] * fx
    bottom = img[y1][:, x0] * (1 - fx) + img[y1][:, x1] * fx
    resized = np.clip(top * (1 - fy) + bottom * fy + 0.5, 0, 255).astype(np.uint8)
    out = np.zeros((height, width, image.shape[2]), dtype=np.uint8)
    top_pad, left_pad = (height - new_h) // 2, (width - new_w) // 2
    out[top_pad : top_pad + new_h, left_pad : left_pad + new_w] = resized
    return out


# --- observation dicts ---------------------------------------------------------------------------


def gripper_position(aperture_m: float) -> float:
    """DROID gripper position (0 open ... 1 closed) from the distance between the finger pads."""
    return float(np.clip(1.0 - aperture_m / GRIPPER_OPEN_APERTURE_M, 0.0, 1.0))


def pose_matrix(position: tuple[float, float, float], quaternion_wxyz: tuple[float, float, float, float]) -> np.ndarray:
    """(4, 4) homogeneous transform of a position (m) and a unit quaternion (w, x, y, z)."""
    w, x, y, z = quaternion_wxyz
    n = np.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    out = np.eye(4)
    out[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    out[:3, 3] = position
    return out


def frame_extras(camera: str, frame: CameraFrame) -> dict[str, Any]:
    """The pigey extras of one camera frame (depth, segmentation, camera parameters)."""
    k = frame.intrinsics
    extras: dict[str, Any] = {
        extra_key(camera, "intrinsics"): np.array([k.fx, k.fy, k.cx, k.cy], dtype=np.float64),
        extra_key(camera, "camera_to_base"): pose_matrix(
            frame.camera_to_base.position, frame.camera_to_base.quaternion_wxyz
        ),
    }
    if frame.depth is not None:
        extras[extra_key(camera, "depth")] = np.asarray(frame.depth, dtype=np.float32)
    if frame.segmentation is not None:
        extras[extra_key(camera, "segmentation")] = np.asarray(frame.segmentation, dtype=np.int32)
    return extras


def robot_extras(observation: Observation) -> dict[str, Any]:
    """The robot extras of an observation: the TCP pose (4, 4) and the finger aperture (1,), base frame, m;
    in a simulated benchmark also the base's pose (4, 4) in its world frame."""
    robot = observation.robot
    extras = {
        TCP_POSE_KEY: pose_matrix(robot.ee_pose.position, robot.ee_pose.quaternion_wxyz),
        APERTURE_KEY: np.array([robot.gripper_aperture_m], dtype=np.float64),
    }
    if robot.base_in_world is not None:
        extras[BASE_IN_WORLD_KEY] = pose_matrix(robot.base_in_world.position, robot.base_in_world.quaternion_wxyz)
    return extras


def tcp_and_aperture(obs: dict[str, Any], reader: str) -> tuple[np.ndarray, float]:
    """The TCP pose (4, 4; base frame, m) and finger aperture (m) of a policy input's robot extras, as a
    rollout sends them; :class:`PolicyInputError` naming what is missing, malformed or not finite."""
    try:
        tcp = np.asarray(obs[TCP_POSE_KEY], dtype=np.float64).reshape(4, 4)
        aperture = float(np.asarray(obs[APERTURE_KEY], dtype=np.float64).reshape(-1)[0])
    except KeyError as exc:
        raise PolicyInputError(
            f"{reader} needs {exc.args[0]!r} (a rollout sends it; an infer request must carry its observation)"
        ) from None
    except (ValueError, TypeError, IndexError) as exc:
        raise PolicyInputError(f"{TCP_POSE_KEY} must be (4, 4) and {APERTURE_KEY} (1,): {exc}") from None
    if not np.all(np.isfinite(tcp)) or not np.isfinite(aperture):
        raise PolicyInputError("the TCP pose or the gripper aperture contains NaN or infinite values")
    return tcp, aperture


def observation_extras(observation: Observation, cameras: list[str] | None = None) -> dict[str, Any]:
    """The pigey extras of an observation: the robot's, every camera's channels (or ``cameras``'), segment labels."""
    extras: dict[str, Any] = robot_extras(observation)
    for name, frame in observation.cameras.items():
        if cameras is None or name in cameras:
            extras.update(frame_extras(name, frame))
    if observation.segments:
        extras[SEGMENTS_KEY] = {str(s.segment_id): s.label for s in observation.segments}
    return extras


def observation_to_input(
    observation: Observation, prompt: str, needs: ObservationNeeds, image_size: tuple[int, int]
) -> dict[str, Any]:
    """The observation dict a policy gets in a rollout: images resized (with pad) to ``image_size``."""
    height, width = image_size
    obs: dict[str, Any] = {}
    for key, camera in needs.images.items():
        frame = observation.cameras.get(camera)
        if frame is None:
            raise PolicyInputError(
                f"the observation has no camera {camera!r} for {key}; cameras: {list(observation.cameras)}"
            )
        obs[key] = resize_with_pad(frame.rgb, height, width)
    obs[JOINT_KEY] = np.asarray(observation.robot.joint_positions, dtype=np.float64)
    obs[GRIPPER_KEY] = np.array([gripper_position(observation.robot.gripper_aperture_m)], dtype=np.float64)
    obs[PROMPT_KEY] = prompt
    obs.update(robot_extras(observation))
    if needs.depth or needs.segmentation:
        obs.update(observation_extras(observation, list(needs.extra_cameras) or None))
    return obs


def infer_request_to_input(request: InferRequest, image_size: tuple[int, int] | None = None) -> dict[str, Any]:
    """The observation dict of a zenoh ``infer`` request.

    Image keys get the ``observation/`` prefix; with ``image_size`` (height, width) images of
    another size are resized with padding, as the rollout does.
    """
    obs: dict[str, Any] = {}
    for key, image in request.images.items():
        if image_size is not None and image.shape[:2] != tuple(image_size):
            image = resize_with_pad(image, *image_size)
        obs[key if key.startswith("observation/") else f"observation/{key}"] = image
    obs[JOINT_KEY] = request.joint_position
    obs[GRIPPER_KEY] = request.gripper_position
    obs[PROMPT_KEY] = request.prompt
    if request.observation is not None:
        obs.update(observation_extras(request.observation))
    return obs


def metadata_dict(metadata: PolicyMetadata) -> dict[str, Any]:
    """The metadata as the plain dict an openpi server sends on connect."""
    return {
        "backend": metadata.backend,
        "action_dim": metadata.action_dim,
        "chunk_size": metadata.chunk_size,
        "control_hz": metadata.control_hz,
        "image_size": list(metadata.image_size),
        **({"extra": dict(metadata.extra)} if metadata.extra else {}),
    }


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Axis * angle (rad) of a 3x3 rotation matrix (the axis-angle of LIBERO's state and actions)."""
    angle = float(np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0)))
    if angle < 1e-9:
        return np.zeros(3)
    axis = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]])
    norm = float(np.linalg.norm(axis))
    if norm < 1e-9:  # angle ~ pi
        column = (rotation + np.eye(3))[:, int(np.argmax(np.diag(rotation)))]
        return column / np.linalg.norm(column) * angle
    return axis / norm * angle
