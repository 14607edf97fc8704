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
from pigey_protocol.frames import quaternion_matrix
from pigey_protocol.messages.perception import Detection

from .collision import Box

# Words that name open containers (grasped by the rim, filled from above).
HOLLOW_WORDS = frozenset({"cup", "mug", "bowl", "basket", "bin", "pot", "jar", "glass", "tray"})
BOX_SAMPLE_STEP_M = 0.01
RIM_BAND_M = 0.012  # points this close below the top make up a container's rim
WALL_SECTORS = 16
WALL_THICKNESS_M = 0.02  # modelled walls: the real 5 mm plus room for a flared (bowl) wall
FLOOR_THICKNESS_M = 0.008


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

    def words(self) -> set[str]:
        return set(re.findall(r"[a-z]+", self.label.lower()))

    @property
    def named_hollow(self) -> bool:
        return bool(self.words() & HOLLOW_WORDS)

    def looks_hollow(self) -> bool:
        """Open at the top (a cup, a bowl, a basket): its top is a rim around nothing.

        The points decide when there are any (names drift: a detector may call a bottle a "jar");
        only a detection without points is judged by its name. Geometrically: the points within
        12 mm of the top form a ring — spread all around the
        centre, none near it — on an object at least 3 cm tall and 6 cm across. A closed top
        (a box, a tape roll, a cover with a knob) or a top that is one end of the object (a
        doll's head) is not a ring.
        """
        if not self.points_measured or len(self.points) < 20:
            return self.named_hollow  # no geometry to judge by: the name is all there is
        top = self.top_z
        if top - self.bottom_z < 0.03:
            return False
        near_top = self.points[self.points[:, 2] > top - 0.012, :2]
        if len(near_top) < 12:
            return False
        xy = near_top - (near_top.min(axis=0) + near_top.max(axis=0)) / 2  # the rim's own centre
        radius = np.linalg.norm(xy, axis=1)
        rim = float(np.percentile(radius, 90))
        if rim < 0.03:
            return False
        inner = int(np.sum(radius < 0.5 * rim))
        outer = radius > 0.7 * rim
        bearings = np.arctan2(xy[outer, 1], xy[outer, 0])
        sectors = len(np.unique(np.floor((bearings + np.pi) / (np.pi / 4)).astype(int) % 8))
        return inner <= 0.03 * len(near_top) and sectors >= 6

    def rim_centre(self) -> np.ndarray:
        """(2,) centre of the points near the top (a container's opening), base frame."""
        near_top = self.points[self.points[:, 2] > self.top_z - RIM_BAND_M, :2]
        if len(near_top) == 0:
            return self.centre[:2].copy()
        return (near_top.min(axis=0) + near_top.max(axis=0)) / 2

    def obstacles(self, table_z: float = 0.0) -> list[Box]:
        """Boxes the planner avoids: an open container as its walls and floor, anything else as one box."""
        if self.looks_hollow():
            walls = self.open_container(table_z)
            if walls:
                return walls
        return [self.obstacle(table_z)]

    def open_container(self, table_z: float = 0.0) -> list[Box]:
        """A hollow object as a floor and a ring of wall boxes along its rim (empty if the rim is unseen).

        Around the rim centre, each of WALL_SECTORS bearings gets a wall box at the outermost rim
        point seen there (or the median rim radius when none is), aligned with the wall's local
        normal, long enough to overlap its neighbours, from the floor to the top.
        """
        top = self.top_z
        bottom = min(self.bottom_z, table_z) if self.bottom_z < table_z + 0.03 else self.bottom_z
        rim = self.points[self.points[:, 2] > top - RIM_BAND_M, :2]
        if len(rim) < 8:
            return []
        centre = self.rim_centre()
        rel = rim - centre
        radius = np.linalg.norm(rel, axis=1)
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        width = 2 * np.pi / WALL_SECTORS
        radii = []
        for k in range(WALL_SECTORS):
            sector = np.abs(wrap_angle(bearing - (-np.pi + k * width))) < width * 0.75
            radii.append(float(radius[sector].max()) if sector.any() else np.nan)
        radii = np.array(radii)
        if np.all(np.isnan(radii)):
            return []
        radii[np.isnan(radii)] = np.nanmedian(radii)
        points = [
            centre + r * np.array([np.cos(-np.pi + k * width), np.sin(-np.pi + k * width)]) for k, r in enumerate(radii)
        ]
        height = top - bottom
        boxes = []
        for k, point in enumerate(points):
            local = rim[np.linalg.norm(rim - point, axis=1) < 0.025]
            normal = wall_normal(local, point - centre)
            tangent = np.array([-normal[1], normal[0]])
            reach = max(
                abs(np.dot(points[k - 1] - point, tangent)), abs(np.dot(points[(k + 1) % len(points)] - point, tangent))
            )
            half = np.array([WALL_THICKNESS_M / 2, reach / 2 + 0.006, height / 2])
            middle = point - normal * WALL_THICKNESS_M / 2
            rotation = np.array([[normal[0], tangent[0], 0.0], [normal[1], tangent[1], 0.0], [0.0, 0.0, 1.0]])
            boxes.append(Box(self.label, np.array([middle[0], middle[1], bottom + height / 2]), half, rotation))
        inner = max(0.01, float(np.min(radii)) - WALL_THICKNESS_M)
        floor_half = np.array([inner, inner, FLOOR_THICKNESS_M / 2])
        boxes.append(Box(self.label, np.array([centre[0], centre[1], bottom + FLOOR_THICKNESS_M / 2]), floor_half))
        return boxes

    def floor_z(self, table_z: float = 0.0) -> float:
        """Height of an open container's inner floor (its bottom plus a floor's thickness)."""
        bottom = min(self.bottom_z, table_z) if self.bottom_z < table_z + 0.03 else self.bottom_z
        return bottom + FLOOR_THICKNESS_M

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


def wrap_angle(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2 * np.pi) - np.pi


def wall_normal(local_xy: np.ndarray, radial: np.ndarray) -> np.ndarray:
    """Unit normal (2,) of the wall through ``local_xy`` points, pointing along ``radial``."""
    radial = radial / (np.linalg.norm(radial) or 1.0)
    if len(local_xy) < 3:
        return radial
    centred = local_xy - local_xy.mean(axis=0)
    _, values, vectors = np.linalg.svd(centred, full_matrices=False)
    if values[0] < 1e-4 or (len(values) > 1 and values[1] > 0.6 * values[0]):
        return radial  # no clear wall direction (a curved rim seen sparsely)
    tangent = vectors[0]
    normal = np.array([-tangent[1], tangent[0]])
    if np.dot(normal, radial) < 0:
        normal = -normal
    # On a round rim the radial direction is the normal; blend towards it to absorb noise.
    blended = normal + 0.5 * radial
    return blended / np.linalg.norm(blended)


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
        return [b for label, o in self.objects.items() if label not in exclude for b in o.obstacles(self.table_z)]

    def others(self, label: str) -> list[ObjectModel]:
        return [o for name, o in self.objects.items() if name != label]
