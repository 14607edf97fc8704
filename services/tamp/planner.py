"""Collision-free joint-space paths with OMPL (RRTConnect), then shortcut and B-spline simplification.

``MotionPlanner.plan(q_start, q_goal)`` returns an (N, 7) piecewise-linear path in radians whose
every segment was checked at ``resolution_rad`` against the :class:`CollisionChecker`; the
straight segment is tried first (most moves above a table need no search). A failure raises
:class:`PlanningFailed` with ``reason`` ``start_invalid`` (the robot is already in collision),
``goal_invalid`` or ``no_path``.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from .collision import CollisionChecker
from .errors import TampError

ou.setLogLevel(ou.LogLevel.LOG_WARN)


class PlanningFailed(TampError):
    """No collision-free path; ``reason`` is ``start_invalid``, ``goal_invalid`` or ``no_path``."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


@dataclasses.dataclass(frozen=True)
class PlannerSettings:
    time_limit_s: float = 1.5  # RRTConnect budget per query
    simplify_time_s: float = 0.05
    resolution_rad: float = 0.02  # largest joint step between checked states along a segment
    range_rad: float = 0.6  # RRTConnect extension length (joint-space L2)


class MotionPlanner:
    """Plans between joint configurations inside ``[lower, upper]`` (7,) radians."""

    def __init__(
        self,
        checker: CollisionChecker,
        lower: np.ndarray,
        upper: np.ndarray,
        settings: PlannerSettings | None = None,
    ) -> None:
        self.checker = checker
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.settings = settings or PlannerSettings()
        self.space = ob.RealVectorStateSpace(7)
        bounds = ob.RealVectorBounds(7)
        for i in range(7):
            bounds.setLow(i, float(self.lower[i]))
            bounds.setHigh(i, float(self.upper[i]))
        self.space.setBounds(bounds)
        self.last_plan_s = 0.0

    # -- validity ------------------------------------------------------------------------------

    def valid(self, q: np.ndarray) -> bool:
        q = np.asarray(q, dtype=float)
        if np.any(q < self.lower) or np.any(q > self.upper):
            return False
        return self.checker.is_valid(q)

    def segment_valid(self, qa: np.ndarray, qb: np.ndarray, *, skip_start: bool = False) -> bool:
        """Every state on the straight joint-space segment ``qa``-``qb`` is valid (checked densely)."""
        qa, qb = np.asarray(qa, dtype=float), np.asarray(qb, dtype=float)
        n = max(1, int(np.ceil(np.max(np.abs(qb - qa)) / self.settings.resolution_rad)))
        for k in range(1 if skip_start else 0, n + 1):
            if not self.valid(qa + (qb - qa) * (k / n)):
                return False
        return True

    def path_valid(self, path: np.ndarray) -> bool:
        pairs = zip(path[:-1], path[1:], strict=True)
        return all(self.segment_valid(a, b, skip_start=i > 0) for i, (a, b) in enumerate(pairs))

    # -- planning ------------------------------------------------------------------------------

    def plan(self, q_start: np.ndarray, q_goal: np.ndarray, *, time_limit_s: float | None = None) -> np.ndarray:
        q_start, q_goal = np.asarray(q_start, dtype=float), np.asarray(q_goal, dtype=float)
        if not self.valid(q_start):
            raise PlanningFailed("start_invalid", f"the start configuration collides: {self.why(q_start)}")
        if not self.valid(q_goal):
            raise PlanningFailed("goal_invalid", f"the goal configuration collides: {self.why(q_goal)}")
        if self.segment_valid(q_start, q_goal):
            return np.array([q_start, q_goal])
        path = self._search(q_start, q_goal, time_limit_s or self.settings.time_limit_s)
        path[0], path[-1] = q_start, q_goal
        return path

    def why(self, q: np.ndarray) -> str:
        """What makes ``q`` invalid, in words (for failure messages)."""
        q = np.clip(q, self.lower - 1.0, self.upper + 1.0)
        if np.any(q < self.lower) or np.any(q > self.upper):
            return "outside the joint limits"
        if not self.checker.in_workspace(self.checker.tcp_position(q)):
            return "the TCP leaves the workspace box"
        pairs = self.checker.contacts(q)
        return ", ".join(sorted({f"{a} / {b}" for a, b, _ in pairs})) or "unknown"

    def _search(self, q_start: np.ndarray, q_goal: np.ndarray, time_limit_s: float) -> np.ndarray:
        setup = og.SimpleSetup(self.space)
        info = setup.getSpaceInformation()

        def is_valid(state) -> bool:
            return self.checker.is_valid(np.fromiter((state[i] for i in range(7)), dtype=float, count=7))

        setup.setStateValidityChecker(is_valid)
        extent = float(self.space.getMaximumExtent())
        info.setStateValidityCheckingResolution(self.settings.resolution_rad / extent)
        start, goal = self.space.allocState(), self.space.allocState()
        for i in range(7):
            start[i] = float(q_start[i])
            goal[i] = float(q_goal[i])
        setup.setStartAndGoalStates(start, goal)
        planner = og.RRTConnect(info)
        planner.setRange(self.settings.range_rad)
        setup.setPlanner(planner)
        # OMPL checks segments at points other than ours, so a path it accepts can still graze an
        # obstacle between its samples: only a path that passes our dense check is returned, the
        # simplified one first, then the raw one, then a fresh search while the budget lasts.
        deadline = time.monotonic() + time_limit_s
        rejected, remaining = 0, time_limit_s
        while remaining > 0:
            setup.clear()
            if not setup.solve(remaining) or not setup.haveExactSolutionPath():
                break
            raw = self._states(setup.getSolutionPath())
            setup.simplifySolution(self.settings.simplify_time_s)
            for candidate in (self._states(setup.getSolutionPath()), raw):
                if self.path_valid(candidate):
                    return candidate
            rejected += 1
            remaining = deadline - time.monotonic()
        raise PlanningFailed(
            "no_path",
            f"RRTConnect found no collision-free path in {time_limit_s:.1f} s"
            + (f"; the {rejected} it found failed the dense re-check" if rejected else ""),
        )

    @staticmethod
    def _states(path) -> np.ndarray:
        return np.array([[path.getState(k)[i] for i in range(7)] for k in range(path.getStateCount())])
