"""Finite differences of a sampled joint trajectory: what the robot bridge's safety guard checks and
what TAMP's time parameterisation keeps within the limits, computed one way for both.

``times`` (N,) seconds, ``positions`` (N, 7) radians. The first difference is the velocity between
consecutive samples (N-1, 7), rad/s; each further difference is taken between the midpoints where the
one before applies: acceleration (N-2, 7) rad/s^2, jerk (N-3, 7) rad/s^3. Too few samples give an
empty (0, 7) array.
"""

from __future__ import annotations

import numpy as np


def finite_differences(times, positions, order: int) -> np.ndarray:
    """The ``order``-th finite difference of ``positions`` over ``times`` (1: velocity, 2: acceleration, 3: jerk)."""
    t = np.asarray(times, dtype=np.float64)
    values = np.asarray(positions, dtype=np.float64)
    for _ in range(order):
        if len(values) < 2:
            return np.zeros((0, values.shape[1]))
        values = np.diff(values, axis=0) / np.diff(t)[:, None]
        t = (t[:-1] + t[1:]) / 2
    return values
