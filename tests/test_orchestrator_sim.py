"""Whole simulated episodes: every reasoner (the API ones through their real SDKs against local fake
servers) drives the real stack — MuJoCo robot bridge, perception, TAMP, VLA server over zenoh — on
task PP3, and the simulator's predicate (read here, by the test, as the harness does) holds."""

from __future__ import annotations

import contextlib

import pytest
from fakes.fake_anthropic_server import FakeAnthropic
from fakes.fake_openai_server import FakeOpenAI
from pigey_protocol.messages.robot_bridge import EvaluateRequest, ResetRequest
from pigey_protocol.services import robot_bridge

from apps.run import backend_stack, task_files
from pigey.runtime.config import load_config
from pigey.runtime.connections import ServiceConnections
from services.orchestrator.backends import RemoteBackends
from services.orchestrator.loop import Episode
from services.orchestrator.reasoners.base import build_reasoner

FAST = {"backoff_s": 0.01, "retries": 2, "timeout_s": 60.0}


@pytest.fixture(scope="module")
def stack():
    with backend_stack(load_config(None)) as config:
        connections = ServiceConnections(config)
        yield connections
        connections.close()


@contextlib.contextmanager
def reasoner_for(name, monkeypatch):
    if name == "anthropic":
        fake = FakeAnthropic()
        with fake.serve() as url:
            monkeypatch.setenv("ANTHROPIC_API_KEY", "sk-test")
            monkeypatch.setenv("ANTHROPIC_BASE_URL", url)
            yield build_reasoner("anthropic", **FAST), fake
    elif name == "openai":
        fake = FakeOpenAI()
        with fake.serve() as url:
            monkeypatch.setenv("PIGEY_OPENAI_BASE_URL", url + "/v1")
            monkeypatch.setenv("PIGEY_OPENAI_MODEL", "local-vlm")
            yield build_reasoner("openai", **FAST), fake
    else:
        yield build_reasoner(name), None


@pytest.mark.parametrize("name", ["offline", "anthropic", "openai"])
def test_a_reasoner_drives_a_full_simulated_pick_and_place(name, stack, monkeypatch, tmp_path):
    task = task_files()["PP3"].read_text()
    robot = stack.client(robot_bridge.SPEC)
    robot.call(robot_bridge.RESET, ResetRequest(scene_yaml=task, seed=2))
    with reasoner_for(name, monkeypatch) as (reasoner, fake):
        result = Episode(
            "Pick up the cup and put it in the basket.", reasoner, RemoteBackends.from_connections(stack), tmp_path
        ).run()
    assert result.final_status == "done", result.message
    holds = robot.call(robot_bridge.SIM_EVALUATE, EvaluateRequest(predicate="in(cup, basket)")).holds
    assert holds, result.tool_calls
    if fake is not None:
        assert len(fake.requests) == result.steps  # one model turn per tool call
