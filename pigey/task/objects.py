"""The object library: every kind the 30 capability probes use, built from MuJoCo primitives.

Each kind is a list of :class:`Part` primitives in the object's frame: origin at the centre of
the footprint on the table, z up, metres. Containers (cup, bowls, basket, container) are really
hollow: a floor and walls, so objects can go inside and a container can be lifted off what it
covers. Sizes scale the whole kind; colours are names from :data:`COLOURS`.

Geometry follows MuJoCo's size conventions: box = half-extents (x, y, z); cylinder and capsule
= (radius, half-length along z); sphere = (radius,); ellipsoid = semi-axes (x, y, z).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Literal

import numpy as np

Shape = Literal["box", "cylinder", "sphere", "capsule", "ellipsoid"]

# Colour names perception must be able to tell apart, with their render colour (linear RGB).
COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.10, 0.10),
    "green": (0.10, 0.65, 0.15),
    "blue": (0.10, 0.25, 0.85),
    "yellow": (0.95, 0.85, 0.10),
    "orange": (0.95, 0.50, 0.05),
    "purple": (0.50, 0.15, 0.70),
    "pink": (0.95, 0.45, 0.70),
    "white": (0.92, 0.92, 0.92),
    "black": (0.08, 0.08, 0.08),
    "brown": (0.45, 0.28, 0.12),
    "grey": (0.50, 0.50, 0.50),
}


@dataclasses.dataclass(frozen=True)
class Part:
    shape: Shape
    size: tuple[float, ...]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    euler: tuple[float, float, float] = (0.0, 0.0, 0.0)  # radians, intrinsic x-y-z
    colour: str | None = None  # None: the object's colour

    def scaled(self, s: float) -> Part:
        return dataclasses.replace(self, size=tuple(v * s for v in self.size), pos=tuple(v * s for v in self.pos))

    def local_half_extents(self) -> np.ndarray:
        """Half extents of this primitive's own axis-aligned box (before its rotation)."""
        if self.shape == "box" or self.shape == "ellipsoid":
            return np.array(self.size[:3])
        if self.shape == "sphere":
            return np.full(3, self.size[0])
        if self.shape == "cylinder":
            return np.array([self.size[0], self.size[0], self.size[1]])
        return np.array([self.size[0], self.size[0], self.size[1] + self.size[0]])  # capsule

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(min, max) corners of this part's axis-aligned box in the object frame."""
        half = self.local_half_extents()
        rot = euler_to_matrix(self.euler)
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
        world = corners @ rot.T + np.array(self.pos)
        return world.min(axis=0), world.max(axis=0)


@dataclasses.dataclass(frozen=True)
class ObjectKind:
    """One kind of object. ``parts(size)`` gives its primitives at that size."""

    name: str
    build: Callable[[], tuple[Part, ...]]  # the parts at scale 1
    default_colour: str
    colours: tuple[str, ...]
    sizes: dict[str, float]  # size name -> scale factor
    default_size: str
    mass_kg: float
    graspable: bool = True
    container: bool = False  # hollow: objects can be put in it
    flat: bool = False  # a receptacle to put things on (plate)

    def parts(self, size: str | None = None) -> tuple[Part, ...]:
        """The primitives at ``size``, shifted so the lowest point rests at z = 0."""
        scale = self.sizes[size or self.default_size]
        parts = tuple(p.scaled(scale) for p in self.build())
        low = min(p.bounds()[0][2] for p in parts)
        if abs(low) < 1e-9:
            return parts
        return tuple(dataclasses.replace(p, pos=(p.pos[0], p.pos[1], p.pos[2] - low)) for p in parts)

    def bounds(self, size: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        lows, highs = zip(*(p.bounds() for p in self.parts(size)), strict=True)
        return np.min(lows, axis=0), np.max(highs, axis=0)

    def half_extents(self, size: str | None = None) -> np.ndarray:
        low, high = self.bounds(size)
        return (high - low) / 2

    def footprint_radius_m(self, size: str | None = None) -> float:
        low, high = self.bounds(size)
        return float(np.hypot(max(abs(low[0]), abs(high[0])), max(abs(low[1]), abs(high[1]))))

    def height_m(self, size: str | None = None) -> float:
        return float(self.bounds(size)[1][2])


def euler_to_matrix(euler: tuple[float, float, float]) -> np.ndarray:
    """Rotation matrix for intrinsic x-y-z Euler angles (radians), MuJoCo's default sequence."""
    rx, ry, rz = euler
    cx, sx, cy, sy, cz, sz = math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry), math.cos(rz), math.sin(rz)
    mx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    my = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    mz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return mx @ my @ mz


# --- shape helpers ---------------------------------------------------------------------------

