"""The offline reader's last check (``reasoners/coverage.py``): a reading that leaves out an object, colour,
size, count, condition, exclusion, relation or colour match the instruction names, or a correction it makes,
is refused, naming the word, instead of acting on part of the request; the statements around a request
(the setting, reasons, where a hidden object lies, what stays put) are not requests and are not checked."""

from __future__ import annotations

import pytest

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import grounding
from services.orchestrator.reasoners.coverage import (
    unaccounted,
    unapplied_corrections,
    unnamed_ones,
    unplaceable_destinations,
)
from services.orchestrator.reasoners.goal import ALL, Hold, Place, Relation, Selector
from services.orchestrator.reasoners.instruction import parse


@pytest.fixture(autouse=True, scope="module")
def _keyword_rules_only():
    """Parse-only: no embedding model loads (set for this module alone, not the worker's environment)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PIGEY_EMBEDDINGS", "none")
        yield


@pytest.mark.parametrize(
    ("said", "read_as", "left_out"),
    [
        ("put the glue on the box. the tape.", "put the glue on the box", ["tape"]),
        ("hand me the mouse, it is the black mouse.", "hand me the mouse", ["black"]),
        ("give me the scissors, the big scissors.", "give me the scissors", ["big"]),
        ("put both bunnies in the basket", "put the bunny in the basket", ["both"]),
        ("once the small bowl is empty, put the block in it.", "put the block in the small bowl", ["empty", "once"]),
        ("put all the toys in the basket except the doll", "put all the toys in the basket", ["except"]),
        ("put the cup on the plate", "put the cup on the plate", []),
        # a sense of size, a relation of direction or a colour match the goal does not say
        ("put the largest box , smallest, sorry , in the basket.", "put the largest box in the basket", ["smallest"]),
        ("put the block in_front_of the basket, behind_of it.", "put the block in front of the basket", ["behind_of"]),
        ("put the elephant in a box of its own color.", "put the elephant in a box", ["own color"]),
        ("put the glue in the tiniest container that is big enough for it.", None, []),
        ("put the cup left_of the plate, not right_of it.", "put the cup left of the plate", []),
    ],
)
def test_what_the_goal_does_not_carry_is_named(said, read_as, left_out):
    assert unaccounted(said, parse(said if read_as is None else read_as)) == left_out


@pytest.mark.parametrize(
    ("said", "read_as"),
    [
        ("the banana is getting brown and i want to eat it later; put it on the plate.", "put the banana on the plate"),
        ("the doll is under the box. get it for me.", "give me the doll"),
        ("put the eggplant in the bowl, the knife stays where it is", "put the eggplant in the bowl"),
        ("the knife goes in the box. not the basket. the box.", "put the knife in the box"),
        ("give me something i could seal a box with", "give me something to seal things with"),
        ("put the glue in the cup once more, that is all", "put the glue in the cup"),
        ("would you be so kind and lay the doll in the bowl? tack s å bucket.", "put the doll in the bowl"),
    ],
)
def test_statements_reasons_and_asides_are_not_requests(said, read_as):
    guessed = frozenset({"bucket"})  # as the spelling tolerance reports a guess
    assert unaccounted(said, parse(read_as), guessed) == []


def test_a_phrase_that_names_one_thing_read_as_many_is_named():
    many = Hold(obj=Selector(text="something toy or food", kinds=frozenset({"doll", "banana"}), quantity=ALL))
    assert unaccounted("hand me something toy or food.", many) == ["something"]
    assert unaccounted("hand me something toy or food.", parse("hand me something that is a toy or food")) == []


def test_one_read_as_any_object_is_named_unless_it_is_the_odd_one_a_colour_or_an_exclusion():
    bowl = Selector(text="the bowl", kinds=frozenset({"bowl"}))
    closest = Selector(text="the one closest to the bowl", generic=True, relations=(Relation("next_to", bowl),))
    assert unnamed_ones(Hold(obj=closest)) == ["the one"]
    assert unnamed_ones(Hold(obj=Selector(text="that one", generic=True))) == ["that one"]
    assert unnamed_ones(Hold(obj=Selector(text="the odd one out", generic=True, odd_one_out=True))) == []
    assert unnamed_ones(Hold(obj=Selector(text="the red one", generic=True, colours=frozenset({"red"})))) == []
    assert unnamed_ones(Hold(obj=Selector(text="one thing in the box", generic=True))) == []
    assert unnamed_ones(parse("Stack all the cups except the smallest one.")) == []
    with pytest.raises(ReasonerError, match=r"'the one' stands for an object said elsewhere"):
        parse("There are a few green cups around; take the one closest to the bowl and put it in the basket.")


def test_a_destination_of_several_places_or_of_any_object_is_named():
    cup, box = Selector(text="the cup", kinds=frozenset({"cup"})), Selector(text="the box", kinds=frozenset({"box"}))
    sticky = Selector(text="everything sticky", predicates=("adhesive",), quantity=ALL, generic=True)
    assert unplaceable_destinations(Place(cup, sticky, "in")) == ["everything sticky"]
    assert unplaceable_destinations(Place(cup, Selector(text="anything", generic=True), "on")) == ["anything"]
    assert unplaceable_destinations(Place(cup, box, "in")) == []
    assert unplaceable_destinations(Place(cup, Selector(text="it", pronoun=True), "in")) == []


def test_a_guess_inside_the_request_itself_still_counts():
    assert unaccounted("put the doll in the bowl and the bucket", parse("put the doll in the bowl"), {"bucket"})


def test_the_parser_refuses_a_reading_that_drops_a_sentence_and_names_what_it_dropped():
    with pytest.raises(ReasonerError, match=r"leaves out 'red', 'blue'"):
        parse("Put the cup on the plate. The red one and the blue one.")


@pytest.mark.parametrize(
    ("said", "read_as", "marks"),
    [
        # the replacement after the mark is lost, or the mark is left before words that name something
        ("Put the purple doll (sorry, the pink one) in the cup.", "put the purple doll in the cup.", ["sorry"]),
        ("Put one block, actually make it all the blocks, in the basket.", None, ["actually"]),
        (
            "Stack the cups, no, the bowls... no, I was right the first time, the cups.",
            "stack the bowls... no, i was right the first time, the cups.",
            ["no"],
        ),
        # applied corrections, and marks that correct nothing
        ("Put the purple doll (sorry, the pink one) in the cup.", "put the pink doll in the cup.", []),
        ("Give me the scissors. No, the knife. Actually no, the scissors after all.", "give me the scissors.", []),
        ("Put the block in the cup - actually, only if the cup is empty.", None, []),
        ("Put the banana in the bowl on the left... no, the one on the right.", "put the banana in the right bowl", []),
        ("Put three cups, no, just two, in the basket.", "put two cups in the basket", []),
        (
            "Put the tape on the plate. Hmm, no, leave the tape, put the glue on the plate.",
            "put the glue on the plate",
            [],
        ),
        ("Oh no, sorry, I typed it wrong: put the bunny in the box.", "put the bunny in the box.", []),
        ("if there is no bowl, put the banana on the plate", None, []),
        ("put the purple cup in the basket, sorry, i am colour-blind.", None, []),
    ],
)
def test_a_correction_the_reading_does_not_carry_is_named(said, read_as, marks):
    assert unapplied_corrections(said, said if read_as is None else read_as) == marks


def test_the_parser_refuses_a_correction_it_did_not_apply():
    with pytest.raises(ReasonerError, match=r"'actually'.*what the correction changes"):
        parse("put the bunny on the plate. actually let's do the elephant instead")


def test_restore_and_imitate_are_not_checked():
    assert unaccounted("put everything back where it was, the red cup too", parse("put everything back")) == []


def test_a_free_spot_is_never_within_the_folded_elbow_radius():
    x, y = grounding.free_spot([], None)
    assert grounding.REACH_MIN_M <= (x**2 + y**2) ** 0.5 <= grounding.REACH_MAX_M
    crowd = [
        {
            "label": f"o{i}",
            "centroid_m": [0.45 + 0.05 * (i % 4), -0.2 + 0.1 * (i // 4), 0.02],
            "extents_m": [0.08, 0.08, 0.04],
        }
        for i in range(16)
    ]
    x, y = grounding.free_spot(crowd, None)
    assert grounding.REACH_MIN_M <= (x**2 + y**2) ** 0.5 <= grounding.REACH_MAX_M
