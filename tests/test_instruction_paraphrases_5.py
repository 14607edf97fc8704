"""A fifth, blind paraphrase battery for the offline reasoner's instruction parser.

The first four batteries (``tests/test_instruction_paraphrases.py``, ``_2.py``, ``_3.py`` and
``_4.py``) were written blind, but the parser was then fixed against all of their failures, so none
of them measures how it does on wordings it has never seen any more. This file does: 200 new
instructions that mix the voices of all the earlier batteries rather than adding one new voice
(terse, chatty, polite, non-native, a child, a researcher in a hurry, long requests with a stated
reason, questions, hedges, corrections mid-sentence, numbers as digits), in about the fourth
battery's proportions per category (``LOCATION`` included), each with the goal a careful reader
finds in it, and 16 instructions the robot must refuse, all written down before the parser was run
on any of them (and without reading the parser or its wording module). It reuses the first file's
expectation helpers and meaning-based checker, the fourth file's ``IN``/``ON`` and the third
file's fast near-repeat test, extended to the fourth battery.

Fourteen first drafts (six cases, eight refusals) were near-repeats of earlier instructions (the
last test) and were reworded before the parser had seen any case.

First run (parser at 497b633, a clean export of that commit, ``PIGEY_EMBEDDINGS=none``): 145 of the
200 paraphrases passed (72.5 %) and 16 of the 16 refusals. A second look at each of the 55
failures found no expectation wrong; all 55 are the parser's and are marked ``bug(...)`` (xfail,
strict) with what it does wrong, so a fix shows up as an XPASS: 49 paraphrases refused and 6
silently parsed into a wrong goal ("the elephant and the rabbit" read as the rabbit alone, the "on"
of "munch on" taken as the placement relation, "Out of the blocks, which is the littlest?" losing
the blocks, "Don't touch the mug; ... all the other stuff" losing the exclusion, "check whether the
basket's empty and, if it is, put the elephant in it" made unconditional, "empty the plate into the
bowl" moving an empty plate). The refusals are mostly asides and remarks around an otherwise known
instruction (", I'm peckish", ", in that order please", "then you're done", "Before you do
anything else,"), corrections ("no, the tape", "sorry, I meant the basket", "not the black one"),
statements and questions as the frame of a request ("Is it possible to ...?", "Could I get ...?",
"We need X in Y eventually, but first ...", "the X goes in the Y, ..."), pronouns across sentences
or other than "it" ("him", "there"), and restore/imitate wordings.

The live working tree was the same as 497b633 when this was recorded: the same 145 pass there.
"""

from __future__ import annotations

import pytest
from paraphrase_battery import assert_battery_size, assert_nothing_repeated

# tests/ is on sys.path (rootdir conftest, no package), as for ``fakes``; import the helpers only,
# never the other files' test functions (pytest would collect them a second time here).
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
    bug,
    case,
    reject,
    sel,
)
from test_instruction_paraphrases import REJECTED as FIRST_REJECTED
from test_instruction_paraphrases_2 import (
    ADHESIVES,
    ANIMALS,
    DRINKWARE,
    FOOD,
    HAZARDS,
    SHARP,
    SOFT,
)
from test_instruction_paraphrases_2 import CASES as SECOND_CASES
from test_instruction_paraphrases_2 import REJECTED as SECOND_REJECTED
from test_instruction_paraphrases_3 import CASES as THIRD_CASES
from test_instruction_paraphrases_3 import REJECTED as THIRD_REJECTED
from test_instruction_paraphrases_4 import CASES as FOURTH_CASES
from test_instruction_paraphrases_4 import IN, ON
from test_instruction_paraphrases_4 import REJECTED as FOURTH_REJECTED


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


CRAFT = {"glue", "tape", "scissors"}

# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case(
        "mug to the hamper, thanks",
        P("cup", "basket", "in"),
    ),
    case("Could you put the elephant into the bowl for me, please?", P("elephant", "bowl", "in")),
    case("Pop the cleaner into the bucket.", P("bleach", "container", "in")),
    case("Please take the knife and lay it down on the plate.", P("knife", "plate", "on")),
    case(
        "I need the scissors in the tub, the kids are coming over and I don't want them lying around.",
        P("scissors", "container", "in"),
    ),
    case(
        "Can you to put the bottle on plate?",
        P("bottle", "plate", "on"),
    ),
    case("Put please the cube in bowl.", P("block", "bowl", "in")),
    case(
        "I want my elephant! Put him on the plate!",
        P("elephant", "plate", "on"),
    ),
    case("Can the bunny go in the basket? He's sleepy.", P("bunny", "basket", "in")),
    case(
        "Put the mug in the bowl — sorry, I meant the basket.",
        P("cup", "basket", "in"),
    ),
    case(
        "Put the glue, no, the tape, on the plate.",
        P("tape", "plate", "on"),
    ),
    case("Maybe drop the mouse in the crate?", P("mouse", "basket", "in")),
    case(
        "I think the banana should probably go in the basin.",
        P("banana", "bowl", "in"),
    ),
    case(
        "Is it possible to move the doll onto the saucer?",
        P("doll", "plate", "on"),
    ),
    case("Hand me the roll of tape.", H("tape")),
    case("Give me the bleach bottle, carefully.", H("bleach")),
    case(
        "Could I get the aubergine, please?",
        H("eggplant"),
    ),
    case(
        "Hold on to the mouse for a second.",
        H("mouse"),
    ),
    case("Lift the kitchen knife, please.", H("knife")),
    case(
        "Right, can you grab the figurine and stick it in the bucket for me?",
        P("doll", "container", "in"),
    ),
    case("Put the beaker and the flask on the platter.", P(sel({"cup", "bottle"}, quantity="all"), "plate", "on")),
    case(
        "Take the elephant and the rabbit and drop them in the bin.",
        P(sel(ANIMALS, quantity="all"), "basket", "in"),
    ),
    case("The computer mouse belongs on the plate.", P("mouse", "plate", "on")),
    case(
        "We're testing grasp stability on deformables today, so please place the stuffed bunny in the hamper.",
        P("bunny", "basket", "in"),
    ),
    case("For the next trial, put the glue bottle on the plate, please.", P("glue", "plate", "on")),
    case("Place the shears inside the basin.", P("scissors", "bowl", "in")),
    case(
        "eggplant -> plate, asap",
        P("eggplant", "plate", "on"),
    ),
    case("Chuck the duct tape in the crate.", P("tape", "basket", "in")),
    case("put the brick in the glass", P("block", "cup", "in")),
    bug(
        "refused: 'the X goes in the Y' followed by an aside (', it's not safe out') is not read",
        "Hey robot, the knife goes in the box please, it's not safe out.",
        P("knife", "container", "in"),
    ),
    case("Would you pick up the action figure and put it in the bin?", P("doll", "basket", "in")),
    case(
        "Put the jar into the bucket, then you're done.",
        P("bottle", "container", "in"),
    ),
]

