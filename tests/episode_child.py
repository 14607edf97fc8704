"""Test helper: one orchestrator episode in a process of its own, so a test can SIGKILL it mid-motion.

Usage: ``python tests/episode_child.py INSTRUCTION CONDITION TRACE_ROOT`` with the stack's
``PIGEY_*`` variables in the environment. Prints every event as one JSON line on stdout (its kind,
time, step, the tool of a reasoner turn, and the ending's status and stop).
"""

from __future__ import annotations

import json
import sys

from pigey.runtime.config import load_config
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.offline import OfflineReasoner


def main() -> None:
    instruction, condition, trace_root = sys.argv[1:4]
    connections = ServiceConnections(load_config(None))

    def listener(event: dict) -> None:
        fields = {k: event.get(k) for k in ("kind", "t", "step", "final_status", "message", "stop", "status")}
        fields["tool"] = (event.get("call") or {}).get("name")
        print(json.dumps(fields), flush=True)

    episode = Episode(
        instruction,
        OfflineReasoner(),
        RemoteBackends.from_connections(connections),
        trace_root,
        EpisodeConfig(condition=condition),
        listener=listener,
    )
    try:
        episode.run()
    finally:
        connections.close()


if __name__ == "__main__":
    main()
