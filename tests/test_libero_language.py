"""The offline reasoner on LIBERO-PRO's own instructions (tests/fixtures/libero_pro_instructions.yaml): which
it reads, which it refuses by name, and the spatial relations LIBERO's spatial suites use ("between",
"not between") grounded on perception-like detections."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import grounding as g
from services.orchestrator.reasoners.goal import Place, Rel
from services.orchestrator.reasoners.instruction import understand

TASKS = yaml.safe_load((Path(__file__).parent / "fixtures" / "libero_pro_instructions.yaml").read_text())["tasks"]
# articulated-object and compound skills the offline reasoner has no goal for (it refuses them by name)
NOT_READ = {"open", "turn"}


@pytest.fixture(autouse=True)
def libero_knowledge(monkeypatch):
    monkeypatch.setenv("PIGEY_OFFLINE_KNOWLEDGE", "tabletop,libero")
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


@pytest.mark.parametrize("task", TASKS, ids=[t["scene"] for t in TASKS])
def test_each_libero_instruction_is_read_or_refused_by_name(task):
    text = task["instruction"]
    if text.split()[0] in NOT_READ:
        with pytest.raises(ReasonerError, match="expected an action"):
            understand(text)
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


def test_betweenness_is_zero_on_the_segment_and_grows_off_it():
    a, b = det("a", 0.0, 0.0), det("b", 1.0, 0.0)
    assert g.betweenness_m(det("c", 0.5, 0.0), a, b) == pytest.approx(0.0)
    assert g.betweenness_m(det("c", 0.5, 0.2), a, b) == pytest.approx(0.2)
    assert g.betweenness_m(det("c", 1.3, 0.0), a, b) == pytest.approx(0.3)  # beyond b: its distance to b
