"""Records a motion's steps (:class:`~pigey_protocol.messages.common.StepLog`) while it runs.

The bridge core polls :meth:`StepRecorder.poll` from its stop check, which every backend calls at
its control steps during a motion (the simulator on a grid that includes every ``1 / 15`` s of
robot time, DROID before each 15 Hz waypoint). A row is sampled at the first poll at or after each
``1 / hz`` tick of the motion's clock: the robot state, the cameras at ``1 / downscale`` resolution
(:meth:`Robot.record_frame`, which in simulation does not advance the episode's observation-driven
events) and the command in effect then: the trajectory's interpolated target and the gripper
command. The clock is the robot's (``RobotState.time_s``) in simulation, the workstation's
monotonic clock on a real arm. Cost: one render per camera per row (in simulation 4-12 ms each at
160x120 on one loaded core), so a 15 Hz recording of two cameras adds about 0.5 s per second of
motion. A motion keeps at most :data:`MAX_ROWS` rows.
"""

from __future__ import annotations

import time

import numpy as np
from pigey_protocol.messages.common import RecordRequest, RobotState, StepLog

from .robot import Robot

TICK_TOLERANCE_S = 1e-3  # a poll this close before a tick counts as on it (the simulator's 2 ms steps)
MAX_ROWS = 300  # rows a motion keeps at most (20 s at 15 Hz, ~35 MB at 2 x 160x120): a longer one keeps its start


class StepRecorder:
    """Samples one motion; ``times`` / ``positions`` are its (N,) and (N, 7) target trajectory (None: hold)."""

    def __init__(
        self,
        robot: Robot,
        request: RecordRequest,
        times: np.ndarray | None = None,
        positions: np.ndarray | None = None,
    ) -> None:
        self.robot = robot
        self.request = request
        self.period_s = 1.0 / request.hz
        self._times = None if times is None else np.asarray(times, dtype=np.float64) - float(times[0])
        self._positions = None if positions is None else np.asarray(positions, dtype=np.float64)
        self._start: float | None = None
        self._next = 0.0
        self._rows: list[tuple[float, np.ndarray, np.ndarray]] = []
        self._images: dict[str, list[np.ndarray]] = {}

    def _clock(self, state: RobotState) -> float:
        return float(state.time_s) if self.robot.simulated else time.monotonic()

    def poll(self) -> None:
        """Sample a row when the next tick is due (call at every control step of the motion)."""
        if len(self._rows) >= MAX_ROWS:
            return
        state = self.robot.state()
        now = self._clock(state)
        if self._start is None:
            self._start = now
        elapsed = now - self._start
        if elapsed + TICK_TOLERANCE_S < self._next:
            return
        self._next += self.period_s * max(1, int((elapsed + TICK_TOLERANCE_S - self._next) / self.period_s) + 1)
        self.sample(state, elapsed)

    def sample(self, state: RobotState | None = None, elapsed: float | None = None, gripper: float | None = None):
        """Record a row now (``gripper``: the gripper command to record, default the one in effect)."""
        if state is None:
            state = self.robot.state()
        if elapsed is None:
            now = self._clock(state)
            if self._start is None:
                self._start = now
            elapsed = now - self._start
        frame_state, images = self.robot.record_frame(self.request.cameras, self.request.downscale)
        command = np.empty(8)
        command[:7] = self._target(elapsed, frame_state)
        command[7] = (1.0 if frame_state.gripper_closed else 0.0) if gripper is None else gripper
        self._rows.append((float(frame_state.time_s), frame_state.step_state(), command))
        for name, rgb in images.items():
            self._images.setdefault(name, []).append(rgb)

    def _target(self, elapsed: float, state: RobotState) -> np.ndarray:
        if self._times is None or self._positions is None:
            return np.asarray(state.joint_positions, dtype=np.float64)  # a hold: the target is where it is
        t = min(max(elapsed, 0.0), float(self._times[-1]))
        return np.array([np.interp(t, self._times, self._positions[:, j]) for j in range(self._positions.shape[1])])

    def log(self) -> StepLog:
        """What was recorded (possibly no rows)."""
        n = len(self._rows)
        images = {name: np.stack(frames) for name, frames in self._images.items() if len(frames) == n and n}
        return StepLog(
            times_s=np.array([r[0] for r in self._rows], dtype=np.float64),
            state=np.array([r[1] for r in self._rows], dtype=np.float64).reshape(n, 8),
            action=np.array([r[2] for r in self._rows], dtype=np.float64).reshape(n, 8),
            action_space="joint_position",
            images=images,
        )
