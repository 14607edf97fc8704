"""Services split across two "machines" that know only the router: the workstation group (router,
robot_bridge, tamp) and the GPU-box group (perception, vla_server) are separate process groups, each
service a zenoh client of the one router, sharing a namespace. An episode runs across both."""

from __future__ import annotations

import dataclasses

from pigey_protocol.messages.robot_bridge import EvaluateRequest, ResetRequest
from pigey_protocol.services import robot_bridge
from pigey_protocol.testing import free_port, private_namespace

from apps.run import task_files
from apps.up import LocalStack
from pigey.runtime.config import load_config
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode
from services.orchestrator.reasoners.offline import OfflineReasoner


def test_an_episode_runs_with_the_services_split_across_two_groups(tmp_path):
    router = f"tcp/127.0.0.1:{free_port()}"
    config = dataclasses.replace(load_config(None), namespace=private_namespace("split"), log_level="error")
    with (
        LocalStack(config, ["robot_bridge", "tamp"], router_listen=router) as workstation,
        LocalStack(config, ["perception", "vla_server"], router_listen=router, start_router=False) as gpu_box,
    ):
        workstation.wait_live(180.0)
        gpu_box.wait_live(180.0)
        assert workstation.config.zenoh.connect == gpu_box.config.zenoh.connect == (router,)
        connections = ServiceConnections(workstation.config)
        try:
            robot = connections.client(robot_bridge.SPEC)
            robot.call(robot_bridge.RESET, ResetRequest(scene_yaml=task_files()["PP2"].read_text(), seed=4))
            result = Episode(
                "Pick up the eggplant and put it on the plate.",
                OfflineReasoner(),
                RemoteBackends.from_connections(connections),
                tmp_path,
            ).run()
            assert result.final_status == "done", result.message
            assert robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate="on(eggplant, plate)")).holds
        finally:
            connections.close()
