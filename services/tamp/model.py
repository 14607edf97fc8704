"""The planning model: what TAMP knows about the scene, built only from perceived detections.

Each :class:`~pigey_protocol.messages.perception.Detection` becomes an :class:`ObjectModel`:
its oriented box (centre, half extents, rotation) and surface points (the detection's
``points_m``, or points sampled on its box when the detector gave none). Obstacle boxes reach
down to the table: a camera does not see an object's underside, and whatever is below a seen
surface is in the way too. Units: metres, base frame.
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np
from pigey_protocol.messages.perception import Detection

from .collision import Box

# Words that name open containers (grasped by the rim, filled from above).
HOLLOW_WORDS = frozenset({"cup", "mug", "bowl", "basket", "bin", "pot", "jar", "glass", "tray"})
FLAT_WORDS = frozenset({"plate", "dish", "saucer", "board", "mat", "coaster"})
BOX_SAMPLE_STEP_M = 0.01


@dataclasses.dataclass(frozen=True)
class ObjectModel:
    """One perceived object. ``points`` (N, 3) are surface points in the base frame."""

    label: str
    centre: np.ndarray  # (3,)
    half_extents: np.ndarray  # (3,)
    rotation: np.ndarray  # (3, 3) box axes as columns
    points: np.ndarray  # (N, 3)
    points_measured: bool  # False: sampled on the box because the detection had none

    @property
    def top_z(self) -> float:
        return float(np.max(self.points[:, 2]))

    @property
    def bottom_z(self) -> float:
        return float(min(np.min(self.points[:, 2]), self.centre[2] - self._vertical_half()))

    def _vertical_half(self) -> float:
        return float(np.sum(np.abs(self.rotation[2, :]) * self.half_extents))

    @property
    def footprint_half(self) -> np.ndarray:
        """Half sizes (2,) of the horizontal footprint along the world x and y axes."""
        return np.array([np.sum(np.abs(self.rotation[i, :]) * self.half_extents) for i in (0, 1)])

    def words(self) -> set[str]:
        return set(re.findall(r"[a-z]+", self.label.lower()))

    @property
    def named_hollow(self) -> bool:
        return bool(self.words() & HOLLOW_WORDS)

    @property
    def named_flat(self) -> bool:
        return bool(self.words() & FLAT_WORDS)

    def looks_hollow(self) -> bool:
        """Open at the top: points high on the rim and, inside the rim, points well below it."""
        if self.named_hollow:
            return True
        if not self.points_measured or len(self.points) < 20:
            return False
        top = self.top_z
        height = top - self.bottom_z
        if height < 0.03:
            return False
        xy = self.points[:, :2] - self.centre[:2]
        radius = np.linalg.norm(xy, axis=1)
        rim = self.points[:, 2] > top - 0.01
        if rim.sum() < 5:
            return False
        rim_radius = np.median(radius[rim])
        inside = radius < 0.6 * rim_radius
        return bool(rim_radius > 0.03 and inside.any() and np.max(self.points[inside, 2]) < top - 0.5 * height)

    def obstacle(self, table_z: float = 0.0) -> Box:
        """The box the planner avoids: the detection's box and points, extended down to the table."""
        local = (self.points - self.centre) @ self.rotation  # (N, 3) in the box frame
        lo = np.minimum(local.min(axis=0), -self.half_extents)
        hi = np.maximum(local.max(axis=0), self.half_extents)
        up = self.rotation[2, 2]
        if abs(up) > 0.99:  # upright box: its z axis is the world's (or its opposite)
            table_local = (table_z - self.centre[2]) * np.sign(up)
            if up > 0:
                lo[2] = min(lo[2], table_local)
            else:
                hi[2] = max(hi[2], table_local)
            centre = self.centre + self.rotation @ ((lo + hi) / 2)
            return Box(self.label, centre, (hi - lo) / 2, self.rotation)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        world = corners @ self.rotation.T + self.centre
        w_lo, w_hi = world.min(axis=0), world.max(axis=0)
        w_lo[2] = min(w_lo[2], table_z)
        return Box(self.label, (w_lo + w_hi) / 2, (w_hi - w_lo) / 2, np.eye(3))


def quaternion_matrix(wxyz) -> np.ndarray:
    w, x, y, z = (float(v) for v in wxyz)
    n = np.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _box_surface_points(centre: np.ndarray, half: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Points on the top and the four sides of a box, about BOX_SAMPLE_STEP_M apart."""
    axes = [np.linspace(-h, h, max(2, int(np.ceil(2 * h / BOX_SAMPLE_STEP_M)) + 1)) for h in half]
    faces = []
    gx, gy = np.meshgrid(axes[0], axes[1], indexing="ij")
    faces.append(np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, half[2])]))
    for axis, other in ((0, 1), (1, 0)):
        ga, gz = np.meshgrid(axes[other], axes[2], indexing="ij")
        for sign in (-1.0, 1.0):
            pts = np.zeros((ga.size, 3))
            pts[:, axis] = sign * half[axis]
            pts[:, other] = ga.ravel()
            pts[:, 2] = gz.ravel()
            faces.append(pts)
    local = np.concatenate(faces)
    return local @ rotation.T + centre


def object_model(detection: Detection) -> ObjectModel:
    centre = np.asarray(detection.centroid_m, dtype=float)
    half = np.asarray(detection.extents_m, dtype=float) / 2
    rotation = quaternion_matrix(detection.orientation_wxyz)
    points = detection.points_m
    measured = points is not None and len(points) >= 10
    if measured:
        pts = np.asarray(points, dtype=float)
    else:
        pts = _box_surface_points(centre, half, rotation)
    return ObjectModel(detection.label, centre, half, rotation, pts, measured)


@dataclasses.dataclass(frozen=True)
class SceneModel:
    """All perceived objects by label."""

    objects: dict[str, ObjectModel]
    table_z: float = 0.0

    @classmethod
    def from_detections(cls, detections: list[Detection], table_z: float = 0.0) -> SceneModel:
        return cls({d.label: object_model(d) for d in detections}, table_z)

    def obstacles(self, *, exclude: tuple[str, ...] = ()) -> list[Box]:
        return [o.obstacle(self.table_z) for label, o in self.objects.items() if label not in exclude]

    def others(self, label: str) -> list[ObjectModel]:
        return [o for name, o in self.objects.items() if name != label]
