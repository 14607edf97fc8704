"""The perception core: observation -> labelled detections; label + query -> yes / no / unsure.

Pure (no zenoh): it receives the detector and a function that observes (robot_bridge's
``observe``) in its constructor. Only what a camera and a detector give is used; never the
simulator's state. While the arm rests at the look-away pose the core uses (and returns) the
wrist camera only, so a perceive cannot watch the table it is meant to be blind to.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import msgspec
from pigey_protocol.errors import BadRequest, NotFound, Unavailable
from pigey_protocol.messages.common import Observation
from pigey_protocol.messages.perception import (
    Detection,
    PerceiveReply,
    PerceiveRequest,
    VerifyCandidateReply,
    VerifyCandidateRequest,
)
from pigey_protocol.messages.robot_bridge import ObserveRequest

from .detector import Detector
from .errors import DetectorError, PerceptionError
from .fusion import PerceivedObject, measure
from .labels import LabelInput, Labeller
from .verify import crop, verify

LOOK_AWAY_POSE = "look_away"
WRIST_CAMERA = "wrist"

Observe = Callable[[ObserveRequest], Observation]


class PerceptionCore:
    def __init__(self, detector: Detector, observe: Observe | None = None, *, table_z_m: float = 0.0) -> None:
        self.detector = detector
        self._observe = observe
        self.table_z_m = table_z_m
        self.labeller = Labeller()
        self.backend = detector.name
        self._last: list[tuple[Detection, PerceivedObject]] = []
        self._last_observation: Observation | None = None
        self._last_time_s: float | None = None

    # -- RPC methods ------------------------------------------------------------------------------

    def perceive(self, request: PerceiveRequest) -> PerceiveReply:
        timing: dict[str, float] = {}
        t0 = time.perf_counter()
        observation = request.observation or self._fresh_observation()
        timing["observe_ms"] = (time.perf_counter() - t0) * 1e3
        cameras = self._cameras(observation, request.cameras)
        self._notice_new_episode(observation)
        t1 = time.perf_counter()
        try:
            masks = self.detector.detect(observation, cameras)
        except DetectorError as exc:  # the detector's API failed: worth retrying later
            raise Unavailable(str(exc)) from None
        except PerceptionError as exc:  # the observation lacks what the detector needs
            raise BadRequest(str(exc)) from None
        timing["detect_ms"] = (time.perf_counter() - t1) * 1e3
        t2 = time.perf_counter()
        objects = measure(observation, masks, self.table_z_m)
        labels = self.labeller.assign(
            [
                LabelInput(o.phrase, o.colour, tuple(o.box.extents_m.tolist()), o.box.centre_m, o.instance_key)
                for o in objects
            ]
        )
        detections = [
            self._detection(label, o, request.include_points) for label, o in zip(labels, objects, strict=True)
        ]
        order = sorted(range(len(detections)), key=lambda i: detections[i].label)
        self._last = [(detections[i], objects[i]) for i in order]
        timing["geometry_ms"] = (time.perf_counter() - t2) * 1e3
        timing["total_ms"] = (time.perf_counter() - t0) * 1e3
        returned = _restrict(observation, cameras).without_segmentation()
        self._last_observation = returned
        return PerceiveReply(detections=[d for d, _ in self._last], observation=returned, timing_ms=timing)

    def verify_candidate(self, request: VerifyCandidateRequest) -> VerifyCandidateReply:
        known_before = {d.label for d, _ in self._last}
        fresh = self.perceive(PerceiveRequest(observation=request.observation, include_points=False))
        current = {d.label: (d, o) for d, o in self._last}
        if request.label not in current:
            if request.label in known_before:
                return VerifyCandidateReply(
                    answer="unsure", reason=f"{request.label!r} is not visible now; perceive again or uncover it"
                )
            known = ", ".join(sorted(current)) or "nothing is visible"
            raise NotFound(f"unknown label {request.label!r}; known: {known}")
        detection, obj = current[request.label]
        answer, reason = verify(detection, request.query, [d for d, _ in self._last])
        return VerifyCandidateReply(answer=answer, reason=reason, crop=crop(fresh.observation, detection))

    # -- helpers ----------------------------------------------------------------------------------

    def _fresh_observation(self) -> Observation:
        if self._observe is None:
            raise BadRequest("this perception service has no robot_bridge connection: pass an observation")
        return self._observe(ObserveRequest(depth=True, segmentation=self.detector.needs_segmentation))

    def _cameras(self, observation: Observation, asked: list[str] | None) -> list[str]:
        names = list(asked) if asked else list(observation.cameras)
        unknown = [n for n in names if n not in observation.cameras]
        if unknown:
            raise BadRequest(f"unknown camera {unknown[0]!r}; the observation has {', '.join(observation.cameras)}")
        if observation.robot.named_pose == LOOK_AWAY_POSE:
            names = [n for n in names if n == WRIST_CAMERA]
        missing_depth = [n for n in names if observation.cameras[n].depth is None]
        if missing_depth:
            raise BadRequest(
                f"camera {missing_depth[0]!r} has no depth image; perception needs RGB-D (observe with depth)"
            )
        return names

    def _notice_new_episode(self, observation: Observation) -> None:
        """A robot clock that went backwards means a reset: forget the label tracks."""
        now = observation.robot.time_s
        if self._last_time_s is not None and now < self._last_time_s:
            self.labeller.reset()
            self._last = []
        self._last_time_s = now

    @staticmethod
    def _detection(label: str, obj: PerceivedObject, include_points: bool) -> Detection:
        return Detection(
            label=label,
            centroid_m=tuple(float(v) for v in obj.box.centre_m),
            extents_m=tuple(float(v) for v in obj.box.extents_m),
            orientation_wxyz=obj.box.quaternion_wxyz,
            colour=obj.colour,
            bboxes=obj.bboxes,
            visible_fraction=obj.visible_fraction,
            score=min(1.0, max(0.0, obj.score)),
            points_m=obj.points_m if include_points else None,
        )


def _restrict(observation: Observation, cameras: list[str]) -> Observation:
    if list(observation.cameras) == cameras:
        return observation
    return msgspec.structs.replace(observation, cameras={n: observation.cameras[n] for n in cameras})
