"""``DroidRobot``: a real Franka FR3 + Robotiq 2F-85 behind the DROID NUC's zerorpc server.

The NUC runs DROID's ``FrankaRobot`` served by ``zerorpc.Server(...).bind("tcp://0.0.0.0:4242")``.
Its operator starts the controller and the robot there (``launch_controller`` / ``launch_robot``):
this backend never calls them (nor ``kill_controller``), so a workstation cannot restart or kill
the arm's controller by accident. A NUC that is not ready answers remote errors (``internal``).

What goes on the wire (zerorpc passes positional arguments only, lists of floats, no numpy):

- ``get_robot_state()`` -> ``[state, timestamps]``; ``state`` has ``cartesian_position`` (xyz +
  extrinsic euler xyz of the *flange*, 6 floats), ``gripper_position`` (0 open ... 1 closed),
  ``joint_positions`` (7) and ``joint_velocities`` (7).
- ``update_joints(q, False, False, None)``: one joint-position waypoint, non-blocking.
- ``update_command(action, action_space, "position", False)``: one 15 Hz velocity step.
- ``update_gripper(position, False, blocking)``; ``get_joint_positions()``.

Threading: a zerorpc client works only on the thread (and gevent hub) that created it, and is not
thread-safe. Each ``DroidRobot`` therefore owns one connection thread that creates the client and
runs every call; callers on any thread hand calls to it and wait, one at a time (a lock). After a
connection failure the client is rebuilt, discarding requests still queued for a NUC that was not
there, so a stale motion command cannot run late when the NUC comes back.

Errors: no answer in time or a lost connection -> :class:`~pigey_protocol.errors.Unavailable`
(naming the address: check the NUC server); a Python exception on the NUC ->
:class:`~pigey_protocol.errors.Internal` with its message; bad arguments -> ``ValueError``.

Cameras: the NUC has none; DROID reads its ZED cameras on the workstation. Pass a
:class:`CameraSource` (a :class:`~services.robot_bridge.cameras.CameraRig` built from
``PIGEY_CAMERA_CONFIG``) to get frames; without one ``observe`` returns robot state only. Frames of
gripper-mounted cameras carry camera-to-gripper from the source; ``observe`` composes it with the
``ee_pose`` it reads right after, so every frame's ``camera_to_base`` is in the base frame, as the
simulator's.

Units: radians, metres, seconds, robot base frame; gripper 0 = open ... 1 = closed.
"""

from __future__ import annotations

import concurrent.futures
import threading
import time
from collections.abc import Callable
from typing import Any

import gevent
import gevent.event
import msgspec
import numpy as np
import zerorpc
import zmq
from pigey_protocol.errors import Internal, Unavailable
from pigey_protocol.frames import quaternion_matrix as quat_wxyz_to_matrix
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Observation, Pose, RobotState

from .cameras.base import CameraSource, matrix_from_pose, pose_from_matrix
from .robot import HOME_Q, ActionSpace, MotionOutcome, NamedPose, Robot, RobotLimits, StopCheck

DEFAULT_ADDRESS = "tcp://127.0.0.1:4242"
HEARTBEAT_S = 20  # DROID's client setting; zerorpc declares the remote lost after two missed beats
CONTROL_HZ = 15.0

# FR3 limits (Franka datasheet) and the published DROID workspace (TCP box, base frame).
FR3_JOINT_LOWER_RAD = np.array([-2.7437, -1.7837, -2.9007, -3.0421, -2.8065, 0.5445, -3.0159])
FR3_JOINT_UPPER_RAD = np.array([2.7437, 1.7837, 2.9007, -0.1518, 2.8065, 4.5169, 3.0159])
FR3_VELOCITY_MAX_RAD_S = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])
WORKSPACE_MIN_M = (0.2, -0.55, 0.0)
WORKSPACE_MAX_M = (0.85, 0.55, 0.7)

# FR3 kinematics: Franka's modified (Craig) DH parameters, joints 1..7, then the flange.
FR3_DH_A_M = np.array([0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088])
FR3_DH_D_M = np.array([0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0])
FR3_DH_ALPHA_RAD = np.array([0.0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, np.pi / 2])
FR3_FLANGE_D_M = 0.107
# Flange to the 2F-85's pinch point (between the finger pads), along the flange z axis.
TCP_OFFSET_M = 0.1493

