"""The motion lease: a deadman between the robot bridge and whoever drives the arm.

A caller (the orchestrator, for one episode) acquires the lease, renews it well within its
time-to-live (``ttl_s``, default 0.5 s), passes its ``lease_id`` with every motion command
(directly, or through TAMP and the VLA server, which pass it on), and releases it at the end.
The lease is exclusive: while it is valid, motion without its id is answered ``busy``. When
renewals stop (the caller crashed, was SIGKILLed, or the router between them died) the lease
*lapses* ``ttl_s`` after the last renewal: the bridge stops any running motion, the arm holds
position, and every motion command carrying the lapsed id is refused until the caller acquires
a new lease. A ``stop`` never needs a lease.

Motion without any lease id is allowed only while no lease is held and leases are not required
(``PIGEY_ROBOT_LEASE=optional``, the simulator's default, for tests and benchmarks that drive the
bridge directly); a real robot (``auto`` with a non-simulated backend, or ``required``) refuses it.

:class:`LeaseTable` is pure and thread-safe; time comes from ``clock`` (monotonic seconds).
"""

from __future__ import annotations

import collections
import dataclasses
import threading
import time
import uuid
from collections.abc import Callable

from pigey_protocol.errors import Busy, Refused

LAPSED_REMEMBERED = 64  # lapsed ids kept, so their holders get "lapsed" rather than "unknown"


@dataclasses.dataclass
class Lease:
    lease_id: str
    holder: str
    expires_at: float  # clock seconds
    renewals: int = 0


class LeaseTable:
    """Who may move the arm now. ``ttl_s``: seconds a lease lives after its last renewal."""

    def __init__(self, ttl_s: float, *, required: bool, clock: Callable[[], float] = time.monotonic) -> None:
        if ttl_s <= 0:
            raise ValueError(f"the lease time-to-live must be positive; got {ttl_s}")
        self.ttl_s = ttl_s
        self.required = required
        self._clock = clock
        self._lock = threading.Lock()
        self._current: Lease | None = None
        self._lapsed: collections.OrderedDict[str, float] = collections.OrderedDict()  # id -> when it lapsed
        self.lapses = 0

    # -- caller side ---------------------------------------------------------------------------

    def acquire(self, holder: str) -> Lease:
        """A lease for ``holder`` (the same one renewed if ``holder`` already has it); ``busy`` if another has it."""
        with self._lock:
            now = self._clock()
            self._expire(now)
            current = self._current
            if current is not None and current.holder != holder:
                raise Busy(
                    f"the arm is leased to {current.holder!r} (expires in {max(0.0, current.expires_at - now):.2f} s "
                    "unless renewed); wait for that episode to end, or stop it first"
                )
            if current is None:
                current = self._current = Lease(uuid.uuid4().hex, holder, now + self.ttl_s)
            current.expires_at = now + self.ttl_s
            return dataclasses.replace(current)

    def renew(self, lease_id: str) -> Lease:
        """Extend the lease by ``ttl_s`` from now; ``refused`` if it lapsed or is not the current one."""
        with self._lock:
            now = self._clock()
            self._expire(now)
            current = self._require(lease_id, now)
            current.expires_at = now + self.ttl_s
            current.renewals += 1
            return dataclasses.replace(current)

    def release(self, lease_id: str) -> bool:
        """End the lease now (the arm stays where it is); False if it was not the current lease."""
        with self._lock:
            if self._current is not None and self._current.lease_id == lease_id:
                self._current = None
                return True
            return False

    # -- bridge side ---------------------------------------------------------------------------

    def authorize(self, lease_id: str | None) -> None:
        """Raise unless a motion command carrying ``lease_id`` (None: none) may run now."""
        with self._lock:
            now = self._clock()
            self._expire(now)
            current = self._current
            if lease_id is None:
                if current is not None:
                    raise Busy(
                        f"the arm is leased to {current.holder!r}; motion needs that lease's id "
                        "(or wait for the lease to be released)"
                    )
                if self.required:
                    raise Refused(
                        "this robot moves only under a motion lease: call robot_bridge acquire_lease, renew it "
                        "(renew_lease) well within its ttl_s and pass its lease_id with every motion command"
                    )
                return
            self._require(lease_id, now)

    def valid(self, lease_id: str | None) -> bool:
        """Whether a motion under ``lease_id`` may go on (None: an unleased motion, valid while unleased)."""
        with self._lock:
            now = self._clock()
            if lease_id is None:
                return self._current is None or self._current.expires_at > now
            return self._current is not None and self._current.lease_id == lease_id and self._current.expires_at > now

    def expire(self) -> Lease | None:
        """Retire the current lease if it has lapsed; returns it (once) so the caller can stop the arm."""
        with self._lock:
            return self._expire(self._clock())

    def current(self) -> tuple[Lease | None, float]:
        """(a copy of the current lease or None, seconds until it lapses)."""
        with self._lock:
            now = self._clock()
            self._expire(now)
            if self._current is None:
                return None, 0.0
            return dataclasses.replace(self._current), max(0.0, self._current.expires_at - now)

    # -- internals (lock held) -----------------------------------------------------------------

    def _expire(self, now: float) -> Lease | None:
        current = self._current
        if current is None or current.expires_at > now:
            return None
        self._current = None
        self._lapsed[current.lease_id] = current.expires_at
        while len(self._lapsed) > LAPSED_REMEMBERED:
            self._lapsed.popitem(last=False)
        self.lapses += 1
        return current

    def _require(self, lease_id: str, now: float) -> Lease:
        current = self._current
        if current is not None and current.lease_id == lease_id:
            return current
        if lease_id in self._lapsed:
            raise Refused(
                f"the motion lease lapsed {now - self._lapsed[lease_id]:.2f} s ago (no renewal within "
                f"{self.ttl_s:.2f} s); the arm is holding: acquire a new lease to move again"
            )
        if current is not None:
            raise Busy(f"the arm is leased to {current.holder!r} under another lease id; wait or stop it")
        raise Refused("unknown motion lease id (released, or never acquired here): acquire a new lease")
