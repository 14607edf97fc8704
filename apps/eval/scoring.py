"""Binary scoring (paper, Appendix "Scoring Protocol") and first-failure modes (Appendix
"First-failure mode distribution"), from what the harness recorded about one episode.

Success: the episode ended ``done`` (the agent, or the baseline's fixed script, called Done after
Perceive) AND the task's success predicate holds on the simulator's ground truth afterwards. So a
run that stops at ``max_steps`` (the tool-call budget) or any other status without Done fails, and
a Done issued before the predicate holds fails.

First-failure mode of a failed episode: the first rule that matches, in this order.

1. ``system error``: the episode ended ``error`` or ``cancelled`` (a backend went away, an
   orchestrator bug): not the agent's failure; kept apart from the paper's four modes.
2. ``grounding`` (wrong / random target): the reasoner gave up because no detected object matched
   a referent (``reasoner_error`` saying "no detected object matches" / "is"), or the robot
   grasped an object the task protects (harness ground truth: the simulator's ``grasp`` events
   against the ids the predicate says must not be displaced, see :func:`protected_ids`).
3. ``verifier false-success``: agentic condition, the agent called Done, the predicate is false.
   (In ``direct`` and ``open_loop`` Done is part of the baseline's fixed script, not a verdict.)
4. ``grasp execution``: a Pick failed with a grasp code (:data:`GRASP_FAILURES`), or a VLARollout
   whose subgoal is a pick failed, and no later Pick succeeded; only when no perturbation fired
   (a grasp that misses a relocated or removed object is a failure to re-plan, rule 5), and in
   ``open_loop`` only before the plan's first successful DropAbove/Release/VLARollout (later Picks
   aim at where things were at the one perception: a planning failure).
5. ``reasoning / planning``: everything else: the budget ran out, too many failures in a row, the
   reasoner did not understand the instruction, the plan ran but left the wrong world state,
   a perturbation was not recovered from.

Transient errors the loop recovered from are not counted, because only failed episodes are
classified and rules 2 and 4 look at what was never recovered.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from pigey.task.predicates import And, Unmoved, parse
from services.orchestrator.trace import read_jsonl

GROUNDING = "grounding"
REASONING = "reasoning/planning"
GRASP = "grasp execution"
FALSE_SUCCESS = "verifier false-success"
SYSTEM = "system error"
FAILURE_MODES = (GROUNDING, REASONING, GRASP, FALSE_SUCCESS, SYSTEM)
FAILURE_MODE_TITLES = {
    GROUNDING: "Grounding (wrong / random target)",
    REASONING: "Reasoning / planning",
    GRASP: "Grasp (execution)",
    FALSE_SUCCESS: "Verifier false-success",
    SYSTEM: "System error (not the agent)",
}
GRASP_FAILURES = frozenset({"grasp_empty", "no_grasp_found", "ik_failed", "plan_failed", "unreachable"})
GROUNDING_MESSAGES = ("no detected object matches", "no detected object is")


def is_success(final_status: str, predicate_holds: bool | None) -> bool:
    """The paper's binary score: Done was called and the predicate holds."""
    return final_status == "done" and predicate_holds is True


def protected_ids(success: str, scene_ids: Iterable[str]) -> frozenset[str]:
    """Objects the success predicate says must stay put: for each top-level conjunct
    ``unmoved(*, except=[...])`` every scene id not excepted, for ``unmoved(a, b)`` a and b.
    ``unmoved(*)`` with no exceptions is a goal (restore everything), not a non-target rule."""
    pred = parse(success)
    conjuncts = pred.items if isinstance(pred, And) else (pred,)
    ids = set(scene_ids)
    out: set[str] = set()
    for c in conjuncts:
        if not isinstance(c, Unmoved):
            continue
        if c.objects is None and c.excluded:
            out |= ids - {r.name for r in c.excluded}
        elif c.objects is not None:
            out |= {r.name for r in c.objects}
    return frozenset(out)


def read_tool_results(trace_dir: str | Path | None) -> list[dict[str, Any]]:
    """The ``tool_result`` events of an episode's ``events.jsonl``: name, args, ok, failure, message."""
    if not trace_dir:
        return []
    out = []
    for event in read_jsonl(Path(trace_dir) / "events.jsonl"):  # a line cut short by a crash is skipped
        if event.get("kind") != "tool_result":
            continue
        call, result = event.get("call") or {}, event.get("result") or {}
        out.append(
            {
                "name": call.get("name"),
                "args": call.get("args") or {},
                "ok": bool(result.get("ok")),
                "failure": result.get("failure") or result.get("rule_violated"),
                "message": result.get("message", ""),
            }
        )
    return out


def classify_failure(
    *,
    condition: str,
    final_status: str,
    message: str,
    tool_results: list[Mapping[str, Any]],
    grasped: Iterable[str],
    protected: Iterable[str],
    perturbations_fired: Iterable[str],
) -> str:
    """The first-failure mode of a failed episode (rules in the module docstring)."""
    if final_status in ("error", "cancelled"):
        return SYSTEM
    if final_status == "reasoner_error" and any(m in message for m in GROUNDING_MESSAGES):
        return GROUNDING
    if set(grasped) & set(protected):
        return GROUNDING
    if final_status == "done" and condition == "agentic":
        return FALSE_SUCCESS
    if not list(perturbations_fired) and _unrecovered_grasp_failure(tool_results, stale_plan=condition == "open_loop"):
        return GRASP
    return REASONING


def _unrecovered_grasp_failure(tool_results: list[Mapping[str, Any]], stale_plan: bool = False) -> bool:
    """A grasp failure no later Pick recovered from. ``stale_plan`` (open loop): a Pick planned
    from the one perception after the plan already moved something is the plan's failure, not
    the grasp's."""
    last_failure = None
    for i, r in enumerate(tool_results):
        if stale_plan and r.get("ok") and r.get("name") in ("DropAbove", "Release", "VLARollout"):
            break
        name = r.get("name")
        is_pick_rollout = name == "VLARollout" and str(r.get("args", {}).get("subgoal", "")).lower().startswith("pick")
        if not r.get("ok") and (
            (name == "Pick" and r.get("failure") in GRASP_FAILURES) or (is_pick_rollout and r.get("failure"))
        ):
            last_failure = i
    if last_failure is None:
        return False
    return not any(r.get("name") == "Pick" and r.get("ok") for r in tool_results[last_failure + 1 :])
