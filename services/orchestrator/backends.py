"""What the tools run on: perception, TAMP, the VLA server and the robot bridge, through ``protocol/``.

:class:`Backends` is the interface the tool executor needs; :class:`RemoteBackends` implements it
with RPC clients (any transport, any machine). RPC errors propagate as
:class:`~pigey_protocol.errors.RpcError`; the executor decides which end a tool call and which end
the episode.

Every motion asks to record its steps (:attr:`Backends.record`, default :data:`DEFAULT_RECORD`:
the exterior and wrist cameras at half resolution, 15 Hz), so tool results carry per-step states,
actions and images for the trace (``steps.jsonl``, the video) and datasets (``pigey export lerobot``).

Motion runs under robot_bridge's motion lease (:meth:`Backends.motion_lease`, held for the whole
episode and renewed by :class:`~.lease.LeaseKeeper`); every TAMP action and rollout carries its id.
:meth:`Backends.stop` is the verified stop: the robot stop first, retried until robot_bridge
acknowledges it, with the TAMP and VLA cancels in parallel; it reports what was acknowledged.
"""

from __future__ import annotations

import abc
import contextlib
import dataclasses
import threading
import time
from collections.abc import Iterator

import msgspec
from pigey_protocol import ServiceClient
from pigey_protocol.messages import perception as perc
from pigey_protocol.messages import tamp as tp
from pigey_protocol.messages import vla_server as vla
from pigey_protocol.messages.common import Empty, Observation, RecordRequest
from pigey_protocol.messages.robot_bridge import ObserveRequest
from pigey_protocol.services import perception, robot_bridge, tamp, vla_server

from .lease import LeaseKeeper

STOP_ATTEMPT_TIMEOUT_S = 0.5  # one robot stop call
STOP_DEADLINE_S = 3.0  # keep retrying the robot stop this long
CANCEL_TIMEOUT_S = 2.0
CANCEL_GRACE_S = 0.1  # after the robot's answer, wait this long for the cancels' answers to report them
# What every motion records: an exterior view (the simulator's exterior_1, LIBERO's agentview: each robot
# records those it has) and the wrist, at 15 Hz, DROID's control rate (a rollout's rows come at its policy's rate).
DEFAULT_RECORD = RecordRequest(cameras=["exterior_1", "agentview", "wrist"], hz=15.0, downscale=2)


@dataclasses.dataclass
class StopReport:
    """What a stop reached. ``status``: ``stopped`` (robot_bridge acknowledged) or ``stop_unconfirmed``."""

    robot_acknowledged: bool
    attempts: int  # robot stop calls made
    robot_ms: float | None  # from the first attempt to the acknowledgement
    cancels: dict[str, str]  # service -> "acknowledged", the error, or "pending" (still in flight)
    errors: list[str] = dataclasses.field(default_factory=list)  # failed robot stop attempts

    @property
    def status(self) -> str:
        return "stopped" if self.robot_acknowledged else "stop_unconfirmed"

    def to_json(self) -> dict:
        return {"status": self.status, **dataclasses.asdict(self)}


class Backends(abc.ABC):
    record: RecordRequest | None = None  # what motions record into their replies' ``recorded`` (None: nothing)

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
    def stop(self) -> StopReport | None:
        """Stop the arm now and cancel running rollouts and TAMP actions (never raises); what was acknowledged."""

    @contextlib.contextmanager
    def motion_lease(self, holder: str) -> Iterator[None]:
        """Hold the robot's motion lease as ``holder`` inside the block (default: none needed)."""
        yield


