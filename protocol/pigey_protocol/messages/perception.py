"""perception: labelled 3-D objects from RGB-D observations, and candidate verification.

Labels are the reasoner's vocabulary: stable, human-readable (``doll``, ``small blue bowl``),
disambiguated when two objects would share one. Hidden objects are not reported.
"""

from __future__ import annotations

from typing import Annotated, Literal

import msgspec

from ..message import Array, Message
from .common import Fraction, Label, Observation, Quat, Vec3


class BoundingBox(Message):
    """Pixel box in one camera image: [x0, x1) x [y0, y1)."""

    x0: int
    y0: int
    x1: int
    y1: int


class Detection(Message):
    """One detected object, in the robot base frame."""

    label: Label
    centroid_m: Vec3
    extents_m: Vec3  # full lengths along the box axes
    orientation_wxyz: Quat = (1.0, 0.0, 0.0, 0.0)  # of the oriented box
    colour: str | None = None  # dominant colour name measured from the pixels
    bboxes: dict[str, BoundingBox] = {}  # camera name -> box
    visible_fraction: Fraction = 1.0
    score: Fraction = 1.0
    points_m: Array((None, 3), "float32") | None = None  # (N, 3) subsampled surface points


class PerceiveRequest(Message):
    """Detect objects in ``observation``, or in a fresh one from robot_bridge when omitted."""

    observation: Observation | None = None
    cameras: list[str] | None = None  # restrict to these cameras (None = the service's default)
    include_points: bool = True


class PerceiveReply(Message):
    detections: list[Detection]
    observation: Observation  # the observation the detections come from
    timing_ms: dict[str, float] = {}


class VerifyCandidateRequest(Message):
    """Does the object ``label`` match ``query`` (e.g. "is it the green bowl?")."""

    label: Label
    query: Annotated[str, msgspec.Meta(min_length=1, max_length=2000)]
    observation: Observation | None = None


class VerifyCandidateReply(Message):
    answer: Literal["yes", "no", "unsure"]
    reason: str
    crop: Array((None, None, 3), "uint8") | None = None
