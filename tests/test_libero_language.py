"""The offline reasoner on LIBERO-PRO's own instructions (tests/fixtures/libero_pro_instructions.yaml): which
it reads, which it refuses by name, and the spatial relations LIBERO's spatial suites use ("between",
"not between") grounded on perception-like detections."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import grounding as g
from services.orchestrator.reasoners.goal import InOrder, Operate, Place, Rel, from_json, to_json
from services.orchestrator.reasoners.instruction import understand
from services.orchestrator.reasoners.knowledge import load
from services.orchestrator.reasoners.planner import Finished, Planner, Rollout

TASKS = yaml.safe_load((Path(__file__).parent / "fixtures" / "libero_pro_instructions.yaml").read_text())["tasks"]
OPERATED = {"open", "turn"}  # skills on articulated objects: handed whole to the VLA (Operate)


@pytest.fixture(autouse=True)
def libero_knowledge(monkeypatch):
    monkeypatch.setenv("PIGEY_OFFLINE_KNOWLEDGE", "tabletop,libero")
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


@pytest.mark.parametrize("task", TASKS, ids=[t["scene"] for t in TASKS])
def test_each_libero_instruction_is_read_or_refused_by_name(task):
    text = task["instruction"]
    if text.split()[0] in OPERATED:
        goal, _ = understand(text)
        if " and put " in text:  # the skill, then the place "inside" what was opened
            assert isinstance(goal, InOrder) and isinstance(goal.steps[1], Place)
            assert goal.steps[1].dest.kinds == goal.steps[0].obj.kinds == {"cabinet"}
            goal = goal.steps[0]
        assert isinstance(goal, Operate) and text.startswith(goal.text)
        assert goal.obj.kinds & {"cabinet", "stove"}, goal.obj
        return
    goal, _ = understand(text)
    assert isinstance(goal, Place)
    moved = task["goal"].split()[2]  # "(And (On akita_black_bowl_1 plate_1))" -> the moved object's id
    kinds = goal.obj.kinds or frozenset()
    assert any(k.replace(" ", "_") in moved for k in kinds), (text, kinds, moved)


def det(label, x, y, z=0.03, ex=(0.08, 0.08, 0.05)):
    return {"label": label, "centroid_m": [x, y, z], "extents_m": list(ex), "colour": None}


SCENE = [
    det("plate", 0.70, 0.20, 0.005, (0.13, 0.13, 0.01)),
    det("ramekin", 0.45, 0.18),
    det("left black bowl", 0.50, 0.32),
    det("right black bowl", 0.58, 0.19),
]


@pytest.mark.parametrize(
    "text, chosen",
    [
        ("pick the akita black bowl between the plate and the ramekin and place it on the plate", "right black bowl"),
        ("pick the akita black bowl not between the plate and the ramekin, place it on the plate", "left black bowl"),
    ],
)
def test_between_and_not_between_choose_by_the_segment_between_the_references(text, chosen):
    goal, _ = understand(text)
    relation = goal.obj.relations[0]
    assert relation.kind in (Rel.BETWEEN, Rel.NOT_BETWEEN)
    assert g.select(goal.obj, SCENE)[0]["label"] == chosen


def test_between_needs_two_plain_objects():
    with pytest.raises(ReasonerError, match="two plainly named objects"):
        understand("pick up the bowl between the plate next to the cup and the ramekin")


def test_an_operate_step_is_one_rollout_of_the_whole_clause_then_done():
    goal, _ = understand("turn on the stove")
    kinds = frozenset(load().kinds)
    assert from_json(to_json(goal), kinds=kinds, predicates=frozenset()) == goal  # the JSON round trip
    with pytest.raises(ReasonerError, match="operate needs a verb"):
        from_json({**to_json(goal), "verb": "juggle"}, kinds=kinds, predicates=frozenset())
    planner = Planner(goal)
    scene = [det("stove", 0.4, -0.15, 0.02, (0.26, 0.2, 0.04)), det("plate", 0.7, 0.2)]
    first = planner.next(scene, None)
    assert isinstance(first, Rollout) and first.subgoal == "turn on the stove"
    assert isinstance(planner.next(scene, None), Finished)
    with pytest.raises(ReasonerError, match="nothing seen is 'the stove'"):
        Planner(goal).next([det("plate", 0.7, 0.2)], None)


def test_betweenness_is_zero_on_the_segment_and_grows_off_it():
    a, b = det("a", 0.0, 0.0), det("b", 1.0, 0.0)
    assert g.betweenness_m(det("c", 0.5, 0.0), a, b) == pytest.approx(0.0)
    assert g.betweenness_m(det("c", 0.5, 0.2), a, b) == pytest.approx(0.2)
    assert g.betweenness_m(det("c", 1.3, 0.0), a, b) == pytest.approx(0.3)  # beyond b: its distance to b
