"""The detector interface: an observation in, per-camera instance masks with a phrase out.

A detector only says *where* objects are in each image and *what they are called*; everything
metric (centroid, extents, colour, visible fraction, points) is computed from depth by
:mod:`.geometry`, the same for every detector. Implementations:

- ``sim`` (:class:`.sim_detector.SimDetector`): the simulator's instance-segmentation channel.
- ``gemini`` (:class:`.gemini.GeminiDetector`): Gemini Robotics-ER over its REST API.

To plug in another open-vocabulary detector, subclass :class:`Detector`, return one
:class:`InstanceMask` per object per camera, and declare it in the entry-point group
``pigey.detectors`` (``pyproject.toml``, or your own package's metadata). Its contract
test is ``tests/test_perception_detectors.py``: every detector must pass it.
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Sequence

import numpy as np
from pigey_protocol.messages.common import Observation

from pigey.runtime.registry import DETECTORS, load_registered, registered
from pigey.settings import PerceptionSettings

from .errors import PerceptionError


@dataclasses.dataclass(frozen=True)
class InstanceMask:
    """One object seen in one camera image.

    ``phrase`` is the detector's name for it (lower case, e.g. ``"green bowl"``); ``mask`` is
    (H, W) bool over that camera's image. ``instance_key`` identifies the same physical object
    across cameras and across calls when the detector knows it (the simulator does); ``None``
    lets perception associate by phrase and 3-D proximity.
    """

    camera: str
    phrase: str
    mask: np.ndarray  # (H, W) bool
    score: float = 1.0
    instance_key: str | None = None


class Detector(abc.ABC):
    """Finds objects in camera images. Stateless between calls unless documented."""

    name: str = "detector"
    #: ask robot_bridge for the simulator's segmentation channel when observing for this detector
    needs_segmentation: bool = False

    @abc.abstractmethod
    def detect(self, observation: Observation, cameras: Sequence[str]) -> list[InstanceMask]:
        """Instance masks for the objects visible in ``cameras`` of ``observation``.

        Raises :class:`PerceptionError` when the observation lacks what the detector needs.
        An object visible in no camera yields no mask.
        """


def detector_names() -> tuple[str, ...]:
    """The detectors installed (entry-point group ``pigey.detectors``)."""
    return tuple(registered(DETECTORS))


def build_detector(name: str, settings: PerceptionSettings | None = None) -> Detector:
    """The detector ``name``; its factory takes the perception settings (default: the environment's)."""
    factory = load_registered(DETECTORS, name, "detector", PerceptionError)
    return factory(PerceptionSettings.from_env() if settings is None else settings)
