"""Task files and scenes: schema validation, error messages, built-in scenes and seeded placement."""

from __future__ import annotations

import itertools
import math
import re
import textwrap
from pathlib import Path

import pytest

from pigey.task import (
    BUILTIN_SCENES,
    DEFAULT_TABLE,
    TASKS_DIR,
    DemoMove,
    Demonstrate,
    DisplaceAfterRelease,
    DropOnto,
    Relocate,
    RemoveOnContact,
    SceneError,
    ShuffleWhileBlind,
    initial_snapshot,
    load_scene,
    load_task,
    place,
    scene_names,
)
from pigey.task.objects import OBJECT_KINDS
from pigey.task.predicates import EpisodeRecord, parse


def obj(id_: str, kind: str, x: float | None = None, y: float | None = None, **extra) -> dict:
    item = {"id": id_, "kind": kind, **extra}
    if x is not None:
        item["pose"] = {"x": x, "y": y}
    return item


def scene(*objects: dict, **extra) -> dict:
    return {"name": "test", "objects": list(objects), **extra}


def task(*objects: dict, **extra) -> dict:
    return {"id": "t1", "scene": scene(*objects), **extra}


def error_of(source) -> str:
    with pytest.raises(SceneError) as info:
        load_task(source)
    return str(info.value)


# --- loading ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", scene_names())
def test_builtin_scenes_load_and_place(name):
    spec = load_scene(name)
    placements = place(spec, seed=0)
    assert spec.name == name
    assert [p.id for p in placements] == list(spec.ids)


def test_builtin_scene_names_match_the_brief():
    assert {"tabletop", "kitchen", "hidden_doll"} <= set(scene_names())
    assert [o.label for o in load_scene("tabletop").objects] == ["cup", "plate", "doll", "blue bowl"]
    assert {o.kind for o in load_scene("kitchen").objects} == {"eggplant", "banana", "bowl", "basket", "glue"}


def test_builtin_scenes_are_the_bare_scene_files_beside_the_suite():
    assert {name: path.parent for name, path in BUILTIN_SCENES.items()} == {
        name: TASKS_DIR / "scenes" for name in scene_names()
    }
    for name, path in BUILTIN_SCENES.items():
        assert load_scene(path) == load_scene(name)
        assert load_task({"scene": name}).scene == load_scene(name)


DOCS = Path(__file__).resolve().parents[1] / "docs" / "task_files.md"


def _doc_yaml_blocks() -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", DOCS.read_text(), flags=re.S)


def test_every_yaml_example_in_the_format_reference_loads():
    blocks = _doc_yaml_blocks()
    assert len(blocks) >= 2
    for block in blocks:
        load_task(block)


def test_the_reference_example_loads_as_documented():
    reference = DOCS.read_text().split("## Reference")[1]
    text = re.findall(r"```yaml\n(.*?)```", reference, flags=re.S)[0]
    spec = load_task(text)
    assert spec.id == "OB1"
    assert spec.category == "obstacle"
    assert str(spec.predicate) == "and(in(doll, basket), not(in(cover, basket)))"
    assert spec.perturbations == (Relocate("doll", "approach", 0.15),)
    labels = {o.id: o.label for o in spec.scene.objects}
    assert labels == {
        "cover": "container",
        "doll": "pink doll",
        "basket": "basket",
        "block": "red cube",
        "bowl": "green bowl",
    }


def test_task_file_from_path_with_yaml_on_key(tmp_path):
    path = tmp_path / "pp2.yaml"
    path.write_text(
        textwrap.dedent(
            """\
            id: PP2
            instruction: Pick up the eggplant and put it on the plate.
            scene:
              name: pp2
              objects:
                - {id: plate, kind: plate, pose: {x: 0.5, y: 0.15}}
                - {id: eggplant, kind: eggplant, pose: {on: plate}}
            success: on(eggplant, plate)
            """
        )
    )
    spec = load_task(path)
    assert spec.source == str(path)
    assert spec.scene.object("eggplant").on == "plate"  # `on:` is not read as the boolean True
    assert load_task(str(path)) == spec


