"""Server-side VLARollout: the paper's pi0.5 inference loop (Appendix "pi0.5 Inference Loop") against robot_bridge.

For t = 1 .. K (``max_steps``): when the chunk is empty or ``H`` (``open_loop_horizon``) of its
actions have run, observe (the cameras and channels the policy ``needs``), resize the images to
the policy's input size and infer a new chunk; take the next action, binarise its gripper value
at 0.5, clip velocities to [-1, 1] and send it with robot_bridge ``step_action`` in the action
space the policy declares (a LIBERO 7-D action becomes ``cartesian_velocity``,
:func:`libero_to_cartesian`); record a frame if asked. On a real robot the loop is paced to the
control rate; in simulation it runs as fast as the simulator steps (``realtime=False``).
Observations are fetched only when the policy is queried: between queries the policy does not
look, so a per-step observation would be waste — unless the request asks to ``record`` the steps
(for datasets): then every step's reply carries the observation (the ``record`` cameras, at
``1 / record.downscale`` resolution) that the next row starts from, and ``RolloutReply.recorded``
has one row per action (the first :data:`MAX_RECORDED_STEPS`, so the reply stays under the
transport's payload limit): the state and images observed before it, and the action robot_bridge
applied (in its action space).

How it ends (``RolloutReply.failure``):

* ``None``: the policy said the instruction is done (reply extra ``pigey/done``); openpi
  policies never say so, so their rollouts end by the budget;
* ``step_budget_exhausted``: ``max_steps`` actions ran, or the arm stood still (joints within
  ``IDLE_TRAVEL_RAD``, the gripper command unchanged) for ``IDLE_STEPS`` steps in a row: the policy
  has nothing to do with this subgoal, so the budget is bounded by the subgoal, not spent standing
  still;
* ``cancelled``: ``should_stop()`` became true (the ``cancel`` RPC, or SIGTERM), or robot_bridge
  refused a step because the caller's motion lease lapsed (the caller is gone: the arm holds);
* ``limit_violation``: robot_bridge refused an action (the refusal is in ``detail``).

Other robot_bridge errors (unavailable, timeout) propagate: the rollout did not run as asked.
"""

from __future__ import annotations

import collections
import logging
import time
from collections.abc import Callable

import numpy as np
from pigey_protocol import ServiceClient
from pigey_protocol.errors import Refused
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty, FailureCode, Observation, StepLog
from pigey_protocol.messages.vla_server import RolloutReply, RolloutRequest
from pigey_protocol.services import robot_bridge

from .errors import PolicyOutputError
from .policy import ACTION_SPACES, DONE_KEY, Policy, check_actions, observation_to_input, resize_with_pad

log = logging.getLogger("pigey.vla_server.rollout")

GRIPPER_THRESHOLD = 0.5
IDLE_STEPS = 30  # 2 s at 15 Hz standing still ends the rollout
MAX_RECORDED_STEPS = 450  # a recording keeps the first 450 steps (30 s at 15 Hz; ~52 MB of 2 x 160x120 images)
IDLE_TRAVEL_RAD = 0.005  # "still": no joint further than this from where the window began


def prepare_action(action: np.ndarray) -> np.ndarray:
    """One chunk row ready for the robot: velocities clipped to [-1, 1], gripper binarised at 0.5."""
    out = np.clip(np.asarray(action, dtype=np.float64)[:8], -1.0, 1.0)
    out[7] = 1.0 if action[7] >= GRIPPER_THRESHOLD else 0.0
    return out


