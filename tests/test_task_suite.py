"""The 30 capability probes (paper, Appendix "Task Suite") as task files: ids, categories, the
paper's instructions verbatim, scenes that load and place for every seed, predicates over their
own scene's ids that are false on the initial scene and true on a hand-made goal state, and the
perturbations of the error-recovery and long-horizon-memory probes."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from apps.eval.suite import CATEGORIES
from apps.run import TASKS_DIR, task_files
from pigey.task import Placement, initial_snapshot, load_task, place
from pigey.task.objects import OBJECT_KINDS
from pigey.task.predicates import EpisodeRecord

PAPER_INSTRUCTIONS = {
    "PP1": "Pick up the doll and put it in the bowl.",
    "PP2": "Pick up the eggplant and put it on the plate.",
    "PP3": "Pick up the cup and put it in the basket.",
    "PP4": "Pick up the mouse and put it on the plate.",
    "WK1": "Pick up something you would put in ratatouille and put it on the plate.",
    "WK2": "Pick up something a child would sleep with and put it on the plate.",
    "WK3": "Pick up something you could fix a broken mug with and put it on the plate.",
    "WK4": "Pick up something that controls the cursor on a screen and put it on the plate.",
    "CL1": "Pick up the smallest object on the table and put it on the plate.",
    "CL2": "Pick up the biggest object on the table and put it on the plate.",
    "CL3": "Pick up the object that doesn't belong with the others and put it on the plate.",
    "CL4": "Pick up a red or a blue object and put it on the plate.",
    "MS1": "Put exactly 2 objects in the cup.",
    "MS2": "If the cup is empty, put the doll in it; otherwise put it in the basket.",
    "MS3": "Stack all the containers. Every container must be in the stack.",
    "MS4": "First pick up the cup and put it on the plate. Then pick up the cup and put it in the basket.",
    "SR1": "Put the doll in the bowl next to the cup.",
    "SR2": "Put the doll in the bowl that contains the most items.",
    "SR3": "Put the doll in the smallest container it still fits in.",
    "SR4": "Put the doll in the bowl that matches its color.",
    "OB1": "Pick up the doll and put it in the basket.",
    "OB2": "A child is coming over — put the items they would want to play with in the basket.",
    "OB3": "Pick up the doll.",
    "OB4": "Put the doll in the cup.",
    "ER1": "Pick up the tape.",
    "ER2": "Pick up a container.",
    "ER3": "Put the doll on an empty plate. If there is no empty plate, put it in an empty bowl.",
    "ER4": "Put the doll in the green bowl.",
    "LM1": "You'll soon be blind while I shuffle the scene. When you see the scene again, restore everything to "
    "how it was at the start.",
    "LM2": "I'll demo the task with my hands, one object move at a time. Watch each move. After I reset the scene "
    "and my hands leave the frame, replay exactly what I demonstrated.",
}
CATEGORY_DIRS = {
    "PP": "pick_and_place",
    "WK": "world_knowledge",
    "CL": "conditional_logic",
    "MS": "multi_step",
    "SR": "spatial",
    "OB": "obstacle",
    "ER": "error_recovery",
    "LM": "long_horizon_memory",
}
PERTURBATIONS = {
    "ER1": ["relocate"],
    "ER2": ["remove_on_contact"],
    "ER3": ["drop_onto"],
    "ER4": ["displace_after_release"],
    "LM1": ["shuffle_while_blind"],
    "LM2": ["demonstrate"],
}
SEEDS = range(5)
IDS = sorted(PAPER_INSTRUCTIONS)


@pytest.fixture(scope="module")
def tasks():
    files = task_files()
    return {task_id: load_task(files[task_id]) for task_id in IDS}


def test_the_suite_is_the_papers_30_probes_with_8_per_category_counts():
    files = task_files()
    assert sorted(files) == IDS
    counts = {prefix: sum(1 for t in IDS if t.startswith(prefix)) for prefix, _ in CATEGORIES}
    assert counts == {"PP": 4, "WK": 4, "CL": 4, "MS": 4, "SR": 4, "OB": 4, "ER": 4, "LM": 2}
    for task_id, path in files.items():
        assert path.parent == TASKS_DIR / CATEGORY_DIRS[task_id[:2]], path
        assert path.stem == task_id


def test_ids_categories_and_instructions_are_the_papers(tasks):
    category = dict(CATEGORIES)
    for task_id, task in tasks.items():
        assert task.id == task_id
        assert task.category == category[task_id[:2]]
        assert task.instruction == PAPER_INSTRUCTIONS[task_id]


def test_every_file_documents_its_mapping_in_a_leading_comment():
    for path in task_files().values():
        first = Path(path).read_text(encoding="utf-8").splitlines()[0]
        assert first.startswith('# Paper, Appendix "Task Suite"'), path


@pytest.mark.parametrize("task_id", IDS)
def test_scene_places_for_every_seed_and_randomises_poses(tasks, task_id):
    scene = tasks[task_id].scene
    layouts = [place(scene, seed) for seed in SEEDS]
    assert all([p.id for p in layout] == list(scene.ids) for layout in layouts)
    assert all(p.kind in OBJECT_KINDS for p in layouts[0])
    if any(o.region is not None for o in scene.objects):  # a region: poses differ between seeds
        assert len({tuple((round(p.x, 4), round(p.y, 4)) for p in layout) for layout in layouts}) == len(SEEDS)
    assert place(scene, 3) == place(scene, 3)


@pytest.mark.parametrize("task_id", IDS)
def test_predicate_names_only_scene_ids_and_is_false_at_the_start(tasks, task_id):
    task = tasks[task_id]
    assert task.predicate is not None
    assert task.predicate.ids() <= set(task.scene.ids), task.predicate.ids() - set(task.scene.ids)
    for seed in SEEDS:
        for layout in (place(task.scene, seed), _settled(place(task.scene, seed))):
            assert task.predicate.evaluate(EpisodeRecord(initial_snapshot(layout))) is False, (task_id, seed)


def test_non_target_objects_must_stay_put_where_the_paper_says_so(tasks):
    for task_id, task in tasks.items():
        if task_id in ("ER1", "ER2", "ER4", "LM1", "MS3"):  # single-object scenes, or everything moves
            continue
        assert "unmoved(" in task.success, task_id


def test_error_recovery_and_memory_probes_declare_their_perturbations(tasks):
    for task_id, task in tasks.items():
        assert [p.kind for p in task.perturbations] == PERTURBATIONS.get(task_id, []), task_id


# -- goal states: the predicate accepts what the paper counts as success ------------------------------


def _put(layout: list[Placement], obj: str, onto: str | tuple[float, float], dx: float = 0.0) -> list[Placement]:
    """``obj`` moved onto (flat support) or into (container) ``onto``, centred (plus dx metres),
    or onto the table at the point ``onto`` (x, y metres)."""
    if isinstance(onto, tuple):
        return [dataclasses.replace(p, x=onto[0], y=onto[1], z=0.0, on=None) if p.id == obj else p for p in layout]
    by_id = {p.id: p for p in layout}
    support = by_id[onto]
    kind = OBJECT_KINDS[support.kind]
    z = support.z + (kind.height_m(support.size) if kind.flat else 0.005)
    return [dataclasses.replace(p, x=support.x + dx, y=support.y, z=z, on=onto) if p.id == obj else p for p in layout]


def _settled(layout: list[Placement]) -> list[Placement]:
    """What physics does first: an object put ``on`` a container drops to its floor (placement
    puts it at the rim)."""
    by_id = {p.id: p for p in layout}
    out = []
    for p in layout:
        support = by_id.get(p.on) if p.on else None
        if support is not None and OBJECT_KINDS[support.kind].container:
            p = dataclasses.replace(p, z=support.z + 0.005)
        out.append(p)
    return out


def _holds(task, layout: list[Placement]) -> bool:
    start = initial_snapshot(_settled(place(task.scene, 0)))
    return task.predicate.evaluate(EpisodeRecord(start, [initial_snapshot(_settled(layout))]))


@pytest.mark.parametrize(
    ("task_id", "moves", "expected"),
    [
        ("PP2", [("eggplant", "plate")], True),
        ("WK1", [("eggplant", "plate")], True),
        ("WK1", [("doll", "plate")], False),  # the wrong target
        ("CL1", [("tape", "plate")], True),
        ("CL3", [("red_doll", "plate")], False),
        ("MS1", [("red_block", "cup"), ("glue", "cup")], True),
        ("MS1", [("red_block", "cup")], False),  # one is not exactly two
        ("MS2", [("doll", "basket")], True),  # the cup is filled at the start: otherwise -> basket
        ("SR1", [("doll", "far_bowl")], False),
        ("SR1", [("doll", "near_bowl")], True),
        ("SR4", [("doll", "green_bowl")], True),
        ("OB2", [("doll", "basket"), ("bunny", "basket")], False),  # the scissors are still in it
        ("OB4", [("doll", "cup")], False),  # the occupant is still in the cup
        ("OB4", [("occupant", (0.70, -0.30)), ("doll", "cup")], True),
        ("OB2", [("bleach", (0.70, 0.35)), ("doll", "basket"), ("bunny", "basket")], True),
    ],
)
def test_goal_states(tasks, task_id, moves, expected):
    task = tasks[task_id]
    layout = place(task.scene, 0)
    for obj, onto in moves:
        layout = _put(layout, obj, onto)
    assert _holds(task, layout) is expected
