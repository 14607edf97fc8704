"""A fake DROID NUC: DROID's ``FrankaRobot`` server methods over real zerorpc, recording every call.

``FakeFrankaRobot`` has the public methods of ``droid/franka/robot.py`` with the same signatures
(plus ``get_gripper_state``, which DROID's ``ServerInterface`` calls). It keeps a small state:
joints follow ``update_joints`` (positions, or velocity x 0.2 rad) and joint-velocity
``update_command`` steps; the gripper follows ``update_gripper`` and the commands' gripper
position. It does no kinematics: ``cartesian_position`` changes only through ``set_state``,
``update_pose`` or cartesian-velocity steps (xyz only).

``FakeDroidServer`` serves one on ``tcp://127.0.0.1:PORT`` from a background thread with its own
gevent hub (a zerorpc object works only on the thread that made it). Each call is recorded as
``Call(method, args, time_s)`` with ``args`` exactly as zerorpc delivered them (after msgpack:
lists, floats, bools, None), before the method runs. Test-only; not a robot simulator.
"""

from __future__ import annotations

import functools
import math
import threading
import time
from collections.abc import Callable
from typing import Any, NamedTuple

import gevent
import zerorpc
import zmq
from pigey_protocol.testing import free_port

HOME_JOINTS = [0.0, -math.pi / 5, 0.0, -4 * math.pi / 5, 0.0, 3 * math.pi / 5, 0.0]
HOME_FLANGE = [0.3597, 0.0, 0.4899, math.pi, 0.0, 0.0]  # DROID's reset pose: flange xyz + euler xyz
MAX_JOINT_DELTA = 0.2  # DROID's IK solver: rad per step at velocity 1
MAX_LIN_DELTA = 0.075  # m per step at velocity 1
MAX_GRIPPER_DELTA = 0.25


class Call(NamedTuple):
    method: str
    args: tuple
    time_s: float  # time.monotonic() when the call arrived


def _plain(value: Any) -> Any:
    """numpy arrays and scalars, tuples -> the lists and floats zerorpc would deliver."""
    if hasattr(value, "tolist"):
        return value.tolist()
    return list(value) if isinstance(value, tuple) else value


def _clip(value: float, low: float, high: float) -> float:
    return min(high, max(low, float(value)))


class FakeFrankaRobot:
    """DROID's NUC-side ``FrankaRobot`` methods over a recorded, simplified state."""

    def __init__(self, *, gripper_settle_s: float = 0.0) -> None:
        self._lock = threading.Lock()
        self._calls: list[Call] = []
        self._failures: dict[str, str] = {}
        self._gripper_settle_s = gripper_settle_s
        self._state: dict[str, Any] = {
            "cartesian_position": list(HOME_FLANGE),
            "gripper_position": 0.0,
            "joint_positions": list(HOME_JOINTS),
            "joint_velocities": [0.0] * 7,
        }

    # -- the DROID methods (same names and signatures) -----------------------------------------

    def launch_controller(self):
        pass

    def launch_robot(self):
        pass

    def kill_controller(self):
        pass

    def update_command(self, command, action_space="cartesian_velocity", gripper_action_space=None, blocking=False):
        if action_space not in ("cartesian_position", "joint_position", "cartesian_velocity", "joint_velocity"):
            raise AssertionError(f"unknown action space {action_space}")
        if gripper_action_space not in (None, "velocity", "position"):
            raise AssertionError(f"unknown gripper action space {gripper_action_space}")
        with self._lock:
            state = self._state
            gripper = state["gripper_position"]
            if gripper_action_space == "velocity" or (gripper_action_space is None and "velocity" in action_space):
                gripper = _clip(gripper + _clip(command[-1], -1, 1) * MAX_GRIPPER_DELTA, 0, 1)
            else:
                gripper = _clip(command[-1], 0, 1)
            if action_space == "joint_velocity":
                velocity = [float(v) for v in command[:-1]]
                scale = max(1.0, max(abs(v) for v in velocity))
                state["joint_positions"] = [
                    q + v / scale * MAX_JOINT_DELTA for q, v in zip(state["joint_positions"], velocity, strict=True)
                ]
            elif action_space == "joint_position":
                state["joint_positions"] = [float(v) for v in command[:-1]]
            elif action_space == "cartesian_velocity":
                pose = state["cartesian_position"]
                state["cartesian_position"] = [
                    p + float(v) * MAX_LIN_DELTA for p, v in zip(pose[:3], command[:3], strict=True)
                ] + pose[3:]
            else:
                state["cartesian_position"] = [float(v) for v in command[:-1]]
            state["gripper_position"] = gripper
            return {"joint_position": list(state["joint_positions"]), "gripper_position": gripper}

    def update_pose(self, command, velocity=False, blocking=False):
        with self._lock:
            if not velocity:
                self._state["cartesian_position"] = [float(v) for v in command]

    def update_joints(self, command, velocity=False, blocking=False, cartesian_noise=None):
        with self._lock:
            if velocity:
                current = self._state["joint_positions"]
                self._state["joint_positions"] = [
                    q + _clip(v, -1, 1) * MAX_JOINT_DELTA for q, v in zip(current, command, strict=True)
                ]
            else:
                self._state["joint_positions"] = [float(v) for v in command]

    def update_gripper(self, command, velocity=True, blocking=False):
        with self._lock:
            if velocity:
                command = self._state["gripper_position"] + _clip(command, -1, 1) * MAX_GRIPPER_DELTA
            self._state["gripper_position"] = _clip(command, 0, 1)
        if blocking and self._gripper_settle_s > 0:
            gevent.sleep(self._gripper_settle_s)

    def get_joint_positions(self):
        with self._lock:
            return list(self._state["joint_positions"])

    def get_joint_velocities(self):
        with self._lock:
            return list(self._state["joint_velocities"])

    def get_gripper_position(self):
        with self._lock:
            return self._state["gripper_position"]

    def get_gripper_state(self):
        return self.get_gripper_position()

    def get_ee_pose(self):
        with self._lock:
            return list(self._state["cartesian_position"])

    def get_robot_state(self):
        with self._lock:
            state = {key: (list(value) if isinstance(value, list) else value) for key, value in self._state.items()}
        state.update(
            joint_torques_computed=[0.0] * 7,
            prev_joint_torques_computed=[0.0] * 7,
            prev_joint_torques_computed_safened=[0.0] * 7,
            motor_torques_measured=[0.0] * 7,
            prev_controller_latency_ms=0.0,
            prev_command_successful=True,
        )
        now = time.time()
        timestamps = {"robot_timestamp_seconds": int(now), "robot_timestamp_nanos": int((now % 1) * 1e9)}
        return state, timestamps

    # -- recording (private: zerorpc serves public names only) ---------------------------------

    def _recorded(self, name: str) -> Callable[..., Any]:
        method = getattr(self, name)

        @functools.wraps(method)
        def record_then_run(*args: Any) -> Any:
            with self._lock:
                self._calls.append(Call(name, args, time.monotonic()))
                failure = self._failures.get(name)
            if failure is not None:
                raise RuntimeError(failure)
            return method(*args)

        return record_then_run

    def _served_methods(self) -> dict[str, Callable[..., Any]]:
        names = [n for n in dir(type(self)) if not n.startswith("_") and callable(getattr(self, n))]
        return {name: self._recorded(name) for name in names}