def libero_to_cartesian(action: np.ndarray) -> np.ndarray:
    """A LIBERO 7-D action as our 8-column ``cartesian_velocity`` row: ``[*a[:6], 0, (a[6] + 1) / 2]``.

    ``a[:6]``: the OSC position / axis-angle deltas in [-1, 1]; ``a[6]``: gripper -1 open ... +1
    closed (LIBERO's), becoming our 0 open ... 1 closed. Not clipped or binarised (``prepare_action``).
    """
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    if a.shape[0] < 7:
        raise PolicyOutputError(f"a LIBERO action has 7 values (6 deltas, gripper); got {a.shape[0]}")
    out = np.zeros(8)
    out[:6] = a[:6]
    out[7] = (float(np.clip(a[6], -1.0, 1.0)) + 1.0) / 2.0
    return out


def bridge_action(action: np.ndarray, action_space: str) -> tuple[np.ndarray, str]:
    """(robot_bridge action (8,), robot_bridge action space) of one chunk row in a policy's action space."""
    if action_space == "libero":
        return prepare_action(libero_to_cartesian(action)), "cartesian_velocity"
    if action_space in ("joint_velocity", "cartesian_velocity"):
        return prepare_action(action), action_space
    raise PolicyOutputError(
        f"the policy declares action space {action_space!r}; the rollout drives {', '.join(ACTION_SPACES)}"
    )


def run_rollout(
    policy: Policy,
    robot: ServiceClient,
    request: RolloutRequest,
    *,
    should_stop: Callable[[], bool] = lambda: False,
    realtime: bool = False,
) -> RolloutReply:
    """Run ``request.subgoal`` for up to ``request.max_steps`` control steps (module docstring)."""
    metadata = policy.metadata
    needs = policy.needs
    action_space = metadata.extra.get("action_space", "joint_velocity")
    if action_space not in ACTION_SPACES:
        raise PolicyOutputError(
            f"the {metadata.backend} policy declares action space {action_space!r}; "
            f"the rollout drives {', '.join(ACTION_SPACES)}"
        )
    period_s = 1.0 / metadata.control_hz
    record_cameras = list(dict.fromkeys(needs.images.values()))
    frames: dict[str, list[np.ndarray]] = {name: [] for name in record_cameras} if request.record_frames else {}
    rows = _StepRows(request.record.cameras or record_cameras, request.record.downscale) if request.record else None
    observe_request = rb.ObserveRequest(cameras=needs.cameras(), depth=needs.depth, segmentation=needs.segmentation)

    chunk: np.ndarray | None = None
    index = 0
    steps = 0
    failure: FailureCode | None = FailureCode.STEP_BUDGET_EXHAUSTED
    detail = ""
    window: collections.deque = collections.deque(maxlen=IDLE_STEPS)  # (joints, gripper command) per step
    started = time.monotonic()
    while steps < request.max_steps:
        if should_stop():
            failure, detail = FailureCode.CANCELLED, f"cancelled after {steps} steps"
            break
        if chunk is None or index >= request.open_loop_horizon or index >= len(chunk):
            observation = robot.call(robot_bridge.OBSERVE, observe_request)
            if rows is not None and rows.before is None:
                rows.start(robot, observation)
            result = policy.infer(observation_to_input(observation, request.subgoal, needs, metadata.image_size))
            chunk, index = check_actions(result, metadata), 0
            if bool(result.get(DONE_KEY, False)):
                failure, detail = None, f"the policy reported the subgoal done after {steps} steps"
                break
        action, bridge_space = bridge_action(chunk[index], action_space)
        record = request.record_frames and steps % request.frame_stride == 0
        cameras = list(dict.fromkeys((record_cameras if record else []) + (rows.cameras if rows else [])))
        try:
            reply = robot.call(
                robot_bridge.STEP_ACTION,
                rb.StepActionRequest(
                    action=action,
                    action_space=bridge_space,
                    observe=bool(cameras),
                    cameras=cameras or None,
                    depth=False,  # frames and recorded rows are RGB
                    lease_id=request.lease_id,
                ),
            )
        except Refused as err:
            code = FailureCode.CANCELLED if "lease" in err.message else FailureCode.LIMIT_VIOLATION
            failure, detail = code, f"robot_bridge refused step {steps + 1}: {err.message}"
            break
        if record and reply.observation is not None:
            _record(frames, reply.observation)
        if rows is not None:
            rows.step(reply, bridge_space)
        index += 1
        steps += 1
        window.append((np.asarray(reply.state.joint_positions, dtype=np.float64), float(action[7])))
        if _standing_still(window):
            detail = f"the arm stood still for {IDLE_STEPS} steps: the policy has nothing to do; ended after {steps}"
            break
        if realtime:
            delay = started + steps * period_s - time.monotonic()
            if delay > 0:
                time.sleep(delay)
    else:
        detail = f"ran all {steps} steps of the budget without the policy reporting done"
    final = robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(depth=True))
    log.info("rollout %r: %d steps, %s", request.subgoal, steps, failure or "done")
    return RolloutReply(
        steps=steps,
        failure=failure,
        detail=detail,
        elapsed_s=time.monotonic() - started,
        observation=final,
        frames={name: np.stack(images) for name, images in frames.items() if images},
        recorded=rows.log() if rows is not None else None,
    )


