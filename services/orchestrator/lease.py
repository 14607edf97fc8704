"""The orchestrator's side of robot_bridge's motion lease (docs/motion_lease.md).

:class:`LeaseKeeper` acquires the lease for one episode, renews it on its own thread every
``ttl_s / 5`` while the episode runs (tool calls and reasoner turns alike), and releases it at the
end. If this process dies, is SIGKILLed, or loses the router, renewals stop and the bridge holds
the arm ``ttl_s`` (0.5 s) after the last one. A renewal the bridge refuses because the lease
lapsed (this process stalled, or the network between them did, for longer than ``ttl_s``) means the
bridge has stopped the arm: the keeper takes a new lease at once (``relapses`` counts them), so the
episode goes on from where the arm stopped — the interrupted action reports its failure, and nothing
moves under the old lease. If a new lease cannot be had (another holder took it), the lease is
*lost*: :meth:`check` then raises and the episode ends.
"""

from __future__ import annotations

import logging
import threading

from pigey_protocol import ServiceClient
from pigey_protocol.errors import Refused, RpcError, Unavailable
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.services import robot_bridge

log = logging.getLogger("pigey.orchestrator.lease")

RENEWALS_PER_TTL = 5


class LeaseKeeper:
    """Holds the motion lease as ``holder`` between :meth:`acquire` and :meth:`release` (a context manager)."""

    def __init__(self, robot: ServiceClient, holder: str) -> None:
        self.robot = robot
        self.holder = holder
        self.lease_id: str | None = None
        self.ttl_s = 0.5
        self.renewals = 0
        self.relapses = 0  # leases that lapsed and were taken again
        self.lost: str | None = None  # why the lease was lost, once it was
        self._done = threading.Event()
        self._thread: threading.Thread | None = None

    def __enter__(self) -> LeaseKeeper:
        self.acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    def acquire(self) -> str:
        """Take the lease (``busy`` if another episode holds it) and start renewing it."""
        reply = self.robot.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder=self.holder))
        self.lease_id, self.ttl_s = reply.lease_id, reply.ttl_s
        self._done.clear()
        self._thread = threading.Thread(target=self._renew_forever, name="lease-renewal", daemon=True)
        self._thread.start()
        return reply.lease_id

    def check(self) -> None:
        """Raise :class:`Unavailable` if the lease was lost (the arm was stopped by the bridge)."""
        if self.lost is not None:
            raise Unavailable(f"robot_bridge motion lease lost: {self.lost}", retryable=False)

    def release(self) -> None:
        """Stop renewing and give the lease back (best effort: an unreachable bridge lets it lapse)."""
        self._done.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None
        if self.lease_id is not None and self.lost is None:
            try:
                self.robot.call(robot_bridge.RELEASE_LEASE, rb.LeaseRequest(lease_id=self.lease_id), timeout_s=1.0)
            except RpcError as exc:
                log.info("releasing the motion lease failed (%s); it lapses by itself", exc)
        self.lease_id = None

    def _renew_forever(self) -> None:
        period = self.ttl_s / RENEWALS_PER_TTL
        assert self.lease_id is not None
        request = rb.LeaseRequest(lease_id=self.lease_id)
        failures = 0
        while not self._done.wait(period):
            try:
                self.robot.call(robot_bridge.RENEW_LEASE, request, timeout_s=self.ttl_s)
                self.renewals += 1
            except Refused as exc:
                log.warning("robot_bridge refused to renew the motion lease (%s); taking a new one", exc.message)
                try:
                    reply = self.robot.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder=self.holder))
                except RpcError as again:
                    self.lost = f"{exc.message}; a new lease was refused: {again}"
                    return
                self.lease_id, self.relapses = reply.lease_id, self.relapses + 1
                request = rb.LeaseRequest(lease_id=reply.lease_id)
            except RpcError as exc:  # unreachable for now: keep trying; the bridge holds the arm meanwhile
                failures += 1
                if failures == 1 or failures % 50 == 0:  # once, then every ~5 s
                    log.warning("renewing the motion lease failed (%d in a row): %s", failures, exc)
                continue
            failures = 0
