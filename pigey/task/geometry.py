"""Per-kind geometry the validator and the placement sampler share (cached per kind and size).

Metres and radians; an object's origin is the centre of its footprint at its base.
"""

from __future__ import annotations

import functools
import math
from typing import TYPE_CHECKING

import numpy as np

from .objects import OBJECT_KINDS, WALL, euler_to_matrix

if TYPE_CHECKING:
    from .schema import ObjectSpec, SceneSpec


@functools.cache
def footprint_radius(kind: str, size: str) -> float:
    return OBJECT_KINDS[kind].footprint_radius_m(size)


@functools.cache
def height(kind: str, size: str) -> float:
    return OBJECT_KINDS[kind].height_m(size)


@functools.cache
def bounds(kind: str, size: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    lo, hi = OBJECT_KINDS[kind].bounds(size)
    return tuple(float(v) for v in lo), tuple(float(v) for v in hi)


@functools.cache
def xy_extent(kind: str, size: str, yaw: float) -> tuple[float, float]:
    """Max |x| and |y| of the object's parts (origin at 0, rotated by ``yaw``), metres. Spheres and
    capsules are exact; other primitives use the corners of their own box."""
    c, s = math.cos(yaw), math.sin(yaw)
    ex = ey = 0.0
    for part in OBJECT_KINDS[kind].parts(size):
        rot = euler_to_matrix(part.euler)
        pos = np.array(part.pos)
        if part.shape == "sphere":
            points, pad = [pos], part.size[0]
        elif part.shape == "capsule":
            axis = rot @ np.array([0.0, 0.0, part.size[1]])
            points, pad = [pos + axis, pos - axis], part.size[0]
        else:
            half = part.local_half_extents()
            signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            points, pad = list((signs * half) @ rot.T + pos), 0.0
        for p in points:
            ex = max(ex, abs(c * p[0] - s * p[1]) + pad)
            ey = max(ey, abs(s * p[0] + c * p[1]) + pad)
    return ex, ey


@functools.cache
def cover_inside(kind: str, size: str) -> tuple[float, float, float]:
    """Inner half-extents x, y and inner height (metres) of a cover: inside its walls, below the
    lowest part over its centre (the roof)."""
    lo, hi = bounds(kind, size)
    roof = min(
        float(b_lo[2])
        for b_lo, b_hi in (p.bounds() for p in OBJECT_KINDS[kind].parts(size))
        if b_lo[0] <= 0 <= b_hi[0] and b_lo[1] <= 0 <= b_hi[1]
    )
    return (hi[0] - lo[0]) / 2 - WALL, (hi[1] - lo[1]) / 2 - WALL, roof


def effective_radius(scene: SceneSpec, obj: ObjectSpec) -> float:
    """Footprint radius of ``obj``; a cover's includes the object it hides."""
    r = obj.footprint_radius_m
    for other in scene.objects:
        if other.under == obj.id:
            r = max(r, other.footprint_radius_m)
    return r