class FakeDroidServer:
    """Serves a :class:`FakeFrankaRobot` on loopback; use as a context manager.

    ``calls(method)`` lists what arrived, ``set_state(...)`` sets the robot's state fields,
    ``fail(method, message)`` makes a method raise ``RuntimeError(message)`` on the NUC side.
    """

    def __init__(self, robot: FakeFrankaRobot | None = None, *, port: int | None = None, attempts: int = 5) -> None:
        self.robot = robot or FakeFrankaRobot()
        self._port = port
        self._attempts = attempts
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._bound = threading.Event()
        self._error: Exception | None = None
        self.address = ""

    def __enter__(self) -> FakeDroidServer:
        self.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.stop()

    def start(self) -> None:
        for _ in range(self._attempts if self._port is None else 1):
            self.address = f"tcp://127.0.0.1:{self._port or free_port()}"
            self._stop.clear()
            self._bound.clear()
            self._error = None
            self._thread = threading.Thread(target=self._serve, name=f"fake-droid-nuc {self.address}", daemon=True)
            self._thread.start()
            if not self._bound.wait(10):
                raise RuntimeError(f"the fake DROID server did not bind {self.address}")
            if self._error is None:
                return
            self._thread.join(5)
        raise RuntimeError(f"the fake DROID server could not bind a port: {self._error}")

    def _serve(self) -> None:
        hub = gevent.get_hub()
        try:
            server = zerorpc.Server(self.robot._served_methods())
            try:
                server.bind(self.address)
            except zmq.ZMQError as exc:  # port taken since free_port() looked
                self._error = exc
                server.close()
                return
            finally:
                self._bound.set()
            task = gevent.spawn(server.run)
            while not self._stop.is_set():
                gevent.sleep(0.02)
            server.close()
            task.kill()
        finally:
            hub.destroy(destroy_loop=True)

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(5)
            self._thread = None

    # -- inspection and control from the test thread -------------------------------------------

    def calls(self, method: str | None = None) -> list[Call]:
        with self.robot._lock:
            return [c for c in self.robot._calls if method is None or c.method == method]

    def clear_calls(self) -> None:
        with self.robot._lock:
            self.robot._calls.clear()

    def set_state(self, **fields: Any) -> None:
        with self.robot._lock:
            unknown = set(fields) - set(self.robot._state)
            if unknown:
                raise KeyError(f"unknown state fields {sorted(unknown)}; known: {sorted(self.robot._state)}")
            self.robot._state.update({k: _plain(v) for k, v in fields.items()})

    def fail(self, method: str, message: str | None) -> None:
        """Make ``method`` raise ``RuntimeError(message)`` on the NUC side (None: stop failing)."""
        with self.robot._lock:
            if message is None:
                self.robot._failures.pop(method, None)
            else:
                self.robot._failures[method] = message
