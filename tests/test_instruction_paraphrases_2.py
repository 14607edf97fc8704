"""A second, blind paraphrase battery for the offline reasoner's instruction parser.

The first battery (``tests/test_instruction_paraphrases.py``) was written blind, but the parser was
then fixed until every one of its cases passed, so it no longer measures how the parser does on
wordings it has never seen. This file does: new instructions in the voices of different users
(terse, chatty, non-native, multi-clause, British and American spelling, the knowledge file's
synonyms), each with the goal a careful reader finds in it, written before the parser was run on
any of them. It reuses the first file's expectation helpers and meaning-based checker.

First run (parser at 47d3b21, ``PIGEY_EMBEDDINGS=none``): 116 of the 200 paraphrases passed (58 %)
and 12 of the 13 refusals (one instruction was silently half-understood instead). A second look at
each failure found one expectation genuinely wrong ("the container" names either the kind or the
category; now ``kinds_ge``); the other 84 failures are the parser's and are marked ``bug(...)``
(xfail, strict) with what it does wrong, so a fix shows up as an XPASS.

By the end of that session 189 passed; the next session fixed the last 11 (7f80e7d and after), so
every case here passes now and only the first-run 58 % measures unseen wordings.
"""

from __future__ import annotations

import pytest
from paraphrase_battery import assert_battery_size, assert_nothing_repeated

# tests/ is on sys.path (rootdir conftest, no package), as for ``fakes``; import the helpers only,
# never the first file's test functions (pytest would collect them a second time here).
from test_instruction_paraphrases import CASES as FIRST_CASES
from test_instruction_paraphrases import (
    CONTAINERS,
    TOYS,
    C,
    H,
    I,
    P,
    Q,
    R,
    S,
    assert_parses_as,
    assert_rejected_naming,
    case,
    reject,
    sel,
)
from test_instruction_paraphrases import REJECTED as FIRST_REJECTED


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


SHARP = {"knife", "scissors"}
HAZARDS = {"knife", "scissors", "bleach"}
SOFT = {"doll", "bunny", "elephant"}
FOOD = {"banana", "eggplant"}
ADHESIVES = {"glue", "tape"}
DRINKWARE = {"cup", "bottle"}
ANIMALS = {"bunny", "elephant"}

# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case(
        "doll in the bowl please",
        P("doll", "bowl", "in"),
    ),
    case(
        "pls put the banana on the plate thx",
        P("banana", "plate", "on"),
    ),
    case(
        "Could you kindly place the rabbit into the bin?",
        P("bunny", "basket", "in"),
    ),
    case("Put the beaker on the saucer.", P("cup", "plate", "on")),
    case("Shift the tumbler onto the platter.", P("cup", "plate", "on")),
    case("Pop the shears in the tub.", P("scissors", "container", "in")),
    case("Chuck the cube in the basin.", P("block", "bowl", "in")),
    case("Place the detergent into the crate.", P("bleach", "basket", "in")),
    case("Please could you put the flask on the plate.", P("bottle", "plate", "on")),
    case("Put the action figure into the hamper.", P("doll", "basket", "in")),
    case("I want the stuffed elephant in the basket.", P("elephant", "basket", "in")),
    case("Pick the duct tape up and put it in the bucket.", P("tape", "container", "in")),
    case("Take the adhesive and leave it on the plate.", P("glue", "plate", "on")),
    case("Grab the blade.", H("knife")),
    case("Lift up the cleaner bottle.", H("bleach")),
    case("Can I have the jar?", H("bottle")),
    case("Pick up the plantain and place it in the bowl.", P("banana", "bowl", "in")),
    case("Put the eggplant down on the plate.", P("eggplant", "plate", "on")),
    case(
        "Please to put the doll inside of bowl.",
        P("doll", "bowl", "in"),
    ),
    case(
        "You take knife and put in box.",
        P("knife", "container", "in"),
    ),
    case(
        "Robot, the mouse, put it in the basket please.",
        P("mouse", "basket", "in"),
    ),
    case("Drop the puppet into the crate.", P("doll", "basket", "in")),
    case("Grab hold of the computer mouse.", H("mouse")),
    case(
        "Move the mug off the plate and into the bowl.",
        P(sel("cup", relations=[("located_on", "plate")]), "bowl", "in"),
    ),
    case("Set the bottle down inside the basket.", P("bottle", "basket", "in")),
    case(
        "Hey, would you be able to put the bunny on the plate for me?",
        P("bunny", "plate", "on"),
    ),
    case("The mouse should go in the tub.", P("mouse", "container", "in")),
    case("Deposit the brick in the cup.", P("block", "cup", "in")),
    case("Bring the tape over to the plate.", P("tape", "plate", "on")),
    case(
        "Put the plush bunny and the toy elephant in the hamper.",
        P(sel(ANIMALS, quantity="all"), "basket", "in"),
    ),
    case(
        "Hi! Um, could you maybe grab the bunny for me? Thanks so much!",
        H("bunny"),
    ),
    case(
        "Please you take the banana and put on plate.",
        P("banana", "plate", "on"),
    ),
    case("Put doll into basket, please.", P("doll", "basket", "in")),
]

