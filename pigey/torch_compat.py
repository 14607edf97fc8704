"""torch beside a torchvision built for another torch.

The only torchvision wheels on PyPI are CUDA builds; beside the CPU torch we pin
(``torch==2.13.0+cpu``) their C ops do not load, and ``import torchvision`` then fails while
registering fake kernels for ``torchvision::nms``/``qnms``, ops it never defined. transformers
imports torchvision whenever it is installed (sentence-transformers, our embedder, goes through it),
and lerobot's datasets import its Python transforms. :func:`tolerate_cpu_torch` defines the two op
schemas first when the C ops are missing, so those imports work; calling the ops still fails, as it
would without this. Nothing happens when torchvision is absent, already imported or matches torch.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from typing import Any

_LIBRARY: list[Any] = []  # keeps the fallback op definitions alive
_SCHEMAS = (
    "nms(Tensor dets, Tensor scores, float iou_threshold) -> Tensor",
    "qnms(Tensor dets, Tensor scores, float iou_threshold) -> Tensor",
)


def tolerate_cpu_torch() -> None:
    """Make ``import torchvision`` work beside a torch its C extension was not built for (see the module)."""
    if _LIBRARY or "torchvision" in sys.modules:
        return
    spec = importlib.util.find_spec("torchvision")
    if spec is None or not spec.submodule_search_locations:
        return
    import torch

    try:
        torch.ops.load_library(str(Path(next(iter(spec.submodule_search_locations))) / "_C.so"))
        return  # a torchvision that matches this torch: nothing to do
    except (OSError, RuntimeError):
        pass
    library = torch.library.Library("torchvision", "DEF")
    for schema in _SCHEMAS:
        library.define(schema)
    _LIBRARY.append(library)
