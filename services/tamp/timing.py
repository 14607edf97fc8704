"""Time parameterisation: a joint path becomes a time-stamped trajectory within velocity limits.

The path (N, 7) is followed at a trapezoidal speed profile along its length, measured so that
full speed moves each joint at most ``speed_fraction * velocity_max`` (7,) rad/s; speeding up
and slowing down take ``ramp_s`` seconds. Samples come at ``rate_hz``; the bridge interpolates
linearly between them, so every joint velocity between samples is within the limits.

With ``acceleration_max`` / ``jerk_max`` (7,), the finite-difference accelerations and jerks over the
samples (what the bridge's safety guard checks: at the path's corners the direction of motion
changes between two samples) are kept within them too, by slowing the whole trajectory down
uniformly (velocity scales with 1/k, acceleration 1/k^2, jerk 1/k^3 when time is stretched by k).
"""

from __future__ import annotations

import numpy as np

from pigey.trajectory import finite_differences


def time_parameterize(
    path: np.ndarray,
    velocity_max: np.ndarray,
    *,
    speed_fraction: float = 0.5,
    ramp_s: float = 0.4,
    rate_hz: float = 50.0,
    acceleration_max: np.ndarray | None = None,
    jerk_max: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(times (M,), positions (M, 7)) following ``path`` from rest to rest."""
    times, positions = _trapezoid(path, velocity_max, speed_fraction, ramp_s, rate_hz)
    for _ in range(3):  # the stretch is exact for a uniform scaling; repeat only for rounding
        k = max(
            1.0,
            np.sqrt(_excess(finite_differences(times, positions, 2), acceleration_max)) * SAFETY,
            np.cbrt(_excess(finite_differences(times, positions, 3), jerk_max)) * SAFETY,
        )
        if k <= 1.0:
            break
        times = times * k
    return times, positions


SAFETY = 1.02  # stretch a little past the limit, for numerical noise


def _excess(values: np.ndarray, limit: np.ndarray | None) -> float:
    """The largest |value| / limit (0 when there is no limit or no value)."""
    if limit is None or len(values) == 0:
        return 0.0
    return float(np.max(np.abs(values) / np.asarray(limit, dtype=float)))


def _trapezoid(
    path: np.ndarray, velocity_max: np.ndarray, speed_fraction: float, ramp_s: float, rate_hz: float
) -> tuple[np.ndarray, np.ndarray]:
    path = np.asarray(path, dtype=float)
    if len(path) == 1:
        return np.array([0.0, 0.1]), np.array([path[0], path[0]])
    limits = np.asarray(velocity_max, dtype=float) * speed_fraction
    seg = np.max(np.abs(np.diff(path, axis=0)) / limits, axis=1)  # seconds per segment at full speed
    s_knots = np.concatenate([[0.0], np.cumsum(seg)])
    length = float(s_knots[-1])  # seconds at full speed
    if length < 1e-9:
        return np.array([0.0, 0.1]), np.array([path[0], path[-1]])
    accel = 1.0 / ramp_s  # ds/dt goes 0 -> 1 in ramp_s
    if length >= ramp_s:  # trapezoid: ramp up, cruise, ramp down
        peak, t_ramp = 1.0, ramp_s
        duration = length + ramp_s
    else:  # triangle
        peak = float(np.sqrt(accel * length))
        t_ramp = peak / accel
        duration = 2 * t_ramp
    count = max(2, int(np.ceil(duration * rate_hz)) + 1)
    times = np.linspace(0.0, duration, count)
    s = np.empty(count)
    for i, t in enumerate(times):
        if t < t_ramp:
            s[i] = 0.5 * accel * t * t
        elif t > duration - t_ramp:
            r = duration - t
            s[i] = length - 0.5 * accel * r * r
        else:
            s[i] = 0.5 * accel * t_ramp * t_ramp + peak * (t - t_ramp)
    s = np.clip(s, 0.0, length)
    s[-1] = length
    positions = np.column_stack([np.interp(s, s_knots, path[:, j]) for j in range(path.shape[1])])
    positions[0], positions[-1] = path[0], path[-1]
    return times, positions