WORLD_KNOWLEDGE = [
    case(
        "I need to cut some string, hand me something for that.",
        H(sel(SHARP)),
    ),
    case(
        "Something to drink out of, put it on the plate.",
        P(sel(DRINKWARE), "plate", "on"),
    ),
    case("Put something you could use to disinfect the counter into the bin.", P("bleach", "basket", "in")),
    case("Pick up the thing a child would cuddle at bedtime.", H(sel(SOFT))),
    case(
        "Put something healthy to eat in the bowl.",
        P(sel(FOOD), "bowl", "in"),
    ),
    case("Grab the fruit.", H("banana")),
    case(
        "Put a veggie on the plate.",
        P("eggplant", "plate", "on"),
    ),
    case("Toss every stuffed animal into the hamper.", P(sel(ANIMALS, quantity="all"), "basket", "in")),
    case("Put something you'd make a stew with in the bowl.", P("eggplant", "bowl", "in")),
    case(
        "Could you hand me something to stick two pieces of paper together?",
        H(sel(ADHESIVES)),
    ),
    case(
        "Get the thing that runs on electricity.",
        H("mouse"),
    ),
    case(
        "Put all the hazardous stuff in the container.",
        P(sel(HAZARDS, quantity="all"), sel(kinds_ge={"container"}), "in"),
    ),  # corrected: "the container" names the kind or the category
    case("Put the chemical in the bin.", P("bleach", "basket", "in")),
    case("Grab something you'd wrap a present with.", H("tape")),
    case("Put the thing I'd click with on the plate.", P("mouse", "plate", "on")),
    case("Move something vegan to the plate.", P(sel(FOOD), "plate", "on")),
    case("Grab something pointy.", H(sel(SHARP))),
    case("Put a toy animal on the plate.", P(sel(ANIMALS), "plate", "on")),
    case("Fetch something to clean with and put it in the bucket.", P("bleach", "container", "in")),
    case("Give me something I could fix a broken toy with.", H(sel(ADHESIVES))),
    case(
        "If there's anything sharp on the table, put it in the box.",
        C("exists", sel(SHARP), P(sel(SHARP), "container", "in")),
    ),
    case(
        "Put the food in the bowl but keep the knife out of it.",
        P(sel(FOOD, quantity="all"), "bowl", "in", keep_out=["knife"]),
    ),
    case(
        "Put all the toys in the basket, and make sure nothing dangerous ends up in there.",
        P(sel(TOYS, quantity="all"), "basket", "in", keep_out=[sel(HAZARDS, quantity=("one", "all"))]),
    ),
]

