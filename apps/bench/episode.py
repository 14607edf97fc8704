"""``pigey bench episode``: the orchestrator's own cost per tool call, over real simulated episodes.

Runs task PP3 (cup into basket) with the offline reasoner for several seeds on one embedded stack.
Per tool call the loop measures its own overhead (validation, rules, memory, trace: events, PNG
images, the video frame) apart from the backend's time (the RPC and the work behind it) and the
reasoner's; the backend time is reported beside it as the baseline the overhead is small against.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np
from pigey_protocol.messages.robot_bridge import ResetRequest
from pigey_protocol.services import robot_bridge

from apps.run import backend_stack, task_files
from pigey.runtime.config import load_config
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode
from services.orchestrator.reasoners.offline import OfflineReasoner


def run_episode_bench(seeds: int = 3, task: str = "PP3") -> dict:
    config = load_config(None)
    task_text = task_files()[task].read_text()
    overheads, backend_s, walls, calls, statuses = [], [], [], [], []
    with tempfile.TemporaryDirectory() as traces, backend_stack(config) as stack_config:
        connections = ServiceConnections(stack_config)
        try:
            robot = connections.client(robot_bridge.SPEC)
            for seed in range(seeds):
                robot.call(robot_bridge.RESET, ResetRequest(scene_yaml=task_text, seed=seed))
                instruction = "Pick up the cup and put it in the basket."
                result = Episode(
                    instruction, OfflineReasoner(), RemoteBackends.from_connections(connections), traces
                ).run()
                events = [
                    json.loads(line) for line in (Path(result.trace_dir) / "events.jsonl").read_text().splitlines()
                ]
                for e in events:
                    if e["kind"] == "tool_result":
                        overheads.append(e["overhead_ms"])
                        backend_s.append(e["elapsed_s"])
                walls.append(result.wall_s)
                calls.append(result.steps)
                statuses.append(result.final_status)
        finally:
            connections.close()
    return {
        "overhead_per_call_median_ms": round(float(np.median(overheads)), 3),
        "overhead_per_call_p90_ms": round(float(np.percentile(overheads, 90)), 3),
        "backend_per_call_median_ms": round(float(np.median(backend_s)) * 1e3, 3),
        "episode_wall_s": round(float(np.median(walls)), 3),
        "tool_calls": round(float(np.mean(calls)), 2),
        "episodes": seeds,
        "final_statuses": statuses,
        "task": task,
    }
