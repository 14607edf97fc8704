"""The vla_server RPC core: ``infer``, ``rollout``, ``reset``, ``metadata`` and ``cancel`` over a :class:`Policy`.

``infer`` resizes images (with padding) to the policy's input size, as the rollout does. The
core receives the policy and the robot_bridge client in its constructor (it builds
neither). ``cancel`` is concurrent (answered on the transport thread while a rollout runs on the
worker) and makes the rollout end at its next step with ``failure=cancelled``. Policy failures
become typed RPC errors: a malformed observation ``bad_request``, an unreachable remote policy
``unavailable``, anything else ``internal``.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from pigey_protocol import ServiceClient
from pigey_protocol.errors import BadRequest, Internal, Unavailable
from pigey_protocol.messages.common import CancelReply, Empty
from pigey_protocol.messages.vla_server import InferReply, InferRequest, PolicyMetadata, RolloutReply, RolloutRequest

from .errors import PolicyInputError, PolicyOutputError, PolicyUnavailable, VlaError
from .policy import LockedPolicy, Policy, check_actions, infer_request_to_input
from .rollout import run_rollout

RobotClient = ServiceClient | Callable[[], ServiceClient]


class VlaServerCore:
    """Serves ``policy``; rollouts drive ``robot`` (a robot_bridge client, or a function returning one).

    ``realtime``: pace rollouts at the policy's control rate (a real robot). ``None`` decides
    from robot_bridge health: simulators (they serve ``sim_state``) run as fast as they step.
    """

    def __init__(self, policy: Policy, robot: RobotClient | None = None, *, realtime: bool | None = None) -> None:
        self.policy = policy if isinstance(policy, LockedPolicy) else LockedPolicy(policy)
        self.backend_name = self.policy.metadata.backend
        self._robot = robot
        self._realtime = realtime
        self._cancel = threading.Event()
        self._rolling = threading.Event()

    # -- infer ---------------------------------------------------------------------------------

    def infer(self, request: InferRequest) -> InferReply:
        started = time.perf_counter()
        with _typed_errors("infer"):
            result = self.policy.infer(infer_request_to_input(request, self.policy.metadata.image_size))
            actions = check_actions(result, self.policy.metadata)
        return InferReply(actions=actions, server_timing={"infer_ms": (time.perf_counter() - started) * 1e3})

    def metadata(self, request: Empty) -> PolicyMetadata:
        return self.policy.metadata

    def reset(self, request: Empty) -> Empty:
        with _typed_errors("reset"):
            self.policy.reset()
        return Empty()

    # -- rollout -------------------------------------------------------------------------------

    def robot(self) -> ServiceClient:
        if self._robot is None:
            raise Unavailable("this vla_server has no robot_bridge connection; rollouts need one", retryable=False)
        if not isinstance(self._robot, ServiceClient):
            self._robot = self._robot()
        return self._robot

    def rollout(self, request: RolloutRequest) -> RolloutReply:
        robot = self.robot()
        realtime = self._realtime
        if realtime is None:
            health, _ = robot.health()
            realtime = "sim_state" not in health.methods
        self._cancel.clear()
        self._rolling.set()
        try:
            with _typed_errors("rollout"):
                self.policy.reset()
                return run_rollout(self.policy, robot, request, should_stop=self._cancel.is_set, realtime=realtime)
        finally:
            self._rolling.clear()

    def cancel(self, request: Empty) -> CancelReply:
        """Concurrent: the running rollout (if any) stops at its next control step."""
        was_running = self._rolling.is_set()
        if was_running:
            self._cancel.set()
        return CancelReply(was_running=was_running)

    def interrupt(self) -> None:
        """SIGTERM: end a running rollout early."""
        self._cancel.set()

    def close(self) -> None:
        self.policy.close()


class _typed_errors:
    """Context manager turning policy exceptions into typed RPC errors naming ``what``."""

    def __init__(self, what: str) -> None:
        self.what = what

    def __enter__(self) -> None:
        return None

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc is None or not isinstance(exc, VlaError):
            return False
        if isinstance(exc, PolicyInputError):
            raise BadRequest(f"{self.what}: {exc}") from exc
        if isinstance(exc, PolicyUnavailable):
            raise Unavailable(f"{self.what}: {exc}", retryable=True) from exc
        if isinstance(exc, PolicyOutputError):
            raise Internal(f"{self.what}: the policy misbehaved: {exc}") from exc
        raise Internal(f"{self.what}: {exc}") from exc