ATTRIBUTES = [
    case("Put the crimson cup on the plate.", P(sel("cup", colours={"red"}), "plate", "on")),
    case("Grab the violet aubergine.", H(sel("eggplant", colours={"purple"}))),
    case("Place the grey mouse in the basket.", P(sel("mouse", colours={"grey"}), "basket", "in")),
    case(
        "Drop the wee yellow block in the huge bowl.",
        P(sel("block", colours={"yellow"}, size="small"), sel("bowl", size="large"), "in"),
    ),
    case("Set the black bottle onto the platter.", P(sel("bottle", colours={"black"}), "plate", "on")),
    case(
        "Put the white mug in the navy bowl.",
        P(sel("cup", colours={"white"}), sel("bowl", colours={"blue"}), "in"),
    ),
    case(
        "Take the orange or the yellow block and put it in the cup.",
        P(sel("block", colours={"orange", "yellow"}), "cup", "in"),
    ),
    case(
        "Put the pink bunny on the large plate.",
        P(sel("bunny", colours={"pink"}), sel("plate", size="large"), "on"),
    ),
    case(
        "Pick up the small bowl and put it in the large basket.",
        P(sel("bowl", size="small"), sel("basket", size="large"), "in"),
    ),
    case("Grab the red thing.", H(sel("*", colours={"red"}))),
    case("Put the big doll in the basket.", P(sel("doll", size="large"), "basket", "in")),
    case("Put a blue object on the plate.", P(sel("*", colours={"blue"}), "plate", "on")),
    case(
        "Put the brown block, sorry, the white block in the cup.",
        P(sel("block", colours={"white"}), "cup", "in"),
    ),
]

SUPERLATIVES = [
    case(
        "Of all the blocks, pick the biggest one.",
        H(sel("block", superlative="max")),
    ),
    case("Put the shortest bottle in the basket.", P(sel("bottle", superlative="min"), "basket", "in")),
    case(
        "Move the largest of the toys into the hamper.",
        P(sel(TOYS, superlative="max"), "basket", "in"),
    ),
    case(
        "Which is the biggest bowl? Put the banana in it.",
        P("banana", sel("bowl", superlative="max"), "in"),
    ),
    case("Put the doll into whichever bowl is largest.", P("doll", sel("bowl", superlative="max"), "in")),
    case(
        "Put the smallest block on top of the biggest block.",
        P(sel("block", superlative="min"), sel("block", superlative="max"), "on"),
    ),
    case("Give me the littlest animal.", H(sel(ANIMALS, superlative="min"))),
    case("Place the block in the smallest cup.", P("block", sel("cup", superlative="min"), "in")),
    case("Grab the smallest item and drop it in the mug.", P(sel("*", superlative="min"), "cup", "in")),
]

EXCLUSION = [
    case(
        "Put everything except for the knife and the bleach in the basket.",
        P(sel("*", quantity="all", exclude=["knife", "bleach"]), "basket", "in"),
    ),
    case(
        "Put all the toys into the basket apart from the elephant.",
        P(sel(TOYS, quantity="all", exclude=["elephant"]), "basket", "in"),
    ),
    case(
        "Everything but the mouse goes on the plate.",
        P(sel("*", quantity="all", exclude=["mouse"]), "plate", "on"),
    ),
    case(
        "Move all items, save for the cup, into the bin.",
        P(sel("*", quantity="all", exclude=["cup"]), "basket", "in"),
    ),
    case(
        "Put every block besides the green one in the bowl.",
        P(sel("block", quantity="all", exclude=[sel(colours={"green"})]), "bowl", "in"),
    ),
    case(
        "Not the banana: put all the other food on the plate.",
        P(sel(FOOD, quantity="all", exclude=["banana"]), "plate", "on"),
    ),
    case(
        "Put all the objects in the basket, leaving out the scissors.",
        P(sel("*", quantity="all", exclude=["scissors"]), "basket", "in"),
    ),
    case(
        "Clear everything off the table into the basket except the plate.",
        P(sel("*", quantity="all", exclude=["plate"]), "basket", "in"),
    ),
    case(
        "Put all the toys but the doll and the bunny in the basket.",
        P(sel(TOYS, quantity="all", exclude=["doll", "bunny"]), "basket", "in"),
    ),
    case(
        "Put everything that isn't sharp in the bowl.",
        P(sel("*", quantity="all", exclude=[sel(SHARP, quantity=("one", "all"))]), "bowl", "in"),
    ),
    case(
        "Every things except knife put into box.",
        P(sel("*", quantity="all", exclude=["knife"]), "container", "in"),
    ),
]

