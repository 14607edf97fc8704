"""The motion lease (docs/motion_lease.md): pure rules with a fake clock, then a served simulated
bridge over each transport, where a trajectory ends when its caller stops renewing."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from pigey_protocol import Busy, Refused, Unavailable
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.common import Empty, Trajectory
from pigey_protocol.services import robot_bridge
from sim_motion import joint_path

from pigey.task import Placement
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.lease import LeaseKeeper
from services.orchestrator.loop import Episode
from services.orchestrator.reasoners.offline import OfflineReasoner
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.lease import LeaseTable
from services.robot_bridge.sim.mujoco_robot import make_robot


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_a_lease_lives_ttl_after_its_last_renewal_then_lapses_once():
    clock = Clock()
    table = LeaseTable(0.5, required=True, clock=clock)
    lease = table.acquire("episode-a")
    clock.now += 0.4
    table.renew(lease.lease_id)
    clock.now += 0.4  # 0.8 s after acquiring, 0.4 s after the renewal: still valid
    table.authorize(lease.lease_id)
    assert table.expire() is None
    clock.now += 0.11
    assert table.expire().lease_id == lease.lease_id
    assert table.expire() is None and table.lapses == 1
    with pytest.raises(Refused, match="lapsed"):
        table.authorize(lease.lease_id)
    with pytest.raises(Refused, match="lapsed"):
        table.renew(lease.lease_id)


def test_a_lease_is_exclusive_while_valid():
    clock = Clock()
    table = LeaseTable(0.5, required=False, clock=clock)
    lease = table.acquire("episode-a")
    assert table.acquire("episode-a").lease_id == lease.lease_id  # the same holder gets its own lease back
    with pytest.raises(Busy, match="episode-a"):
        table.acquire("pigey run")
    with pytest.raises(Busy):
        table.authorize(None)  # unleased motion beside a lease
    clock.now += 0.6
    other = table.acquire("pigey run")  # the old one lapsed
    assert other.lease_id != lease.lease_id
    assert table.release(other.lease_id)
    table.authorize(None)  # free again, and leases are optional here


def test_a_real_robot_refuses_motion_without_a_lease():
    table = LeaseTable(0.5, required=True, clock=Clock())
    with pytest.raises(Refused, match="acquire_lease"):
        table.authorize(None)
    with pytest.raises(Refused, match="unknown"):
        table.authorize("f" * 32)


@pytest.fixture
def paced_core():
    """A simulated bridge paced to real time, with a 0.5 s lease."""
    block = Placement(
        id="block", kind="block", label="block", colour="red", size="medium", x=0.55, y=0.0, z=0.0, yaw=0.0
    )
    core = SimulatedBridgeCore(make_robot([block]), lambda r: ("none", 0), realtime_factor=1.0)
    yield core
    core.close()


def _long_move(core) -> Trajectory:
    q = core.robot.state().joint_positions
    times, positions = joint_path(q, q + np.array([0.6, 0, 0, 0, 0, 0, 0]), speed_rad_s=0.1)  # ~9 s at real time
    positions[0] = q
    return Trajectory(times_s=times, positions_rad=positions)


def test_a_trajectory_stops_when_its_lease_is_not_renewed(serve, paced_core):
    client = serve(robot_bridge.SPEC, paced_core)
    lease = client.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder="test"))
    assert lease.ttl_s == pytest.approx(0.5)
    result: dict = {}
    request = rb.ExecuteTrajectoryRequest(trajectory=_long_move(paced_core), lease_id=lease.lease_id)
    worker = threading.Thread(target=lambda: result.update(r=client.call(robot_bridge.EXECUTE_TRAJECTORY, request)))
    worker.start()
    renew_until = time.monotonic() + 1.0
    while time.monotonic() < renew_until:  # the caller is alive for 1 s
        client.call(robot_bridge.RENEW_LEASE, rb.LeaseRequest(lease_id=lease.lease_id))
        time.sleep(0.1)
    moving = client.call(robot_bridge.STATUS)
    assert moving.moving and moving.lease_holder == "test"
    last_renewal = time.monotonic()
    worker.join(15)  # then it "dies": the bridge stops the arm ~0.5 s later
    ended = time.monotonic()
    assert not worker.is_alive() and not result["r"].completed
    assert ended - last_renewal < 3.0  # 0.5 s ttl, generous for a loaded machine; the move lasts ~9 s
    status = client.call(robot_bridge.STATUS)
    assert status.lease_lapses == 1 and status.lease_holder is None and not status.moving
    np.testing.assert_allclose(status.joint_positions, paced_core.robot.state().joint_positions, atol=1e-6)
    with pytest.raises(Refused, match="lapsed"):
        client.call(robot_bridge.EXECUTE_TRAJECTORY, request)
    with pytest.raises(Refused, match="lapsed"):
        client.call(robot_bridge.RENEW_LEASE, rb.LeaseRequest(lease_id=lease.lease_id))


def test_a_held_lease_makes_other_callers_busy_and_stops_are_counted(serve, paced_core):
    client = serve(robot_bridge.SPEC, paced_core)
    lease = client.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder="episode"))
    with pytest.raises(Busy, match="episode"):
        client.call(robot_bridge.GRIPPER, rb.GripperRequest(position=1.0))
    with pytest.raises(Busy, match="episode"):
        client.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder="pigey run"))
    client.call(robot_bridge.GRIPPER, rb.GripperRequest(position=0.0, wait=False, lease_id=lease.lease_id))
    client.call(robot_bridge.RELEASE_LEASE, rb.LeaseRequest(lease_id=lease.lease_id))
    client.call(robot_bridge.GRIPPER, rb.GripperRequest(position=0.0, wait=False))  # free again (simulator)
    before = time.time()
    client.call(robot_bridge.STOP)
    client.call(robot_bridge.STOP)
    health, _ = client.health()
    assert health.stats["stops_received"] == 2
    assert before <= health.stats["last_stop_unix_s"] <= time.time()
    assert client.call(robot_bridge.STATUS).lease_lapses == 0


class FakeBridge:
    """A robot_bridge client stand-in for the orchestrator's LeaseKeeper (ttl 0.1 s)."""

    def __init__(self) -> None:
        self.calls: list[str] = []
        self.acquired = 0
        self.refuse_renewal = False
        self.refuse_acquire = False

    def call(self, method, request=None, timeout_s=None):
        self.calls.append(method.name)
        if method.name == "acquire_lease":
            if self.refuse_acquire:
                raise Busy("the arm is leased to 'pigey run'")
            self.acquired += 1
            return rb.LeaseReply(lease_id=f"lease{self.acquired}", holder=request.holder, ttl_s=0.1, remaining_s=0.1)
        if method.name == "renew_lease":
            if self.refuse_renewal:
                self.refuse_renewal = False
                raise Refused("the motion lease lapsed 0.12 s ago")
            return rb.LeaseReply(lease_id=request.lease_id, holder="x", ttl_s=0.1, remaining_s=0.1)
        return Empty()


