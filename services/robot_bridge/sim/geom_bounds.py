"""Tight world-aligned bounds of MuJoCo geoms (metres, world frame).

MuJoCo's ``geom_aabb`` is a box in the geom's own frame; turning its corners into the world
overstates a tilted round shape (a capsule lying at 45 degrees gains several millimetres below
it), and the predicates compare bottoms with 5 mm slack. Primitive shapes get their exact bounds
here; anything else (meshes, height fields) falls back to the rotated local box.
"""

from __future__ import annotations

import numpy as np

from .world import mujoco

_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)


def geom_half_extents(geom_type: int, size: np.ndarray, rotation: np.ndarray) -> np.ndarray | None:
    """Half-extents along the world axes of a primitive centred at its frame origin, or None for a
    shape without a closed form. ``size``: MuJoCo's (3,) size; ``rotation``: the (3, 3) geom-to-world
    matrix."""
    t = mujoco.mjtGeom
    if geom_type == t.mjGEOM_SPHERE:
        return np.full(3, size[0])
    if geom_type == t.mjGEOM_BOX:
        return np.abs(rotation) @ size[:3]
    if geom_type == t.mjGEOM_ELLIPSOID:
        return np.sqrt((rotation**2) @ (size[:3] ** 2))
    axis = rotation[:, 2]  # capsules and cylinders run along their local z
    if geom_type == t.mjGEOM_CAPSULE:
        return np.abs(axis) * size[1] + size[0]
    if geom_type == t.mjGEOM_CYLINDER:
        return np.abs(axis) * size[1] + size[0] * np.sqrt(np.clip(1.0 - axis**2, 0.0, 1.0))
    return None


def geom_world_aabb(model, data, geom: int) -> tuple[np.ndarray, np.ndarray]:
    """(min, max) corners of geom ``geom`` in the world frame, as of the last forward pass."""
    rotation = data.geom_xmat[geom].reshape(3, 3)
    centre = data.geom_xpos[geom]
    half = geom_half_extents(int(model.geom_type[geom]), model.geom_size[geom], rotation)
    if half is not None:
        return centre - half, centre + half
    local_centre, local_half = model.geom_aabb[geom, :3], model.geom_aabb[geom, 3:]
    corners = (local_centre + _SIGNS * local_half) @ rotation.T + centre
    return corners.min(axis=0), corners.max(axis=0)
