"""The simulator's detector: instance masks from the segmentation channel of an observation.

The channel names each instance with the scene's label for it (``small blue bowl``), like an
open-vocabulary detector that names what it sees. With ``naming="category"`` it reports only the
object category (the label's head noun, its last word: ``bowl``), like a closed-set detector:
perception then tells duplicates apart by the colour and size it measures itself.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np
from pigey_protocol.messages.common import Observation

from pigey.settings import PerceptionSettings

from .detector import Detector, InstanceMask
from .errors import PerceptionError

MIN_PIXELS = 12  # fewer visible pixels than this in a camera: not a detection in that camera


class SimDetector(Detector):
    name = "sim"
    needs_segmentation = True

    def __init__(self, naming: Literal["scene", "category"] = "scene") -> None:
        if naming not in ("scene", "category"):
            raise PerceptionError(f"unknown sim detector naming {naming!r}; use 'scene' or 'category'")
        self.naming = naming

    @classmethod
    def from_settings(cls, settings: PerceptionSettings) -> SimDetector:
        """Naming from ``PIGEY_SIM_DETECTOR_NAMING`` (``scene`` default, or ``category``)."""
        return cls(settings.sim_detector_naming)  # type: ignore[arg-type]

    def detect(self, observation: Observation, cameras: Sequence[str]) -> list[InstanceMask]:
        labels = {s.segment_id: s.label for s in observation.segments}
        out: list[InstanceMask] = []
        for camera in cameras:
            seg = observation.cameras[camera].segmentation
            if seg is None:
                raise PerceptionError(
                    f"camera {camera!r} has no segmentation channel: the sim detector needs an observation "
                    "taken with ObserveRequest(segmentation=True) from the simulator (or use a real detector)"
                )
            ids, counts = np.unique(seg[seg >= 0], return_counts=True)
            for segment_id, count in zip(ids.tolist(), counts.tolist(), strict=True):
                if count < MIN_PIXELS or segment_id not in labels:
                    continue
                phrase = labels[segment_id].strip().lower()
                if self.naming == "category":
                    phrase = phrase.split()[-1]
                out.append(InstanceMask(camera, phrase, seg == segment_id, 1.0, f"segment:{segment_id}"))
        return out