GRIPPER_MAX_APERTURE_M = 0.085  # Robotiq 2F-85 fully open
GRIPPER_CLOSED_COMMAND = 0.5  # a command above this counts as "close"
# Closed on an object: commanded closed and the fingers stopped short of both ends. The 2F-85
# reports ~1.0 closed on nothing and ~0.0 fully open; 0.05 / 0.95 leave ~4 mm at either end, so
# objects thinner than ~4 mm read as "not grasped". While the fingers are still moving the
# position also lies in between: read is_grasped after ``set_gripper(..., wait=True)``.
GRASP_MIN_POSITION = 0.05
GRASP_MAX_POSITION = 0.95

# Named poses (radians). "capture": home with joint 6 tilted 0.3 rad further, so the wrist camera
# looks down and ~17 degrees forward at the middle of the table (TCP ~(0.43, 0, 0.38) m).
# "look_away": home with the base turned as far as the FR3 allows: it cannot turn a full pi, and
# a command at the limit itself trips the arm's joint-limit reflex, so stay 0.05 rad inside.
JOINT_LIMIT_MARGIN_RAD = 0.12  # look_away stays outside the bridge's 0.1 rad safety margin
CAPTURE_Q = HOME_Q + np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 0.0])
LOOK_AWAY_Q = HOME_Q + np.array([FR3_JOINT_UPPER_RAD[0] - JOINT_LIMIT_MARGIN_RAD, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
NAMED_POSES: dict[str, np.ndarray] = {"home": HOME_Q, "capture": CAPTURE_Q, "look_away": LOOK_AWAY_Q}
NAMED_POSE_TOLERANCE_RAD = 0.02  # state() reports a named pose when every joint is this close

_CONNECTION_START_S = 10.0  # the connection thread has this long to build its client
_CALL_GRACE_S = 2.0  # beyond the zerorpc timeout, before a caller gives up on the connection thread


# -- kinematics ------------------------------------------------------------------------------


def _modified_dh(a: float, d: float, alpha: float, theta: float) -> np.ndarray:
    """Craig's modified DH link transform: RotX(alpha) TransX(a) RotZ(theta) TransZ(d)."""
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -d * sa],
            [st * sa, ct * sa, ca, d * ca],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def fr3_flange_transform(q: np.ndarray) -> np.ndarray:
    """The FR3 flange frame (4x4, base frame, metres) at joint positions ``q`` (7,) radians."""
    q = np.asarray(q, dtype=np.float64)
    if q.shape != (7,):
        raise ValueError(f"joint positions have shape {q.shape}; give 7 values (radians)")
    transform = np.eye(4)
    for i in range(7):
        transform = transform @ _modified_dh(FR3_DH_A_M[i], FR3_DH_D_M[i], FR3_DH_ALPHA_RAD[i], q[i])
    return transform @ _modified_dh(0.0, FR3_FLANGE_D_M, 0.0, 0.0)


def fr3_tcp_position(q: np.ndarray) -> np.ndarray:
    """The 2F-85 pinch point (3,) metres, base frame: flange + ``TCP_OFFSET_M`` along its z axis."""
    flange = fr3_flange_transform(q)
    return flange[:3, 3] + TCP_OFFSET_M * flange[:3, 2]


def euler_xyz_to_quat_wxyz(euler: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z), w >= 0, of extrinsic x-y-z euler angles (radians).

    DROID's convention (scipy ``"xyz"``): rotate about base x, then base y, then base z, i.e.
    R = Rz(ez) @ Ry(ey) @ Rx(ex).
    """
    ex, ey, ez = (float(v) / 2 for v in euler)
    cx, sx, cy, sy, cz, sz = np.cos(ex), np.sin(ex), np.cos(ey), np.sin(ey), np.cos(ez), np.sin(ez)
    quat = np.array(
        [
            cx * cy * cz + sx * sy * sz,
            sx * cy * cz - cx * sy * sz,
            cx * sy * cz + sx * cy * sz,
            cx * cy * sz - sx * sy * cz,
        ]
    )
    return -quat if quat[0] < 0 else quat


# -- the NUC connection ----------------------------------------------------------------------


class _ConnectionDown(Exception):
    """The connection thread is closed, or did not answer in time."""


class _NucConnection:
    """One zerorpc client living on its own thread and gevent hub; any thread may call it.

    ``call`` hands the call to the connection thread (``run_callback_threadsafe``) and waits.
    zerorpc's own exceptions reach the caller unchanged.
    """

    def __init__(self, address: str, heartbeat_s: float) -> None:
        self.address = address
        self._heartbeat_s = heartbeat_s
        self._started = threading.Event()
        self._start_error: Exception | None = None
        self._closed = False
        self._loop: Any = None
        self._stopping: gevent.event.Event | None = None
        self._client: zerorpc.Client | None = None
        self._thread = threading.Thread(target=self._run, name=f"droid-nuc {address}", daemon=True)
        self._thread.start()
        if not self._started.wait(_CONNECTION_START_S):
            raise RuntimeError(f"the zerorpc connection thread for {address} did not start")
        if self._start_error is not None:
            raise ValueError(
                f"cannot connect a zerorpc client to {address!r} ({self._start_error}); use tcp://HOST:PORT"
            )

    def _new_client(self) -> zerorpc.Client:
        client = zerorpc.Client(heartbeat=self._heartbeat_s)
        try:
            # zerorpc keeps unsent requests forever (linger -1); with 0, closing the client drops them.
            client._events._socket.setsockopt(zmq.LINGER, 0)
            client.connect(self.address)
        except (zmq.ZMQError, ValueError):
            client.close()
            raise
        return client

    def _run(self) -> None:
        hub = gevent.get_hub()
        try:
            self._loop = hub.loop
            self._stopping = gevent.event.Event()
            try:
                self._client = self._new_client()
            except (zmq.ZMQError, ValueError) as exc:
                self._start_error = exc
                return
            finally:
                self._started.set()
            self._stopping.wait()
            self._client.close()
        finally:
            hub.destroy(destroy_loop=True)

    def _execute(self, method: str, args: tuple, timeout_s: float, future: concurrent.futures.Future) -> None:
        try:
            assert self._client is not None
            result = self._client(method, *args, timeout=timeout_s)
        except (zerorpc.LostRemote, zerorpc.TimeoutExpired) as exc:
            self._client.close()  # drops whatever is still queued for the NUC
            self._client = self._new_client()
            future.set_exception(exc)
        except Exception as exc:  # remote errors and encoding errors go to the caller
            future.set_exception(exc)
        else:
            future.set_result(result)
        finally:
            if not future.done():  # killed (GreenletExit) while closing
                future.set_exception(_ConnectionDown("the connection closed during the call"))

    def call(self, method: str, args: tuple, timeout_s: float) -> Any:
        """Run ``method(*args)`` on the NUC; raises zerorpc's exceptions or :class:`_ConnectionDown`."""
        if self._closed:
            raise _ConnectionDown("this DroidRobot is closed")
        future: concurrent.futures.Future = concurrent.futures.Future()
        self._loop.run_callback_threadsafe(gevent.spawn, self._execute, method, args, timeout_s, future)
        try:
            return future.result(timeout=timeout_s + _CALL_GRACE_S)
        except concurrent.futures.TimeoutError as exc:
            raise _ConnectionDown(
                f"the connection thread gave no answer within {timeout_s + _CALL_GRACE_S:.1f} s"
            ) from exc

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._stopping is not None and self._thread.is_alive():
            self._loop.run_callback_threadsafe(self._stopping.set)
        self._thread.join(timeout=5.0)


# -- the robot -------------------------------------------------------------------------------


class DroidRobot(Robot):
    """A real FR3 behind the DROID NUC server at ``address`` (``tcp://HOST:4242``).

    ``timeout_s`` bounds every non-blocking call (a dead NUC fails this fast); blocking calls
    (``set_gripper(..., wait=True)``) get ``blocking_timeout_s``. ``sleep`` and ``clock``
    (seconds, monotonic) pace the 15 Hz streams; tests inject fast ones.
    """

    backend_name = "droid"
    simulated = False

    def __init__(
        self,
        address: str = DEFAULT_ADDRESS,
        timeout_s: float = 5.0,
        cameras: CameraSource | None = None,
        *,
        blocking_timeout_s: float = 30.0,
        sleep: Callable[[float], None] = time.sleep,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        if timeout_s <= 0 or blocking_timeout_s <= 0:
            raise ValueError("timeout_s and blocking_timeout_s must be positive seconds")
        self.address = address
        self._timeout_s = float(timeout_s)
        self._blocking_timeout_s = float(blocking_timeout_s)
        self._cameras = cameras
        self._sleep = sleep
        self._clock = clock
        self._period_s = 1.0 / CONTROL_HZ
        self._rpc_lock = threading.Lock()
        self._stop = threading.Event()
        self._gripper_command: float | None = None  # last commanded position; None before the first
        self._next_step_at: float | None = None  # earliest clock time of the next step_action
        self._limits = RobotLimits(
            joint_lower_rad=FR3_JOINT_LOWER_RAD.copy(),
            joint_upper_rad=FR3_JOINT_UPPER_RAD.copy(),
            joint_velocity_max_rad_s=FR3_VELOCITY_MAX_RAD_S.copy(),
            workspace_min_m=WORKSPACE_MIN_M,
            workspace_max_m=WORKSPACE_MAX_M,
            control_hz=CONTROL_HZ,
            joint_step_rad_s=np.full(7, 0.2 * CONTROL_HZ),  # DROID: 0.2 rad per step at 1.0
            cartesian_step_m_s=0.075 * CONTROL_HZ,  # DROID: 0.075 m per step at 1.0
            cartesian_angular_step_rad_s=0.15 * CONTROL_HZ,  # DROID: 0.15 rad per step at norm 1
            cartesian_norm_clipped=True,
        )
        self._connection = _NucConnection(address, HEARTBEAT_S)

    # -- remote calls --------------------------------------------------------------------------

    def _call(self, method: str, *args: Any, timeout_s: float | None = None) -> Any:
        """One call to the NUC server, mapped onto the typed errors."""
        timeout = self._timeout_s if timeout_s is None else timeout_s
        with self._rpc_lock:
            try:
                return self._connection.call(method, args, timeout)
            except (zerorpc.LostRemote, zerorpc.TimeoutExpired, _ConnectionDown) as exc:
                raise Unavailable(
                    f"the DROID NUC server at {self.address} did not answer {method} ({exc}); check that the NUC "
                    "server is running and reachable (zerorpc, port 4242) and that its operator ran "
                    "launch_controller and launch_robot; a timed-out command may still have run"
                ) from exc
            except zerorpc.RemoteError as exc:
                raise Internal(
                    f"the DROID NUC server at {self.address} failed in {method}: {exc.name}: {exc.msg}"
                ) from exc

    def _read_state(self) -> dict[str, Any]:
        reply = self._call("get_robot_state")
        try:
            state = reply[0]
            parsed = {
                "cartesian_position": np.asarray(state["cartesian_position"], dtype=np.float64),
                "gripper_position": float(state["gripper_position"]),
                "joint_positions": np.asarray(state["joint_positions"], dtype=np.float64),
                "joint_velocities": np.asarray(state["joint_velocities"], dtype=np.float64),
            }
        except (TypeError, KeyError, IndexError, ValueError) as exc:
            raise Internal(
                f"the DROID NUC server at {self.address} sent a robot state this backend cannot read ({exc!r}); "
                "expected [state, timestamps] with cartesian_position, gripper_position, joint_positions, "
                "joint_velocities"
            ) from exc
        for key, size in (("cartesian_position", 6), ("joint_positions", 7), ("joint_velocities", 7)):
            if parsed[key].shape != (size,):
                raise Internal(f"the DROID NUC server sent {key} of shape {parsed[key].shape}; expected ({size},)")
        return parsed

    # -- Robot interface -----------------------------------------------------------------------

    def limits(self) -> RobotLimits:
        return self._limits

    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        return fr3_tcp_position(q)

    def named_pose(self, name: NamedPose) -> np.ndarray:
        if name not in NAMED_POSES:
            raise ValueError(f"unknown named pose {name!r}; use one of {', '.join(NAMED_POSES)}")
        return NAMED_POSES[name].copy()

    def state(self) -> RobotState:
        """Proprioception from ``get_robot_state``.

        ``ee_pose`` is the pinch point: DROID's ``cartesian_position`` is the flange, so the
        position is moved ``TCP_OFFSET_M`` along the flange z axis; the orientation is the
        flange's. ``gripper_aperture_m`` = (1 - position) * 85 mm. ``time_s`` is ``clock()``.
        """
        raw = self._read_state()
        now = self._clock()
        cartesian = raw["cartesian_position"]
        quat = euler_xyz_to_quat_wxyz(cartesian[3:6])
        tcp = cartesian[:3] + TCP_OFFSET_M * quat_wxyz_to_matrix(quat)[:, 2]
        position = float(np.clip(raw["gripper_position"], 0.0, 1.0))
        # Until the first command this session, the measured position stands in for the command.
        command = position if self._gripper_command is None else self._gripper_command
        closed = command > GRIPPER_CLOSED_COMMAND
        q = raw["joint_positions"]
        named = next(
            (n for n, pose in NAMED_POSES.items() if np.max(np.abs(q - pose)) < NAMED_POSE_TOLERANCE_RAD), None
        )
        return RobotState(
            joint_positions=q,
            joint_velocities=raw["joint_velocities"],
            gripper_aperture_m=(1.0 - position) * GRIPPER_MAX_APERTURE_M,
            gripper_closed=closed,
            is_grasped=closed and GRASP_MIN_POSITION < position < GRASP_MAX_POSITION,
            ee_pose=Pose(position=tuple(float(v) for v in tcp), quaternion_wxyz=tuple(float(v) for v in quat)),
            named_pose=named,
            time_s=max(0.0, float(now)),
        )

    def observe(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        """Frames from the camera source, then robot state (gripper-mounted cameras posed by its ``ee_pose``).

        Without a source: no cameras."""
        if segmentation:
            raise ValueError(
                "segmentation is a simulator channel and a real robot has none; "
                "run perception with a real detector (PIGEY_DETECTOR) instead"
            )
        if self._cameras is None:
            if cameras:
                raise ValueError(
                    f"unknown camera {cameras[0]!r}: this DroidRobot has no camera source; "
                    "construct it with a CameraSource to read cameras"
                )
            frames: dict[str, CameraFrame] = {}
        else:
            frames = self._cameras.frames(cameras, depth)
        robot = self.state()
        moving = self._cameras.gripper_mounted() if self._cameras is not None else frozenset()
        if moving & frames.keys():
            gripper = matrix_from_pose(robot.ee_pose)
            for name in moving & frames.keys():
                to_base = pose_from_matrix(gripper @ matrix_from_pose(frames[name].camera_to_base))
                frames[name] = msgspec.structs.replace(frames[name], camera_to_base=to_base)
        return Observation(cameras=frames, robot=robot)

    def camera_info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        return ({}, {}) if self._cameras is None else self._cameras.info()

    def _resample(self, times_s: np.ndarray, positions_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Times from 0 every control period, plus the end, and the interpolated (M, 7) positions."""
        times = np.asarray(times_s, dtype=np.float64)
        positions = np.asarray(positions_rad, dtype=np.float64)
        if times.ndim != 1 or positions.shape != (len(times), 7) or len(times) == 0:
            raise ValueError(
                "a trajectory needs (N,) times and (N, 7) positions with N >= 1; "
                f"got {times.shape} and {positions.shape}"
            )
        if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
            raise ValueError("the trajectory has non-finite times or positions")
        if np.any(np.diff(times) <= 0):
            raise ValueError("trajectory times must increase strictly")
        times = times - times[0]
        duration = float(times[-1])
        samples = np.arange(int(np.floor(duration * CONTROL_HZ + 1e-9)) + 1) / CONTROL_HZ
        if duration - samples[-1] > 1e-9:
            samples = np.append(samples, duration)
        resampled = np.stack([np.interp(samples, times, positions[:, j]) for j in range(7)], axis=1)
        return samples, resampled

    def execute_trajectory(
        self, times_s: np.ndarray, positions_rad: np.ndarray, should_stop: StopCheck
    ) -> MotionOutcome:
        """Stream the trajectory, resampled at 15 Hz, as non-blocking ``update_joints`` waypoints.

        Waypoint k is sent at ``start + t_k`` by ``clock``; the first is the first waypoint, the
        last the last. Before each, ``request_stop`` and ``should_stop()`` are checked: if either
        is set, the arm is told to hold its measured joint positions (one ``update_joints``) and
        the outcome is not completed ("stopped" or "cancelled"). A stop requested between motions
        is discarded when the next one starts. After the last waypoint one control period passes
        so the controller reaches it; ``elapsed_s`` is workstation time.
        """
        samples, waypoints = self._resample(times_s, positions_rad)
        self._stop.clear()
        start = self._clock()
        for t, q in zip(samples, waypoints, strict=True):
            wait = start + t - self._clock()
            if wait > 0:
                self._sleep(wait)
            reason = "stopped" if self._stop.is_set() else "cancelled" if should_stop() else None
            if reason is not None:
                held = self._call("get_joint_positions")
                self._call("update_joints", [float(v) for v in held], False, False, None)
                return MotionOutcome(completed=False, stopped_reason=reason, elapsed_s=self._clock() - start)
            self._call("update_joints", q.tolist(), False, False, None)
        self._sleep(self._period_s)
        return MotionOutcome(completed=True, stopped_reason=None, elapsed_s=max(0.0, self._clock() - start))

    def step_action(self, action: np.ndarray, action_space: ActionSpace) -> np.ndarray:
        """One 15 Hz ``update_command`` step; returns the (8,) action sent.

        Velocities are clipped to [-1, 1] and the gripper position to [0, 1]. ``joint_velocity``
        sends all 8 values (DROID moves joint i by v_i * 0.2 rad per step). ``cartesian_velocity``
        reads 6 velocities, a pad and the gripper, and sends the 6 velocities and the gripper (7
        values); as DROID's IK solver does, the linear and the angular parts are scaled down to norm
        1 (then 0.075 m and 0.15 rad per step), and the pad is returned as 0. Steps are rate-limited:
        a step waits until one control period after the previous one was sent.
        """
        if action_space not in ("joint_velocity", "cartesian_velocity"):
            raise ValueError(f"unknown action space {action_space!r}; use joint_velocity or cartesian_velocity")
        applied = np.array(action, dtype=np.float64)
        if applied.shape != (8,) or not np.all(np.isfinite(applied)):
            raise ValueError(f"an action is 8 finite values (7 velocities or 6 + pad, then gripper); got {action!r}")
        applied[:7] = np.clip(applied[:7], -1.0, 1.0)
        applied[7] = np.clip(applied[7], 0.0, 1.0)
        if action_space == "joint_velocity":
            command = applied.tolist()
        else:
            for part in (slice(0, 3), slice(3, 6)):
                norm = float(np.linalg.norm(applied[part]))
                if norm > 1.0:
                    applied[part] /= norm
            applied[6] = 0.0
            command = [*applied[:6].tolist(), float(applied[7])]
        if self._next_step_at is not None:
            wait = self._next_step_at - self._clock()
            if wait > 0:
                self._sleep(wait)
        self._call("update_command", command, action_space, "position", False)
        self._next_step_at = self._clock() + self._period_s
        self._gripper_command = float(applied[7])
        return applied

    def set_gripper(self, position: float, wait: bool) -> None:
        """``update_gripper(position, False, wait)``; with ``wait`` the NUC returns once it settles."""
        position = float(position)
        if not np.isfinite(position):
            raise ValueError(f"gripper position must be a number in [0, 1]; got {position}")
        position = float(np.clip(position, 0.0, 1.0))
        timeout = self._blocking_timeout_s if wait else None
        self._call("update_gripper", position, False, bool(wait), timeout_s=timeout)
        self._gripper_command = position

    def request_stop(self) -> None:
        """Make a running ``execute_trajectory`` hold position at its next waypoint (any thread)."""
        self._stop.set()

    def hold_position(self) -> None:
        """Stop a running trajectory and command the measured joints (``update_joints``), so the arm
        holds even when step actions were streaming (their last target is discarded)."""
        self._stop.set()
        held = self._call("get_joint_positions")
        self._call("update_joints", [float(v) for v in held], False, False, None)

    def hold(self, seconds: float, should_stop: StopCheck) -> MotionOutcome:
        """Wait ``seconds`` of wall time; the controller keeps the last commanded pose."""
        self._stop.clear()
        start = self._clock()
        while self._clock() - start < seconds:
            if self._stop.is_set() or should_stop():
                return MotionOutcome(False, "stopped", self._clock() - start)
            self._sleep(min(1.0 / CONTROL_HZ, seconds - (self._clock() - start)))
        return MotionOutcome(True, None, self._clock() - start)

    def close(self) -> None:
        self._stop.set()
        self._connection.close()
        if self._cameras is not None:
            self._cameras.close()