WORLD_KNOWLEDGE = [
    bug(
        "refused: 'the veg for it' is not read ('veg' unknown, 'it' does not reach the ratatouille named before)",
        "I'm making ratatouille tonight — put the veg for it on the plate.",
        P("eggplant", "plate", "on"),
    ),
    case(
        "Something I could munch on, in the bowl please.",
        P("banana", "bowl", "in"),
    ),
    case("Hand me something to snip this thread with.", H(sel(SHARP))),
    case(
        "The baby is crawling around, so please get anything poisonous into the crate.",
        P(sel("bleach", quantity=("one", "all")), "basket", "in"),
    ),
    case("Give me a thing I can drink coffee out of.", H(sel(DRINKWARE))),
    bug(
        "refused: 'it' in 'Hand it to me' does not reach the thing asked for by 'What can I use?' after the wrapping",
        "I have to wrap a birthday present. What can I use? Hand it to me.",
        H("tape"),
    ),
    case("I skipped lunch. Put something to eat on the plate.", P(sel(FOOD), "plate", "on")),
    case("Grab me something that plugs into a laptop.", H("mouse")),
    case(
        "Could you put the things my daughter plays with in the toy box?",
        P(sel(TOYS, quantity="all"), "basket", "in"),
    ),
    case("Put something you'd clean a bathroom with into the bucket.", P("bleach", "container", "in")),
    case("Which of these is a veggie? Pop it on the plate.", P("eggplant", "plate", "on")),
    case("Move all the office stuff to the basket.", P(sel(kinds_ge=CRAFT, quantity="all"), "basket", "in")),
    case("Put a cuddly toy in the hamper.", P(sel(SOFT), "basket", "in")),
    case(
        "Safety first: put everything that could hurt someone in the box.",
        P(sel(HAZARDS, quantity="all"), "container", "in"),
    ),
    case("I need to stick this label back on. Pass me something sticky.", H(sel(ADHESIVES))),
    case("Put something a vegan could eat on the saucer.", P(sel(FOOD), "plate", "on")),
    case("Please put the electronic gadget in the crate.", P("mouse", "basket", "in")),
    case(
        "Hand me the fruit, I'm peckish.",
        H("banana"),
    ),
    case("Pick up the sharp object and put it in the tub.", P(sel(SHARP), "container", "in")),
    case("My son wants to play. Put one of his toys on the plate.", P(sel(TOYS, quantity=("one", 1)), "plate", "on")),
    case(
        "Could all the drinkware go in the basket, please?",
        P(sel(DRINKWARE, quantity="all"), "basket", "in"),
    ),
    case(
        "Get something you'd use for arts and crafts and put it in the bowl.",
        P(sel(CRAFT), "bowl", "in"),
    ),
]

ATTRIBUTES = [
    case("grab the purple cup for me quick", H(sel("cup", colours={"purple"}))),
    case(
        "Put the small pink cup on the large plate.",
        P(sel("cup", colours={"pink"}, size="small"), sel("plate", size="large"), "on"),
    ),
    case(
        "Could you put the yellow block into the black bowl?",
        P(sel("block", colours={"yellow"}), sel("bowl", colours={"black"}), "in"),
    ),
    case("Give me the large red bowl, please.", H(sel("bowl", colours={"red"}, size="large"))),
    case("The white mouse goes in the hamper.", P(sel("mouse", colours={"white"}), "basket", "in")),
    case(
        "Put the green cube, I mean the blue cube, on the plate.",
        P(sel("block", colours={"blue"}), "plate", "on"),
    ),
    case("Drop a yellow or orange cup into the basket.", P(sel("cup", colours={"yellow", "orange"}), "basket", "in")),
    case("Put the medium-sized bowl on the plate.", P(sel("bowl", size="medium"), "plate", "on")),
    case("Put something blue in the mug.", P(sel("*", colours={"blue"}), "cup", "in")),
    case(
        "Put the tiny green doll in the big white bowl.",
        P(sel("doll", colours={"green"}, size="small"), sel("bowl", colours={"white"}, size="large"), "in"),
    ),
    case(
        "Grab the grey bottle, not the black one.",
        H(sel("bottle", colours={"grey"})),
    ),
    case(
        "Put the pink elephant in the grey basket.",
        P(sel("elephant", colours={"pink"}), sel("basket", colours={"grey"}), "in"),
    ),
    case("Lift the little orange brick.", H(sel("block", colours={"orange"}, size="small"))),
]

