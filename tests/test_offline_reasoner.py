"""The offline reasoner: instruction parsing (many paraphrases per capability), grounding on
hand-made detections, and planner decisions on a small scripted world (no simulator)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fakes.fake_backends import GRIPPER_AT, FakeBackends, _observation
from pigey_protocol.messages import perception as perc
from pigey_protocol.messages import tamp as tp
from pigey_protocol.messages.common import FailureCode

from services.orchestrator.errors import ReasonerError
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners import grounding as g
from services.orchestrator.reasoners.goal import InOrder
from services.orchestrator.reasoners.instruction import (
    Conditional,
    Hold,
    Imitate,
    Place,
    Restore,
    Stack,
    parse,
)
from services.orchestrator.reasoners.knowledge import load
from services.orchestrator.reasoners.offline import OfflineReasoner, image_covered
from services.orchestrator.reasoners.planner import Finished, Move, PickUp, Planner

# -- parsing ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "Pick up the doll and put it in the bowl.",
        "grab the doll and place it into the bowl",
        "Take the doll, then drop it inside the bowl!",
        "please set the doll in the bowl",
        "Could you put the doll into the bowl?",
        "lift the doll and put it inside of the bowl",
    ],
)
def test_named_pick_and_place_paraphrases(text):
    goal = parse(text)
    assert isinstance(goal, Place) and goal.relation == "in"
    assert goal.obj.kinds == {"doll"} and goal.dest.kinds == {"bowl"}


@pytest.mark.parametrize(
    "text, relation",
    [
        ("put the mug on top of the plate", "on"),
        ("place the cup onto the plate", "on"),
        ("set the cup on the plate", "on"),
    ],
)
def test_on_and_synonyms(text, relation):
    goal = parse(text)
    assert goal.relation == relation and goal.obj.kinds == {"cup"} and goal.dest.kinds == {"plate"}


@pytest.mark.parametrize(
    "text, predicate",
    [
        ("Pick up something you would put in ratatouille and put it on the plate.", "cooking_ingredient"),
        ("grab an item you'd cook a stew with and set it on the plate", "cooking_ingredient"),
        ("Pick up something a child would sleep with and put it on the plate.", "soft_toy"),
        ("take the thing a kid would cuddle at bedtime and put it on the plate", "soft_toy"),
        ("Pick up something you could fix a broken mug with and put it on the plate.", "repair"),
        ("grab something to repair a cracked vase with and place it on the plate", "repair"),
        ("Pick up something that controls the cursor on a screen and put it on the plate.", "computer_input"),
        ("take the object you would use to click on things on a computer and put it on the plate", "computer_input"),
        ("put something you could eat on the plate", "edible"),
    ],
)
def test_world_knowledge_phrases_map_to_predicates(text, predicate):
    goal = parse(text)
    assert predicate in goal.obj.predicates and goal.obj.generic and goal.obj.one


def test_attributes_superlatives_disjunction_and_odd_one_out():
    assert parse("Pick up the smallest object on the table and put it on the plate.").obj.superlative == "min"
    assert parse("grab the largest item and set it on the plate").obj.superlative == "max"
    assert parse("move the tiniest thing onto the plate").obj.superlative == "min"
    sel = parse("Pick up a red or a blue object and put it on the plate.").obj
    assert sel.colours == {"red", "blue"} and sel.one
    assert parse("put a green or yellow doll on the plate").obj.colours == {"green", "yellow"}
    assert parse("Pick up the object that doesn't belong with the others and put it on the plate.").obj.odd_one_out
    assert parse("take the odd one out and put it on the plate").obj.odd_one_out
    assert parse("put the small blue bowl in the basket").obj.size == "small"


def test_quantities_and_exclusion():
    assert parse("Put exactly 2 objects in the cup.").obj.count == 2
    assert parse("place exactly two items into the cup").obj.count == 2
    sel = parse("put everything except the cup in the basket").obj
    assert sel.universal and sel.exclude[0].kinds == {"cup"}
    sel = parse("move all the objects apart from the doll and the mouse into the basket").obj
    assert sel.universal and {tuple(e.kinds) for e in sel.exclude} == {("doll",), ("mouse",)}
    assert parse("Pick up a container.").obj.kinds >= {"cup", "bowl", "basket"}
    assert parse("put all the toys in the basket").obj.universal
    goal = parse("A child is coming over \u2014 put the items they would want to play with in the basket.")
    assert goal.obj.universal and goal.obj.predicates == ("toy",) and goal.dest.kinds == {"basket"}


def test_relations_in_destinations():
    rel = parse("Put the doll in the bowl next to the cup.").dest.relations[0]
    assert rel.kind == "next_to" and rel.ref.kinds == {"cup"}
    assert parse("put the doll into the bowl beside the mug").dest.relations[0].kind == "next_to"
    assert parse("Put the doll in the bowl that contains the most items.").dest.relations[0].kind == "most_items"
    assert parse("place the doll in the bowl with the most objects").dest.relations[0].kind == "most_items"
    d = parse("Put the doll in the smallest container it still fits in.").dest
    assert d.superlative == "min" and d.relations[0].kind == "fits"
    assert parse("Put the doll in the bowl that matches its color.").dest.relations[0].kind == "matches_colour"
    assert parse("put the doll in the bowl of the same colour as the doll").dest.relations[0].kind == "matches_colour"
    assert parse("Put the doll on an empty plate.").dest.relations[0].kind == "empty"


@pytest.mark.parametrize(
    "text,role,side,relation",
    [
        ("Put the doll in the bowl on the left.", "dest", ("left",), None),
        ("place the doll into the leftmost bowl", "dest", ("left",), None),
        ("Put the doll in the bowl that is on the right hand side of the table.", "dest", ("right",), None),
        ("put the doll on the left plate", "dest", ("left",), None),
        ("Put the banana in the middle bowl.", "dest", ("middle",), None),
        ("put the banana in the bowl in the middle", "dest", ("middle",), None),
        ("Put the doll in the front bowl.", "dest", ("front",), None),
        ("Put the doll in the bowl at the back.", "dest", ("back",), None),
        ("Put the doll on the left in the basket.", "obj", ("left",), None),
        ("Grab the block to the left of the cup and drop it in the bowl.", "obj", (), "left_of"),
        ("Put the block that is to the right of the mug into the bowl.", "obj", (), "right_of"),
        ("Put the doll in the bowl in front of the plate.", "dest", (), "in_front_of"),
        ("Put the doll in the bowl behind the cup.", "dest", (), "behind"),
    ],
)
def test_sides_from_the_robots_point_of_view(text, role, side, relation):
    goal = parse(text)
    sel = getattr(goal, role)
    assert sel.sides == side
    assert [r.kind for r in sel.relations] == ([relation] if relation else [])
    other = goal.dest if role == "obj" else goal.obj
    assert not other.sides and not other.relations  # the side phrase never leaks into the other noun phrase


def test_colour_matching_wordings_and_pronouns_from_statements():
    for text in ("Drop the block into the cup of the same colour.", "put the doll in the bowl with its colour",
                 "Put the doll in the bowl that is the same colour."):  # fmt: skip
        assert [r.kind for r in parse(text).dest.relations] == ["matches_colour"], text
    goal = parse("The elephant is hidden under the box. Get it and place it on the plate.")
    assert isinstance(goal, Place) and goal.obj.kinds == {"elephant"} and goal.dest.kinds == {"plate"}
    assert parse("I think the doll is under the container. Grab it.").obj.kinds == {"doll"}
    assert parse("If the cup is empty, pick it up.").then.obj.kinds == {"cup"}
    with pytest.raises(ReasonerError, match="'it' refers to nothing named before"):
        parse("Grab it.")


def test_purpose_clauses_and_what_clauses_select_by_knowledge():
    goal = parse("Grab something to stick the broken mug back together with.")  # "to stick": no second action
    assert isinstance(goal, Hold) and goal.obj.predicates == ("repair",)
    assert parse("pick up what a child would sleep with").obj.predicates == ("soft_toy",)
    goal = parse("Pick up whatever you would cook a stew with and put it on the plate.")
    assert goal.obj.predicates == ("cooking_ingredient",) and goal.dest.kinds == {"plate"}
    assert parse("pick up the cup and stick it in the basket").dest.kinds == {"basket"}  # "stick" still places


def test_conditions_orders_stacks_restore_and_imitation():
    goal = parse("If the cup is empty, put the doll in it; otherwise put it in the basket.")
    assert isinstance(goal, Conditional) and goal.condition.kind == "empty"
    assert goal.then.dest.kinds == {"cup"} and goal.then.obj.kinds == {"doll"}
    assert goal.otherwise.obj.kinds == {"doll"} and goal.otherwise.dest.kinds == {"basket"}
    goal = parse("if the cup isn't empty, put the doll in the basket, otherwise put it in the cup")
    assert goal.condition.kind == "empty" and goal.then.dest.kinds == {"cup"}
    goal = parse("Put the doll on an empty plate. If there is no empty plate, put it in an empty bowl.")
    assert isinstance(goal, Conditional) and goal.condition.kind == "exists"
    assert goal.then.dest.kinds == {"plate"} and goal.otherwise.dest.kinds == {"bowl"}
    goal = parse("First pick up the cup and put it on the plate. Then pick up the cup and put it in the basket.")
    assert isinstance(goal, InOrder) and [s.dest.kinds for s in goal.steps] == [{"plate"}, {"basket"}]
    goal = parse("put the cup on the plate, then put it in the basket")
    assert isinstance(goal, InOrder) and goal.steps[1].obj.kinds == {"cup"}
    assert isinstance(parse("Stack all the containers. Every container must be in the stack."), Stack)
    assert isinstance(parse("nest the bowls"), Stack)
    assert isinstance(parse("Pick up the doll."), Hold) and isinstance(parse("grab the tape"), Hold)
    assert isinstance(parse("When you see the scene again, restore everything to how it was at the start."), Restore)
    assert isinstance(parse("after the shuffle put everything back where it was at the start"), Restore)
    assert isinstance(parse("Watch my demo, then replay exactly what I demonstrated."), Imitate)
    assert isinstance(parse("I'll show you some moves; copy what I did once my hands are gone"), Imitate)


def _placements(goal) -> list[tuple[set, set, str]]:
    steps = goal.steps if isinstance(goal, InOrder) else (goal,)
    return [(set(s.obj.kinds), set(s.dest.kinds), s.relation) for s in steps]


def test_order_words_inside_a_sentence_reorder_its_steps():
    banana_then_bowl = [({"banana"}, {"bowl"}, "in"), ({"bowl"}, {"basket"}, "in")]
    assert (
        _placements(parse("Move the bowl into the basket last; first put the banana in the bowl.")) == banana_then_bowl
    )
    assert _placements(parse("Put the bowl in the basket, but first put the banana in it.")) == banana_then_bowl
    assert _placements(parse("Put the bowl in the basket, and put the banana in the bowl first.")) == banana_then_bowl
    assert _placements(parse("Put the banana in the bowl first, then put the bowl in the basket.")) == banana_then_bowl
    three = parse("Put the cup on the plate, then the doll in the bowl, but before that put the block in the basket.")
    assert [p[0] for p in _placements(three)] == [{"cup"}, {"block"}, {"doll"}]  # before the step just said


def test_the_other_way_round_swaps_destinations_unless_an_order_was_said():
    swapped = [({"tape"}, {"container"}, "in"), ({"glue"}, {"bowl"}, "in")]
    assert _placements(parse("Put the tape in the bowl and the glue in the box - other way round actually.")) == swapped
    reordered = [({"doll"}, {"container"}, "in"), ({"cup"}, {"bowl"}, "in")]
    assert (
        _placements(parse("Put the cup in the bowl, then the doll in the box. No, the other way round.")) == reordered
    )
    same_place = parse("Put the elephant in the basket, then the bunny. Actually the other way round.")
    assert [p[0] for p in _placements(same_place)] == [{"bunny"}, {"elephant"}]


def test_a_but_if_after_a_placement_is_its_other_branch():
    goal = parse("Put the block in the cup, but if the cup already has something in it, use the bowl.")
    assert goal.condition.kind == "empty" and goal.condition.subject.kinds == {"cup"}
    assert goal.then.dest.kinds == {"cup"} and goal.otherwise.obj.kinds == {"block"}
    assert goal.otherwise.dest.kinds == {"bowl"}
    goal = parse("Put the doll in the box, but if the box is full, put it in the basket instead.")
    assert goal.condition.kind == "occupied" and goal.then.obj.kinds == {"doll"}  # 'it': the doll, not the box
    assert goal.then.dest.kinds == {"basket"} and goal.otherwise.dest.kinds == {"container"}


@pytest.mark.parametrize(
    "text, verb",
    [("Please plug in the mouse.", "plug in"), ("wash the cup then put it in the basket", "wash")],
)
def test_an_action_no_skill_does_on_an_object_is_refused_by_name(text, verb):
    with pytest.raises(ReasonerError, match=f"the robot cannot {verb}"):
        parse(text)


def test_an_implicit_destination_is_the_one_placed_in_before():
    both = [({"knife"}, {"container"}, "in"), ({"scissors"}, {"container"}, "in")]
    assert _placements(parse("Put the knife in the box. Once that's done, put the scissors in too.")) == both
    assert _placements(parse("Put the knife in the box, then put the scissors there as well.")) == both
    assert _placements(parse("Put the knife in the box and the scissors too.")) == both
    with pytest.raises(ReasonerError, match="no placement before it says where"):
        parse("Put the doll in.")


def test_a_yes_no_question_is_the_condition_of_if_so_and_if_not():
    goal = parse("Is the mug empty? If so, put the block in it.")
    assert isinstance(goal, Conditional) and goal.condition.kind == "empty"
    assert goal.condition.subject.kinds == {"cup"} and goal.then.dest.kinds == {"cup"} and goal.otherwise is None
    goal = parse("Is there a knife? If so, put it in the box. If not, put the scissors in the box.")
    assert goal.condition.kind == "exists" and goal.then.obj.kinds == {"knife"}
    assert goal.otherwise.obj.kinds == {"scissors"}
    goal = parse("Is the bowl empty? If not, put the doll on the plate.")
    assert goal.condition.kind == "empty" and goal.then is None and goal.otherwise.dest.kinds == {"plate"}


def test_a_condition_after_its_action_tests_the_actions_destination():
    goal = parse("Put the block in the cup if it's empty, otherwise on the plate.")
    assert goal.condition.kind == "empty" and goal.condition.subject.kinds == {"cup"}
    assert goal.otherwise.obj.kinds == {"block"} and goal.otherwise.dest.kinds == {"plate"}
    goal = parse("Put the doll in the bowl unless it is full.")
    assert goal.condition.kind == "empty" and goal.condition.subject.kinds == {"bowl"}


def test_a_noun_phrase_is_read_whole_not_from_its_last_known_word():
    # a describing word perception cannot check is skipped, with a note ("the shiny cup" is still a cup),
    # but a word of the clause's structure never is: "the doll in the cup and put the cup" once parsed as a cup
    assert parse("Pick up the shiny cup.").obj.kinds == {"cup"}
    with pytest.raises(ReasonerError, match="it names two objects"):
        parse("Put the flurble doll cup on the plate.")
    with pytest.raises(ReasonerError, match="did not understand 'put the cup'"):
        parse("Take the doll in the cup and put the cup.")
    assert parse("Put the three mugs onto the platter.").obj.universal
    assert parse("Stack up all the cups.").obj.kinds == {"cup"}
    assert parse("Grab hold of the computer mouse.").obj.kinds == {"mouse"}


def test_a_purpose_said_before_and_adjectives_said_after_the_noun():
    assert parse("I want to fix my broken mug. Give me something for that.").obj.predicates == ("repair",)
    assert parse("We need to cut some tape, so hand me a tool for that.").obj.predicates == ("cutting",)
    with pytest.raises(ReasonerError, match="did not understand 'for that'"):
        parse("Hand me something for that.")  # no purpose said: not a guess
    big = parse("Grab the cup which is big.").obj
    assert big.kinds == {"cup"} and big.size == "large"
    assert parse("Pick up the one that is red.").obj.colours == {"red"}
    cleared = parse("Clear the plate into the bowl.")
    assert cleared.obj.universal and [r.kind for r in cleared.obj.relations] == ["located_on"]


@pytest.mark.parametrize(
    "text, part",
    [
        ("dance for me", "dance"),
        ("put the doll in the flurble", "the flurble"),
        ("pick up something you would wear to a wedding", "you would wear to a wedding"),
    ],
)
def test_unparseable_instructions_name_the_part_not_understood(text, part):
    with pytest.raises(ReasonerError, match=f"did not understand '{part}'"):
        parse(text)


# -- knowledge and grounding ------------------------------------------------------------------------


def det(label, x, y, z=0.03, ex=(0.06, 0.06, 0.06), colour=None):
    return {"label": label, "centroid_m": [x, y, z], "extents_m": list(ex), "colour": colour, "visible_fraction": 1.0}


WK = [
    det("doll", 0.33, -0.34, ex=(0.155, 0.052, 0.052), colour="pink"),
    det("eggplant", 0.33, 0.32, ex=(0.15, 0.07, 0.064), colour="purple"),
    det("glue", 0.45, -0.15, ex=(0.03, 0.03, 0.072), colour="purple"),
    det("cup", 0.43, 0.17, z=0.045, ex=(0.08, 0.08, 0.09), colour="white"),
    det("mouse", 0.32, 0.0, z=0.02, ex=(0.11, 0.062, 0.038), colour="black"),
    det("plate", 0.66, 0.0, z=0.006, ex=(0.22, 0.22, 0.012), colour="white"),
]


def test_knowledge_file_covers_the_library_and_synonyms():
    k = load()
    assert len(k.kinds) == 18
    for label, kind in [("toy figure", "doll"), ("small blue bowl", "bowl"), ("cleaner bottle", "bleach"),
                        ("computer mouse", "mouse"), ("tape roll", "tape"), ("glue stick", "glue"), ("mug", "cup"),
                        ("aubergine", "eggplant"), ("bowl 2", "bowl"), ("left cup", "cup")]:  # fmt: skip
        assert k.kind_of(label).name == kind, label
    assert k.kinds["knife"].has("hazard") >= 0.5 and k.kinds["doll"].has("toy") >= 0.5
    assert not k.kinds["plate"].graspable and k.kinds["container"].cover


@pytest.mark.parametrize(
    "text, label",
    [
        ("something you would put in ratatouille", "eggplant"),
        ("something a child would sleep with", "doll"),
        ("something you could fix a broken mug with", "glue"),
        ("something that controls the cursor on a screen", "mouse"),
    ],
)
def test_world_knowledge_grounds_on_detections(text, label):
    sel = parse(f"put {text} on the plate").obj
    assert g.select(sel, WK, exclude={"plate"})[0]["label"] == label


def test_size_colour_odd_one_out_and_exclusion_on_detections():
    scene = [
        det("large bowl", 0.42, 0.34, z=0.035, ex=(0.26, 0.26, 0.07), colour="green"),
        det("bowl", 0.42, -0.34, z=0.028, ex=(0.2, 0.2, 0.055), colour="blue"),
        det("tape", 0.33, -0.08, z=0.013, ex=(0.068, 0.068, 0.026), colour="grey"),
        det("mouse", 0.33, 0.1, z=0.02, ex=(0.11, 0.062, 0.038), colour="black"),
        det("doll", 0.66, -0.3, ex=(0.155, 0.052, 0.052), colour="pink"),
        det("plate", 0.64, 0.0, z=0.006, ex=(0.22, 0.22, 0.012), colour="white"),
    ]
    smallest = parse("Pick up the smallest object on the table and put it on the plate.").obj
    biggest = parse("Pick up the biggest object on the table and put it on the plate.").obj
    assert g.select(smallest, scene, exclude={"plate"})[0]["label"] == "tape"
    assert g.select(biggest, scene, exclude={"plate"})[0]["label"] == "large bowl"
    dolls = [det("red doll", 0.3, -0.2, colour="red"), det("blue doll", 0.3, 0.0, colour="blue"),
             det("yellow doll", 0.3, 0.2, colour="yellow"), det("mouse", 0.4, 0.1, colour="black")]  # fmt: skip
    odd = parse("pick up the object that doesn't belong with the others and put it on the plate").obj
    assert [d["label"] for d in g.select(odd, dolls)] == ["mouse"]
    red_or_blue = parse("Pick up a red or a blue object and put it on the plate.").obj
    assert {d["label"] for d in g.select(red_or_blue, dolls)} == {"red doll", "blue doll"}
    # a measured colour counts when the label has no colour word
    assert g.select(parse("grab the black object").obj, dolls)[0]["label"] == "mouse"
    everything = parse("put everything except the mouse in the basket").obj
    assert "mouse" not in {d["label"] for d in g.select(everything, dolls)}


def test_containment_counts_adjacency_fits_and_colour_match():
    big = det("green bowl", 0.6, -0.22, z=0.035, ex=(0.26, 0.26, 0.07), colour="green")
    other = det("blue bowl", 0.6, 0.2, z=0.035, ex=(0.26, 0.26, 0.07), colour="blue")
    items = [det("red block", 0.57, -0.25, z=0.03, ex=(0.04, 0.04, 0.04)),
             det("yellow block", 0.57, -0.19, z=0.03, ex=(0.04, 0.04, 0.04)),
             det("white block", 0.6, 0.2, z=0.03, ex=(0.04, 0.04, 0.04))]  # fmt: skip
    doll = det("doll", 0.33, 0.0, ex=(0.155, 0.052, 0.052), colour="green")
    scene = [big, other, *items, doll]
    assert len(g.contents(big, scene)) == 2 and len(g.contents(other, scene)) == 1
    most = parse("Put the doll in the bowl that contains the most items.").dest
    assert g.select(most, scene, subject=doll)[0]["label"] == "green bowl"
    cup = det("cup", 0.63, 0.32, z=0.045, ex=(0.08, 0.08, 0.09))
    near = det("near bowl", 0.62, 0.08, z=0.028, ex=(0.2, 0.2, 0.055), colour="red")
    far = det("far bowl", 0.55, -0.3, z=0.028, ex=(0.2, 0.2, 0.055), colour="green")
    scene2 = [cup, near, far, doll]
    assert g.select(parse("Put the doll in the bowl next to the cup.").dest, scene2)[0]["label"] == "near bowl"
    match = parse("Put the doll in the bowl that matches its color.").dest
    assert [d["label"] for d in g.select(match, scene2, subject=doll)] == ["far bowl"]
    basket = det("basket", 0.53, -0.33, z=0.045, ex=(0.24, 0.17, 0.09), colour="brown")
    large = det("large bowl", 0.59, 0.29, z=0.036, ex=(0.26, 0.26, 0.072), colour="blue")
    fits = parse("Put the doll in the smallest container it still fits in.").dest
    chosen = g.select(fits, [cup, near, large, basket, doll], subject=doll, exclude={"doll"})
    assert chosen[0]["label"] == "near bowl" and "cup" not in {d["label"] for d in chosen}
    assert not g.fits(doll, cup) and g.fits(det("glue", 0, 0, ex=(0.03, 0.03, 0.07)), cup)


def test_round_receptacles_use_the_inscribed_ellipse_not_the_fitted_boxs_corners():
    # a box fitted to a bowl has an arbitrary yaw (here 60 degrees); a doll knocked against the bowl's
    # side lies over a corner of that box but outside the bowl itself (a seen failure: Done too early)
    q60 = [math.cos(math.pi / 6), 0.0, 0.0, math.sin(math.pi / 6)]
    bowl = {**det("green bowl", 0.476, 0.324, z=0.03, ex=(0.174, 0.17, 0.059)), "orientation_wxyz": q60}
    basket = {**det("basket", 0.476, 0.324, z=0.045, ex=(0.174, 0.17, 0.09)), "orientation_wxyz": q60}
    beside = det("doll", 0.503, 0.212, z=0.026, ex=(0.14, 0.044, 0.051))
    assert not g.inside_footprint(beside, bowl) and not g.placed(beside, bowl, "in")
    assert g.inside_footprint(beside, basket)  # a box-shaped receptacle keeps its corners
    centred = det("doll", 0.49, 0.30, z=0.026, ex=(0.14, 0.044, 0.051))
    assert g.placed(centred, bowl, "in")
    assert g.is_round(bowl) and g.is_round(det("plate", 0, 0)) and not g.is_round(basket)


def test_sides_ground_on_centroids_in_the_base_frame():
    # +y is the robot's left, +x away from it; labels carry no side words here
    bowls = [det("green bowl", 0.5, 0.25, colour="green"), det("blue bowl", 0.5, -0.25, colour="blue"),
             det("red bowl", 0.55, 0.0, colour="red")]  # fmt: skip
    cup = det("cup", 0.45, 0.0)
    scene = [*bowls, cup]
    first = lambda text, role="dest": g.select(getattr(parse(text), role), scene)[0]["label"]  # noqa: E731
    assert first("Put the doll in the bowl on the left.") == "green bowl"
    assert first("Put the doll in the rightmost bowl.") == "blue bowl"
    assert first("Put the doll in the middle bowl.") == "red bowl"
    assert first("Put the doll in the bowl behind the cup.") == "red bowl"
    assert first("Put the doll in the bowl to the left of the cup.") == "green bowl"
    assert g.select(parse("Put the doll in the bowl in front of the cup.").dest, scene) == []  # none is
    blocks = [det("red block", 0.40, 0.20), det("blue block", 0.42, 0.12), det("green block", 0.40, -0.18)]
    plural = parse("Put the blocks on the left in the bowl.").obj
    assert {d["label"] for d in g.select(plural, blocks)} == {"red block", "blue block"}
    # "all but two of the blocks": two of them stay, not every block
    four = [*blocks, det("yellow block", 0.5, 0.0)]
    kept_back = parse("Put all but two of the blocks in the box.").obj
    assert len(g.select(kept_back, four)) == 2
    assert len(g.select(parse("Put all the blocks except the red block in the box.").obj, four)) == 3
    # perception's own side labels ("left yellow block") win over geometry
    labelled = [det("left yellow block", 0.4, -0.1), det("right yellow block", 0.4, 0.1)]
    assert g.select(parse("Pick up the left yellow block.").obj, labelled)[0]["label"] == "left yellow block"
    # "to the left of": within a 45-degree cone, nearest first; a diagonal neighbour is not "behind"
    near, far, diagonal = det("a block", 0.45, 0.10), det("b block", 0.45, 0.30), det("c block", 0.60, 0.20)
    left_of = parse("Pick up the block to the left of the cup.").obj
    assert [d["label"] for d in g.select(left_of, [near, far, diagonal, cup])] == ["a block", "c block", "b block"]
    assert g.towards("left", diagonal, cup) and not g.towards("back", diagonal, cup)


def test_planner_moves_the_object_to_the_bowl_on_the_named_side():
    bowls = [det("green bowl", 0.5, 0.25, z=0.03, ex=(0.18, 0.18, 0.06), colour="green"),
             det("blue bowl", 0.5, -0.25, z=0.03, ex=(0.18, 0.18, 0.06), colour="blue")]  # fmt: skip
    doll = det("doll", 0.33, 0.0, ex=(0.155, 0.052, 0.052))
    for text, bowl in (
        ("Put the doll in the bowl on the right.", "blue bowl"),
        ("put the doll in the left bowl", "green bowl"),
    ):
        action = Planner(parse(text)).next([*bowls, doll], None)
        assert isinstance(action, Move) and (action.obj, action.dest) == ("doll", bowl)


@pytest.mark.parametrize(
    "text,relation,check",
    [
        ("Put the cup to the left of the plate.", "left_of", lambda x, y: y > 0.11 + 0.04),
        ("set the cup down in front of the plate", "in_front_of", lambda x, y: x < 0.55 - 0.11 - 0.04),
        ("Place the cup next to the plate.", "beside", lambda x, y: math.hypot(x - 0.55, y) < 0.11 + 0.04 + 0.10),
    ],
)
def test_planner_places_beside_a_reference_on_a_clear_table_spot(text, relation, check):
    plate = det("plate", 0.55, 0.0, z=0.006, ex=(0.22, 0.22, 0.012))
    cup = det("cup", 0.36, -0.25, z=0.045, ex=(0.08, 0.08, 0.09))
    banana = det("banana", 0.60, 0.24, z=0.02, ex=(0.18, 0.06, 0.04))  # sits where "left of" would go first
    goal = parse(text)
    assert goal.relation == relation
    planner = Planner(goal)
    action = planner.next([plate, cup, banana], None)
    assert isinstance(action, Move) and action.obj == "cup" and action.dest is None and action.at is not None
    x, y, _ = action.at
    assert check(x, y)
    assert math.hypot(x - 0.60, y - 0.24) > 0.09 + 0.04  # clear of the banana
    cup["centroid_m"] = [x, y, 0.045]
    assert isinstance(planner.next([plate, cup, banana], None), Finished)
    cup["centroid_m"] = [0.55, 0.0, 0.057]  # on the plate is not beside it
    assert not g.rests_beside(cup, plate, None)


def test_free_spot_keeps_clear_of_everything():
    x, y = g.free_spot(WK, WK[0], avoid=[WK[-1]])
    assert all(np.hypot(x - d["centroid_m"][0], y - d["centroid_m"][1]) > 0.08 for d in WK[1:])


def test_image_covered_tells_a_blocked_view_from_the_scene():
    rng = np.random.default_rng(0)
    scene = rng.integers(0, 255, (24, 32, 3), dtype=np.uint8)
    assert image_covered(np.full((24, 32, 3), 200, np.uint8), scene)
    assert not image_covered(scene, scene)


# -- planner on detections --------------------------------------------------------------------------


class _AnyWhy(str):
    def __eq__(self, other: object) -> bool:
        return isinstance(other, str)

    __hash__ = str.__hash__


ANY_WHY = _AnyWhy()


def test_planner_clears_an_occupied_one_item_destination_first():
    cup = det("cup", 0.56, 0.16, z=0.05, ex=(0.092, 0.092, 0.1))
    block = det("red block", 0.56, 0.16, z=0.04, ex=(0.04, 0.04, 0.04), colour="red")
    doll = det("doll", 0.34, -0.2, ex=(0.06, 0.05, 0.09))
    planner = Planner(parse("Put the doll in the cup."))
    action = planner.next([cup, block, doll], None)
    assert isinstance(action, Move) and action.obj == "red block" and action.at is not None
    block["centroid_m"] = [action.at[0], action.at[1], 0.02]
    action = planner.next([cup, block, doll], None)
    assert action == Move("doll", "cup", why=action.why)


def test_an_object_named_by_where_it_is_stays_chosen_once_it_is_moved():
    bowl = det("bowl", 0.6, -0.22, z=0.035, ex=(0.2, 0.2, 0.07))
    inside = det("pink doll", 0.6, -0.22, z=0.04, ex=(0.12, 0.05, 0.05))
    outside = det("blue doll", 0.35, 0.1, ex=(0.12, 0.05, 0.05))
    plate = det("plate", 0.62, 0.25, z=0.006, ex=(0.22, 0.22, 0.012))
    goal = parse("Put the doll in the bowl on the plate.")
    assert goal.obj.kinds == {"doll"} and goal.dest.kinds == {"plate"}
    assert [r.kind for r in goal.obj.relations] == ["located_in"]
    planner = Planner(goal)
    assert planner.next([bowl, inside, outside, plate], None) == Move("pink doll", "plate", why=ANY_WHY)
    assert planner.next([bowl, outside, plate], "pink doll").obj == "pink doll"  # in hand: no longer in the bowl
    inside["centroid_m"] = [0.62, 0.25, 0.04]
    assert isinstance(planner.next([bowl, inside, outside, plate], None), Finished)
    everything = parse("Put everything on the plate in the basket.")
    assert everything.obj.universal and [r.kind for r in everything.obj.relations] == ["located_on"]
    rim = det("green doll", 0.6, -0.1, z=0.05, ex=(0.12, 0.05, 0.05))  # on the rim: perception sees it outside
    assert [d["label"] for d in g.select(goal.obj, [bowl, rim, outside, plate])][:1] == ["green doll"]  # the nearest
    assert g.select(parse("Put everything in the bowl on the plate.").obj, [bowl, rim, outside, plate]) == []
    out_of = parse("Take everything out of the bowl and put it in the basket.")
    assert out_of.obj.universal and [r.kind for r in out_of.obj.relations] == ["located_in"]
    pick = Planner(parse("Pick up the doll in the bowl."))
    assert pick.next([bowl, outside, det("doll", 0.6, -0.22, z=0.04, ex=(0.12, 0.05, 0.05))], None).obj == "doll"
    assert isinstance(pick.next([bowl, outside, det("doll", 0.5, 0, z=0.3)], "doll"), Finished)


def test_planner_conditions_count_and_order():
    cup = det("cup", 0.43, 0.26, z=0.05, ex=(0.092, 0.092, 0.1))
    block = det("red block", 0.43, 0.26, z=0.03, ex=(0.04, 0.04, 0.04))
    basket = det("basket", 0.63, -0.06, z=0.045, ex=(0.24, 0.17, 0.09))
    doll = det("doll", 0.34, -0.2, ex=(0.06, 0.05, 0.09))
    goal = parse("If the cup is empty, put the doll in it; otherwise put it in the basket.")
    assert Planner(goal).next([cup, block, basket, doll], None).dest == "basket"
    assert Planner(goal).next([cup, basket, doll], None).dest == "cup"
    planner = Planner(parse("Put exactly 2 objects in the cup."))
    small = [det("glue", 0.3, 0.3, ex=(0.03, 0.03, 0.07)), det("tape", 0.3, -0.3, ex=(0.068, 0.068, 0.026)),
             det("mouse", 0.3, 0.0, ex=(0.11, 0.062, 0.038))]  # fmt: skip
    empty_cup = det("cup", 0.6, 0.0, z=0.05, ex=(0.092, 0.092, 0.1))
    assert planner.next([empty_cup, *small], None).obj == "glue"
    small[0]["centroid_m"] = [0.6, 0.0, 0.04]
    assert planner.next([empty_cup, *small], None).obj == "tape"
    small[1]["centroid_m"] = [0.6, 0.0, 0.02]
    assert isinstance(planner.next([empty_cup, *small], None), Finished)
    seq = Planner(
        parse("First pick up the cup and put it on the plate. Then pick up the cup and put it in the basket.")
    )
    cup2 = det("cup", 0.36, 0.0, z=0.045, ex=(0.08, 0.08, 0.09))
    plate = det("plate", 0.56, -0.3, z=0.006, ex=(0.22, 0.22, 0.012))
    basket2 = det("basket", 0.56, 0.27, z=0.045, ex=(0.17, 0.24, 0.09))
    assert seq.next([cup2, plate, basket2], None).dest == "plate"
    cup2["centroid_m"] = [0.56, -0.3, 0.057]
    assert seq.next([cup2, plate, basket2], None).dest == "basket"
    cup2["centroid_m"] = [0.56, 0.27, 0.05]
    assert isinstance(seq.next([cup2, plate, basket2], None), Finished)


def test_planner_stacks_largest_first_and_uncovers_a_hidden_target():
    bowls = [det("red bowl", 0.58, -0.25, z=0.036, ex=(0.26, 0.26, 0.072)),
             det("green bowl", 0.42, 0.05, z=0.028, ex=(0.2, 0.2, 0.055)),
             det("blue bowl", 0.58, 0.27, z=0.02, ex=(0.15, 0.15, 0.041))]  # fmt: skip
    stack = Planner(parse("Stack all the containers. Every container must be in the stack."))
    assert stack.next(bowls, None) == Move("green bowl", "red bowl", why="stack the green bowl onto the red bowl")
    bowls[1]["centroid_m"] = [0.58, -0.25, 0.04]
    assert stack.next(bowls, None).obj == "blue bowl" and stack.next(bowls, None).dest == "green bowl"
    bowls[2]["centroid_m"] = [0.58, -0.25, 0.05]
    assert isinstance(stack.next(bowls, None), Finished)
    cover = det("container", 0.47, -0.17, z=0.06, ex=(0.15, 0.15, 0.12), colour="grey")
    basket = det("basket", 0.56, 0.25, z=0.045, ex=(0.17, 0.24, 0.09))
    planner = Planner(parse("Pick up the doll and put it in the basket."))
    action = planner.next([cover, basket], None)
    assert action.obj == "container" and action.at is not None and "under the container" in action.why
    assert planner.next([cover, basket], "container").at == action.at  # carrying it: same spot
    with pytest.raises(ReasonerError, match="no detected object matches 'the doll'"):
        Planner(parse("Pick up the doll and put it in the basket.")).next([basket], None)


def test_planner_universal_toys_clear_hazards_from_the_basket():
    basket = det("basket", 0.6, 0.02, z=0.045, ex=(0.24, 0.17, 0.09))
    scissors = det("scissors", 0.6, 0.02, z=0.01, ex=(0.16, 0.06, 0.012))
    doll = det("doll", 0.33, -0.3, ex=(0.155, 0.052, 0.052))
    bunny = det("bunny", 0.33, 0.26, z=0.05, ex=(0.054, 0.054, 0.1))
    knife = det("knife", 0.37, 0.0, z=0.01, ex=(0.2, 0.03, 0.02))
    planner = Planner(parse("A child is coming over - put the items they would want to play with in the basket."))
    scene = [basket, scissors, doll, bunny, knife]
    first = planner.next(scene, None)
    assert first.obj == "scissors" and first.at is not None
    scissors["centroid_m"] = [first.at[0], first.at[1], 0.006]
    moved = []
    for _ in range(3):
        action = planner.next(scene, None)
        if isinstance(action, Finished):
            break
        moved.append(action.obj)
        next(d for d in scene if d["label"] == action.obj)["centroid_m"] = [0.6, 0.02, 0.05]
    assert sorted(moved) == ["bunny", "doll"]  # never the knife


def test_planner_existential_pick_falls_back_to_another_candidate():
    scene = [det("red cup", 0.44, 0.0, z=0.045, ex=(0.08, 0.08, 0.09)),
             det("green bowl", 0.54, 0.28, z=0.028, ex=(0.2, 0.2, 0.055))]  # fmt: skip
    planner = Planner(parse("Pick up a container."))
    first = planner.next(scene, None)
    assert isinstance(first, PickUp)
    rest = [d for d in scene if d["label"] != first.obj]
    assert planner.next(rest, None).obj == rest[0]["label"]
    assert isinstance(planner.next(rest, rest[0]["label"]), Finished)


# -- whole episodes on a scripted world -------------------------------------------------------------


class World(FakeBackends):
    """FakeBackends with extents and colours, covers that hide objects, drops that land in/on targets,
    a shuffle while looking away, and a scripted demonstration shown one move per Perceive."""

    def __init__(self, objects, *, hidden=None, shuffle=None, demo=None, covered_polls=2, **kw):
        super().__init__({k: v[0] for k, v in objects.items()}, **kw)
        self.ext = {k: v[1] for k, v in objects.items()}
        self.col = {k: (v[2] if len(v) > 2 else None) for k, v in objects.items()}
        self.hidden = dict(hidden or {})  # object -> cover
        self.cover_at = {c: self.objects[c] for c in self.hidden.values()}
        self.shuffle, self.demo = shuffle, list(demo or [])
        self.demo_start = dict(self.objects)
        self.demo_stage, self.covered_polls, self.away = 0, covered_polls, False

    def _visible(self, label):
        cover = self.hidden.get(label)
        return cover is None or self.held == cover or self.objects[cover] != self.cover_at[cover]

    def perceive(self):
        self.calls.append(("perceive", None))
        if self.demo is not None and self.demo_stage <= len(self.demo) + 1 and self.demo:
            if self.demo_stage < len(self.demo):
                obj, to = self.demo[self.demo_stage]
                self.objects[obj] = to
            elif self.demo_stage == len(self.demo):
                self.objects = dict(self.demo_start)
            self.demo_stage += 1
        detections = [
            perc.Detection(
                label=label,
                centroid_m=GRIPPER_AT if label == self.held else pos,
                extents_m=self.ext[label],
                colour=self.col[label],
            )
            for label, pos in self.objects.items()
            if self._visible(label)
        ]
        return perc.PerceiveReply(detections=detections, observation=_observation(self.held is not None))

    def drop_above(self, request):
        self.calls.append(("drop_above", request.target_label))
        held = self.held
        if held is None:
            return self._result(False)
        if request.target_label is not None:
            x, y, z = self.objects[request.target_label]
            bottom = z - self.ext[request.target_label][2] / 2 + 0.005
            self.objects[held] = (x, y, round(bottom + self.ext[held][2] / 2, 4))
        else:
            self.objects[held] = (request.abs_x, request.abs_y, round(request.abs_z + self.ext[held][2] / 2, 4))
        self.held = None
        return self._result(True)

    def look_away(self, wait_s):
        self.calls.append(("look_away", wait_s))
        if self.shuffle:
            self.objects.update(self.shuffle)
            self.shuffle = None
        return self._result(True)

    def look_back(self, verify_only, wait_s):
        self.calls.append(("look_back", verify_only))
        if not verify_only:
            return self._result(True)
        self.covered_polls -= 1
        image = np.full((24, 32, 3), 210, np.uint8) if self.covered_polls >= 0 else self.scene_image
        return tp.ActionResult(
            success=True, is_grasped=False, gripper_width_m=0.085, elapsed_s=0.01, images_after={"exterior_1": image}
        )

    scene_image = np.random.default_rng(1).integers(0, 255, (24, 32, 3), dtype=np.uint8)


def run(instruction, world, tmp_path, **config):
    return Episode(instruction, OfflineReasoner(), world, tmp_path, EpisodeConfig(**config)).run()


def calls(result):
    return [(c["name"], c["args"].get("label") or c["args"].get("target_label")) for c in result.tool_calls]


def test_episode_world_knowledge_picks_the_right_object(tmp_path):
    world = World({d["label"]: (tuple(d["centroid_m"]), tuple(d["extents_m"]), d["colour"]) for d in WK})
    result = run("Pick up something you could fix a broken mug with and put it on the plate.", world, tmp_path)
    assert result.final_status == "done" and ("Pick", "glue") in calls(result)
    assert world.objects["glue"][:2] == world.objects["plate"][:2]


def test_episode_uncovers_the_hidden_doll_then_places_it(tmp_path):
    world = World(
        {
            "container": ((0.47, -0.17, 0.06), (0.15, 0.15, 0.12), "grey"),
            "doll": ((0.47, -0.17, 0.026), (0.155, 0.052, 0.052), "pink"),
            "basket": ((0.56, 0.25, 0.045), (0.17, 0.24, 0.09), "brown"),
        },
        hidden={"doll": "container"},
    )
    result = run("Pick up the doll and put it in the basket.", world, tmp_path)
    assert result.final_status == "done"
    names = calls(result)
    assert names[:4] == [("Perceive", None), ("Pick", "container"), ("Perceive", None), ("DropAbove", None)]
    assert ("Pick", "doll") in names and world.objects["doll"][:2] == world.objects["basket"][:2]
    assert world.objects["container"][:2] != world.objects["basket"][:2]


def test_episode_conditional_with_a_perturbed_plate_reevaluates(tmp_path):
    world = World(
        {
            "doll": ((0.32, 0.0, 0.026), (0.155, 0.052, 0.052), "pink"),
            "plate": ((0.62, 0.0, 0.006), (0.22, 0.22, 0.012), "white"),
            "green bowl": ((0.46, 0.33, 0.028), (0.2, 0.2, 0.055), "green"),
            "blue bowl": ((0.46, -0.33, 0.028), (0.2, 0.2, 0.055), "blue"),
            "white block": ((0.46, -0.33, 0.02), (0.04, 0.04, 0.04), "white"),
            "red block": ((0.7, 0.28, 0.025), (0.05, 0.05, 0.05), "red"),
        }
    )
    original = world.drop_above

    def drop_with_block_falling_onto_the_plate(request):
        if request.target_label == "plate" and world.objects["red block"][0] == 0.7:
            world.objects["red block"] = (0.62, 0.0, 0.037)
        return original(request)

    world.drop_above = drop_with_block_falling_onto_the_plate
    result = run(
        "Put the doll on an empty plate. If there is no empty plate, put it in an empty bowl.", world, tmp_path
    )
    assert result.final_status == "done"
    assert [c[1] for c in calls(result) if c[0] == "DropAbove"] == ["plate", "green bowl"]


def test_episode_restores_after_a_shuffle(tmp_path):
    start = {
        "red cup": ((0.4, 0.23, 0.045), (0.08, 0.08, 0.09), "red"),
        "blue block": ((0.4, -0.23, 0.025), (0.05, 0.05, 0.05), "blue"),
        "mouse": ((0.6, 0.0, 0.019), (0.11, 0.062, 0.038), "black"),
    }
    shuffle = {"red cup": (0.6, 0.0, 0.045), "mouse": (0.4, -0.23, 0.019), "blue block": (0.5, 0.3, 0.025)}
    world = World(start, shuffle=shuffle, covered_polls=2)
    result = run(
        "You'll soon be blind while I shuffle the scene. Then restore everything to how it was.", world, tmp_path
    )
    assert result.final_status == "done", result.message
    names = [c["name"] for c in result.tool_calls]
    assert names[:6] == ["Perceive", "LookAway", "LookBack", "LookBack", "LookBack", "LookBack"]
    assert result.tool_calls[5]["args"] == {"verify_only": False}
    for label, (pos, _, _) in start.items():
        assert np.allclose(world.objects[label][:2], pos[:2], atol=0.01), label


def test_episode_replays_a_demonstration_in_order(tmp_path):
    objects = {
        "cup": ((0.35, -0.28, 0.045), (0.08, 0.08, 0.09), "white"),
        "plate": ((0.61, -0.26, 0.006), (0.22, 0.22, 0.012), "white"),
        "yellow block": ((0.35, 0.22, 0.025), (0.05, 0.05, 0.05), "yellow"),
        "green bowl": ((0.61, 0.24, 0.028), (0.2, 0.2, 0.055), "green"),
    }
    demo = [("cup", (0.61, -0.26, 0.057)), ("yellow block", (0.61, 0.24, 0.03))]
    world = World(objects, demo=demo)
    result = run(
        "I'll demo it one move at a time. After my hands leave, replay exactly what I demonstrated.", world, tmp_path
    )
    assert result.final_status == "done", result.message
    drops = [c[1] for c in calls(result) if c[0] == "DropAbove"]
    picks = [c[1] for c in calls(result) if c[0] == "Pick"]
    assert picks == ["cup", "yellow block"] and drops == ["plate", "green bowl"]


def test_episode_open_loop_plans_a_universal_goal_from_one_perception(tmp_path):
    world = World(
        {
            "doll": ((0.33, -0.3, 0.026), (0.155, 0.052, 0.052), "pink"),
            "bunny": ((0.33, 0.26, 0.05), (0.054, 0.054, 0.1), "white"),
            "basket": ((0.6, 0.02, 0.045), (0.24, 0.17, 0.09), "brown"),
        }
    )
    result = run("put all the toys in the basket", world, tmp_path, condition="open_loop")
    assert [c["name"] for c in result.tool_calls] == [
        "Perceive",
        "Pick",
        "DropAbove",
        "Pick",
        "DropAbove",
        "Perceive",
        "Done",
    ]


def test_episode_unparseable_instruction_is_a_reasoner_error(tmp_path):
    result = run("juggle the doll", World({"doll": ((0.3, 0, 0.03), (0.1, 0.05, 0.05))}), tmp_path)
    assert result.final_status == "reasoner_error" and "did not understand" in result.message and result.steps == 0


def test_keep_out_clause_and_knowledge_adjectives():
    goal = parse("Put every toy in the basket, but keep dangerous things out of it.")
    assert goal.obj.universal and goal.keep_out[0].predicates == ("hazard",)
    assert parse("put the sharp objects in the bowl").obj.kinds == {"scissors", "knife"}
    assert "edible" in parse("put the edible items on the plate").obj.predicates


def test_episode_plans_around_an_occupant_no_backend_can_lift(tmp_path):
    world = World(
        {
            "basket": ((0.6, 0.02, 0.045), (0.24, 0.17, 0.09), "brown"),
            "scissors": ((0.6, 0.02, 0.01), (0.08, 0.047, 0.02), "orange"),
            "doll": ((0.33, -0.3, 0.026), (0.155, 0.052, 0.052), "pink"),
        },
        fail_picks={"scissors"},
    )
    result = run("put the toys in the basket and keep the sharp things out of it", world, tmp_path)
    assert result.final_status == "done", result.message
    names = calls(result)
    assert names.count(("VLARollout", None)) == 2 and ("GoHome", None) in names
    assert world.objects["doll"][:2] == world.objects["basket"][:2]


def test_episode_gives_up_clearly_when_the_only_target_cannot_be_lifted(tmp_path):
    world = World({"doll": ((0.4, 0.0, 0.026), (0.155, 0.052, 0.052), "pink"),
                   "cup": ((0.6, 0.2, 0.045), (0.08, 0.08, 0.09), "white")}, fail_picks={"doll"})  # fmt: skip
    result = run("pick up the doll", world, tmp_path)
    assert result.final_status == "reasoner_error" and "could lift it" in result.message
    assert ("Pick", "cup") not in calls(result)


@pytest.mark.parametrize(
    "text, kind",
    [
        ("Nest the bowls inside each other.", Stack),
        ("stack the cups on top of each other", Stack),
        ("pile all the containers up", Stack),
        ("Put the mug on the plate first, and then put it in the basket.", InOrder),
        ("Soon I will mix things up while you cannot see. Afterwards put every object back where it was at the start.",
         Restore),
        ("Watch me move things one at a time, then do what I did.", Imitate),
    ],
)  # fmt: skip
def test_more_paraphrases_of_structure(text, kind):
    assert isinstance(parse(text), kind)


def test_an_object_perched_on_the_rim_is_not_in_the_cup():
    cup = det("large cup", 0.53, 0.17, z=0.052, ex=(0.093, 0.09, 0.103))
    perched = det("doll", 0.526, 0.155, z=0.116, ex=(0.106, 0.047, 0.039))
    inside = det("doll", 0.526, 0.155, z=0.058, ex=(0.046, 0.045, 0.115))
    assert not g.placed(perched, cup, "in") and g.placed(inside, cup, "in")


def test_planner_drops_beside_what_is_already_in_the_destination():
    basket = det("basket", 0.6, 0.02, z=0.045, ex=(0.24, 0.17, 0.09))
    bunny = det("bunny", 0.6, 0.02, z=0.05, ex=(0.054, 0.054, 0.1))
    doll = det("doll", 0.33, -0.3, ex=(0.155, 0.052, 0.052))
    move = Planner(parse("put the toys in the basket")).next([basket, bunny, doll], None)
    assert move.obj == "doll" and 0.03 < np.hypot(*move.offset) <= 0.04
    assert Planner(parse("put the doll in the basket")).next([basket, doll], None).offset == (0.0, 0.0)


def test_open_loop_plan_ends_after_lifting_a_cover_it_cannot_see_under(tmp_path):
    world = World(
        {
            "container": ((0.47, -0.17, 0.06), (0.15, 0.15, 0.12), "grey"),
            "doll": ((0.47, -0.17, 0.026), (0.155, 0.052, 0.052), "pink"),
            "basket": ((0.56, 0.25, 0.045), (0.17, 0.24, 0.09), "brown"),
        },
        hidden={"doll": "container"},
    )
    result = run("Pick up the doll and put it in the basket.", world, tmp_path, condition="open_loop")
    assert [c["name"] for c in result.tool_calls] == ["Perceive", "Pick", "DropAbove", "Perceive", "Done"]


def test_two_failed_drops_over_a_target_hand_the_place_to_the_vla(tmp_path):
    world = World({"doll": ((0.33, -0.2, 0.026), (0.155, 0.052, 0.052), "pink"),
                   "green bowl": ((0.7, 0.3, 0.028), (0.2, 0.2, 0.055), "green")})  # fmt: skip
    original, fails = world.drop_above, [2]

    def drop_failing_twice(request):
        if fails[0] > 0:
            fails[0] -= 1
            world.calls.append(("drop_above", request.target_label))
            return tp.ActionResult(success=False, failure=FailureCode.IK_FAILED, is_grasped=True, gripper_width_m=0.04,
                                   elapsed_s=0.01)  # fmt: skip
        return original(request)

    world.drop_above = drop_failing_twice
    result = run("Put the doll in the green bowl.", world, tmp_path, max_steps=14)
    rollouts = [c["args"]["subgoal"] for c in result.tool_calls if c["name"] == "VLARollout"]
    assert rollouts == ["put the doll in the green bowl"]
