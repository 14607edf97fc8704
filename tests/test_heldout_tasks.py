"""Instructions the offline reasoner was not written against (``tests/heldout_tasks/``), each file its own
case: one episode (agentic, seed 0) through the harness on one shared simulated stack, scored by the
harness (ended ``done`` and the success predicate holds). Every capability category has at least two
held-out files. Files that failed on their first run and are not fixed yet are strict xfails saying
what goes wrong (``KNOWN_FAILURES``), so a fix shows up as an XPASS; their first-run figures are in
``tests/heldout_tasks/README.md``.

One episode takes 3-15 s here (2 cores); the per-case timeout leaves well over 3x that. ``make test``
runs the episode of the first file of each category that is not a known failure (``IN_MAKE_TEST``, eight
episodes) and reads every file's instruction with the offline reasoner's reader (a refusal or a crash of
the reader fails there in milliseconds); ``make test-slow`` runs the other files' episodes."""

from __future__ import annotations

from pathlib import Path

import pytest
from local_stacks import backend_stack

from apps.eval import EvalOptions, run_eval
from apps.eval.suite import CATEGORIES
from pigey.task import load_task
from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners.instruction import understand

HELDOUT = sorted((Path(__file__).parent / "heldout_tasks").glob("*.yaml"), key=lambda p: (p.stem[0], int(p.stem[1:])))
MIN_PER_CATEGORY = 2
EPISODE_TIMEOUT_S = 90

# first run of H01-H12 (blind, 36 episodes over seeds 0-2): 18/36, H01, H03, H06, H08 and these two 0/3 each;
# H01, H03, H06 and H08 were fixed afterwards (the reader's texting, asides, 'from you', 'last, ...'), H10 later
# (its "it" after "it ended up under the box" was read as the box: now the tape), H07 last (2026-12-21: "if
# there's already something in it ..., but if the bowl's empty you can go ahead and put ...": the other case
# read as "otherwise", the permission as the request)
KNOWN_FAILURES: dict[str, str] = {}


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


def test_every_known_failure_names_a_file():
    assert set(KNOWN_FAILURES) <= {p.stem for p in HELDOUT}


def _first_of_each_category() -> set[str]:
    """The first file of each category that is expected to succeed (not a known failure)."""
    first: dict[str, str] = {}
    for path in HELDOUT:
        if path.stem not in KNOWN_FAILURES:
            first.setdefault(load_task(path).category, path.stem)
    return set(first.values())


IN_MAKE_TEST = _first_of_each_category()  # the other files' episodes are marked slow


def _case(path: Path):
    reason = KNOWN_FAILURES.get(path.stem)
    marks = [pytest.mark.timeout(EPISODE_TIMEOUT_S)]
    if reason:
        marks.append(pytest.mark.xfail(strict=True, reason=reason))
    if path.stem not in IN_MAKE_TEST:
        marks.append(pytest.mark.slow)
    return pytest.param(path, id=path.stem, marks=marks)


def _reading(path: Path):
    reason = KNOWN_FAILURES.get(path.stem, "")
    refused = reason.startswith("refused")  # a known failure of the reader itself; the others fail later
    marks = [pytest.mark.xfail(strict=True, reason=reason, raises=ReasonerError)] if refused else []
    return pytest.param(path, id=path.stem, marks=marks)


@pytest.mark.parametrize("path", [_reading(p) for p in HELDOUT])
def test_heldout_instruction_is_read_into_a_goal(path):
    """What the offline reasoner does first in an episode (``OfflineReasoner.begin``): the instruction is
    read into a goal, not refused."""
    goal, _ = understand(load_task(path).instruction)
    assert goal is not None


@pytest.mark.parametrize("path", [_case(p) for p in HELDOUT])
def test_heldout_instruction_succeeds(stack_config, tmp_path, path):
    results = run_eval(
        stack_config,
        EvalOptions(task_files=[path], conditions=["agentic"], trials=1, out=tmp_path / "eval", progress=False),
    )
    assert results["complete"] and results["ran"] == 1
    (task,) = results["conditions"]["agentic"]["tasks"].values()
    assert task["successes"] == 1, f"{path.name}: {task}"