ODD_ONE_OUT = [
    case(
        "One of these things is not like the others, put that one in the basket.",
        P(sel("*", odd=True), "basket", "in"),
    ),
    case(
        "Grab the misfit and set it down in the bowl.",
        P(sel("*", odd=True), "bowl", "in"),
    ),
    case(
        "Which object is out of place here? Move it into the bowl.",
        P(sel("*", odd=True), "bowl", "in"),
    ),
    case(
        "Find the item that doesn't fit with the rest and hand it to me.",
        H(sel("*", odd=True)),
    ),
    case(
        "Put the one that's not like the others in the cup.",
        P(sel("*", odd=True), "cup", "in"),
    ),
    case(
        "There's an odd one out among these objects; drop it in the basket.",
        P(sel("*", odd=True), "basket", "in"),
    ),
    case(
        "Pick out whichever thing is unlike the rest.",
        H(sel("*", odd=True)),
    ),
]

QUANTITIES = [
    case("Put 3 cubes into the hamper.", P(sel("block", quantity=3), "basket", "in")),
    case(
        "Put a pair of blocks in the bowl.",
        P(sel("block", quantity=2), "bowl", "in"),
    ),
    case("Place one cup on the plate.", P(sel("cup", quantity=("one", 1)), "plate", "on")),
    case("Put all of the bananas in the bowl.", P(sel("banana", quantity="all"), "bowl", "in")),
    case("Put five things in the basket.", P(sel("*", quantity=5), "basket", "in")),
    case("Grab two toys and drop them in the hamper.", P(sel(TOYS, quantity=2), "basket", "in")),
    case("Put every single cup in the basket.", P(sel("cup", quantity="all"), "basket", "in")),
    case(
        "Put any two objects on the plate.",
        P(sel("*", quantity=2), "plate", "on"),
    ),
    case("Put the three mugs onto the saucer.", P(sel("cup", quantity=("all", 3)), "plate", "on")),
    case("Put all four blocks in the basket.", P(sel("block", quantity=("all", 4)), "basket", "in")),
    case("Place one of the dolls in the bowl.", P("doll", "bowl", "in")),
    case("Put a single toy on the plate.", P(sel(TOYS, quantity=("one", 1)), "plate", "on")),
    case(
        "Take all toy and put in basket.",
        P(sel(TOYS, quantity="all"), "basket", "in"),
    ),
]

