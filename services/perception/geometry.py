"""Detector-independent geometry: masked depth -> points in the base frame -> object box.

Conventions: camera frames are OpenCV optical frames (x right, y down, z forward), pixel
centres at (u + 0.5, v + 0.5), depth in metres along the optical axis (0 = unknown); all
outputs in the robot base frame, metres. An object's box is oriented about z only (objects rest
on a support): yaw from the principal axis of its points in x-y, extents along the box axes
(long axis first), its bottom snapped to the table plane when the lowest visible point is near it
(the underside is never visible).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pigey_protocol.frames import quaternion_matrix
from pigey_protocol.messages.common import CameraFrame, Pose

TABLE_SNAP_M = 0.03  # a lowest visible point this close to the table plane: the object rests on it
EXTENT_PERCENTILE = 0.5  # trim this percentile at each end of every box axis (flying pixels)
VOXEL_M = 0.006  # points summary: one point per voxel
MAX_SUMMARY_POINTS = 600
OCCLUDER_MARGIN_M = 0.01  # a pixel this much nearer than the object's box occludes it


def pose_matrix(pose: Pose) -> tuple[np.ndarray, np.ndarray]:
    """(R (3, 3), t (3,)) of a pose."""
    return quaternion_matrix(pose.quaternion_wxyz), np.asarray(pose.position, dtype=np.float64)


@dataclasses.dataclass(frozen=True)
class MaskCrop:
    """A mask cut to its bounding box plus a one-pixel margin: ``sub`` covers rows y0:y1, cols x0:x1.

    Perception works on crops: a 320x240 image holds many small objects, and scanning the whole
    image once per object per step dominated the cost.
    """

    y0: int
    y1: int
    x0: int
    x1: int
    sub: np.ndarray  # (y1 - y0, x1 - x0) bool
    count: int
    bbox: tuple[int, int, int, int]  # (x0, y0, x1, y1) of the mask itself, exclusive ends

    @classmethod
    def of(cls, mask: np.ndarray) -> MaskCrop | None:
        rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
        if len(rows) == 0:
            return None
        h, w = mask.shape
        y0, y1 = max(0, rows[0] - 1), min(h, rows[-1] + 2)
        x0, x1 = max(0, cols[0] - 1), min(w, cols[-1] + 2)
        sub = mask[y0:y1, x0:x1]
        return cls(
            int(y0),
            int(y1),
            int(x0),
            int(x1),
            sub,
            int(sub.sum()),
            (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1),
        )

    def window(self, image: np.ndarray) -> np.ndarray:
        return image[self.y0 : self.y1, self.x0 : self.x1]

    def contains(self, v: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Whether full-image pixels (v, u) belong to the mask."""
        inside = (v >= self.y0) & (v < self.y1) & (u >= self.x0) & (u < self.x1)
        out = np.zeros(len(v), dtype=bool)
        out[inside] = self.sub[v[inside] - self.y0, u[inside] - self.x0]
        return out