def _until(condition, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline
        time.sleep(0.01)


def test_the_keeper_renews_takes_a_lapsed_lease_again_and_gives_up_when_refused():
    bridge = FakeBridge()
    keeper = LeaseKeeper(bridge, "orchestrator/e1")
    with keeper:
        assert keeper.lease_id == "lease1"
        _until(lambda: keeper.renewals >= 3)  # every ttl / 5
        bridge.refuse_renewal = True  # this process stalled past the ttl: the bridge stopped the arm
        _until(lambda: keeper.relapses == 1)
        assert keeper.lease_id == "lease2"
        keeper.check()
        bridge.refuse_acquire, bridge.refuse_renewal = True, True  # and now someone else holds the arm
        _until(lambda: keeper.lost is not None)
        with pytest.raises(Unavailable, match="lost"):
            keeper.check()
    assert "release_lease" not in bridge.calls  # a lost lease is not released (it is not ours)
    with LeaseKeeper(FakeBridge(), "orchestrator/e2"):
        pass


def test_an_episode_beside_a_leased_arm_ends_error_without_touching_it(serve, paced_core, tmp_path):
    """`pigey run` beside a running orchestrator: the second episode cannot take the lease."""
    robot = serve(robot_bridge.SPEC, paced_core)
    robot.call(robot_bridge.ACQUIRE_LEASE, rb.AcquireLeaseRequest(holder="orchestrator/first"))
    nobody = object()  # perception, tamp, vla: never reached
    episode = Episode("put the block away", OfflineReasoner(), RemoteBackends(robot, nobody, nobody, nobody), tmp_path)
    result = episode.run()
    assert result.final_status == "error" and "orchestrator/first" in result.message and result.steps == 0
    status = robot.call(robot_bridge.STATUS)
    assert status.stops_received == 0 and status.lease_holder == "orchestrator/first"  # its arm was left alone
