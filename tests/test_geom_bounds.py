"""Tight world bounds of primitive geoms: they contain every surface point and are reached by one."""

from __future__ import annotations

import numpy as np
import pytest

from services.robot_bridge.sim.geom_bounds import geom_half_extents
from services.robot_bridge.sim.world import mujoco

T = mujoco.mjtGeom


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def _surface(geom_type: int, size: np.ndarray, rng: np.random.Generator, n: int = 20000) -> np.ndarray:
    """Points on (or inside) the shape in its own frame."""
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    if geom_type == T.mjGEOM_SPHERE:
        return u * size[0]
    if geom_type == T.mjGEOM_ELLIPSOID:
        return u * size[:3]
    if geom_type == T.mjGEOM_BOX:
        return rng.choice([-1.0, 1.0], size=(n, 3)) * size[:3]
    if geom_type == T.mjGEOM_CAPSULE:
        ends = rng.choice([-1.0, 1.0], size=(n, 1)) * np.array([0.0, 0.0, size[1]])
        return ends + u * size[0]
    angle = rng.uniform(0, 2 * np.pi, size=n)  # cylinder: the two rim circles
    z = rng.choice([-1.0, 1.0], size=n) * size[1]
    return np.stack([size[0] * np.cos(angle), size[0] * np.sin(angle), z], axis=1)


@pytest.mark.parametrize(
    "geom_type,size",
    [
        (T.mjGEOM_SPHERE, (0.03, 0.0, 0.0)),
        (T.mjGEOM_BOX, (0.05, 0.02, 0.01)),
        (T.mjGEOM_ELLIPSOID, (0.07, 0.034, 0.032)),
        (T.mjGEOM_CAPSULE, (0.017, 0.04, 0.0)),
        (T.mjGEOM_CYLINDER, (0.034, 0.013, 0.0)),
    ],
)
def test_bounds_are_tight_for_any_rotation(geom_type, size):
    rng = np.random.default_rng(7)
    size = np.array(size)
    for _ in range(20):
        rotation = _rotation(rng)
        half = geom_half_extents(int(geom_type), size, rotation)
        points = _surface(int(geom_type), size, rng) @ rotation.T
        reach = np.abs(points).max(axis=0)
        assert np.all(reach <= half + 1e-9), (reach, half)
        assert np.all(half - reach < 2e-3), (reach, half)  # the sampled surface comes within 2 mm


def test_tilted_capsule_is_tighter_than_its_rotated_local_box():
    size = np.array([0.017, 0.04, 0.0])
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    rotation = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    half = geom_half_extents(int(T.mjGEOM_CAPSULE), size, rotation)
    box = np.abs(rotation) @ np.array([0.017, 0.017, 0.057])
    assert half[2] < box[2] - 0.005
    assert half[2] == pytest.approx(0.04 * c + 0.017)


def test_meshes_have_no_closed_form():
    assert geom_half_extents(int(T.mjGEOM_MESH), np.zeros(3), np.eye(3)) is None
