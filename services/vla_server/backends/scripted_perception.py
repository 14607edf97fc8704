"""Where a named object is, from the observation alone: depth + segmentation + camera parameters.

Every camera that carries depth, a segmentation mask and its parameters (the ``pigey/<cam>/...``
extras, see :mod:`services.vla_server.policy`) contributes the back-projected pixels of the
object's segment; the merged cloud (robot base frame) gives the object's footprint (an oriented
rectangle from the cloud's principal axes), its top height, and whether it is open at the top
(a container: its middle lies well below its rim). No simulator state is read.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from ..policy import EXTRA_PREFIX, SEGMENTS_KEY, extra_key

MIN_POINTS = 25
GRASP_BIN_M = 0.01  # resolution along the long axis when choosing where to grip
GRASP_HEIGHT_FRACTION = 0.75  # grip parts at least this fraction of the top height (not a thin blade)
HOLLOW_DEPTH_M = 0.025  # a middle this far below the top: open at the top (cup, bowl, basket)
RIM_BAND_M = 0.012  # points this close to the top count as the top (a rim, or a lid)


@dataclasses.dataclass(frozen=True)
class ObjectEstimate:
    """An object seen in the observation: base frame, metres and radians.

    ``centre``: (x, y) of the footprint's middle; ``top_z``: its highest point; ``yaw``: direction
    of the footprint's long axis; ``half_extents``: (long, short) half sizes of the footprint;
    ``hollow``: open at the top; ``points``: how many pixels saw it; ``grasp_xy`` /
    ``grasp_top_z``: the tallest part along the long axis nearest the middle, and its height.
    """

    label: str
    centre: np.ndarray
    top_z: float
    yaw: float
    half_extents: tuple[float, float]
    hollow: bool
    points: int
    bottom_z: float = 0.0  # its lowest point seen (above the table when held)
    grasp_xy: np.ndarray | None = None  # where to grip a solid object: its tallest part nearest the middle
    grasp_top_z: float | None = None  # the top height there


def segment_labels(obs: dict[str, Any]) -> dict[int, str]:
    """Segment id -> label from the ``pigey/segments`` extra (empty when the observation has none)."""
    raw = obs.get(SEGMENTS_KEY) or {}
    out = {}
    for key, label in raw.items():
        try:
            out[int(key)] = str(label)
        except (TypeError, ValueError):
            continue
    return out


def cameras_with_channels(obs: dict[str, Any]) -> list[str]:
    """Cameras whose depth, segmentation and parameters are all in the observation."""
    names = {k[len(EXTRA_PREFIX) :].split("/")[0] for k in obs if k.startswith(EXTRA_PREFIX) and k.count("/") == 2}
    channels = ("depth", "segmentation", "intrinsics", "camera_to_base")
    return sorted(n for n in names if all(extra_key(n, c) in obs for c in channels))


def segment_points(obs: dict[str, Any], segment_id: int, cameras: list[str] | None = None) -> np.ndarray:
    """(N, 3) base-frame points of ``segment_id`` seen by ``cameras`` (default: every camera with channels)."""
    clouds = []
    for cam in cameras if cameras is not None else cameras_with_channels(obs):
        seg = np.asarray(obs[extra_key(cam, "segmentation")])
        depth = np.asarray(obs[extra_key(cam, "depth")], dtype=np.float64)
        v, u = np.nonzero((seg == segment_id) & (depth > 0))
        if len(v) == 0:
            continue
        fx, fy, cx, cy = np.asarray(obs[extra_key(cam, "intrinsics")], dtype=np.float64)
        z = depth[v, u]
        cam_points = np.stack([(u + 0.5 - cx) * z / fx, (v + 0.5 - cy) * z / fy, z], axis=1)
        transform = np.asarray(obs[extra_key(cam, "camera_to_base")], dtype=np.float64)
        clouds.append(cam_points @ transform[:3, :3].T + transform[:3, 3])
    return np.concatenate(clouds) if clouds else np.zeros((0, 3))


def estimate(obs: dict[str, Any], segment_id: int, label: str = "") -> ObjectEstimate | None:
    """The object's footprint, height and openness, or None when fewer than MIN_POINTS pixels see it."""
    points = segment_points(obs, segment_id, [c for c in cameras_with_channels(obs) if c != "wrist"])
    if len(points) < MIN_POINTS:  # the exterior views miss it (occluded): try every view
        points = segment_points(obs, segment_id)
    if len(points) < MIN_POINTS:
        return None
    xy = points[:, :2]
    mean = xy.mean(axis=0)
    cov = np.cov((xy - mean).T)
    eigvals, eigvecs = np.linalg.eigh(cov)
    major = eigvecs[:, int(np.argmax(eigvals))]
    yaw = float(np.arctan2(major[1], major[0]))
    axes = np.array([[np.cos(yaw), np.sin(yaw)], [-np.sin(yaw), np.cos(yaw)]])  # rows: long, short axis
    local = (xy - mean) @ axes.T
    low, high = np.percentile(local, 1, axis=0), np.percentile(local, 99, axis=0)
    mid_local = (low + high) / 2
    centre = mean + mid_local @ axes
    half = (high - low) / 2
    top_z = float(np.percentile(points[:, 2], 98))
    hollow = top_z > HOLLOW_DEPTH_M + 0.01 and _open_at_the_top(points, xy, centre, top_z, float(min(half)))
    grasp_xy, grasp_top = centre, top_z
    if not hollow:  # grip where the object is tallest along its long axis, nearest its middle
        along = local[:, 0] - mid_local[0]
        bins = np.arange(-half[0], half[0] + 1e-9, GRASP_BIN_M)
        best = None
        for b in bins:
            inside = np.abs(along - b) < GRASP_BIN_M
            if np.count_nonzero(inside) < 5:
                continue
            local_top = float(np.percentile(points[inside, 2], 95))
            if local_top >= GRASP_HEIGHT_FRACTION * top_z and (best is None or abs(b) < abs(best[0])):
                best = (b, local_top)
        if best is not None:
            grasp_xy, grasp_top = centre + best[0] * axes[0], best[1]
    return ObjectEstimate(
        label=label,
        centre=centre,
        top_z=top_z,
        yaw=_wrap_half_pi(yaw),
        half_extents=(float(half[0]), float(half[1])),
        hollow=hollow,
        points=len(points),
        bottom_z=float(np.percentile(points[:, 2], 2)),
        grasp_xy=grasp_xy,
        grasp_top_z=grasp_top,
    )


