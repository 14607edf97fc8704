"""``pigey eval``: a subset of the suite (one task per category, agentic, offline reasoner, one
trial) through the real harness on a simulated stack, its scoring and tables; resuming after an
interruption; and the first-failure-mode rules on hand-made traces."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from local_stacks import backend_stack

from apps.eval import EvalOptions, run_eval
from apps.eval.scoring import (
    FAILURE_MODES,
    FALSE_SUCCESS,
    GRASP,
    GROUNDING,
    REASONING,
    SYSTEM,
    classify_failure,
    protected_ids,
)
from apps.eval.suite import CATEGORIES
from apps.run import task_files

ONE_PER_CATEGORY = "PP3,WK1,CL1,MS4,SR1,OB3,ER1,LM2"


@pytest.fixture(scope="module")
def stack_config():
    with backend_stack("evaltest") as stack:
        yield stack.config


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]


def test_one_task_per_category_runs_scores_and_tabulates(stack_config, tmp_path):
    # An external task file: PP3's scene with a predicate that can never hold, so a Done is scored as failure.
    never = tmp_path / "never.yaml"
    text = task_files()["PP3"].read_text().replace("id: PP3", "id: CUSTOM1").replace("Pick-and-place", "Custom")
    never.write_text(text.replace("success: and(in(cup, basket)", "success: and(in(basket, cup)"))
    out = tmp_path / "eval"
    results = run_eval(
        stack_config,
        EvalOptions(
            tasks=ONE_PER_CATEGORY, task_files=[never], conditions=["agentic"], trials=1, out=out, progress=False
        ),
    )
    ids = [*ONE_PER_CATEGORY.split(","), "CUSTOM1"]
    assert results["complete"] and results["ran"] == len(ids)

    # runs.jsonl: one scored record per episode; success is exactly "Done and the predicate holds".
    records = {r["task"]: r for r in _records(out)}
    assert sorted(records) == sorted(ids)
    for r in records.values():
        assert r["condition"] == "agentic" and r["trial"] == 0 and r["seed"] == 0
        assert r["predicate_holds"] in (True, False), r  # evaluated on the simulator's ground truth
        assert r["success"] == (r["final_status"] == "done" and r["predicate_holds"])
        assert (r["failure_mode"] is None) == r["success"]
        assert r["failure_mode"] in (None, *FAILURE_MODES)
        assert Path(r["trace_dir"], "events.jsonl").is_file()
    never_rec = records["CUSTOM1"]
    assert never_rec["predicate_holds"] is False and never_rec["success"] is False
    if never_rec["final_status"] == "done":
        assert never_rec["failure_mode"] == FALSE_SUCCESS
    er1 = records["ER1"]
    if any(c["name"] == "Pick" for c in er1["tool_calls"]):  # the arm reached for the tape: it was relocated
        assert er1["perturbations_fired"] == ["relocate"]

    # results.json: the documented shape, the same object as returned.
    on_disk = json.loads((out / "results.json").read_text())
    assert on_disk == {k: v for k, v in results.items() if k not in ("complete", "ran")}
    agentic = on_disk["conditions"]["agentic"]
    assert set(on_disk["conditions"]) == {"agentic"}
    assert list(agentic["tasks"]) == ids
    assert all(row["trials"] == 1 and row["successes"] in (0, 1) for row in agentic["tasks"].values())
    assert agentic["tasks"]["SR1"]["category"] == "Spatial reasoning"
    assert list(agentic["categories"]) == [name for _, name in CATEGORIES] + ["Custom"]
    assert agentic["episodes"] == len(ids) and agentic["missing"] == 0
    assert agentic["success_rate"] == pytest.approx(agentic["successes"] / len(ids), abs=1e-4)
    assert sum(agentic["failure_modes"].values()) == len(ids) - agentic["successes"]
    assert set(on_disk["failure_modes"]) == set(FAILURE_MODES)
    assert on_disk["perturbations"]["ER1"]["agentic"]["trials"] == 1

    # results.md: the three tables.
    md = (out / "results.md").read_text()
    for heading in ("## Success rate by capability probe (%)", "## Per task", "## First-failure modes"):
        assert heading in md
    for _, name in CATEGORIES:
        assert f"| {name} | 1 |" in md
    for title in ("Grounding (wrong / random target)", "Reasoning / planning", "Grasp (execution)"):
        assert f"| {title} |" in md
    assert "| Verifier false-success |" in md and "| **Total failures** |" in md
    assert "| CUSTOM1 | Custom |" in md


def test_an_interrupted_evaluation_resumes_where_it_stopped(stack_config, tmp_path):
    out = tmp_path / "eval"
    options = dict(tasks="PP3,WK1", conditions=["agentic"], trials=1, out=out, progress=False)
    first = run_eval(stack_config, EvalOptions(**options, max_episodes=1))  # stops after one episode
    assert first["ran"] == 1 and not first["complete"]
    assert first["conditions"]["agentic"]["missing"] == 1
    assert "**Incomplete**" in (out / "results.md").read_text()
    (before,) = _records(out)
    assert before["task"] == "PP3"
    with open(out / "runs.jsonl", "a") as f:
        f.write('{"task": "WK1", "condit')  # the line a kill cut short: ignored, WK1 runs again

    second = run_eval(stack_config, EvalOptions(**options))
    assert second["ran"] == 1 and second["complete"]
    records = _records_tolerant(out)
    assert [r["task"] for r in records] == ["PP3", "WK1"]
    assert records[0]["episode_id"] == before["episode_id"]  # PP3 was not run again

    third = run_eval(stack_config, EvalOptions(**options))
    assert third["ran"] == 0 and third["complete"]
    assert third["conditions"]["agentic"]["tasks"]["WK1"]["trials"] == 1


def _records_tolerant(out: Path) -> list[dict]:
    out_records = []
    for line in (out / "runs.jsonl").read_text().splitlines():
        try:
            out_records.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return out_records


# -- first-failure modes on hand-made traces ------------------------------------------------------------


def _classify(**overrides) -> str:
    args = dict(
        condition="agentic",
        final_status="max_steps",
        message="",
        tool_results=[],
        grasped=[],
        protected=["plate"],
        perturbations_fired=[],
    )
    return classify_failure(**{**args, **overrides})


def test_failure_modes_follow_the_documented_rules():
    pick_failed = {"name": "Pick", "args": {"label": "cup"}, "ok": False, "failure": "grasp_empty"}
    pick_ok = {"name": "Pick", "args": {"label": "cup"}, "ok": True, "failure": None}
    assert _classify(final_status="error") == SYSTEM
    assert _classify(final_status="reasoner_error", message="no detected object matches 'the toy'") == GROUNDING
    assert _classify(final_status="done", grasped=["plate"]) == GROUNDING  # a protected object was grasped
    assert _classify(final_status="done") == FALSE_SUCCESS
    assert _classify(final_status="done", condition="direct") == REASONING  # Done is the baseline's script
    assert _classify(tool_results=[pick_failed]) == GRASP
    assert _classify(tool_results=[pick_failed, pick_ok]) == REASONING  # the retry recovered: transient
    assert _classify(tool_results=[pick_failed], perturbations_fired=["relocate"]) == REASONING
    drop_ok = {"name": "DropAbove", "args": {"target_label": "plate"}, "ok": True, "failure": None}
    assert _classify(condition="open_loop", tool_results=[pick_failed]) == GRASP
    assert _classify(condition="open_loop", tool_results=[pick_ok, drop_ok, pick_failed]) == REASONING  # stale plan
    assert _classify(final_status="reasoner_error", message="did not understand the instruction") == REASONING


def test_protected_objects_come_from_the_non_target_rule():
    ids = ["doll", "plate", "cup"]
    assert protected_ids("and(on(doll, plate), unmoved(*, except=[doll]))", ids) == {"plate", "cup"}
    assert protected_ids("and(in(doll, cup), unmoved(cup))", ids) == {"cup"}
    assert protected_ids("and(unmoved(*, tol=0.05), ever(not(unmoved(*))))", ids) == set()
    assert protected_ids("grasped(doll)", ids) == set()


class _MovedScene:
    """A bridge's answers for the diagnosis of a false ``unmoved(*)``: the plate moved, the bowl did not."""

    def __init__(self) -> None:
        from types import SimpleNamespace

        self.asked: list[str] = []
        self._objects = [SimpleNamespace(object_id=i) for i in ("doll", "plate", "bowl")]

    def call(self, method, request=None):
        from types import SimpleNamespace

        from pigey_protocol.services import robot_bridge

        if method is robot_bridge.SIM_STATE:
            return SimpleNamespace(objects=self._objects)
        self.asked.append(request.predicate)
        return SimpleNamespace(holds=not (request.predicate.startswith("unmoved(*") or "plate" in request.predicate))


def test_a_false_unmoved_names_the_objects_that_moved():
    from apps.eval.runner import _failed_parts

    robot = _MovedScene()
    parts = _failed_parts(robot, "and(in(doll, bowl), unmoved(*, except=[doll]))")
    assert parts == ["unmoved(*, except=[doll], tol=0.03): moved plate"]
    assert "unmoved(doll, tol=0.03)" not in robot.asked  # the excluded object is not tested
