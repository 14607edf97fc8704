"""Render a scene to a PNG (all cameras side by side), so users can see what a scene looks like.

The PNG writer is a few lines of zlib: no imaging library needed.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from pigey.task import load_scene, place

from .mujoco_robot import MujocoRobot
from .world import CAMERAS, build_world


def write_png(path: Path, rgb: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as an 8-bit RGB PNG."""
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + np.ascontiguousarray(rgb[row]).tobytes() for row in range(height))

    def chunk(tag: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + tag + body + struct.pack(">I", zlib.crc32(tag + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    path.write_bytes(
        b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
    )


def render_scene(source: str | Path, out: Path, seed: int = 0) -> Path:
    """Build ``source`` (a built-in name or a scene/task file), let it settle, save every camera."""
    scene = load_scene(source)
    placements = place(scene, seed)
    robot = MujocoRobot(build_world(placements), placements)
    try:
        images = [robot.render(camera.name) for camera in CAMERAS]
    finally:
        robot.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    write_png(out, np.concatenate(images, axis=1))
    return out
