"""The robot bridge core of the ``libero`` backend: the common methods plus LIBERO's reset and checks.

``reset`` takes a LIBERO scene name (``ResetRequest.scene = "libero_object_swap/3"``) and uses the
request's ``seed`` as the index of the task's official initial state. ``sim_segmentation``,
``libero_task`` and ``libero_success`` are simulator-only (harness-side) methods, like ``sim_*``
on the MuJoCo backend: the orchestrator and its reasoners never call them.
"""

from __future__ import annotations

from pigey_protocol.errors import BadRequest, NotFound
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty

from ..core import RobotBridgeCore
from ..safety import SafetyGuard
from .robot import LiberoRobot
from .scenes import LiberoSceneError


class LiberoBridgeCore(RobotBridgeCore):
    robot: LiberoRobot

    def _make_guard(self) -> SafetyGuard:
        """The guard over the Panda's own links and tool rotation (its MuJoCo model, not the FR3's)."""
        return SafetyGuard(
            self.robot.limits(),
            self.robot.tcp_position,
            link_positions=self.robot.link_positions,
            tcp_rotation=self.robot.tcp_rotation,
        )

    def reset(self, request: rb.ResetRequest) -> rb.ResetReply:
        if request.scene is None:
            raise BadRequest(
                "the libero backend resets to a LIBERO task by name: scene='<suite>/<task index>' "
                "(e.g. 'libero_object_swap/0'), seed = the official initial state's index"
            )
        try:
            task = self.robot.load(request.scene, request.seed)
        except LiberoSceneError as exc:
            raise BadRequest(str(exc)) from None
        self.leases.authorize(request.lease_id)
        self.guard = self._make_guard()
        return rb.ResetReply(
            scene=task.name,
            seed=request.seed,
            object_count=len(self.robot.object_names),
            observation=self.robot.capture(None, True),
        )

    def sim_segmentation(self, request: rb.SegmentationRequest) -> rb.SegmentationReply:
        names = request.cameras or self.robot.camera_names()
        unknown = [n for n in names if n not in self.robot.camera_names()]
        if unknown:
            raise NotFound(f"unknown camera {unknown[0]!r}; cameras: {', '.join(self.robot.camera_names())}")
        objects = [
            rb.SegmentedObject(segment_id=i, object_id=name, label=self.robot.labels[name])
            for i, name in enumerate(self.robot.object_names)
        ]
        return rb.SegmentationReply(masks={n: self.robot.segmentation(n) for n in names}, objects=objects)

    def libero_task(self, request: Empty) -> rb.LiberoTaskReply:
        task = self.robot.task
        return rb.LiberoTaskReply(
            scene=task.name,
            suite=task.suite,
            task_index=task.index,
            instruction=task.language,
            horizon=task.horizon,
            init_index=self.robot.init_index,
            init_states=len(task.init_states),
            listed_instruction=task.listed_language,
        )

    def libero_success(self, request: Empty) -> rb.LiberoSuccessReply:
        return rb.LiberoSuccessReply(
            success=self.robot.success(), scene=self.robot.task.name, init_index=self.robot.init_index
        )