def _open_at_the_top(points: np.ndarray, xy: np.ndarray, centre: np.ndarray, top_z: float, half_short: float) -> bool:
    """A container: its middle is seen well below its top, or its top is a ring around an unseen middle.

    The second test is for deep containers seen from the side (a cup's floor hides behind its
    rim): the highest points surround the middle (6 of 8 sectors) and none of them lies in it.
    A solid object's top covers its middle (or, for a doll's head, lies to one side).
    """
    radial = np.linalg.norm(xy - centre, axis=1)
    inner = max(0.45 * half_short, 0.006)
    middle = radial < inner
    if np.count_nonzero(middle) >= 5 and float(np.median(points[middle, 2])) < top_z - HOLLOW_DEPTH_M:
        return True
    band = points[:, 2] > top_z - RIM_BAND_M
    if np.count_nonzero(band & middle) > 2 or np.count_nonzero(band) < 20:
        return False
    rel = xy[band & ~middle] - centre
    sectors = {int(a) for a in ((np.arctan2(rel[:, 1], rel[:, 0]) + np.pi) // (np.pi / 4)) % 8}
    return len(sectors) >= 6


def _wrap_half_pi(angle: float) -> float:
    """An axis direction in (-pi/2, pi/2] (an axis and its opposite are the same)."""
    return float((angle + np.pi / 2) % np.pi - np.pi / 2)