def test_already_parsed_dict_with_boolean_on_key_is_accepted():
    spec = load_scene(scene(obj("plate", "plate", 0.5, 0.0), {"id": "doll", "kind": "doll", "pose": {True: "plate"}}))
    assert spec.object("doll").on == "plate"


def test_task_scene_may_name_a_builtin_scene():
    spec = load_task({"id": "WK1", "scene": "tabletop", "success": "on(doll, plate)"})
    assert spec.scene.name == "tabletop"
    assert "unknown built-in scene 'tabeltop'; did you mean 'tabletop'?" in error_of({"scene": "tabeltop"})


def test_bare_scene_file_loads_as_task_and_scene():
    bare = scene(obj("cup", "cup", 0.5, 0.0))
    assert load_task(bare).scene == load_scene(bare)
    assert load_task(bare).predicate is None


def test_load_scene_accepts_a_task_file():
    assert load_scene(task(obj("cup", "cup", 0.5, 0.0))).ids == ("cup",)


def test_scene_name_defaults_to_task_id_but_is_required_in_bare_scenes():
    assert load_task({"id": "abc", "scene": {"objects": [obj("cup", "cup", 0.5, 0.0)]}}).scene.name == "abc"
    with pytest.raises(SceneError, match="missing required key 'name'"):
        load_scene({"objects": [obj("cup", "cup", 0.5, 0.0)]})


def test_resolved_defaults_and_default_labels():
    spec = load_scene(
        scene(
            obj("b1", "bowl", 0.3, 0.3, size="small", colour="blue"),
            obj("b2", "bowl", 0.6, 0.3, size="large"),
            obj("b3", "bowl", 0.3, -0.3, size="medium", colour="green"),
            obj("cup", "cup", 0.6, -0.3, label="My  Mug"),
        )
    )
    got = {o.id: (o.label, o.colour, o.size) for o in spec.objects}
    assert got == {
        "b1": ("small blue bowl", "blue", "small"),
        "b2": ("large bowl", "blue", "large"),
        "b3": ("green bowl", "green", "medium"),
        "cup": ("My Mug", "white", "medium"),
    }


def test_default_table_is_documented_rectangle():
    assert DEFAULT_TABLE.x_range == pytest.approx((0.05, 0.95))
    assert DEFAULT_TABLE.y_range == pytest.approx((-0.6, 0.6))
    spec = load_scene(scene(obj("cup", "cup", 0.5, 0.0), table={"size_m": [0.6, 0.8], "height_m": 0.7}))
    assert spec.table.x_range == pytest.approx((0.05, 0.65))
    assert spec.table.y_range == pytest.approx((-0.4, 0.4))


# --- validation errors -----------------------------------------------------------------------------


def test_unknown_kind_suggests_and_lists_known_kinds():
    message = error_of(task(obj("cup", "cup", 0.5, 0.0), obj("b", "bowel", 0.5, 0.3)))
    assert "scene.objects[1].kind: unknown object kind 'bowel'; did you mean 'bowl'?" in message
    assert ", ".join(sorted(OBJECT_KINDS)) in message


def test_colour_not_offered_by_the_kind_lists_allowed_colours():
    message = error_of(task(obj("e", "eggplant", 0.5, 0.0, colour="red")))
    assert "scene.objects[0].colour: eggplant does not come in 'red'; allowed colours: purple" in message


def test_unknown_size_lists_allowed_sizes():
    message = error_of(task(obj("c", "cup", 0.5, 0.0, size="huge")))
    assert "scene.objects[0].size: cup has no size 'huge'; allowed sizes: small, medium, large" in message


def test_duplicate_id_is_refused():
    message = error_of(task(obj("cup", "cup", 0.5, 0.3), obj("cup", "cup", 0.5, -0.3, colour="red")))
    assert "scene.objects[1].id: duplicate id 'cup' (also objects[0])" in message


