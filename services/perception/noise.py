"""Label noise for robustness tests: synonym drift between perceives, off by default.

The paper warns that an open-vocabulary detector may call the same object a "cup" on one call
and a "mug" on the next. :class:`SynonymDrift` wraps any detector and, on each call, renames
each object's category to a synonym with probability ``rate`` (seeded, so a test is repeatable).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from pigey_protocol.messages.common import Observation

from .detector import Detector, InstanceMask

SYNONYMS: dict[str, tuple[str, ...]] = {
    "cup": ("mug", "coffee mug"),  # not a beaker or a glass: the reasoner refuses those as other objects
    "bowl": ("dish", "basin"),
    "plate": ("platter", "dish plate"),
    "doll": ("toy figure", "figurine"),
    "block": ("cube", "brick"),
    "basket": ("bin", "hamper"),
    "container": ("box", "tub"),
    "bottle": ("flask", "water bottle"),
    "knife": ("blade",),
    "scissors": ("shears",),
    "mouse": ("computer mouse",),
    "tape": ("tape roll",),
    "glue": ("glue stick",),
    "bleach": ("cleaner bottle", "detergent"),
    "bunny": ("rabbit",),
    "elephant": ("toy elephant",),
    "eggplant": ("aubergine",),
    "banana": ("plantain",),
}


class SynonymDrift(Detector):
    """Wraps ``inner``; renames categories to synonyms with probability ``rate`` per object per call."""

    def __init__(self, inner: Detector, rate: float, seed: int = 0) -> None:
        if not 0.0 <= rate <= 1.0:
            raise ValueError(f"label noise rate must be in [0, 1], got {rate}")
        self.inner = inner
        self.rate = rate
        self.name = f"{inner.name}+synonym_drift"
        self.needs_segmentation = inner.needs_segmentation
        self._rng = np.random.default_rng(seed)

    def detect(self, observation: Observation, cameras: Sequence[str]) -> list[InstanceMask]:
        masks = self.inner.detect(observation, cameras)
        renamed: dict[str, str] = {}  # the same object gets the same drifted name in every camera
        out = []
        for m in masks:
            key = m.instance_key or m.phrase
            if key not in renamed:
                renamed[key] = self._drift(m.phrase)
            out.append(dataclasses.replace(m, phrase=renamed[key]))
        return out

    def _drift(self, phrase: str) -> str:
        words = phrase.split()
        if not words or self._rng.random() >= self.rate:
            return phrase
        noun = words[-1]
        options = SYNONYMS.get(noun)
        if not options:
            return phrase
        return " ".join([*words[:-1], options[int(self._rng.integers(len(options)))]])
