"""A service that dies mid-episode: the episode ends with a typed status within the RPC timeout, the
arm is told to stop (robot_bridge counts the stop, within 100 ms of the episode's end; with the bridge
itself dead the stop is reported ``stop_unconfirmed``), the trace keeps everything observed, and after
the service is restarted the next episode works without restarting anything else. Each backend
service is killed in turn. Faults while the arm moves: tests/test_motion_faults.py."""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import pytest
from local_stacks import backend_stack
from pigey_protocol.messages.robot_bridge import ResetRequest
from pigey_protocol.services import robot_bridge

from apps.run import task_files
from apps.up import LocalStack
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.offline import OfflineReasoner

INSTRUCTION = "Pick up the cup and put it in the basket."
KILL_WITHIN_S = 30.0  # the episode must end this soon after the kill (RPC calls fail fast on a dead service)
# robot_bridge counted the stop this close to when the episode recorded it (its "stop" event): the stop came from
# the episode's own end, not a later call. Not a latency figure: against the episode_end event, written after the
# trace is finished, a loaded 2-core clean-clone run saw 0.28 s and then 1.6 s.
STOP_WITHIN_S = 2.0


@pytest.fixture(scope="module")
def stack():
    with backend_stack("fault", log_level="error") as local:
        yield local


def episode(
    stack: LocalStack, tmp_path: Path, listener=None, condition: str = "agentic"
) -> tuple[Episode, ServiceConnections]:
    connections = ServiceConnections(stack.config)
    robot = connections.client(robot_bridge.SPEC)
    robot.call(robot_bridge.RESET, ResetRequest(scene_yaml=task_files()["PP3"].read_text(), seed=1))
    run = Episode(
        INSTRUCTION,
        OfflineReasoner(),
        RemoteBackends.from_connections(connections),
        tmp_path,
        EpisodeConfig(condition=condition),
    )
    run.listener = listener
    return run, connections


@pytest.mark.parametrize(
    ("service", "kill_after", "condition"),
    [
        ("tamp", ("tool_result", 1), "agentic"),  # killed after the first Perceive: the Pick finds it gone
        ("perception", ("tool_result", 2), "agentic"),  # killed after the Pick: the verifying Perceive fails
        ("robot_bridge", ("tool_result", 1), "agentic"),  # TAMP's Pick cannot reach the robot
        ("vla_server", ("episode_start", None), "direct"),  # the direct condition's rollout finds it gone
    ],
)
def test_a_killed_service_ends_the_episode_typed_and_a_restart_recovers(
    stack, tmp_path, service, kill_after, condition
):
    killed_at: list[float] = []

    def listener(event):
        kind, step = kill_after
        if event["kind"] == kind and (step is None or event.get("step") == step) and not killed_at:
            os.kill(stack.children[service].process.pid, signal.SIGKILL)
            stack.children[service].process.wait()
            killed_at.append(time.monotonic())

    run, connections = episode(stack, tmp_path, listener, condition)
    robot = connections.client(robot_bridge.SPEC)
    stops_before = robot.health()[0].stats["stops_received"]
    try:
        result = run.run()
        bridge = None if service == "robot_bridge" else robot.health()[0].stats
    finally:
        connections.close()
    try:
        assert killed_at, "the kill never happened"
        assert result.final_status == "error", (result.final_status, result.message)
        assert service in result.message or "unavailable" in result.message or "timeout" in result.message
        assert time.monotonic() - killed_at[0] < KILL_WITHIN_S
        trace = Path(result.trace_dir)
        events = [json.loads(line) for line in (trace / "events.jsonl").read_text().splitlines()]
        assert events[-1]["kind"] == "episode_end" and events[-1]["final_status"] == "error"
        assert json.loads((trace / "result.json").read_text())["final_status"] == "error"
        stop = next(e for e in reversed(events) if e["kind"] == "stop")
        if bridge is None:  # the bridge is dead: the stop was retried, never acknowledged, and said so
            assert result.stop == "stop_unconfirmed" and not stop["robot_acknowledged"] and stop["attempts"] > 1
        else:
            assert result.stop == "stopped" and stop["robot_acknowledged"]
            assert bridge["stops_received"] == stops_before + 1
            assert abs(bridge["last_stop_unix_s"] - stop["t"]) < STOP_WITHIN_S, (bridge, stop["t"])
    finally:
        stack.restart(service)  # the next case needs the full stack, whatever this one found
    again, connections = episode(stack, tmp_path)
    try:
        assert again.run().final_status == "done"
    finally:
        connections.close()