def back_project(frame: CameraFrame, crop: MaskCrop, sub: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Base-frame points (N, 3) of the crop's pixels with known depth, and their RGB (N, 3) uint8.

    ``sub`` replaces the crop's own mask (same window), e.g. an eroded one.
    """
    assert frame.depth is not None
    depth = crop.window(frame.depth)
    sv, su = np.nonzero((crop.sub if sub is None else sub) & (depth > 0))
    v, u = sv + crop.y0, su + crop.x0
    z = depth[sv, su].astype(np.float64)
    k = frame.intrinsics
    cam = np.stack([(u + 0.5 - k.cx) * z / k.fx, (v + 0.5 - k.cy) * z / k.fy, z], axis=1)
    rot, t = pose_matrix(frame.camera_to_base)
    return cam @ rot.T + t, frame.rgb[v, u]


def pixel_heights(frame: CameraFrame) -> np.ndarray:
    """(H, W) base-frame z of every pixel (meaningless where depth is 0)."""
    assert frame.depth is not None
    h, w = frame.depth.shape
    k = frame.intrinsics
    rot, t = pose_matrix(frame.camera_to_base)
    u = (np.arange(w) + 0.5 - k.cx) / k.fx
    v = (np.arange(h) + 0.5 - k.cy) / k.fy
    # z_base = t_z + depth * (R[2,0] * u + R[2,1] * v + R[2,2])
    ray_z = rot[2, 0] * u[None, :] + rot[2, 1] * v[:, None] + rot[2, 2]
    return t[2] + frame.depth * ray_z


def erode(mask: np.ndarray) -> np.ndarray:
    """One-pixel 4-neighbour erosion (drops boundary pixels, where real depth is least reliable)."""
    out = mask.copy()
    out[1:, :] &= mask[:-1, :]
    out[:-1, :] &= mask[1:, :]
    out[:, 1:] &= mask[:, :-1]
    out[:, :-1] &= mask[:, 1:]
    return out


@dataclasses.dataclass(frozen=True)
class ObjectBox:
    """An object's oriented box in the base frame: centre, full extents (long axis first), yaw."""

    centre_m: np.ndarray  # (3,)
    extents_m: np.ndarray  # (3,)
    yaw_rad: float  # of the box's first axis about z, in [-pi/2, pi/2)

    @property
    def quaternion_wxyz(self) -> tuple[float, float, float, float]:
        return (math.cos(self.yaw_rad / 2), 0.0, 0.0, math.sin(self.yaw_rad / 2))

    def corners(self) -> np.ndarray:
        """(8, 3) corners."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        signs = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])
        return (signs * self.extents_m) @ rot.T + self.centre_m


def fit_box(points: np.ndarray, table_z_m: float = 0.0) -> ObjectBox:
    """The z-oriented box of (N, 3) surface points (N >= 1)."""
    xy = points[:, :2]
    mean_xy = xy.mean(axis=0)
    yaw = 0.0
    if len(points) >= 3:
        cov = np.cov((xy - mean_xy).T)
        evals, evecs = np.linalg.eigh(cov)
        major = evecs[:, int(np.argmax(evals))]
        if evals.max() > 1.2 * max(evals.min(), 1e-12):  # a clear long axis; round things keep yaw 0
            yaw = math.atan2(major[1], major[0])
    yaw = (yaw + math.pi / 2) % math.pi - math.pi / 2  # (-pi/2, pi/2]
    c, s = math.cos(yaw), math.sin(yaw)
    local_x = (xy - mean_xy) @ np.array([c, s])
    local_y = (xy - mean_xy) @ np.array([-s, c])
    lo_q, hi_q = EXTENT_PERCENTILE, 100 - EXTENT_PERCENTILE
    x0, x1 = np.percentile(local_x, [lo_q, hi_q])
    y0, y1 = np.percentile(local_y, [lo_q, hi_q])
    z0, z1 = np.percentile(points[:, 2], [lo_q, hi_q])
    z0 = min(z0, points[:, 2].min())
    if z0 - table_z_m < TABLE_SNAP_M:
        z0 = table_z_m
    z1 = max(z1, z0 + 1e-3)
    extents = np.array([x1 - x0, y1 - y0, z1 - z0])
    centre_local = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    centre_xy = mean_xy + centre_local[0] * np.array([c, s]) + centre_local[1] * np.array([-s, c])
    if extents[1] > extents[0]:  # long axis first
        extents[[0, 1]] = extents[[1, 0]]
        yaw = (yaw + math.pi) % math.pi - math.pi / 2
    return ObjectBox(np.array([centre_xy[0], centre_xy[1], (z0 + z1) / 2]), extents, float(yaw))


def summarise_points(points: np.ndarray, voxel_m: float = VOXEL_M, limit: int = MAX_SUMMARY_POINTS) -> np.ndarray:
    """One point per occupied voxel (the mean), then at most ``limit`` of them, deterministically."""
    if len(points) == 0:
        return np.zeros((0, 3), np.float32)
    cells = np.floor(points / voxel_m).astype(np.int64)
    cells -= cells.min(axis=0)
    span = cells.max(axis=0) + 1
    keys = (cells[:, 0] * span[1] + cells[:, 1]) * span[2] + cells[:, 2]  # one int per voxel: a 1-D sort
    _, inverse, counts = np.unique(keys, return_inverse=True, return_counts=True)
    sums = np.zeros((len(counts), 3))
    np.add.at(sums, inverse, points)
    summary = sums / counts[:, None]
    if len(summary) > limit:
        summary = summary[np.linspace(0, len(summary) - 1, limit).astype(int)]
    return summary.astype(np.float32)


def project(frame: CameraFrame, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates (N, 2) (u, v, continuous) and depths (N,) of base-frame points."""
    rot, t = pose_matrix(frame.camera_to_base)
    cam = (points - t) @ rot
    z = cam[:, 2]
    k = frame.intrinsics
    safe = np.where(z > 1e-6, z, 1e-6)
    return np.stack([cam[:, 0] * k.fx / safe + k.cx, cam[:, 1] * k.fy / safe + k.cy], axis=1), z


def visible_fraction(frame: CameraFrame, crop: MaskCrop, box: ObjectBox) -> float | None:
    """Of the object's expected silhouette in this camera, the fraction not hidden by something nearer.

    The silhouette is the box's projected convex hull; a pixel in it is *occluded* when it is not
    the object's and its depth is nearer than the box's nearest corner (something in front); see
    also :func:`occluded_contour_share`. ``None`` when this camera cannot judge: the box is behind
    it or partly outside its image.
    """
    assert frame.depth is not None
    uv, z = project(frame, box.corners())
    if np.any(z <= 0.05):
        return None
    hull = _convex_hull(uv)
    h, w = frame.depth.shape
    u0, v0 = np.floor(uv.min(axis=0)).astype(int)
    u1, v1 = np.ceil(uv.max(axis=0)).astype(int)
    uu, vv = np.meshgrid(np.arange(u0, u1 + 1) + 0.5, np.arange(v0, v1 + 1) + 0.5)
    inside = _inside_convex(hull, uu.ravel(), vv.ravel())
    ui, vi = (uu.ravel()[inside] - 0.5).astype(int), (vv.ravel()[inside] - 0.5).astype(int)
    in_image = (ui >= 0) & (ui < w) & (vi >= 0) & (vi < h)
    if not in_image.all():
        return None
    mine = crop.contains(vi, ui)
    depth = frame.depth[vi, ui]
    nearer = (~mine) & (depth > 0) & (depth < z.min() - OCCLUDER_MARGIN_M)
    visible = int(mine.sum())
    hidden = int(nearer.sum())
    if visible + hidden == 0:
        return 0.0
    return min(visible / (visible + hidden), 1.0 - occluded_contour_share(crop.window(frame.depth), crop.sub))


def occluded_contour_share(depth: np.ndarray, mask: np.ndarray) -> float:
    """Share of the mask's contour where something nearer than the object cuts it off.

    A box fitted to the visible points shrinks with the part hidden from every camera, so the
    silhouette test alone cannot see it; an occluding edge along the contour still shows it.
    """
    h, w = mask.shape
    boundary = mask & ~erode(mask)
    v, u = np.nonzero(boundary)
    if len(v) == 0:
        return 0.0
    own = depth[v, u]
    occluded = np.zeros(len(v), dtype=bool)
    for dv, du in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        nv, nu = np.clip(v + dv, 0, h - 1), np.clip(u + du, 0, w - 1)
        other = depth[nv, nu]
        occluded |= (~mask[nv, nu]) & (other > 0) & (other < own - OCCLUDER_MARGIN_M)
    return float(occluded.mean())


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull (monotone chain) of (N, 2) points."""
    pts = sorted(map(tuple, points.tolist()))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def _inside_convex(hull: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    inside = np.ones(len(u), dtype=bool)
    n = len(hull)
    if n < 3:
        return np.zeros(len(u), dtype=bool)
    for i in range(n):
        (x0, y0), (x1, y1) = hull[i], hull[(i + 1) % n]
        inside &= (x1 - x0) * (v - y0) - (y1 - y0) * (u - x0) >= 0
    return inside
