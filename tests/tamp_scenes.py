"""Test helpers for TAMP: detections built from simple shapes (what a detector would report)."""

from __future__ import annotations

import numpy as np
from pigey_protocol.messages.perception import Detection


def box_detection(label: str, centre, extents, yaw: float = 0.0, step: float = 0.006) -> Detection:
    """A detection of a box resting on the table, with points sampled on its top and sides."""
    centre, extents = np.asarray(centre, float), np.asarray(extents, float)
    half = extents / 2
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    grid = [np.arange(-h, h + 1e-9, step) for h in half]
    pts = [[x, y, half[2]] for x in grid[0] for y in grid[1]]
    pts += [[sx * half[0], y, z] for sx in (-1, 1) for y in grid[1] for z in grid[2]]
    pts += [[x, sy * half[1], z] for sy in (-1, 1) for x in grid[0] for z in grid[2]]
    world = np.array(pts) @ rot.T + centre
    return Detection(
        label=label,
        centroid_m=tuple(centre),
        extents_m=tuple(extents),
        orientation_wxyz=(np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)),
        points_m=world.astype(np.float32),
    )


def ring_detection(label: str, centre_xy, radius: float, height: float) -> Detection:
    """A hollow cup-like object seen from outside: its outer wall and rim."""
    angles = np.linspace(0, 2 * np.pi, 72, endpoint=False)
    zs = np.arange(0.0, height + 1e-9, 0.006)
    pts = [[centre_xy[0] + radius * np.cos(a), centre_xy[1] + radius * np.sin(a), z] for a in angles for z in zs]
    return Detection(
        label=label,
        centroid_m=(centre_xy[0], centre_xy[1], height / 2),
        extents_m=(2 * radius, 2 * radius, height),
        points_m=np.array(pts, dtype=np.float32),
    )