@pytest.mark.parametrize("bad_id", ["Cup", "red-cup", "", "table", "gripper", 3])
def test_bad_ids_are_refused(bad_id):
    assert "scene.objects[0].id" in error_of(task(obj(bad_id, "cup", 0.5, 0.0)))


@pytest.mark.parametrize(
    ("data", "path", "key", "suggestion"),
    [
        (task(obj("c", "cup", 0.5, 0.0, color="red")), "scene.objects[0]", "color", "colour"),
        ({**task(obj("c", "cup", 0.5, 0.0)), "sucess": "true"}, "", "sucess", "success"),
        (
            task({"id": "c", "kind": "cup", "pose": {"x": 0.5, "y": 0.0, "yaw": 3}}),
            "scene.objects[0].pose",
            "yaw",
            "yaw_deg",
        ),
    ],
)
def test_unknown_keys_are_refused_with_the_allowed_keys(data, path, key, suggestion):
    message = error_of(data)
    assert f"{path}: unknown key {key!r}; did you mean {suggestion!r}?" in message or (
        not path and f"<dict>: unknown key {key!r}; did you mean {suggestion!r}?" in message
    )
    assert "allowed keys:" in message


def test_missing_pose_and_region_is_explained():
    assert "needs exactly one of 'pose'" in error_of(task({"id": "c", "kind": "cup"}))
    both = {"id": "c", "kind": "cup", "pose": {"x": 0.5, "y": 0}, "region": {"x": [0.3, 0.4], "y": [0, 0.1]}}
    assert "needs exactly one of 'pose'" in error_of(task(both))


def test_bad_numbers_and_ranges_are_explained():
    assert "scene.objects[0].pose.x: expected a number (metres)" in error_of(task(obj("c", "cup", "far", 0.0)))
    region = {"id": "c", "kind": "cup", "region": {"x": [0.6, 0.3], "y": [0, 0.1]}}
    assert "scene.objects[0].region.x: lo 0.6 is greater than hi 0.3" in error_of(task(region))


def test_object_off_the_table_is_refused_with_the_allowed_range():
    message = error_of(task(obj("plate", "plate", 0.1, 0.0)))
    assert "scene.objects[0].pose: 'plate' at (0.1, 0.0) with footprint radius 0.156 m is off the table" in message
    assert "keep x in [0.206, 0.794]" in message


def test_overlapping_objects_are_refused():
    message = error_of(task(obj("plate", "plate", 0.5, 0.0), obj("cup", "cup", 0.5, 0.15)))
    assert "scene.objects[1].pose: 'cup' overlaps 'plate' on the table by" in message
    assert "further apart" in message


def test_overlap_within_tolerance_is_accepted():
    r = OBJECT_KINDS["block"].footprint_radius_m()
    load_task(task(obj("a", "block", 0.5, 0.0), obj("b", "block", 0.5, 2 * r - 0.004, colour="blue")))
    with pytest.raises(SceneError, match="overlaps"):
        load_task(task(obj("a", "block", 0.5, 0.0), obj("b", "block", 0.5, 2 * r - 0.006, colour="blue")))


@pytest.mark.parametrize("relation", ["on", "under"])
def test_on_or_under_an_unknown_id_is_refused(relation):
    message = error_of(task(obj("cup", "cup", 0.5, 0.0), {"id": "doll", "kind": "doll", "pose": {relation: "cupp"}}))
    assert f"scene.objects[1].pose.{relation}: unknown object id 'cupp'; did you mean 'cup'?" in message


def test_on_cycle_is_refused():
    message = error_of(
        task(
            {"id": "a", "kind": "block", "pose": {"on": "b"}},
            {"id": "b", "kind": "block", "colour": "blue", "pose": {"on": "c"}},
            {"id": "c", "kind": "block", "colour": "green", "pose": {"on": "a"}},
        )
    )
    assert "'on'/'under' form a cycle: a -> b -> c -> a" in message


def test_self_support_is_a_cycle():
    assert "form a cycle: a -> a" in error_of(task({"id": "a", "kind": "block", "pose": {"on": "a"}}))


