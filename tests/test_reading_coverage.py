"""The offline reader's last check (``reasoners/coverage.py``): a reading that leaves out an object, colour,
size, count, condition or exclusion the instruction names is refused, naming the word, instead of acting
on part of the request; the statements around a request (the setting, reasons, where a hidden object
lies, what stays put) are not requests and are not checked."""

from __future__ import annotations

import pytest

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import grounding
from services.orchestrator.reasoners.coverage import unaccounted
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
        ("once the small bowl is empty, put the block in it.", "put the block in the small bowl", ["once"]),
        ("put all the toys in the basket except the doll", "put all the toys in the basket", ["except"]),
        ("put the cup on the plate", "put the cup on the plate", []),
    ],
)
def test_what_the_goal_does_not_carry_is_named(said, read_as, left_out):
    assert unaccounted(said, parse(read_as)) == left_out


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


def test_a_guess_inside_the_request_itself_still_counts():
    assert unaccounted("put the doll in the bowl and the bucket", parse("put the doll in the bowl"), {"bucket"})


def test_the_parser_refuses_a_reading_that_drops_a_sentence_and_names_what_it_dropped():
    with pytest.raises(ReasonerError, match=r"leaves out 'red', 'blue'"):
        parse("Put the cup on the plate. The red one and the blue one.")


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