CONDITIONS = [
    case(
        "If the basket's empty put the bunny in it, else put the bunny on the plate.",
        C("empty", "basket", P("bunny", "basket", "in"), P("bunny", "plate", "on")),
    ),
    case(
        "Only if the bowl is empty, put the banana into it.",
        C("empty", "bowl", P("banana", "bowl", "in")),
    ),
    case(
        "Put the block in the cup if it's empty, otherwise on the plate.",
        C("empty", "cup", P("block", "cup", "in"), P("block", "plate", "on")),
    ),
    case(
        "If you see a knife, put it in the box.",
        C("exists", "knife", P("knife", "container", "in")),
    ),
    case("If there isn't any banana, pick up the eggplant.", C("absent", "banana", H("eggplant"))),
    case(
        "In case there's no cup on the table, put the doll in the bowl.",
        C("absent", "cup", P("doll", "bowl", "in")),
    ),
    case(
        "If the plate has something on it, put the banana in the bowl instead.",
        C("occupied", "plate", P("banana", "bowl", "in")),
    ),
    case(
        "Is the mug empty? If so, put the block in it.",
        C("empty", "cup", P("block", "cup", "in")),
    ),
    case(
        "If the bowl contains anything, put the doll on the plate; if it doesn't, put the doll in the bowl.",
        C("occupied", "bowl", P("doll", "plate", "on"), P("doll", "bowl", "in")),
    ),
    case(
        "When the basket is empty, put all the toys in it.",
        C("empty", "basket", P(sel(TOYS, quantity="all"), "basket", "in")),
    ),
    case(
        "If there are scissors on the table, put them in the box.",
        C(
            "exists",
            sel("scissors", quantity=("one", "all")),
            P(sel("scissors", quantity=("one", "all")), "container", "in"),
        ),
    ),
    case(
        "Put the elephant in the basket, but only if the basket is empty.",
        C("empty", "basket", P("elephant", "basket", "in")),
    ),
    case(
        "If the cup's already got something in it, then leave the block on the plate.",
        C("occupied", "cup", P("block", "plate", "on")),
    ),
    case(
        "If bowl is empty, you put banana inside.",
        C("empty", "bowl", P("banana", "bowl", "in")),
    ),
    case(
        "Provided the plate is free, set the mug on it; failing that, put the mug in the basket.",
        C("empty", "plate", P("cup", "plate", "on"), P("cup", "basket", "in")),
    ),
]