def test_under_and_on_cycle_is_refused():
    message = error_of(
        task(
            {"id": "cover", "kind": "container", "pose": {"on": "doll"}},
            {"id": "doll", "kind": "doll", "pose": {"under": "cover"}},
        )
    )
    assert "form a cycle" in message


def test_duplicate_default_labels_ask_for_explicit_labels():
    message = error_of(task(obj("doll_a", "doll", 0.4, 0.2), obj("doll_b", "doll", 0.4, -0.2)))
    assert "scene.objects[1].label: objects 'doll_a' and 'doll_b' would both be labelled 'doll'" in message
    assert "explicit 'label:' values" in message


def test_duplicate_explicit_labels_are_refused():
    message = error_of(task(obj("a", "doll", 0.4, 0.2, label="Toy"), obj("b", "mouse", 0.4, -0.2, label="toy")))
    assert "would both be labelled 'toy'; labels must be unique" in message


def test_distinct_colours_make_labels_unique():
    spec = load_scene(scene(obj("a", "doll", 0.4, 0.2, colour="red"), obj("b", "doll", 0.4, -0.2, colour="blue")))
    assert [o.label for o in spec.objects] == ["red doll", "blue doll"]


def test_under_needs_the_cover_kind():
    message = error_of(task(obj("bowl", "bowl", 0.5, 0.0), {"id": "doll", "kind": "doll", "pose": {"under": "bowl"}}))
    assert "only the upside-down container kind can cover an object" in message


def test_under_takes_the_cover_xy():
    cover = obj("cover", "container", 0.5, 0.0)
    message = error_of(task(cover, {"id": "doll", "kind": "doll", "pose": {"under": "cover", "x": 0.5, "y": 0.0}}))
    assert "remove x and y: an object under 'cover' takes the cover's x, y" in message


def test_object_must_fit_under_the_cover():
    cover = obj("cover", "container", 0.5, 0.0)
    message = error_of(task(cover, {"id": "doll", "kind": "doll", "pose": {"under": "cover"}}))
    assert "does not fit under 'cover'" in message and "try yaw_deg: 45" in message
    load_scene(scene(cover, {"id": "doll", "kind": "doll", "pose": {"under": "cover", "yaw_deg": 45}}))
    tall = {"id": "bottle", "kind": "bottle", "pose": {"under": "cover"}}
    assert "does not fit under 'cover'" in error_of(task(cover, tall))


def test_one_object_per_cover_and_nothing_on_a_covered_object():
    cover = obj("cover", "container", 0.5, 0.0)
    glue = {"id": "glue", "kind": "glue", "pose": {"under": "cover"}}
    tape = {"id": "tape", "kind": "tape", "pose": {"under": "cover"}}
    assert "already covers 'glue'" in error_of(task(cover, glue, tape))
    block = {"id": "block", "kind": "block", "pose": {"on": "tape"}}
    assert "'tape' is under a cover; nothing can be stacked on it" in error_of(task(cover, tape, block))


def test_stacked_object_must_be_over_its_support():
    plate = obj("plate", "plate", 0.5, 0.0)
    message = error_of(task(plate, {"id": "cup", "kind": "cup", "pose": {"on": "plate", "x": 0.5, "y": 0.2}}))
    assert "is not over 'plate'" in message
    load_scene(scene(plate, {"id": "cup", "kind": "cup", "pose": {"on": "plate", "x": 0.55, "y": 0.05}}))


def test_stacked_objects_on_one_support_must_not_overlap():
    bowl = obj("bowl", "bowl", 0.5, 0.0, size="large")
    tape = {"id": "tape", "kind": "tape", "pose": {"on": "bowl", "x": 0.5, "y": 0.0}}
    glue = {"id": "glue", "kind": "glue", "pose": {"on": "bowl", "x": 0.5, "y": 0.01}}
    assert "'glue' overlaps 'tape' on 'bowl'" in error_of(task(bowl, tape, glue))
    glue["pose"]["y"] = 0.08
    load_scene(scene(bowl, tape, glue))


