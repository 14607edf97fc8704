"""A scripted stand-in for the four backend services, for orchestrator tests that need no simulator.

A tiny world of labelled boxes: ``perceive`` reports them; ``pick`` grasps one unless its label is
listed in ``fail_picks`` (answer ``no_grasp_found``) or ``empty_picks`` (the backend claims success
but the sensor reads empty), and ``wrong_picks`` maps a label to the object actually grasped; a held
object is reported at the gripper (:data:`GRIPPER_AT`); ``drop_above`` moves the held one over its
target; everything else succeeds. Every call is recorded in ``calls``.
"""

from __future__ import annotations

import numpy as np
from pigey_protocol.messages import perception as perc
from pigey_protocol.messages import tamp as tp
from pigey_protocol.messages import vla_server as vla
from pigey_protocol.messages.common import CameraFrame, FailureCode, Observation, Pose

from services.orchestrator.backends import Backends, StopReport

GRIPPER_AT = (0.4, 0.0, 0.35)  # where the fake robot holds what it grasped


def _observation(is_grasped: bool) -> Observation:
    obs = Observation.example()
    frame = CameraFrame.example()
    fields = {f: getattr(obs.robot, f) for f in obs.robot.__struct_fields__}
    fields |= {"is_grasped": is_grasped, "ee_pose": Pose(position=GRIPPER_AT)}
    return Observation(cameras={"exterior_1": frame, "wrist": frame}, robot=obs.robot.__class__(**fields))


class FakeBackends(Backends):
    def __init__(
        self,
        objects: dict[str, tuple[float, float, float]] | None = None,
        *,
        fail_picks=(),
        empty_picks=(),
        wrong_picks=None,
    ) -> None:
        self.objects = dict(objects or {"cup": (0.45, 0.2, 0.045), "basket": (0.55, -0.3, 0.045)})
        self.fail_picks, self.empty_picks = set(fail_picks), set(empty_picks)
        self.wrong_picks = dict(wrong_picks or {})
        self.held: str | None = None
        self.calls: list[tuple[str, object]] = []
        self.stopped = 0

    def _result(self, success: bool, failure: FailureCode | None = None, message: str = "") -> tp.ActionResult:
        return tp.ActionResult(
            success=success,
            failure=failure,
            message=message,
            is_grasped=self.held is not None,
            gripper_width_m=0.05 if self.held else 0.085,
            elapsed_s=0.01,
            images_after={"wrist": np.zeros((4, 6, 3), np.uint8)},
        )

    def perceive(self) -> perc.PerceiveReply:
        self.calls.append(("perceive", None))
        detections = [
            perc.Detection(
                label=label,
                centroid_m=GRIPPER_AT if label == self.held else pos,
                extents_m=(0.08, 0.08, 0.09),
                colour="white",
            )
            for label, pos in self.objects.items()
        ]
        return perc.PerceiveReply(detections=detections, observation=_observation(self.held is not None))

    def pick(self, label, detections) -> tp.ActionResult:
        self.calls.append(("pick", label))
        if label in self.fail_picks:
            return self._result(False, FailureCode.NO_GRASP_FOUND, "no antipodal grasp")
        if label in self.empty_picks:
            return self._result(True)  # optimistic backend, empty gripper
        self.held = self.wrong_picks.get(label, label)
        return self._result(True)

    def drop_above(self, request) -> tp.ActionResult:
        self.calls.append(("drop_above", request.target_label))
        if self.held is None:
            return self._result(False, FailureCode.NOT_HOLDING)
        if request.target_label is not None:
            x, y, z = self.objects[request.target_label]
            self.objects[self.held] = (x, y, z + 0.02)
        else:
            self.objects[self.held] = (request.abs_x, request.abs_y, request.abs_z)
        self.held = None
        return self._result(True)

    def rollout(self, subgoal, max_steps) -> vla.RolloutReply:
        self.calls.append(("rollout", subgoal))
        return vla.RolloutReply(
            steps=max_steps,
            failure=FailureCode.STEP_BUDGET_EXHAUSTED,
            elapsed_s=0.1,
            observation=_observation(self.held is not None),
        )

    def release(self) -> tp.ActionResult:
        self.calls.append(("release", None))
        self.held = None
        return self._result(True)

    def go_home(self) -> tp.ActionResult:
        self.calls.append(("go_home", None))
        return self._result(True)

    def look_away(self, wait_s) -> tp.ActionResult:
        self.calls.append(("look_away", wait_s))
        return self._result(True)

    def look_back(self, verify_only, wait_s) -> tp.ActionResult:
        self.calls.append(("look_back", verify_only))
        return self._result(True)

    def verify_candidate(self, label, query) -> perc.VerifyCandidateReply:
        self.calls.append(("verify_candidate", label))
        return perc.VerifyCandidateReply(answer="yes", reason="fake says yes")

    def observe(self) -> Observation:
        return _observation(self.held is not None)

    def stop(self) -> StopReport:
        self.stopped += 1
        return StopReport(robot_acknowledged=True, attempts=1, robot_ms=0.1, cancels={"tamp": "acknowledged"})
