"""Seeded placement: where every object of a scene starts, and the state before physics."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .geometry import bounds, effective_radius
from .objects import OBJECT_KINDS
from .predicates import TABLE_ID, BodySnapshot, WorldSnapshot
from .schema import PLACEMENT_RESTARTS, PLACEMENT_TRIES, ObjectSpec, Placement, SceneError, SceneSpec


def place(scene: SceneSpec, seed: int) -> list[Placement]:
    """Poses for every object, in scene order. Fixed poses are used as given; ``region`` objects are
    sampled with ``numpy.random.default_rng(seed)`` (uniform x, y, yaw), rejecting samples whose
    footprint circle leaves the table or overlaps any other table-resting object's (no tolerance).
    Same scene and seed give the same placements. Raises :class:`SceneError` naming the object if
    no pose is found in PLACEMENT_RESTARTS x PLACEMENT_TRIES samples."""
    rng = np.random.default_rng(seed)
    table = scene.table
    resting = [o for o in scene.objects if o.on is None and o.under is None]
    fixed = [(o.pose.x, o.pose.y, effective_radius(scene, o)) for o in resting if o.region is None]
    sampled: dict[str, tuple[float, float, float]] = {}
    failed: ObjectSpec | None = None
    for _ in range(PLACEMENT_RESTARTS):
        sampled, failed = {}, None
        taken = list(fixed)
        for obj in (o for o in resting if o.region is not None):
            r = effective_radius(scene, obj)
            for _ in range(PLACEMENT_TRIES):
                x, y = rng.uniform(*obj.region.x), rng.uniform(*obj.region.y)
                yaw = _wrap(math.radians(rng.uniform(*obj.region.yaw_deg)))
                if table.contains_circle(x, y, r) and all(
                    math.dist((x, y), (tx, ty)) >= r + tr for tx, ty, tr in taken
                ):
                    sampled[obj.id] = (float(x), float(y), yaw)
                    taken.append((x, y, r))
                    break
            else:
                failed = obj
                break
        if failed is None:
            break
    if failed is not None:
        raise SceneError(
            f"scene {scene.name!r}: could not place {failed.id!r} "
            f"(footprint radius {effective_radius(scene, failed):.3f} m) "
            f"in region x {list(failed.region.x)}, y {list(failed.region.y)} without overlaps after "
            f"{PLACEMENT_RESTARTS * PLACEMENT_TRIES} samples; widen the region or remove objects near it"
        )
    by_id = {o.id: o for o in scene.objects}
    poses: dict[str, tuple[float, float, float, float]] = {}

    def pose_of(obj: ObjectSpec) -> tuple[float, float, float, float]:
        if obj.id not in poses:
            if obj.region is not None:
                x, y, yaw = sampled[obj.id]
                poses[obj.id] = (x, y, 0.0, yaw)
            elif obj.under is not None:
                cx, cy, _, cyaw = pose_of(by_id[obj.under])
                poses[obj.id] = (cx, cy, 0.0, _wrap(cyaw + math.radians(obj.pose.yaw_deg)))
            elif obj.on is not None:
                support = by_id[obj.on]
                sx, sy, sz, _ = pose_of(support)
                x, y = (sx, sy) if obj.pose.x is None else (obj.pose.x, obj.pose.y)
                poses[obj.id] = (x, y, sz + support.height_m, _wrap(math.radians(obj.pose.yaw_deg)))
            else:
                poses[obj.id] = (obj.pose.x, obj.pose.y, 0.0, _wrap(math.radians(obj.pose.yaw_deg)))
        return poses[obj.id]

    out = []
    for obj in scene.objects:
        x, y, z, yaw = pose_of(obj)
        out.append(Placement(obj.id, obj.kind, obj.label, obj.colour, obj.size, x, y, z, yaw, obj.on, obj.under))
    return out


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def initial_snapshot(placements: Sequence[Placement], time_s: float = 0.0) -> WorldSnapshot:
    """An approximate :class:`WorldSnapshot` of placements before physics: each aabb is the kind's
    box rotated by yaw, and contacts are each object with its support (``on``) or the table. For
    tests and dry runs; the simulator reports the settled state."""
    bodies = {}
    contacts = []
    for p in placements:
        kind = OBJECT_KINDS[p.kind]
        lo, hi = bounds(p.kind, p.size)
        c, s = math.cos(p.yaw), math.sin(p.yaw)
        corners = [(c * x - s * y + p.x, s * x + c * y + p.y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
        xs, ys = zip(*corners, strict=True)
        bodies[p.id] = BodySnapshot(
            p.id,
            p.kind,
            (p.x, p.y, p.z),
            p.yaw,
            (min(xs), min(ys), p.z + lo[2]),
            (max(xs), max(ys), p.z + hi[2]),
            kind.container,
            kind.flat,
        )
        contacts.append((p.id, p.on or TABLE_ID))
    return WorldSnapshot(time_s, bodies, frozenset(frozenset(c) for c in contacts))