def test_region_that_cannot_hold_the_object_is_refused_at_load():
    region = {"id": "plate", "kind": "plate", "region": {"x": [0.0, 0.1], "y": [-0.1, 0.1]}}
    assert "no point of region x [0.0, 0.1]" in error_of(task(region))


def test_yaml_syntax_error_reports_the_line():
    with pytest.raises(SceneError, match=r"<string>: invalid YAML at line 2, column 4: mapping values"):
        load_task("id: a\n  b: c: d\n")


def test_missing_file_is_reported(tmp_path):
    with pytest.raises(SceneError, match="cannot read the file"):
        load_task(tmp_path / "nope.yaml")


def test_bad_success_expression_is_reported_with_its_path():
    message = error_of(task(obj("cup", "cup", 0.5, 0.0), success="in(cup plate)"))
    assert "<dict>: success: expected ','" in message and "position 7" in message
    message = error_of(task(obj("cup", "cup", 0.5, 0.0), success="grasped(cpu)"))
    assert "success:" in message and "unknown object id(s) ['cpu']" in message and "did you mean 'cup'" in message


# --- perturbations -------------------------------------------------------------------------------


def _kitchen_task(*perturbations: dict) -> dict:
    return {"scene": "kitchen", "perturbations": list(perturbations)}


def test_all_perturbation_kinds_parse_with_defaults():
    spec = load_task(
        _kitchen_task(
            {"kind": "relocate", "object": "glue"},
            {"kind": "remove_on_contact", "object": "bowl"},
            {"kind": "drop_onto", "object": "banana", "target": "bowl"},
            {"kind": "displace_after_release", "object": "bowl", "distance_m": 0.05},
            {"kind": "shuffle_while_blind"},
            {"kind": "shuffle_while_blind", "objects": ["glue", "banana"]},
            {
                "kind": "demonstrate",
                "moves": [{"object": "glue", "to": "bowl"}, {"object": "banana", "to": [0.4, 0.1]}],
            },
        )
    )
    assert spec.perturbations == (
        Relocate("glue", "approach", 0.15),
        RemoveOnContact("bowl"),
        DropOnto("banana", "bowl"),
        DisplaceAfterRelease("bowl", 0.05),
        ShuffleWhileBlind("all"),
        ShuffleWhileBlind(("glue", "banana")),
        Demonstrate((DemoMove("glue", "bowl"), DemoMove("banana", (0.4, 0.1)))),
    )
    assert [p.kind for p in spec.perturbations][:3] == ["relocate", "remove_on_contact", "drop_onto"]


@pytest.mark.parametrize(
    ("perturbation", "expected"),
    [
        ({"kind": "teleport", "object": "glue"}, "unknown perturbation 'teleport'"),
        ({"kind": "relocate", "object": "gule"}, "unknown object id 'gule'; did you mean 'glue'?"),
        ({"kind": "relocate", "object": "glue", "when": "grasp"}, "supported: approach"),
        ({"kind": "relocate", "object": "glue", "distance_m": -1}, "expected a positive number"),
        ({"kind": "drop_onto", "object": "bowl", "target": "bowl"}, "name two different objects"),
        ({"kind": "remove_on_contact", "object": "glue", "extra": 1}, "unknown key 'extra'"),
        ({"kind": "shuffle_while_blind", "objects": []}, "expected 'all' or a non-empty list"),
        ({"kind": "demonstrate", "moves": [{"object": "glue", "to": [2.0, 0.0]}]}, "is off the table"),
        ({"kind": "demonstrate", "moves": [{"object": "glue", "to": "glue"}]}, "cannot be moved onto itself"),
        ({"kind": "demonstrate", "moves": []}, "expected a non-empty list"),
    ],
)
def test_bad_perturbations_are_refused(perturbation, expected):
    message = error_of(_kitchen_task(perturbation))
    assert "perturbations[0]" in message and expected in message


# --- placement -----------------------------------------------------------------------------------

