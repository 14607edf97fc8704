"""Faults *while the arm moves*: the orchestrator SIGKILLed mid-Pick and mid-rollout, the zenoh router
SIGKILLed mid-Pick. The simulator runs at real time (``PIGEY_ROBOT_REALTIME_FACTOR=1``), as a real
arm would, so a motion outlives its supervisor unless the motion lease stops it.

The orchestrator is a process of its own (tests/episode_child.py: the real agent loop and
backends), the router too, so either can be killed. The test watches the arm over JSON lines
(robot_bridge ``status``, answered even mid-motion), which does not go through the router.

Acceptance (issue 18): 0.5 s after the kill the joints change by < 0.01 rad (measured from
kill + 0.5 s to kill + 2 s), vla_server is not busy 1 s after, and the bridge records that it
stopped the arm (a lapsed lease; where the orchestrator survives, its stop is reported
``stop_unconfirmed`` because the router is gone).
"""

from __future__ import annotations

import dataclasses
import json
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from pigey_protocol import ServiceClient
from pigey_protocol.messages.robot_bridge import ResetRequest
from pigey_protocol.services import SERVICES, robot_bridge
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import JsonLinesClientTransport

from apps.run import BACKEND_SERVICES, task_files
from apps.up import LocalStack
from pigey.runtime.config import load_config
from pigey.settings import subprocess_env

ROOT = Path(__file__).resolve().parents[1]
INSTRUCTION = "Pick up the cup and put it in the basket."
HELD_RAD = 0.01
LEASE_TTL_S = 0.35
ROUTER = (
    "import sys, time\n"
    "from pigey_protocol.transport import ZenohConfig, open_session\n"
    "s = open_session(ZenohConfig(mode='router', connect=(), listen=(sys.argv[1],)))\n"
    "print('up', flush=True)\n"
    "time.sleep(3600)\n"
)
JSONL = ("robot_bridge", "tamp", "vla_server")  # watched over JSON lines, which survive the router


@dataclasses.dataclass
class Stack:
    local: LocalStack
    router: subprocess.Popen
    clients: dict[str, ServiceClient]

    def status(self):
        return self.clients["robot_bridge"].call(robot_bridge.STATUS, timeout_s=5.0)

    def busy(self, service: str) -> bool:
        return self.clients[service].health(5.0)[0].busy


@pytest.fixture(scope="module")
def stack():
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    router = subprocess.Popen([sys.executable, "-c", ROUTER, endpoint], stdout=subprocess.PIPE, text=True)
    assert router.stdout is not None and router.stdout.readline().strip() == "up"
    ports = {name: free_port() for name in JSONL}
    args = {name: ["--transport", "zenoh", "--transport", "jsonl", "--jsonl-port", str(p)] for name, p in ports.items()}
    args["vla_server"] += ["--ws-port", "0"]  # no openpi websocket (another stack may hold port 8000)
    config = dataclasses.replace(load_config(None), namespace=private_namespace("motion"), log_level="error")
    local = LocalStack(
        config,
        BACKEND_SERVICES,
        router_listen=endpoint,
        start_router=False,
        # the lease lapses 0.35 s after the last renewal (default 0.5 s): the arm must hold by kill + 0.5 s,
        # and with a 0.5 s lease the stop lands right at that mark (0.06 rad seen on a loaded machine)
        extra_env={"PIGEY_ROBOT_REALTIME_FACTOR": "1", "PIGEY_ROBOT_LEASE_TTL_S": str(LEASE_TTL_S)},
        service_args=args,
    )
    clients = {
        name: ServiceClient(SERVICES[name], JsonLinesClientTransport("127.0.0.1", port)) for name, port in ports.items()
    }
    try:
        with local:
            local.wait_live(180.0)
            yield Stack(local, router, clients)
    finally:
        for client in clients.values():
            client.close()
        if router.poll() is None:
            router.kill()
        router.wait()


def start_episode(stack: Stack, tmp_path: Path, condition: str) -> tuple[subprocess.Popen, queue.Queue]:
    """Reset the scene, then run one episode in a child process; its events arrive on the queue."""
    scene = task_files()["PP3"].read_text()
    stack.clients["robot_bridge"].call(robot_bridge.RESET, ResetRequest(scene_yaml=scene, seed=1), timeout_s=60.0)
    env = subprocess_env(**stack.local.config.child_env(), PYTHONPATH=str(ROOT))
    child = subprocess.Popen(
        [sys.executable, str(ROOT / "tests" / "episode_child.py"), INSTRUCTION, condition, str(tmp_path)],
        env=env,
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
    )
    events: queue.Queue = queue.Queue()

    def read() -> None:
        assert child.stdout is not None
        for line in child.stdout:
            events.put(json.loads(line))
        events.put(None)

    threading.Thread(target=read, daemon=True).start()
    return child, events