WALL = 0.005  # container wall half-thickness is WALL / 2 ... thin enough for a rim grasp


def _hollow_cylinder(radius: float, height: float, segments: int = 16, flare: float = 0.0) -> tuple[Part, ...]:
    """A floor disc and a ring of wall boxes; ``flare`` tilts the walls outwards (bowls), radians."""
    floor = Part("cylinder", (radius - WALL, WALL / 2), (0, 0, WALL / 2))
    wall_h = height - WALL
    mean_r = radius - WALL / 2 + math.sin(flare) * wall_h / 2
    chord = 2 * (mean_r + math.sin(flare) * wall_h / 2) * math.tan(math.pi / segments) + 0.002
    walls = []
    for i in range(segments):
        a = 2 * math.pi * i / segments
        walls.append(
            Part(
                "box",
                (WALL / 2, chord / 2, wall_h / 2 / math.cos(flare)),
                (mean_r * math.cos(a), mean_r * math.sin(a), WALL + wall_h / 2),
                # yaw to face the centre, then tilt outwards about the box's own y axis
                _yaw_then_pitch(a, flare),
            )
        )
    return (floor, *walls)


def _yaw_then_pitch(yaw: float, pitch: float) -> tuple[float, float, float]:
    """Euler x-y-z angles equal to rotating by ``yaw`` about z, then ``pitch`` about the new y."""
    rot = euler_to_matrix((0, 0, yaw)) @ euler_to_matrix((0, -pitch, 0))
    return _matrix_to_euler_xyz(rot)


def _matrix_to_euler_xyz(m: np.ndarray) -> tuple[float, float, float]:
    ry = math.asin(max(-1.0, min(1.0, m[0, 2])))
    rx = math.atan2(-m[1, 2], m[2, 2])
    rz = math.atan2(-m[0, 1], m[0, 0])
    return (rx, ry, rz)


def _open_box(x: float, y: float, z: float) -> tuple[Part, ...]:
    """A floor and four walls, open at the top (basket), outer size x, y, z (full lengths)."""
    t = WALL / 2
    return (
        Part("box", (x / 2 - WALL, y / 2 - WALL, t), (0, 0, t)),
        Part("box", (t, y / 2, z / 2), (x / 2 - t, 0, z / 2)),
        Part("box", (t, y / 2, z / 2), (-x / 2 + t, 0, z / 2)),
        Part("box", (x / 2 - WALL, t, z / 2), (0, y / 2 - t, z / 2)),
        Part("box", (x / 2 - WALL, t, z / 2), (0, -y / 2 + t, z / 2)),
    )


def _cover(x: float, y: float, z: float, knob: float = 0.03) -> tuple[Part, ...]:
    """An upside-down open box (open at the bottom) with a knob on top to lift it by."""
    t = WALL / 2
    return (
        Part("box", (x / 2, y / 2, t), (0, 0, z - t)),
        Part("box", (t, y / 2, z / 2 - t), (x / 2 - t, 0, z / 2 - t)),
        Part("box", (t, y / 2, z / 2 - t), (-x / 2 + t, 0, z / 2 - t)),
        Part("box", (x / 2 - WALL, t, z / 2 - t), (0, y / 2 - t, z / 2 - t)),
        Part("box", (x / 2 - WALL, t, z / 2 - t), (0, -y / 2 + t, z / 2 - t)),
        Part("box", (knob / 2, knob / 2, knob / 2), (0, 0, z + knob / 2)),
    )


ALL_COLOURS = tuple(COLOURS)