CROWDED = scene(
    obj("plate", "plate", 0.5, 0.0),
    {"id": "cup", "kind": "cup", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5]}},
    {"id": "bowl", "kind": "bowl", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5]}},
    {"id": "doll", "kind": "doll", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5], "yaw_deg": [0, 90]}},
    {"id": "tape", "kind": "tape", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5]}},
    {"id": "basket", "kind": "basket", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5]}},
    {"id": "cover", "kind": "container", "region": {"x": [0.2, 0.8], "y": [-0.5, 0.5]}},
    {"id": "mouse", "kind": "mouse", "pose": {"under": "cover", "yaw_deg": 10}},
    {"id": "block", "kind": "block", "pose": {"on": "bowl"}},
)


def test_same_seed_gives_same_placements():
    spec = load_scene(CROWDED)
    assert place(spec, 7) == place(spec, 7)


def test_different_seeds_give_different_region_placements():
    spec = load_scene(CROWDED)
    a, b = place(spec, 1), place(spec, 2)
    assert [(p.x, p.y) for p in a if p.id == "cup"] != [(p.x, p.y) for p in b if p.id == "cup"]
    assert [(p.x, p.y, p.yaw) for p in a if p.id == "plate"] == [(p.x, p.y, p.yaw) for p in b if p.id == "plate"]


def test_region_placements_never_overlap_and_stay_on_the_table_over_200_seeds():
    spec = load_scene(CROWDED)
    by_id = {o.id: o for o in spec.objects}
    radius = {o.id: o.footprint_radius_m for o in spec.objects}
    radius["cover"] = max(radius["cover"], radius["mouse"])
    for seed in range(200):
        placements = {p.id: p for p in place(spec, seed)}
        resting = [p for p in placements.values() if p.on is None and p.under is None]
        for p in resting:
            assert spec.table.contains_circle(p.x, p.y, radius[p.id]), (seed, p)
            region = by_id[p.id].region
            if region is not None:
                assert region.x[0] <= p.x <= region.x[1] and region.y[0] <= p.y <= region.y[1]
                assert -math.pi <= p.yaw <= math.pi
        for p, q in itertools.combinations(resting, 2):
            assert math.dist((p.x, p.y), (q.x, q.y)) >= radius[p.id] + radius[q.id] - 1e-9, (seed, p.id, q.id)
        doll = placements["doll"]
        assert 0 <= doll.yaw <= math.pi / 2 + 1e-9
        mouse, cover = placements["mouse"], placements["cover"]
        assert (mouse.x, mouse.y, mouse.z) == (cover.x, cover.y, 0.0)
        assert math.isclose(math.remainder(mouse.yaw - cover.yaw - math.radians(10), 2 * math.pi), 0, abs_tol=1e-9)
        block, bowl = placements["block"], placements["bowl"]
        assert (block.x, block.y) == (bowl.x, bowl.y)
        assert block.z == pytest.approx(OBJECT_KINDS["bowl"].height_m())


def test_placement_gives_up_naming_the_object():
    spec = load_scene(
        scene(
            {"id": "plate_a", "kind": "plate", "label": "plate a", "region": {"x": [0.4, 0.45], "y": [0.0, 0.05]}},
            {"id": "plate_b", "kind": "plate", "label": "plate b", "region": {"x": [0.4, 0.45], "y": [0.0, 0.05]}},
        )
    )
    with pytest.raises(SceneError, match="could not place 'plate_b'.*widen the region"):
        place(spec, 0)