class RemoteBackends(Backends):
    def __init__(
        self,
        robot: ServiceClient,
        perception_client: ServiceClient,
        tamp_client: ServiceClient,
        vla_client: ServiceClient,
        *,
        frame_stride: int = 1,
        record: RecordRequest | None = DEFAULT_RECORD,
    ) -> None:
        """``frame_stride``: a VLA rollout records its cameras' frames (for the trace video) every this
        many control steps; raise it where rendering a frame costs more than a control step (LIBERO on CPU)."""
        if frame_stride < 1:
            raise ValueError(f"frame_stride must be at least 1, got {frame_stride}")
        self.robot, self.perception, self.tamp, self.vla = robot, perception_client, tamp_client, vla_client
        self.frame_stride = frame_stride
        self.record = record
        self._lease: LeaseKeeper | None = None

    @contextlib.contextmanager
    def motion_lease(self, holder: str) -> Iterator[None]:
        """Acquire robot_bridge's motion lease, renew it while the block runs, release it after."""
        with LeaseKeeper(self.robot, holder) as keeper:
            self._lease = keeper
            try:
                yield
            finally:
                self._lease = None

    @property
    def lease_id(self) -> str | None:
        """The motion lease's id for the next motion (raises if the lease was lost)."""
        if self._lease is None:
            return None
        self._lease.check()
        return self._lease.lease_id

    @classmethod
    def from_connections(
        cls, connections, *, frame_stride: int = 1, record: RecordRequest | None = DEFAULT_RECORD
    ) -> RemoteBackends:
        return cls(
            connections.client(robot_bridge.SPEC),
            connections.client(perception.SPEC),
            connections.client(tamp.SPEC),
            connections.client(vla_server.SPEC),
            frame_stride=frame_stride,
            record=record,
        )

    def perceive(self) -> perc.PerceiveReply:
        return self.perception.call(perception.PERCEIVE, perc.PerceiveRequest())

    def pick(self, label: str, detections: list[perc.Detection] | None) -> tp.ActionResult:
        request = tp.PickRequest(label=label, detections=detections, lease_id=self.lease_id, record=self.record)
        return self.tamp.call(tamp.PICK, request)

    def drop_above(self, request: tp.DropAboveRequest) -> tp.ActionResult:
        return self.tamp.call(
            tamp.DROP_ABOVE, msgspec.structs.replace(request, lease_id=self.lease_id, record=self.record)
        )

    def rollout(self, subgoal: str, max_steps: int) -> vla.RolloutReply:
        """A rollout; with :attr:`record` its steps (whose images also make the video), else its frames."""
        request = vla.RolloutRequest(
            subgoal=subgoal,
            max_steps=max_steps,
            record_frames=self.record is None,
            frame_stride=self.frame_stride,
            lease_id=self.lease_id,
            record=self.record,
        )
        return self.vla.call(vla_server.ROLLOUT, request)

    def release(self) -> tp.ActionResult:
        return self.tamp.call(tamp.RELEASE, tp.MotionRequest(lease_id=self.lease_id, record=self.record))

    def go_home(self) -> tp.ActionResult:
        return self.tamp.call(tamp.GO_HOME, tp.MotionRequest(lease_id=self.lease_id, record=self.record))

    def look_away(self, wait_s: float) -> tp.ActionResult:
        request = tp.LookAwayRequest(wait_s=wait_s, lease_id=self.lease_id, record=self.record)
        return self.tamp.call(tamp.LOOK_AWAY, request)

    def look_back(self, verify_only: bool, wait_s: float) -> tp.ActionResult:
        request = tp.LookBackRequest(verify_only=verify_only, wait_s=wait_s, lease_id=self.lease_id, record=self.record)
        return self.tamp.call(tamp.LOOK_BACK, request)

    def verify_candidate(self, label: str, query: str) -> perc.VerifyCandidateReply:
        return self.perception.call(perception.VERIFY_CANDIDATE, perc.VerifyCandidateRequest(label=label, query=query))

    def observe(self) -> Observation:
        return self.robot.call(robot_bridge.OBSERVE, ObserveRequest(depth=False))

    def stop(self) -> StopReport:
        """The robot stop first, retried until acknowledged (up to ``STOP_DEADLINE_S``), cancels beside it."""
        cancels: dict[str, str] = {}

        def cancel(name: str, client: ServiceClient, method) -> None:
            try:
                client.call(method, Empty(), timeout_s=CANCEL_TIMEOUT_S)
                cancels[name] = "acknowledged"
            except Exception as exc:  # noqa: BLE001 - a cancel that fails is reported, never raised
                cancels[name] = f"{type(exc).__name__}: {exc}"

        started = time.monotonic()
        report = StopReport(robot_acknowledged=False, attempts=0, robot_ms=None, cancels=cancels)
        threads = [
            threading.Thread(target=self._stop_robot, args=(report, started), daemon=True),  # the arm first
            threading.Thread(target=cancel, args=("vla_server", self.vla, vla_server.CANCEL), daemon=True),
            threading.Thread(target=cancel, args=("tamp", self.tamp, tamp.CANCEL), daemon=True),
        ]
        for thread in threads:
            thread.start()
        threads[0].join(timeout=STOP_DEADLINE_S + 1.0)  # the robot: acknowledged, or given up
        for thread in threads[1:]:  # the cancels: whatever answered by now (a dead service answers at once)
            thread.join(timeout=CANCEL_GRACE_S)
        for name in ("vla_server", "tamp"):
            cancels.setdefault(name, "pending")
        return dataclasses.replace(report, cancels=dict(cancels))

    def _stop_robot(self, report: StopReport, started: float) -> None:
        """Call robot_bridge ``stop`` until it answers or ``STOP_DEADLINE_S`` passes."""
        while time.monotonic() - started < STOP_DEADLINE_S:
            report.attempts += 1
            try:
                self.robot.call(robot_bridge.STOP, Empty(), timeout_s=STOP_ATTEMPT_TIMEOUT_S)
            except Exception as exc:  # noqa: BLE001 - any failure is an unacknowledged attempt, retried
                report.errors.append(f"{type(exc).__name__}: {exc}")
                time.sleep(0.05)
                continue
            report.robot_acknowledged = True
            report.robot_ms = round((time.monotonic() - started) * 1e3, 1)
            return
