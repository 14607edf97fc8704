"""Service processes as users run them: `pigey serve`, `pigey up`, `pigey smoke`, signals, death.

Each test uses a private router on a free port and a private namespace.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from pigey_protocol import ServiceClient, Unavailable
from pigey_protocol.messages.robot_bridge import ObserveRequest
from pigey_protocol.services import SERVICES, orchestrator, robot_bridge
from pigey_protocol.testing import client_session, free_port, private_namespace
from pigey_protocol.transport import JsonLinesClientTransport, ZenohClientTransport, live_services

PIGEY = [sys.executable, "-m", "pigey"]


def _env(router: str, namespace: str, **extra: str) -> dict[str, str]:
    return {
        **os.environ,
        "PIGEY_NAMESPACE": namespace,
        "PIGEY_ZENOH_CONNECT": router,
        "PIGEY_LOG_FORMAT": "json",
        "PIGEY_HTTP_PORT": "0",  # the orchestrator's HTTP API on any free port, not a running stack's 8080
        **extra,
    }


def _wait_live(session, namespace: str, services: set[str], timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not services <= live_services(session, namespace, 0.5):
        assert time.monotonic() < deadline, f"not live: {services - live_services(session, namespace, 0.5)}"
        time.sleep(0.1)


def _serve_perception_over_jsonl(router: str, **extra: str) -> tuple[subprocess.Popen, ServiceClient]:
    """`pigey serve perception` on JSON lines only (no router needed), and a client to it."""
    port = free_port()
    proc = subprocess.Popen(
        [*PIGEY, "serve", "perception", "--transport", "jsonl", "--jsonl-port", str(port)],
        env=_env(router, private_namespace(), **extra),
        stderr=subprocess.DEVNULL,
    )
    return proc, ServiceClient(SERVICES["perception"], JsonLinesClientTransport("127.0.0.1", port))


def _wait_health(client: ServiceClient, proc: subprocess.Popen, timeout_s: float = 30.0):
    """The service's first health reply; fails if it does not answer in time or exits first."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return client.health()[0]
        except Unavailable:
            assert time.monotonic() < deadline, "the service never answered"
            assert proc.poll() is None, f"the service exited with {proc.returncode} before answering"
            time.sleep(0.1)


@pytest.fixture
def session(router_endpoint):
    s = client_session(router_endpoint)
    yield s
    s.close()


def test_serve_answers_health_then_stops_on_sigterm(router_endpoint, session):
    namespace = private_namespace()
    proc = subprocess.Popen(
        [*PIGEY, "serve", "orchestrator", "--http-port", str(free_port())],
        env=_env(router_endpoint, namespace),
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        _wait_live(session, namespace, {"orchestrator"})
        client = ServiceClient(orchestrator.SPEC, ZenohClientTransport(session, namespace))
        health, _ = client.health()
        assert health.backend and health.ready and health.pid == proc.pid
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=10) == 0
        assert "orchestrator" not in live_services(session, namespace, 0.5)
    finally:
        proc.kill()
        stderr = proc.communicate()[1]
    lines = [json.loads(line) for line in stderr.splitlines() if line.startswith("{")]
    events = [line.get("event") for line in lines]
    assert "serving" in events and "stopped" in events
    assert all(line["service"] == "orchestrator" and line["namespace"] == namespace for line in lines)


def test_a_killed_service_yields_unavailable_quickly(router_endpoint, session):
    namespace = private_namespace()
    proc = subprocess.Popen([*PIGEY, "serve", "tamp"], env=_env(router_endpoint, namespace), stderr=subprocess.DEVNULL)
    try:
        _wait_live(session, namespace, {"tamp"})
        client = ServiceClient(SERVICES["tamp"], ZenohClientTransport(session, namespace))
        client.health()
        proc.kill()
        proc.wait(10)
        deadline = time.monotonic() + 10
        while True:  # the router notices the closed connection; until then a call may still time out
            started = time.monotonic()
            try:
                client.health(timeout_s=2.0)
            except Unavailable:
                assert time.monotonic() - started < 1.0
                break
            except Exception:  # noqa: BLE001 - timeout while the router catches up
                pass
            assert time.monotonic() < deadline, "still answering after kill -9"
            time.sleep(0.1)
    finally:
        proc.kill()


def test_serve_over_json_lines_only(router_endpoint):
    proc, client = _serve_perception_over_jsonl(router_endpoint)
    try:
        health = _wait_health(client, proc)
        assert health.transports == [f"jsonl:127.0.0.1:{client.transport.port}"]
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=10) == 0
    finally:
        client.close()
        proc.kill()