ORDER = [
    case(
        "Put the banana on the plate and then the eggplant in the bowl.",
        Q(P("banana", "plate", "on"), P("eggplant", "bowl", "in")),
    ),
    case(
        "Firstly, move the cup to the basket; secondly, put the doll on the plate.",
        Q(P("cup", "basket", "in"), P("doll", "plate", "on")),
    ),
    case(
        "Put the knife in the box. Once that's done, put the scissors in too.",
        Q(P("knife", "container", "in"), P("scissors", "container", "in")),
    ),
    case(
        "Before anything else, put the mug on the plate, then put the bunny in the mug.",
        Q(P("cup", "plate", "on"), P("bunny", "cup", "in")),
    ),
    case(
        "Pick up the tape and drop it in the bowl, then do the same with the glue.",
        Q(P("tape", "bowl", "in"), P("glue", "bowl", "in")),
    ),
    case(
        "After putting the block in the cup, move the cup onto the plate.",
        Q(P("block", "cup", "in"), P("cup", "plate", "on")),
    ),
    case(
        "Put the doll in the bowl, then put the bunny in the bowl, then put the elephant in the bowl.",
        Q(P("doll", "bowl", "in"), P("bunny", "bowl", "in"), P("elephant", "bowl", "in")),
    ),
    case(
        "Move the bowl into the basket last; first put the banana in the bowl.",
        Q(P("banana", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Put the glue in the cup and the tape on the plate.",
        Q(P("glue", "cup", "in"), P("tape", "plate", "on")),
    ),
    case(
        "Okay so, what I need is: the banana goes in the bowl, and the eggplant goes on the plate.",
        Q(P("banana", "bowl", "in"), P("eggplant", "plate", "on")),
    ),
    case(
        "Right, first things first: pop the mug on the plate. Then put the doll in the mug, cheers.",
        Q(P("cup", "plate", "on"), P("doll", "cup", "in")),
    ),
    case(
        "Put the bleach in the bin. Lastly, place the knife in the box.",
        Q(P("bleach", "basket", "in"), P("knife", "container", "in")),
    ),
]

RELATIONS = [
    case(
        "Put the banana in the bowl that's closest to the plate.",
        P("banana", sel("bowl", relations=[("next_to", "plate")]), "in"),
    ),
    case(
        "Put the doll into the bowl furthest away from the mug.",
        P("doll", sel("bowl", relations=[("far_from", "cup")]), "in"),
    ),
    case(
        "Put the block in the bowl beside the basket.",
        P("block", sel("bowl", relations=[("next_to", "basket")]), "in"),
    ),
    case(
        "Drop the tape into the cup that is the same color as the tape.",
        P("tape", sel("cup", relations=[("matches_colour", "tape")]), "in"),
    ),
    case(
        "Put the elephant in the bowl whose colour matches the elephant.",
        P("elephant", sel("bowl", relations=[("matches_colour", "elephant")]), "in"),
    ),
    case(
        "Put the mouse in whichever bowl has the most things in it.",
        P("mouse", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Put the cube in the least full bowl.",
        P("block", sel("bowl", relations=[("fewest_items", None)]), "in"),
    ),
    case("Set the banana on a clear plate.", P("banana", sel("plate", relations=[("empty", None)]), "on")),
    case(
        "Put the block in a bowl that isn't empty.",
        P("block", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Drop the glue into the smallest box it'll fit inside.",
        P("glue", sel("container", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the eggplant in the tiniest container it can go in.",
        P("eggplant", sel(kinds_ge=CONTAINERS, superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Take the mug nearest to the bowl and drop it in the basket.",
        P(sel("cup", relations=[("next_to", "bowl")]), "basket", "in"),
    ),
    case(
        "Put the block next to the cup into the bowl.",
        P(sel("block", relations=[("next_to", "cup")]), "bowl", "in"),
    ),
    case(
        "Put the doll in the bowl that has the least stuff in it.",
        P("doll", sel("bowl", relations=[("fewest_items", None)]), "in"),
    ),
]

SIDES = [
    case("Put the banana in the left-hand bowl.", P("banana", sel("bowl", words=("left",)), "in")),
    case("Pick up the cup on your right.", H(sel("cup", words=("right",)))),
    case("Drop the block in the middle cup.", P("block", sel("cup", words=("middle",)), "in")),
    case("Put the doll in the bowl at the back.", P("doll", sel("bowl", words=("back",)), "in")),
    case("Grab the block in the centre.", H(sel("block", words=("middle",)))),
    case("Put the frontmost cup on the plate.", P(sel("cup", words=("front",)), "plate", "on")),
    case("Set the bottle to the left-hand side of the plate.", P("bottle", "plate", "left_of")),
    case("Put the mug on the right of the bowl.", P("cup", "bowl", "right_of")),
    case("Leave the scissors behind the basket.", P("scissors", "basket", "behind")),
    case("Put the elephant just in front of the bowl.", P("elephant", "bowl", "in_front_of")),
    case("Place the mug alongside the plate.", P("cup", "plate", "beside")),
    case("Set the doll down by the bowl.", P("doll", "bowl", "beside")),
    case("Put the bunny close to the mug.", P("bunny", "cup", "beside")),
    case(
        "Grab the block that's in front of the basket.",
        H(sel("block", relations=[("in_front_of", "basket")])),
    ),
    case(
        "Put the block to the right of the cup in the bowl.",
        P(sel("block", relations=[("right_of", "cup")]), "bowl", "in"),
    ),
    case("Put the leftmost bowl into the basket.", P(sel("bowl", words=("left",)), "basket", "in")),
    case("Move the cup on the far right onto the plate.", P(sel("cup", words=("right",)), "plate", "on")),
    case("Put the knife on the left side of the bowl.", P("knife", "bowl", "left_of")),
    case("Place the glue to the right of the basket.", P("glue", "basket", "right_of")),
    case("Put the tape next to the bottle.", P("tape", "bottle", "beside")),
]

OCCLUSION = [
    case(
        "I've put the tape under the lid. Could you get it out and put it on the plate?",
        P("tape", "plate", "on"),
    ),
    case("The doll's hidden beneath the tub; grab it.", H("doll")),
    case(
        "Underneath the container there's a mouse. Put it in the basket.",
        P("mouse", "basket", "in"),
    ),
    case(
        "Somewhere under the box is the block, bring it to the plate.",
        P("block", "plate", "on"),
    ),
    case(
        "You can't see it, but the banana is under the cover. Put it in the bowl.",
        P("banana", "bowl", "in"),
    ),
    case("Uncover the bunny and put it on the plate.", P("bunny", "plate", "on")),
    case("Get the elephant out from under the box.", H("elephant")),
    case(
        "The cube is hiding under the box, please put it in the cup.",
        P("block", "cup", "in"),
    ),
]

STACKING = [
    case("Stack up all the cups.", S(sel("cup", quantity="all"))),
    case("Build a tower with the blocks.", S(sel("block", quantity="all"))),
    case(
        "Put the bowls one inside the other.",
        S(sel("bowl", quantity="all")),
    ),
    case("Stack the three blocks.", S(sel("block", quantity=("all", 3)))),
    case("Pile the bricks up.", S(sel("block", quantity="all"))),
    case(
        "Place the green cup on top of the yellow cup.",
        P(sel("cup", colours={"green"}), sel("cup", colours={"yellow"}), "on"),
    ),
    case("Stack all the boxes up.", S(sel("container", quantity="all"))),
    case("Nest the mugs.", S(sel("cup", quantity="all"))),
    case(
        "Can you stack the blue block onto the red one?",
        P(sel("block", colours={"blue"}), sel("block", colours={"red"}), "on"),
    ),
]

RESTORE = [
    case("Memorise the table as it is. I'll jumble things up, and then you put everything back.", R),
    case(
        "Take note of where everything is now; after I've moved things, return them to their places.",
        R,
    ),
    case("When I'm done shuffling the objects, put them all back in their original positions.", R),
    case("I'm about to scramble the scene, restore it afterwards.", R),
    case(
        "Tidy up after me: put every object back where it started.",
        R,
    ),
    case(
        "Once I've messed with it, reset the table to how it looks right now.",
        R,
    ),
    case("Put things back as they were before I moved them.", R),
]

IMITATE = [
    case("Watch what I do and then copy it.", I),
    case("Pay attention to my demonstration and reproduce it afterwards.", I),
    case("Mimic my actions.", I),
    case("Let me show you how it's done, then you repeat it.", I),
    case("I'll demonstrate a few moves; do them again after me.", I),
    case(
        "See how I move the objects? Do exactly that.",
        I,
    ),
]

CASES = (
    PICK_AND_PLACE + WORLD_KNOWLEDGE + ATTRIBUTES + SUPERLATIVES + EXCLUSION + ODD_ONE_OUT + QUANTITIES
    + CONDITIONS + ORDER + RELATIONS + SIDES + OCCLUSION + STACKING + RESTORE + IMITATE
)  # fmt: skip


@pytest.mark.parametrize("text, expected", CASES)
def test_paraphrase(text, expected):
    assert_parses_as(text, expected)


# -- instructions the robot must refuse, naming what it did not understand ------------------------

REJECTED = [
    ("Dance for me.", "dance"),
    ("Stick the banana in the fridge.", "fridge"),
    ("Could you grab me the spatula?", "spatula"),
    ("Wash the cup.", "wash"),
    ("Put the doll in the bowl and then sweep the floor.", "sweep"),
    ("Peel the banana.", "peel"),
    ("Stack the plates in the dishwasher.", "dishwasher"),
    ("Put the grapes in the bowl.", "grape"),
    ("Put the teddy bear on the plate.", "teddy"),
    ("Hand me something you'd brush your teeth with.", "brush"),
    ("Put the cup on the shelf.", "shelf"),
    ("Make me a sandwich.", "sandwich"),
    ("Put the doll in the bowl, then flip the plate over.", "flip"),
]


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


# -- the battery is new -----------------------------------------------------------------------------


def test_battery_size():
    assert_battery_size(CASES, REJECTED, cases_at_least=120, rejected_at_least=10)


def test_no_case_repeats_a_probe_or_an_earlier_battery_instruction():
    """None identical or near-identical (``paraphrase_battery.near``) to a probe, a held-out task or
    an instruction of the first battery."""
    assert_nothing_repeated(CASES, REJECTED, [(FIRST_CASES, FIRST_REJECTED)])