def _standing_still(window: collections.deque) -> bool:
    if len(window) < (window.maxlen or 0):
        return False
    q0, gripper0 = window[0]
    return all(g == gripper0 and float(np.max(np.abs(q - q0))) < IDLE_TRAVEL_RAD for q, g in window)


class _StepRows:
    """A rollout's recorded steps: each row is the observation before an action and that action."""

    def __init__(self, cameras: list[str], downscale: int) -> None:
        self.cameras = cameras
        self.downscale = downscale
        self.before: Observation | None = None  # what the next action is taken from
        self._times: list[float] = []
        self._states: list[np.ndarray] = []
        self._actions: list[np.ndarray] = []
        self._images: dict[str, list[np.ndarray]] = {name: [] for name in cameras}
        self._space = "joint_velocity"

    def start(self, robot: ServiceClient, observation: Observation) -> None:
        """The first row's observation: the policy's own when it has the cameras, else a fresh one.
        Cameras the robot does not have are dropped (as robot_bridge's own recordings do)."""
        known = robot.call(robot_bridge.CAMERA_INFO, Empty()).intrinsics
        self.cameras = [name for name in self.cameras if name in known]
        self._images = {name: [] for name in self.cameras}
        if not all(name in observation.cameras for name in self.cameras):
            observation = robot.call(robot_bridge.OBSERVE, rb.ObserveRequest(cameras=self.cameras, depth=False))
        self.before = observation

    def step(self, reply: rb.StepActionReply, action_space: str) -> None:
        """One row: the observation before this step's action, and the action robot_bridge applied."""
        before = self.before
        assert before is not None
        if len(self._times) >= MAX_RECORDED_STEPS:
            return
        self._times.append(float(before.robot.time_s))
        self._states.append(before.robot.step_state())
        self._actions.append(np.asarray(reply.applied_action, dtype=np.float64))
        self._space = action_space
        for name, images in self._images.items():
            frame = before.cameras[name].rgb
            h, w = frame.shape[:2]
            images.append(resize_with_pad(frame, max(1, h // self.downscale), max(1, w // self.downscale)))
        self.before = reply.observation if reply.observation is not None else before

    def log(self) -> StepLog:
        n = len(self._times)
        return StepLog(
            times_s=np.array(self._times, dtype=np.float64),
            state=np.array(self._states, dtype=np.float64).reshape(n, 8),
            action=np.array(self._actions, dtype=np.float64).reshape(n, 8),
            action_space=self._space,
            images={name: np.stack(images) for name, images in self._images.items() if n},
        )


def _record(frames: dict[str, list[np.ndarray]], observation: Observation) -> None:
    for name, images in frames.items():
        frame = observation.cameras.get(name)
        if frame is not None:
            h, w = frame.rgb.shape[:2]
            images.append(resize_with_pad(frame.rgb, max(1, h // 2), max(1, w // 2)))
