"""Stable names under label drift (services/orchestrator/reasoners/identity.py)."""

from __future__ import annotations

from services.orchestrator.reasoners.base import Decision, TurnView
from services.orchestrator.reasoners.identity import Identities
from services.orchestrator.tools import ToolCall


def det(label, x, y, colour=None):
    return {"label": label, "centroid_m": [x, y, 0.03], "extents_m": [0.18, 0.18, 0.06], "colour": colour}


def labels(ds):
    return [d["label"] for d in ds]


def test_a_drifted_label_keeps_its_objects_first_name_and_calls_use_the_label_seen_now():
    ids = Identities()
    assert labels(ids.observe([det("green bowl", 0.5, 0.2), det("blue bowl", 0.5, -0.2), det("doll", 0.3, 0.0)])) == [
        "green bowl",
        "blue bowl",
        "doll",
    ]
    drifted = ids.observe([det("green basin", 0.5, 0.21), det("blue bowl", 0.5, -0.2), det("figurine", 0.3, 0.01)])
    assert labels(drifted) == ["green bowl", "blue bowl", "doll"]
    call = ids.decision(Decision("x", ToolCall("DropAbove", {"target_label": "green bowl"}))).call
    assert call.args == {"target_label": "green basin"}
    rollout = ids.decision(Decision("x", ToolCall("VLARollout", {"subgoal": "put the doll in the green bowl"}))).call
    assert rollout.args["subgoal"] == "put the figurine in the green basin"
    # back to the first label: still the same object, and calls follow
    assert labels(ids.observe([det("green bowl", 0.5, 0.2)])) == ["green bowl"]
    assert ids.decision(Decision("x", ToolCall("Pick", {"label": "green bowl"}))).call.args == {"label": "green bowl"}


def test_different_colour_kind_or_side_words_are_different_objects():
    ids = Identities()
    ids.observe([det("green bowl", 0.5, 0.2), det("left cup", 0.4, 0.1), det("right cup", 0.4, -0.1)])
    out = ids.observe([det("red basin", 0.5, 0.2), det("banana", 0.4, 0.1), det("right mug", 0.4, -0.1)])
    assert labels(out) == ["red basin", "banana", "right cup"]
    # an object present under its own label is never claimed by a newcomer of the same description
    out = ids.observe([det("green bowl", 0.5, 0.2), det("green dish", 0.6, 0.3)])
    assert labels(out) == ["green bowl", "green dish"]


def test_a_measured_colour_that_flips_does_not_make_a_new_object():
    # LM2 under label drift: the cup, measured white on the plate, read grey back at its start after the
    # reset; as a new object its demonstrated move was lost from the replay
    ids = Identities()
    ids.observe([det("coffee mug", 0.58, -0.24, colour="white")])
    assert labels(ids.observe([det("cup", 0.36, -0.3, colour="grey")])) == ["coffee mug"]


def test_the_nearest_missing_object_of_the_description_is_the_one():
    ids = Identities()
    ids.observe([det("bowl 1", 0.5, 0.3), det("bowl 2", 0.5, -0.3)])
    assert labels(ids.observe([det("dish 2", 0.5, -0.28)])) == ["bowl 2"]


def test_memory_is_seen_under_stable_names():
    ids = Identities()
    ids.observe([det("cup", 0.4, 0.1)])
    memory = {
        "currently_holding": "mug",
        "pick_failures": {"cup": 1, "mug": 1},
        "initial_poses": {"cup": [0.4, 0.1, 0.0], "mug": [0.5, 0.0, 0.0]},
        "actions_taken": [{"tool": "Pick", "ok": False, "args": {"label": "mug"}}],
    }
    view = TurnView("i", 3, 40, (), None, None, memory, [det("mug", 0.41, 0.1)], {})
    seen = ids.view(view)
    assert labels(seen.detections) == ["cup"]
    assert seen.memory["currently_holding"] == "cup"
    assert seen.memory["pick_failures"] == {"cup": 2}
    assert seen.memory["initial_poses"] == {"cup": [0.4, 0.1, 0.0]}
    assert seen.memory["actions_taken"][0]["args"] == {"label": "cup"}
    assert view.memory["currently_holding"] == "mug"  # the episode's own memory is untouched