OBJECT_KINDS: dict[str, ObjectKind] = {
    k.name: k
    for k in (
        ObjectKind(
            "doll",
            lambda: (
                Part("capsule", (0.021, 0.035), (-0.015, 0, 0.021), (0, math.pi / 2, 0)),
                Part("sphere", (0.026,), (0.058, 0, 0.026)),
            ),
            "pink",
            ALL_COLOURS,
            {"small": 0.85, "medium": 1.0},
            "medium",
            0.08,
        ),
        ObjectKind(
            "eggplant",
            lambda: (
                Part("ellipsoid", (0.07, 0.034, 0.032), (0, 0, 0.032)),
                Part("cylinder", (0.008, 0.012), (0.075, 0, 0.032), (0, math.pi / 2, 0), "green"),
            ),
            "purple",
            ("purple",),
            {"medium": 1.0},
            "medium",
            0.12,
        ),
        ObjectKind(
            "banana",
            lambda: (
                Part("capsule", (0.017, 0.04), (0, 0, 0.017), (0, math.pi / 2, 0)),
                Part("capsule", (0.015, 0.025), (0.058, 0.018, 0.017), (0, math.pi / 2, 0.6)),
                Part("capsule", (0.015, 0.025), (-0.058, 0.018, 0.017), (0, math.pi / 2, -0.6)),
            ),
            "yellow",
            ("yellow", "green", "brown"),
            {"medium": 1.0},
            "medium",
            0.1,
        ),
        ObjectKind(
            "glue",
            lambda: (
                Part("cylinder", (0.015, 0.03), (0, 0, 0.03)),
                Part("cylinder", (0.0155, 0.006), (0, 0, 0.066), colour="white"),
            ),
            "purple",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.03,
        ),
        ObjectKind(
            "tape",
            lambda: (Part("cylinder", (0.034, 0.013), (0, 0, 0.013)),),
            "grey",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.05,
        ),
        ObjectKind(
            "mouse",
            lambda: (Part("ellipsoid", (0.055, 0.031, 0.019), (0, 0, 0.019)),),
            "black",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.08,
        ),
        ObjectKind(
            "cup",
            lambda: _hollow_cylinder(0.04, 0.09),
            "white",
            ALL_COLOURS,
            {"small": 0.8, "medium": 1.0, "large": 1.15},
            "medium",
            0.1,
            container=True,
        ),
        ObjectKind(
            "plate",
            lambda: (Part("cylinder", (0.11, 0.006), (0, 0, 0.006)),),
            "white",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.3,
            graspable=False,
            flat=True,
        ),
        ObjectKind(
            "bowl",
            lambda: _hollow_cylinder(0.075, 0.055, segments=20, flare=0.35),
            "blue",
            ALL_COLOURS,
            {"small": 0.75, "medium": 1.0, "large": 1.3},
            "medium",
            0.15,
            container=True,
        ),
        ObjectKind(
            "basket",
            lambda: _open_box(0.24, 0.17, 0.09),
            "brown",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.3,
            container=True,
        ),
        ObjectKind(
            "container",
            lambda: _cover(0.15, 0.15, 0.12),
            "grey",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.2,
            container=True,
        ),
        ObjectKind(
            "bunny",
            lambda: (
                Part("cylinder", (0.027, 0.02), (0, 0, 0.02)),  # sitting body, flat-bottomed so it stands
                Part("sphere", (0.02,), (0.008, 0, 0.058)),
                Part("capsule", (0.006, 0.014), (0.008, 0.009, 0.09)),
                Part("capsule", (0.006, 0.014), (0.008, -0.009, 0.09)),
            ),
            "white",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.06,
        ),
        ObjectKind(
            "elephant",
            lambda: (
                Part("box", (0.045, 0.025, 0.025), (0, 0, 0.035)),
                Part("sphere", (0.022,), (0.055, 0, 0.05)),
                Part("capsule", (0.007, 0.015), (0.075, 0, 0.028)),
                *(Part("cylinder", (0.008, 0.005), (sx * 0.03, sy * 0.015, 0.005)) for sx in (-1, 1) for sy in (-1, 1)),
            ),
            "grey",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.08,
        ),
        ObjectKind(
            "block",
            lambda: (Part("box", (0.025, 0.025, 0.025), (0, 0, 0.025)),),
            "red",
            ALL_COLOURS,
            {"small": 0.8, "medium": 1.0, "large": 1.2},
            "medium",
            0.06,
        ),
        ObjectKind(
            "scissors",
            lambda: (
                Part("box", (0.045, 0.008, 0.004), (0.04, 0, 0.004), colour="grey"),
                Part("box", (0.03, 0.025, 0.007), (-0.03, 0, 0.007)),
            ),
            "orange",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.05,
        ),
        ObjectKind(
            "knife",
            lambda: (
                Part("box", (0.06, 0.012, 0.002), (0.055, 0, 0.002), colour="grey"),
                Part("box", (0.05, 0.012, 0.011), (-0.045, 0, 0.011)),
            ),
            "black",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.06,
        ),
        ObjectKind(
            "bleach",
            lambda: (
                Part("box", (0.035, 0.028, 0.085), (0, 0, 0.085)),
                Part("cylinder", (0.013, 0.012), (0, 0, 0.182), colour="red"),
            ),
            "white",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.15,
        ),
        ObjectKind(
            "bottle",
            lambda: (Part("cylinder", (0.03, 0.065), (0, 0, 0.065)), Part("cylinder", (0.013, 0.02), (0, 0, 0.15))),
            "yellow",
            ALL_COLOURS,
            {"medium": 1.0},
            "medium",
            0.1,
        ),
    )
}


def object_kind(name: str) -> ObjectKind:
    """Look up a kind; unknown names get the list of known ones."""
    try:
        return OBJECT_KINDS[name]
    except KeyError:
        raise KeyError(f"unknown object kind {name!r}; known: {', '.join(sorted(OBJECT_KINDS))}") from None
