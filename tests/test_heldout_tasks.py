"""Instructions the offline reasoner was not written against (``tests/heldout_tasks/``) succeed at
the suite's rate: at least 12 of the 13, agentic, seed 0, scored by the harness."""

from __future__ import annotations

from pathlib import Path

import pytest
from pigey_protocol.testing import free_port, private_namespace

from pigey.eval import EvalOptions, run_eval
from pigey.runtime.config import RuntimeConfig
from pigey.runtime.run import BACKEND_SERVICES
from pigey.runtime.up import LocalStack

HELDOUT = sorted((Path(__file__).parent / "heldout_tasks").glob("*.yaml"))


@pytest.fixture(scope="module")
def stack_config():
    config = RuntimeConfig(namespace=private_namespace("heldout"), log_level="warning")
    with LocalStack(config, BACKEND_SERVICES, router_listen=f"tcp/127.0.0.1:{free_port()}") as stack:
        stack.wait_live(180.0)
        yield stack.config


def test_heldout_instructions_succeed_at_the_suite_rate(stack_config, tmp_path):
    assert len(HELDOUT) == 13
    results = run_eval(
        stack_config,
        EvalOptions(task_files=HELDOUT, conditions=["agentic"], trials=1, out=tmp_path / "eval", progress=False),
    )
    assert results["complete"] and results["ran"] == len(HELDOUT)
    tasks = results["conditions"]["agentic"]["tasks"]
    solved = sum(t["successes"] for t in tasks.values())
    failed = sorted(task for task, t in tasks.items() if not t["successes"])
    assert solved >= 12, f"solved {solved}/13; failed: {failed}"
