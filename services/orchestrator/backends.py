"""What the tools run on: perception, TAMP, the VLA server and the robot bridge, through ``protocol/``.

:class:`Backends` is the interface the tool executor needs; :class:`RemoteBackends` implements it
with RPC clients (any transport, any machine). RPC errors propagate as
:class:`~pigey_protocol.errors.RpcError`; the executor decides which end a tool call and which end
the episode.
"""

from __future__ import annotations

import abc

from pigey_protocol import ServiceClient
from pigey_protocol.messages import perception as perc
from pigey_protocol.messages import tamp as tp
from pigey_protocol.messages import vla_server as vla
from pigey_protocol.messages.common import Empty, Observation
from pigey_protocol.messages.robot_bridge import ObserveRequest
from pigey_protocol.services import perception, robot_bridge, tamp, vla_server


class Backends(abc.ABC):
    @abc.abstractmethod
    def perceive(self) -> perc.PerceiveReply: ...

    @abc.abstractmethod
    def pick(self, label: str, detections: list[perc.Detection] | None) -> tp.ActionResult: ...

    @abc.abstractmethod
    def drop_above(self, request: tp.DropAboveRequest) -> tp.ActionResult: ...

    @abc.abstractmethod
    def rollout(self, subgoal: str, max_steps: int) -> vla.RolloutReply: ...

    @abc.abstractmethod
    def release(self) -> tp.ActionResult: ...

    @abc.abstractmethod
    def go_home(self) -> tp.ActionResult: ...

    @abc.abstractmethod
    def look_away(self, wait_s: float) -> tp.ActionResult: ...

    @abc.abstractmethod
    def look_back(self, verify_only: bool, wait_s: float) -> tp.ActionResult: ...

    @abc.abstractmethod
    def verify_candidate(self, label: str, query: str) -> perc.VerifyCandidateReply: ...

    @abc.abstractmethod
    def observe(self) -> Observation: ...

    @abc.abstractmethod
    def stop(self) -> None:
        """Stop the arm now and cancel running rollouts and TAMP actions (best effort, never raises)."""


class RemoteBackends(Backends):
    def __init__(
        self,
        robot: ServiceClient,
        perception_client: ServiceClient,
        tamp_client: ServiceClient,
        vla_client: ServiceClient,
    ) -> None:
        self.robot, self.perception, self.tamp, self.vla = robot, perception_client, tamp_client, vla_client

    @classmethod
    def from_connections(cls, connections) -> RemoteBackends:
        return cls(
            connections.client(robot_bridge.SPEC),
            connections.client(perception.SPEC),
            connections.client(tamp.SPEC),
            connections.client(vla_server.SPEC),
        )

    def perceive(self) -> perc.PerceiveReply:
        return self.perception.call(perception.PERCEIVE, perc.PerceiveRequest())

    def pick(self, label: str, detections: list[perc.Detection] | None) -> tp.ActionResult:
        return self.tamp.call(tamp.PICK, tp.PickRequest(label=label, detections=detections))

    def drop_above(self, request: tp.DropAboveRequest) -> tp.ActionResult:
        return self.tamp.call(tamp.DROP_ABOVE, request)

    def rollout(self, subgoal: str, max_steps: int) -> vla.RolloutReply:
        return self.vla.call(
            vla_server.ROLLOUT, vla.RolloutRequest(subgoal=subgoal, max_steps=max_steps, record_frames=True)
        )

    def release(self) -> tp.ActionResult:
        return self.tamp.call(tamp.RELEASE, Empty())

    def go_home(self) -> tp.ActionResult:
        return self.tamp.call(tamp.GO_HOME, Empty())

    def look_away(self, wait_s: float) -> tp.ActionResult:
        return self.tamp.call(tamp.LOOK_AWAY, tp.LookAwayRequest(wait_s=wait_s))

    def look_back(self, verify_only: bool, wait_s: float) -> tp.ActionResult:
        return self.tamp.call(tamp.LOOK_BACK, tp.LookBackRequest(verify_only=verify_only, wait_s=wait_s))

    def verify_candidate(self, label: str, query: str) -> perc.VerifyCandidateReply:
        return self.perception.call(perception.VERIFY_CANDIDATE, perc.VerifyCandidateRequest(label=label, query=query))

    def observe(self) -> Observation:
        return self.robot.call(robot_bridge.OBSERVE, ObserveRequest(depth=False))

    def stop(self) -> None:
        for client, method in (
            (self.vla, vla_server.CANCEL),
            (self.tamp, tamp.CANCEL),
            (self.robot, robot_bridge.STOP),
        ):
            try:
                client.call(method, Empty(), timeout_s=2.0)
            except Exception:  # noqa: BLE001 - stopping is best effort on every service
                pass