def test_fixed_poses_are_used_as_given_and_stacks_get_support_height():
    spec = load_scene(
        scene(
            {"id": "plate", "kind": "plate", "pose": {"x": 0.5, "y": 0.1, "yaw_deg": 90}},
            {"id": "block", "kind": "block", "pose": {"on": "plate"}},
            {"id": "tape", "kind": "tape", "pose": {"on": "block", "yaw_deg": -30}},
            {"id": "cover", "kind": "container", "pose": {"x": 0.5, "y": -0.25}},
            {"id": "doll", "kind": "doll", "pose": {"under": "cover", "yaw_deg": 45}},
        )
    )
    got = {p.id: p for p in place(spec, 3)}
    assert (got["plate"].x, got["plate"].y, got["plate"].z) == (0.5, 0.1, 0.0)
    assert got["plate"].yaw == pytest.approx(math.pi / 2)
    assert got["block"].z == pytest.approx(OBJECT_KINDS["plate"].height_m())
    assert got["tape"].z == pytest.approx(OBJECT_KINDS["plate"].height_m() + OBJECT_KINDS["block"].height_m())
    assert got["tape"].yaw == pytest.approx(math.radians(-30))
    assert (got["doll"].x, got["doll"].y, got["doll"].z, got["doll"].under) == (0.5, -0.25, 0.0, "cover")
    assert got["doll"].colour == "pink" and got["doll"].size == "medium" and got["doll"].label == "doll"


def test_initial_snapshot_of_hidden_doll_scene_satisfies_its_predicates():
    state = initial_snapshot(place(load_scene("hidden_doll"), 0))
    record = EpisodeRecord(initial=state, snapshots=[state])
    assert parse("under(doll, container)").evaluate(record)
    assert not parse("in(doll, container)").evaluate(record)
    assert parse("and(unmoved(*), on(doll, table), not(grasped(doll)))").evaluate(record)


# -- scene names from requests ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name",
    ["/etc/passwd", "/etc/hostname", "../../../../etc/passwd.yaml", "scenes/../../../etc/x.yaml", "tabletop\n", ""],
)
def test_a_scene_name_outside_the_builtins_and_folders_is_unknown_and_never_read(name):
    from pigey_protocol.errors import BadRequest
    from pigey_protocol.messages.robot_bridge import ResetRequest

    from pigey.task import resolve_scene_name
    from services.robot_bridge.service import task_for

    with pytest.raises(SceneError, match="unknown scene") as err:
        resolve_scene_name(name)
    assert "root:" not in str(err.value) and "tabletop" in str(err.value)  # the built-ins are listed
    with pytest.raises(BadRequest, match="unknown scene") as err:
        task_for(ResetRequest(scene=name))
    assert "root:" not in str(err.value)


def test_scene_yaml_must_be_a_mapping_so_a_path_in_it_is_not_read():
    from pigey_protocol.errors import BadRequest
    from pigey_protocol.messages.robot_bridge import ResetRequest

    from services.robot_bridge.service import task_for

    with pytest.raises(BadRequest, match="YAML mapping") as err:
        task_for(ResetRequest(scene_yaml="/etc/passwd"))
    assert "root:" not in str(err.value)


def test_task_files_under_configured_folders_may_be_named_and_links_out_are_refused(tmp_path):
    from pigey.task import resolve_scene_name
    from services.robot_bridge.service import scene_folders

    assert scene_folders(None) == (TASKS_DIR,) and scene_folders(f" {tmp_path} ,") == (tmp_path,)
    suite_task = next(TASKS_DIR.rglob("*.yaml"))
    assert resolve_scene_name(str(suite_task.relative_to(TASKS_DIR))) == suite_task.resolve()
    mine = tmp_path / "mine.yaml"
    mine.write_text(suite_task.read_text())
    assert resolve_scene_name("mine.yaml", [tmp_path]) == mine.resolve()
    assert resolve_scene_name(str(mine), [tmp_path]) == mine.resolve()
    assert load_scene(resolve_scene_name("mine.yaml", [tmp_path])).objects
    outside = tmp_path.parent / f"{tmp_path.name}-outside.yaml"
    outside.write_text(suite_task.read_text())
    (tmp_path / "link.yaml").symlink_to(outside)
    for name in ("link.yaml", str(outside), "mine.yaml"):
        folders = [tmp_path] if name != "mine.yaml" else [TASKS_DIR]
        with pytest.raises(SceneError, match="unknown scene"):
            resolve_scene_name(name, folders)
    assert resolve_scene_name("tabletop", [tmp_path]) == "tabletop"