def wait_for(events: queue.Queue, accept, timeout_s: float = 90.0) -> dict:
    deadline = time.monotonic() + timeout_s
    while True:
        event = events.get(timeout=max(0.1, deadline - time.monotonic()))
        assert event is not None, "the episode process ended before the expected event"
        if accept(event):
            return event


def wait_until_moving(stack: Stack, timeout_s: float = 60.0) -> None:
    """Until the joints change by > 2 mrad within 0.2 s: the arm is moving now."""
    deadline = time.monotonic() + timeout_s
    previous = stack.status().joint_positions
    while True:
        time.sleep(0.2)
        now = stack.status().joint_positions
        if np.max(np.abs(now - previous)) > 0.002:
            return
        previous = now
        assert time.monotonic() < deadline, "the arm never moved"


def assert_holds_after(stack: Stack, killed_at: float, lapses_before: int) -> dict:
    """The acceptance checks after a kill at ``killed_at``; returns the figures."""
    time.sleep(max(0.0, killed_at + 0.5 - time.monotonic()))
    q_half = stack.status().joint_positions
    time.sleep(max(0.0, killed_at + 1.0 - time.monotonic()))
    vla_busy = stack.busy("vla_server")
    time.sleep(max(0.0, killed_at + 2.0 - time.monotonic()))
    status = stack.status()
    drift = float(np.max(np.abs(status.joint_positions - q_half)))
    assert drift < HELD_RAD, f"the arm moved {drift:.4f} rad after kill + 0.5 s"
    assert not vla_busy, "vla_server still busy 1 s after the kill"
    assert not status.moving
    assert status.lease_lapses == lapses_before + 1, "the bridge did not stop the arm on the lapsed lease"
    print(f"joint change from kill + 0.5 s to kill + 2 s: {drift:.5f} rad; vla_server busy at kill + 1 s: {vla_busy}")
    return {"drift_rad": drift}


def test_orchestrator_sigkill_mid_pick_holds_the_arm(stack, tmp_path):
    lapses = stack.status().lease_lapses
    child, events = start_episode(stack, tmp_path, "agentic")
    try:
        wait_for(events, lambda e: e["kind"] == "reasoner_turn" and e["tool"] == "Pick")
        wait_until_moving(stack)
        os.kill(child.pid, signal.SIGKILL)
        killed_at = time.monotonic()
        assert_holds_after(stack, killed_at, lapses)
        assert not stack.busy("tamp"), "TAMP still executing the Pick 2 s after its caller died"
    finally:
        child.kill()
        child.wait()


def test_orchestrator_sigkill_mid_rollout_holds_the_arm(stack, tmp_path):
    lapses = stack.status().lease_lapses
    child, events = start_episode(stack, tmp_path, "direct")  # the instruction as one VLARollout
    try:
        wait_for(events, lambda e: e["kind"] == "episode_start")
        wait_until_moving(stack)
        assert stack.busy("vla_server")
        os.kill(child.pid, signal.SIGKILL)
        assert_holds_after(stack, time.monotonic(), lapses)
    finally:
        child.kill()
        child.wait()


def test_router_sigkill_mid_pick_holds_the_arm_and_reports_the_stop_unconfirmed(stack, tmp_path):
    """Last in this module: the stack has no router afterwards."""
    lapses = stack.status().lease_lapses
    child, events = start_episode(stack, tmp_path, "agentic")
    try:
        wait_for(events, lambda e: e["kind"] == "reasoner_turn" and e["tool"] == "Pick")
        wait_until_moving(stack)
        stack.router.send_signal(signal.SIGKILL)
        killed_at = time.monotonic()
        assert_holds_after(stack, killed_at, lapses)
        end = wait_for(events, lambda e: e["kind"] == "episode_end", timeout_s=60.0)
        assert end["final_status"] == "error", end
        assert end["stop"] == "stop_unconfirmed", end  # the stop could not reach the bridge: said so
    finally:
        child.kill()
        child.wait()