SUPERLATIVES = [
    case("Move the tiniest bowl to the hamper.", P(sel("bowl", superlative="min"), "basket", "in")),
    case("Give me the largest toy, please.", H(sel(TOYS, superlative="max"))),
    case("Which animal is the biggest? Hand it to me.", H(sel(ANIMALS, superlative="max"))),
    case("Put the doll in whichever cup is the biggest.", P("doll", sel("cup", superlative="max"), "in")),
    case(
        "We're calibrating the gripper on big objects today, so take the biggest thing you can see and set it "
        "on the plate.",
        P(sel("*", superlative="max"), "plate", "on"),
    ),
    case("Set the tallest of the mugs on the saucer.", P(sel("cup", superlative="max"), "plate", "on")),
    case(
        "Drop the smallest block into the largest bowl.",
        P(sel("block", superlative="min"), sel("bowl", superlative="max"), "in"),
    ),
    case(
        "Out of the blocks, which is the littlest? Put that one in the cup.",
        P(sel("block", superlative="min"), "cup", "in"),
    ),
    case(
        "Place the banana in the biggest container on the table.",
        P("banana", sel(kinds_ge=CONTAINERS, superlative="max"), "in"),
    ),
]

EXCLUSION = [
    case(
        "Everything into the basket except the bowl and the cup, please.",
        P(sel("*", quantity="all", exclude=["bowl", "cup"]), "basket", "in"),
    ),
    case(
        "Put all of the toys on the plate apart from the block.",
        P(sel(TOYS, quantity="all", exclude=["block"]), "plate", "on"),
    ),
    case(
        "Move every item except the plate into the bin.",
        P(sel("*", quantity="all", exclude=["plate"]), "basket", "in"),
    ),
    case(
        "I'm packing up for the day, so can you put everything but the knife and the scissors in the basket?",
        P(sel("*", quantity="all", exclude=["knife", "scissors"]), "basket", "in"),
    ),
    case(
        "All the blocks except the purple one go in the bucket.",
        P(sel("block", quantity="all", exclude=[sel(colours={"purple"})]), "container", "in"),
    ),
    case(
        "Put the food in the basket, except the banana.",
        P(sel(FOOD, quantity="all", exclude=["banana"]), "basket", "in"),
    ),
    case(
        "Put everything apart from the sharp things in the hamper.",
        P(sel("*", quantity="all", exclude=[sel(SHARP, quantity=("one", "all"))]), "basket", "in"),
    ),
    case(
        "Except for the bleach, put all the things on the table in the crate.",
        P(sel("*", quantity="all", exclude=["bleach"]), "basket", "in"),
    ),
    case(
        "Don't touch the mug; put all the other stuff on the plate.",
        P(sel("*", quantity="all", exclude=["cup"]), "plate", "on"),
    ),
    case(
        "put every toy in the bin but not the doll",
        P(sel(TOYS, quantity="all", exclude=["doll"]), "basket", "in"),
    ),
    bug(
        "refused: ', leaving the X and the Y where they are' is read as a second step ('leave ...')",
        "Put every object in the basket, leaving the bottle and the mouse where they are.",
        P(sel("*", quantity="all", exclude=["bottle", "mouse"]), "basket", "in"),
    ),
]

ODD_ONE_OUT = [
    case(
        "Hand me the one that's different.",
        H(sel("*", odd=True)),
    ),
    case("Which item is the odd one out here? Put it in the basket please.", P(sel("*", odd=True), "basket", "in")),
    case("Take whatever doesn't go with the rest and drop it on the plate.", P(sel("*", odd=True), "plate", "on")),
    case("Spot the item that doesn't belong and hand it over.", H(sel("*", odd=True))),
    case("Find the thing that's out of place and pop it in the cup.", P(sel("*", odd=True), "cup", "in")),
    case(
        "Drop the oddball into the bowl, please.",
        P(sel("*", odd=True), "bowl", "in"),
    ),
    case("Which of these objects is not like the rest? Put it in the hamper.", P(sel("*", odd=True), "basket", "in")),
]

