"""Instructions the offline reasoner was not written against (``tests/heldout_tasks/``) succeed at
the suite's rate: every capability category has at least two held-out files, and at least 90 % of
the files succeed (agentic, seed 0, scored by the harness in one run)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from local_stacks import backend_stack

from pigey.eval import EvalOptions, run_eval
from pigey.eval.suite import CATEGORIES
from services.robot_bridge.sim.scene import load_task

HELDOUT = sorted((Path(__file__).parent / "heldout_tasks").glob("*.yaml"))
MIN_PER_CATEGORY = 2
PASS_RATE = 0.9  # the suite's acceptance: the offline reasoner solves the probes (30/30 agentic, seed 0)


@pytest.fixture(scope="module")
def stack_config():
    with backend_stack("heldout") as stack:
        yield stack.config


def test_every_category_has_at_least_two_heldout_files():
    categories = [load_task(path).category for path in HELDOUT]
    counts = {name: categories.count(name) for _, name in CATEGORIES}
    unknown = sorted({c for c in categories if c not in counts}, key=str)
    assert not unknown, f"categories not in the suite's list: {unknown}"
    short = {name: n for name, n in counts.items() if n < MIN_PER_CATEGORY}
    assert not short, f"fewer than {MIN_PER_CATEGORY} held-out files: {short}"


def test_heldout_instructions_succeed_at_the_suite_rate(stack_config, tmp_path):
    results = run_eval(
        stack_config,
        EvalOptions(task_files=HELDOUT, conditions=["agentic"], trials=1, out=tmp_path / "eval", progress=False),
    )
    assert results["complete"] and results["ran"] == len(HELDOUT)
    tasks = results["conditions"]["agentic"]["tasks"]
    solved = sum(t["successes"] for t in tasks.values())
    failed = sorted(task for task, t in tasks.items() if not t["successes"])
    needed = math.ceil(PASS_RATE * len(HELDOUT))
    assert solved >= needed, f"solved {solved}/{len(HELDOUT)}, need {needed} ({PASS_RATE:.0%}); failed: {failed}"