def test_the_simulated_robot_bridge_serves_observations(router_endpoint, session):
    namespace = private_namespace()
    proc = subprocess.Popen(
        [*PIGEY, "serve", "robot_bridge"], env=_env(router_endpoint, namespace), stderr=subprocess.DEVNULL
    )
    try:
        _wait_live(session, namespace, {"robot_bridge"}, timeout_s=60)
        client = ServiceClient(robot_bridge.SPEC, ZenohClientTransport(session, namespace))
        health, _ = client.health()
        assert health.backend == "mujoco" and "observe" in health.methods
        obs = client.call(robot_bridge.OBSERVE, ObserveRequest(cameras=["wrist"]))
        assert obs.cameras["wrist"].rgb.shape == (240, 320, 3)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=20) == 0
    finally:
        proc.kill()


def test_serve_with_a_bad_endpoint_exits_2_with_a_clear_message():
    result = subprocess.run(
        [*PIGEY, "serve", "tamp"],
        env={**os.environ, "PIGEY_ZENOH_CONNECT": "localhost:7447"},
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert result.returncode == 2 and "PROTOCOL/ADDRESS" in result.stderr


def test_up_starts_every_service_and_ctrl_c_stops_them_all(session):
    namespace = private_namespace()
    router = f"tcp/127.0.0.1:{free_port()}"
    proc = subprocess.Popen(
        [*PIGEY, "up", "--router-listen", router, "--namespace", namespace],
        env={**os.environ, "PIGEY_LOG_FORMAT": "json", "PIGEY_HTTP_PORT": "0"},
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    out_lines = []
    try:
        assert proc.stdout is not None
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            assert line, f"pigey up ended early: {out_lines}"
            out_lines.append(line)
            if "services live" in line:
                break
        text = "".join(out_lines)
        assert f"all 5 services live in namespace '{namespace}'" in text
        for name in SERVICES:
            assert f"zenoh:pigey/{namespace}/{name}/*" in text
        viewer = next(line for line in out_lines if line.startswith("viewer: "))
        assert viewer.split()[1].startswith("http://127.0.0.1:") and viewer.split()[1].endswith("/")
        watcher = client_session(router)
        try:
            assert live_services(watcher, namespace) == set(SERVICES)
            pids = [int(line.split()[1]) for line in out_lines if line.split() and line.split()[0] in SERVICES]
            assert len(pids) == 5
            proc.send_signal(signal.SIGINT)
            assert proc.wait(timeout=30) == 0
            for pid in pids:
                assert not _alive(pid), f"child {pid} survived"
        finally:
            watcher.close()
    finally:
        proc.kill()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_smoke_brings_up_the_stack_and_every_call_answers():
    result = subprocess.run(
        [*PIGEY, "smoke", "--json"],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "PIGEY_LOG_LEVEL": "warning"},
    )
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads(result.stdout)
    assert summary["ok"] and {s["service"] for s in summary["services"]} == set(SERVICES)
    calls = {(c["service"], c["method"]): c["answer"] for c in summary["calls"]}
    assert len(calls) == sum(len(s.methods) for s in SERVICES.values())
    # Every call answered in time with its reply or a typed error (examples may be refused by limits).
    assert "timeout" not in calls.values() and "internal" not in calls.values(), calls
    assert calls[("tamp", "health")] == "ok" and calls[("tamp", "pick")] == "ok"  # a typed ActionResult
    assert calls[("robot_bridge", "sim_state")] == "ok"
    assert calls[("robot_bridge", "observe")] == "bad_request"  # the example asks for a camera named "example"


def test_bench_rpc_prints_one_json_object_with_the_documented_keys():
    from apps.bench.rpc import run_rpc_bench

    result = run_rpc_bench(iterations=20)
    for transport in ("zenoh", "jsonl"):
        for payload in ("small", "image"):
            row = result[transport][payload]
            assert {"median_ms", "p90_ms", "raw_median_ms", "ratio"} <= row.keys()
            assert row["median_ms"] > 0 and row["p90_ms"] >= row["median_ms"]
            assert row["ratio"] == pytest.approx(row["median_ms"] / row["raw_median_ms"], rel=0.01)


def test_a_service_stops_when_the_process_that_started_it_is_gone(router_endpoint):
    """`pigey up` / `pigey eval` give each service PIGEY_PARENT_PID: a parent that crashes (here a stand-in
    killed with SIGKILL) must not leave the service serving."""
    parent = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    proc, client = _serve_perception_over_jsonl(router_endpoint, PIGEY_PARENT_PID=str(parent.pid))
    try:
        _wait_health(client, proc)  # fails if the service stopped while its parent was alive
        parent.kill()
        parent.wait(timeout=10)
        assert proc.wait(timeout=15) == 0  # stopped cleanly within a few polls
    finally:
        client.close()
        proc.kill()
        parent.kill()