QUANTITIES = [
    case("3 blocks into the toy box please", P(sel("block", quantity=3), "basket", "in")),
    case("Could you place two bananas in the bowl?", P(sel("banana", quantity=2), "bowl", "in")),
    case("Put just one of the cups on the plate.", P(sel("cup", quantity=("one", 1)), "plate", "on")),
    bug(
        "refused: the repeat ', any 2' after the placement",
        "I need 2 items on the plate, any 2.",
        P(sel("*", quantity=2), "plate", "on"),
    ),
    case("Put both of the dolls in the basket.", P(sel("doll", quantity=("all", 2)), "basket", "in")),
    case("Move all 4 cups onto the plate.", P(sel("cup", quantity=("all", 4)), "plate", "on")),
    case("Each of the cubes goes in the bowl.", P(sel("block", quantity="all"), "bowl", "in")),
    case("Grab a couple of animals and put them in the hamper.", P(sel(ANIMALS, quantity=2), "basket", "in")),
    case("Put three of the toys on the plate.", P(sel(TOYS, quantity=3), "plate", "on")),
    case(
        "Every last block goes in the crate.",
        P(sel("block", quantity="all"), "basket", "in"),
    ),
    case("Hand me one block.", H(sel("block", quantity=("one", 1)))),
    case("Place exactly 4 things in the basket.", P(sel("*", quantity=4), "basket", "in")),
    case("Put the two bowls on the plate.", P(sel("bowl", quantity=("all", 2)), "plate", "on")),
]

CONDITIONS = [
    case(
        "If the bowl's empty, put the elephant in it. Otherwise put the elephant in the basket.",
        C("empty", "bowl", P("elephant", "bowl", "in"), P("elephant", "basket", "in")),
    ),
    case(
        "Is there a knife? If so, put it in the box please.",
        C("exists", "knife", P("knife", "container", "in")),
    ),
    case(
        "If there aren't any bananas, hand me the eggplant.",
        C("absent", sel("banana", quantity=("one", "all")), H("eggplant")),
    ),
    case(
        "Put the block in the mug, but only if the mug is empty.",
        C("empty", "cup", P("block", "cup", "in")),
    ),
    case(
        "If the plate already has something on it, put the doll in the bowl instead.",
        C("occupied", "plate", P("doll", "bowl", "in")),
    ),
    case(
        "Unless the cup is empty, leave it and put the bunny on the plate.",
        C("occupied", "cup", P("bunny", "plate", "on")),
    ),
    bug(
        "refused: 'it' in 'If it's empty, put the banana in it' does not reach the bowl named in the sentence before",
        "The bowl might already be in use from the last run. If it's empty, put the banana in it; if it isn't, "
        "put the banana on the plate.",
        C("empty", "bowl", P("banana", "bowl", "in"), P("banana", "plate", "on")),
    ),
    case("If you can find a doll, put it in the bowl.", C("exists", "doll", P("doll", "bowl", "in"))),
    case(
        "if no cup then put the block on the plate",
        C("absent", "cup", P("block", "plate", "on")),
    ),
    case(
        "If bowl have something inside, you put the doll on plate.",
        C("occupied", "bowl", P("doll", "plate", "on")),
    ),
    case(
        "Could you check whether the basket's empty and, if it is, put the elephant in it?",
        C("empty", "basket", P("elephant", "basket", "in")),
    ),
    case(
        "Put the bunny on the plate if the plate is clear; if it isn't, put it in the basket.",
        C("empty", "plate", P("bunny", "plate", "on"), P("bunny", "basket", "in")),
    ),
    case(
        "If there's a green cup, put the block in it, otherwise in the yellow cup.",
        C(
            "exists",
            sel("cup", colours={"green"}),
            P("block", sel("cup", colours={"green"}), "in"),
            P("block", sel("cup", colours={"yellow"}), "in"),
        ),
    ),
    case(
        "Provided there's nothing in the cup, put the doll in it.",
        C("empty", "cup", P("doll", "cup", "in")),
    ),
    case(
        "If there's no basket on the table, put the doll in the bowl.",
        C("absent", "basket", P("doll", "bowl", "in")),
    ),
]

