"""Frame conventions shared by every service: quaternions are (w, x, y, z), rotations act on column vectors."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def quaternion_matrix(wxyz: Sequence[float]) -> np.ndarray:
    """The (3, 3) rotation matrix of a quaternion (w, x, y, z); normalised first (zero: identity)."""
    w, x, y, z = (float(v) for v in wxyz)
    n = float(np.sqrt(w * w + x * x + y * y + z * z)) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
