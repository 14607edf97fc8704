"""From per-camera instance masks to physical objects with measured geometry and colour."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from pigey_protocol.messages.common import CameraFrame, Observation
from pigey_protocol.messages.perception import BoundingBox

from .attributes import NOMINAL_TABLE_V, colour_name
from .detector import InstanceMask
from .geometry import (
    MaskCrop,
    ObjectBox,
    back_project,
    erode,
    fit_box,
    pixel_heights,
    summarise_points,
    visible_fraction,
)

SAME_OBJECT_M = 0.05  # keyless masks with the same phrase whose centroids are this close: one object
MIN_POINTS = 8  # fewer 3-D points than this over all cameras: not a detection
ERODE_MIN_PIXELS = 60  # masks at least this big lose their boundary pixels before back-projection


@dataclasses.dataclass
class PerceivedObject:
    """One physical object as perception measured it (base frame, metres)."""

    phrase: str
    instance_key: str | None
    box: ObjectBox
    colour: str | None
    bboxes: dict[str, BoundingBox]
    visible_fraction: float
    score: float
    points_m: np.ndarray  # (N, 3) float32 summary
    pixel_count: int


@dataclasses.dataclass
class _Group:
    phrase: str
    key: str | None
    masks: list[tuple[str, MaskCrop, float]] = dataclasses.field(default_factory=list)  # (camera, crop, score)
    points: list[np.ndarray] = dataclasses.field(default_factory=list)
    colours: list[np.ndarray] = dataclasses.field(default_factory=list)
    references: list[np.ndarray] = dataclasses.field(default_factory=list)  # table brightness per pixel

    def centroid(self) -> np.ndarray:
        return np.concatenate(self.points).mean(axis=0)


def measure(observation: Observation, masks: Sequence[InstanceMask], table_z_m: float = 0.0) -> list[PerceivedObject]:
    """Fuse ``masks`` across cameras into objects and measure each from depth and colour."""
    groups: list[_Group] = []
    by_key: dict[str, _Group] = {}
    crops = [(m, MaskCrop.of(m.mask.astype(bool))) for m in masks]
    crops = [(m, c) for m, c in crops if c is not None]
    tables = {
        camera: TableView(observation.cameras[camera], [m.mask for m, _ in crops if m.camera == camera], table_z_m)
        for camera in {m.camera for m, _ in crops}
    }
    for m, crop in crops:
        frame = observation.cameras[m.camera]
        points, _ = back_project(frame, crop, erode(crop.sub) if crop.count >= ERODE_MIN_PIXELS else None)
        if len(points) == 0:
            continue
        group = by_key.get(m.instance_key) if m.instance_key else _nearest(groups, m.phrase, points)
        if group is None:
            group = _Group(m.phrase, m.instance_key)
            groups.append(group)
            if m.instance_key:
                by_key[m.instance_key] = group
        group.masks.append((m.camera, crop, m.score))
        group.points.append(points)
        group.colours.append(crop.window(frame.rgb)[crop.sub])
        group.references.append(np.full(crop.count, tables[m.camera].brightness_near(crop), np.float32))
    out = []
    for g in groups:
        points = np.concatenate(g.points)
        if len(points) < MIN_POINTS:
            continue
        box = fit_box(points, table_z_m)
        judged = [(visible_fraction(observation.cameras[cam], crop, box), crop.count) for cam, crop, _ in g.masks]
        judged = [(f, n) for f, n in judged if f is not None]
        out.append(
            PerceivedObject(
                phrase=g.phrase,
                instance_key=g.key,
                box=box,
                colour=colour_name(np.concatenate(g.colours), np.concatenate(g.references)),
                bboxes={cam: _bbox(crop) for cam, crop, _ in g.masks},
                visible_fraction=_pixel_weighted(judged),
                score=float(max(score for _, _, score in g.masks)),
                points_m=summarise_points(points),
                pixel_count=sum(crop.count for _, crop, _ in g.masks),
            )
        )
    return out


class TableView:
    """The bare table in one camera image: pixels at the table plane that belong to no object.

    Its brightness next to an object is the reference that colour naming judges grey levels by.
    """

    NEAR_TABLE_M = 0.008
    RING_FRACTION = 0.3  # the ring around an object's box: this fraction of the box, plus RING_PIXELS
    RING_PIXELS = 8
    MIN_PIXELS = 20

    def __init__(self, frame: CameraFrame, object_masks: list[np.ndarray], table_z_m: float) -> None:
        assert frame.depth is not None
        self.value = frame.rgb.max(axis=2).astype(np.float32) / 255.0
        heights = pixel_heights(frame)
        table = (frame.depth > 0) & (np.abs(heights - table_z_m) < self.NEAR_TABLE_M)
        for mask in object_masks:
            table &= ~mask
        self.table = table
        self._overall: float | None = None

    @property
    def overall(self) -> float:
        """The table's median brightness over the whole image (every 5th table pixel)."""
        if self._overall is None:
            values = self.value[self.table][::5]
            self._overall = float(np.median(values)) if len(values) >= self.MIN_PIXELS else NOMINAL_TABLE_V
        return self._overall

    def brightness_near(self, crop: MaskCrop) -> float:
        bx0, by0, bx1, by1 = crop.bbox
        h, w = self.table.shape
        pv = int((by1 - by0) * self.RING_FRACTION) + self.RING_PIXELS
        pu = int((bx1 - bx0) * self.RING_FRACTION) + self.RING_PIXELS
        y0, y1, x0, x1 = max(0, by0 - pv), min(h, by1 + pv), max(0, bx0 - pu), min(w, bx1 + pu)
        ring = self.table[y0:y1, x0:x1]
        if ring.sum() < self.MIN_PIXELS:
            return self.overall
        return float(np.median(self.value[y0:y1, x0:x1][ring]))


def _pixel_weighted(judged: list[tuple[float, int]]) -> float:
    """Visible fraction over the cameras that could judge it, weighted by the pixels each saw."""
    if not judged:
        return 1.0
    total = sum(n for _, n in judged)
    return float(np.clip(sum(f * n for f, n in judged) / max(total, 1), 0.0, 1.0))


def _nearest(groups: list[_Group], phrase: str, points: np.ndarray) -> _Group | None:
    """The keyless group with this phrase that these points belong to, if any.

    Two views of one object see different sides, so their centroids differ by up to about half
    the object's size: the merge radius grows with the smaller of the two footprints.
    """
    centre = points.mean(axis=0)
    size = _footprint(points)
    best, best_d = None, float("inf")
    for g in groups:
        if g.key is None and g.phrase == phrase:
            d = float(np.linalg.norm(g.centroid() - centre))
            radius = max(SAME_OBJECT_M, 0.5 * min(size, _footprint(np.concatenate(g.points))))
            if d < radius and d < best_d:
                best, best_d = g, d
    return best


def _footprint(points: np.ndarray) -> float:
    """Largest x-y spread of points (robust to a few stray ones), metres."""
    lo, hi = np.percentile(points[:, :2], [5, 95], axis=0)
    return float(np.max(hi - lo))


def _bbox(crop: MaskCrop) -> BoundingBox:
    x0, y0, x1, y1 = crop.bbox
    return BoundingBox(x0=x0, y0=y0, x1=x1, y1=y1)