ORDER = [
    case(
        "First the glue in the bowl, then the tape in the basket.",
        Q(P("glue", "bowl", "in"), P("tape", "basket", "in")),
    ),
    case(
        "(1) put the block in the bowl (2) put the bowl in the basket",
        Q(P("block", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Put the doll on the plate. Afterwards, put the bunny in the basket.",
        Q(P("doll", "plate", "on"), P("bunny", "basket", "in")),
    ),
    case(
        "Before you do anything else, move the mug into the basket; then put the banana on the plate.",
        Q(P("cup", "basket", "in"), P("banana", "plate", "on")),
    ),
    case(
        "Put the eggplant in the bowl after you've moved the banana to the plate.",
        Q(P("banana", "plate", "on"), P("eggplant", "bowl", "in")),
    ),
    bug(
        "refused: ', in that order please' is read as part of the destination",
        "Drop the block in the cup and then put the cup on the plate, in that order please.",
        Q(P("block", "cup", "in"), P("cup", "plate", "on")),
    ),
    bug(
        "refused: 'We need the X in the Y eventually, but first ...' is not read",
        "We need the bowl in the basket eventually, but first put the doll in the bowl.",
        Q(P("doll", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Put the mouse in the basket, then the glue in the basket, then the tape in the basket.",
        Q(P("mouse", "basket", "in"), P("glue", "basket", "in"), P("tape", "basket", "in")),
    ),
    case(
        "Could you put the elephant on the plate and then, when you're done, the bunny in the bowl?",
        Q(P("elephant", "plate", "on"), P("bunny", "bowl", "in")),
    ),
    case(
        "Take the cup to the plate first. Next, the doll goes into the cup.",
        Q(P("cup", "plate", "on"), P("doll", "cup", "in")),
    ),
    bug(
        "refused: 'once it's in,' is read as a step",
        "Put the bottle in the basket; once it's in, put the cup on the plate.",
        Q(P("bottle", "basket", "in"), P("cup", "plate", "on")),
    ),
    case(
        "Start by moving the bleach into the bin, and finish by putting the knife in the box.",
        Q(P("bleach", "basket", "in"), P("knife", "container", "in")),
    ),
]

RELATIONS = [
    case(
        "Put the cube in the bowl nearest to the basket.",
        P("block", sel("bowl", relations=[("next_to", "basket")]), "in"),
    ),
    case(
        "Drop the doll into whichever bowl is farthest from the plate.",
        P("doll", sel("bowl", relations=[("far_from", "plate")]), "in"),
    ),
    case(
        "Which bowl has the fewest things in it? Put the mouse there.",
        P("mouse", sel("bowl", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Put the glue in whichever basket is the fullest.",
        P("glue", sel("basket", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Find the bowl whose colour matches the doll's and put the doll in it.",
        P("doll", sel("bowl", relations=[("matches_colour", "doll")]), "in"),
    ),
    case(
        "Put the tape in the smallest box that it fits in.",
        P("tape", sel("container", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the banana in the smallest bowl it can fit into.",
        P("banana", sel("bowl", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case("Put the block on an empty plate.", P("block", sel("plate", relations=[("empty", None)]), "on")),
    case(
        "Drop the cube in one of the non-empty bowls.",
        P("block", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Take the mug that's closest to the plate and put it in the basket.",
        P(sel("cup", relations=[("next_to", "plate")]), "basket", "in"),
    ),
    case("Pick up the block furthest away from the bowl.", H(sel("block", relations=[("far_from", "bowl")]))),
    case(
        "Put the elephant in the basket with the least in it.",
        P("elephant", sel("basket", relations=[("fewest_items", None)]), "in"),
    ),
]

LOCATION = [
    case(
        "Lift the mug out of the hamper and set it on the plate.",
        P(sel("cup", relations=IN("basket")), "plate", "on"),
    ),
    case(
        "Put the block that's in the bowl into the basket.",
        P(sel("block", relations=IN("bowl")), "basket", "in"),
    ),
    case(
        "Move everything in the basket onto the plate.",
        P(sel("*", quantity="all", relations=IN("basket")), "plate", "on"),
    ),
    case("Hand me the banana that's on the plate.", H(sel("banana", relations=ON("plate")))),
    case("Grab the doll sitting in the bowl and give it to me.", H(sel("doll", relations=IN("bowl")))),
    case(
        "Could you empty the plate into the bowl?",
        P(sel("*", quantity="all", relations=ON("plate")), "bowl", "in"),
    ),
    case(
        "All the toys that are in the basket should go on the plate.",
        P(sel(TOYS, quantity="all", relations=IN("basket")), "plate", "on"),
    ),
]

SIDES = [
    case("Put the banana on the left of the plate.", P("banana", "plate", "left_of")),
    case("Place the cup behind the bowl.", P("cup", "bowl", "behind")),
    case("Put the bottle in front of the basket, please.", P("bottle", "basket", "in_front_of")),
    case("Could you set the elephant to the right of the cup?", P("elephant", "cup", "right_of")),
    case("Drop the mouse next to the plate.", P("mouse", "plate", "beside")),
    case("Leave the glue by the mug, thanks.", P("glue", "cup", "beside")),
    case("Take the cup on the left and put it in the basket.", P(sel("cup", words=("left",)), "basket", "in")),
    case("Grab the rightmost bowl.", H(sel("bowl", words=("right",)))),
    case("Put the doll in the bowl on the far right.", P("doll", sel("bowl", words=("right",)), "in")),
    case("Hand me the block at the front.", H(sel("block", words=("front",)))),
    case(
        "Move the cup at the very back onto the plate.",
        P(sel("cup", words=("back",)), "plate", "on"),
    ),
    case("Pop the bunny in the middle basket.", P("bunny", sel("basket", words=("middle",)), "in")),
    case(
        "Put the block that's to the right of the plate in the bowl.",
        P(sel("block", relations=[("right_of", "plate")]), "bowl", "in"),
    ),
    case("Grab the bowl in front of the basket.", H(sel("bowl", relations=[("in_front_of", "basket")]))),
    case("Put the knife to the left-hand side of the box.", P("knife", "container", "left_of")),
    case("Leave the tape just behind the plate.", P("tape", "plate", "behind")),
    case("Put the leftmost block on top of the plate.", P(sel("block", words=("left",)), "plate", "on")),
    case("Move the doll on your left next to the bowl.", P(sel("doll", words=("left",)), "bowl", "beside")),
]

OCCLUSION = [
    case("The cube is under the tub. Can you get it and hand it to me?", H("block")),
    case("I hid the bunny under the lid; find it and put it on the plate.", P("bunny", "plate", "on")),
    case("There should be a mouse under the box. Put it in the basket, please.", P("mouse", "basket", "in")),
    case("Look under the bucket, the doll is there. Put it in the bowl.", P("doll", "bowl", "in")),
    bug(
        "refused: the statement 'the glue's underneath' is read as a step",
        "Lift up the box; the glue's underneath. I need the glue.",
        H("glue"),
    ),
    case("The tape got hidden under the cover. Could you fetch it for me?", H("tape")),
    case(
        "My elephant is stuck under the box, can you rescue him and put him in the hamper?",
        P("elephant", "basket", "in"),
    ),
    case("The banana's under the container somewhere, put it on the plate.", P("banana", "plate", "on")),
]

STACKING = [
    case("Stack up the bowls, please.", S(sel("bowl", quantity="all"))),
    case("Can you stack these 4 cups?", S(sel("cup", quantity=("all", 4)))),
    case(
        "Put the blue cup on top of the green cup.",
        P(sel("cup", colours={"blue"}), sel("cup", colours={"green"}), "on"),
    ),
    bug(
        "refused: 'on the table' after 'every bowl' in 'Build a stack with ...'",
        "Build a stack with every bowl on the table.",
        S(sel("bowl", quantity="all")),
    ),
    case("Stack all the containers into one pile.", S(sel(kinds_ge=CONTAINERS, quantity="all"))),
    case(
        "Pile the blocks one on top of another.",
        S(sel("block", quantity="all")),
    ),
    case(
        "Put the small cube on the big cube.",
        P(sel("block", size="small"), sel("block", size="large"), "on"),
    ),
    case("Make a tower of two blocks.", S(sel("block", quantity=2))),
]

RESTORE = [
    case("Memorize where everything is. When I'm done moving things, put them back.", R),
    bug(
        "refused: 'mess the table up ... fix it afterwards so it looks like now' is not read as a restore",
        "I'm going to mess the table up. Can you fix it afterwards so it looks like now?",
        R,
    ),
    case("Put everything back to its original place once I've finished shuffling.", R),
    case("Note the current layout; after I move things around, restore it.", R),
    case("Once I've rearranged stuff, please undo all my changes.", R),
    case(
        "After I scramble everything, return the table to the way it is now.",
        R,
    ),
    case(
        "Please remember the scene. I'll move a few objects while you look away, then you put them back where "
        "they were.",
        R,
    ),
]

IMITATE = [
    case("Watch what I do, then do it too.", I),
    case("I'll do a demo; you copy it afterwards.", I),
    case("Pay attention to my hands and then repeat what they did.", I),
    case("Can you copy me once I'm done moving things?", I),
    case(
        "I'm going to show you some moves. Replicate them exactly.",
        I,
    ),
    case("Do as I do once I'm finished.", I),
]

CASES = (
    PICK_AND_PLACE + WORLD_KNOWLEDGE + ATTRIBUTES + SUPERLATIVES + EXCLUSION + ODD_ONE_OUT + QUANTITIES
    + CONDITIONS + ORDER + RELATIONS + LOCATION + SIDES + OCCLUSION + STACKING + RESTORE + IMITATE
)  # fmt: skip


@pytest.mark.parametrize("text, expected", CASES)
def test_paraphrase(text, expected):
    assert_parses_as(text, expected)


# -- instructions the robot must refuse, naming what it did not understand ------------------------

REJECTED = [
    ("Drop the pen into the glass.", "pen"),
    ("Hand me the hammer, please.", "hammer"),
    ("Bake the eggplant.", "bake"),
    ("Put the doll in the basket and then jump.", "jump"),
    ("Please feed the rabbit now.", "feed"),
    ("Could you put the glass in the cupboard?", "cupboard"),
    ("Put the doll on the sofa.", "sofa"),
    ("Hand over my phone charger.", "charger"),
    ("Scrub the plate clean.", "scrub"),
    ("Could you grab the headphones?", "headphone"),
    ("Set the candle down on the platter.", "candle"),
    ("Tickle the toy elephant, please!", "tickle"),
    ("Drop a coin in the bowl.", "coin"),
    ("Unscrew the cap on the bottle.", "unscrew"),
    ("Pass me the sponge, it's by the bowl.", "sponge"),
    ("Put the bunny next to the lamp.", "lamp"),
]


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


# -- the battery is new -----------------------------------------------------------------------------


def test_battery_size():
    assert_battery_size(CASES, REJECTED, cases_at_least=200, rejected_at_least=15)


def test_no_case_repeats_a_probe_or_an_earlier_battery_instruction():
    """None identical or near-identical (``paraphrase_battery.near``) to a probe, a held-out task or
    an instruction of the first four batteries."""
    assert_nothing_repeated(
        CASES,
        REJECTED,
        [
            (FIRST_CASES, FIRST_REJECTED),
            (SECOND_CASES, SECOND_REJECTED),
            (THIRD_CASES, THIRD_REJECTED),
            (FOURTH_CASES, FOURTH_REJECTED),
        ],
    )
