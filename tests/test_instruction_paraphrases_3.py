"""A third, blind paraphrase battery for the offline reasoner's instruction parser.

The first two batteries (``tests/test_instruction_paraphrases.py`` and
``tests/test_instruction_paraphrases_2.py``) were written blind, but the parser was then fixed against
their failures, so they no longer measure how it does on wordings it has never seen. This file does:
200 new instructions in the voices of different users (terse, chatty, non-native, multi-sentence,
British and American spelling, the knowledge file's synonyms), each with the goal a careful reader
finds in it, and 16 instructions the robot must refuse, all written down before the parser was run on
any of them. It reuses the first file's expectation helpers and meaning-based checker.

Seven first drafts were near-repeats of earlier instructions (the last test) and were reworded
before the parser had seen any case.

First run (parser at 5d7da13, a clean export of that commit, ``PIGEY_EMBEDDINGS=none``): 160 of the
200 paraphrases passed (80 %) and 16 of the 16 refusals. A second look at each of the 40 failures
found no expectation wrong; all 40 are the parser's and are marked ``bug(...)`` (xfail, strict)
with what it does wrong, so a fix shows up as an XPASS.

While this file was being written, 7f80e7d (an unrelated parser commit, fixing the second
battery's failures) fixed five of the 40 (their marks are removed) and broke one case that had
passed ("Lift the medium-sized cup."): at cd6cd09, 164 of the 200 pass.

The parser was then fixed against the other failures (e350dcc to 8a875f7, the goals of the 30 probes and
the held-out task files unchanged), so every case here passes and this file, too, no longer measures
unseen wordings: the first-run 80 % is the figure to quote (the second battery's first run was 58 %).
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


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case("Place the rabbit on the saucer.", P("bunny", "plate", "on")),
    case("Could you drop the glass into the hamper?", P("cup", "basket", "in")),
    case("Put the water bottle in the crate.", P("bottle", "basket", "in")),
    case("Stick the toy block on the plate.", P("block", "plate", "on")),
    case("Pick the kitchen knife up and lay it in the tub.", P("knife", "container", "in")),
    case("Would you put the sticky tape in the basin, please?", P("tape", "bowl", "in")),
    case(
        "Take the puppet out of the basket and set it on the plate.",
        P(sel("doll", relations=[("located_in", "basket")]), "plate", "on"),
    ),
    case(
        "I'd appreciate it if you moved the aubergine into the bowl.",
        P("eggplant", "bowl", "in"),
    ),
    case("Move the cleaning product to the bin.", P("bleach", "basket", "in")),
    case("Grab the glue bottle.", H("glue")),
    case("Pick up the toy elephant.", H("elephant")),
    case("Give me the flask, please.", H("bottle")),
    case("Put mouse on plate.", P("mouse", "plate", "on")),
    case("Please, the scissors into the box.", P("scissors", "container", "in")),
    case("Can you place the building block inside the mug?", P("block", "cup", "in")),
    case("Now put the stuffed bunny in the toy box.", P("bunny", "basket", "in")),
    case(
        "The eggplant, put that in the bucket.",
        P("eggplant", "container", "in"),
    ),
    case("Lay the banana down on the dish plate.", P("banana", "plate", "on")),
    case("Put the tumbler into the crate, cheers.", P("cup", "basket", "in")),
    case("Hi robot! Please place the cube on the platter.", P("block", "plate", "on")),
    case("Put the bleach bottle inside the tub.", P("bleach", "container", "in")),
    case("I want you to take the shears and put them in the basket.", P("scissors", "basket", "in")),
    case("Fetch the action figure for me.", H("doll")),
    case("Please you put the roll of tape in bowl.", P("tape", "bowl", "in")),
    case("Take the computer mouse and pop it in the hamper.", P("mouse", "basket", "in")),
    case("Move the jar onto the plate.", P("bottle", "plate", "on")),
    case("Could you set the detergent down on the saucer?", P("bleach", "plate", "on")),
    case("Would you mind dropping the brick into the bucket?", P("block", "container", "in")),
    case("Retrieve the cleaner and place it in the crate.", P("bleach", "basket", "in")),
    case("Set the doll on the plate. Thank you!", P("doll", "plate", "on")),
    case("Please lift the banana.", H("banana")),
    case(
        "Place the mug and the bottle in the basket.",
        P(sel({"cup", "bottle"}, quantity="all"), "basket", "in"),
    ),
    case(
        "Take the glue stick off the plate and put it into the bowl.",
        P(sel("glue", relations=[("located_on", "plate")]), "bowl", "in"),
    ),
]

WORLD_KNOWLEDGE = [
    case("Put something you can cut with into the bucket.", P(sel(SHARP), "container", "in")),
    case("I'm thirsty. Hand me something to drink from.", H(sel(DRINKWARE))),
    case(
        "I'm peckish, put some fruit on the plate.",
        P(sel("banana", quantity=("one", "all")), "plate", "on"),
    ),
    case(
        "Give me a tool for trimming paper.",
        H(sel(SHARP)),
    ),
    case("Put every toxic thing in the box.", P(sel("bleach", quantity="all"), "container", "in")),
    case(
        "Move the things a kid could get hurt by into the bin.",
        P(sel(HAZARDS, quantity="all"), "basket", "in"),
    ),
    case("Grab me something I could seal a box with.", H("tape")),
    case("All the produce goes in the bowl.", P(sel(FOOD, quantity="all"), "bowl", "in")),
    case("Hand me something to mend a cracked vase.", H(sel(ADHESIVES))),
    case("Put a vegetarian food item in the bowl.", P(sel(FOOD), "bowl", "in")),
    case("Pick up the gadget and place it in the basket.", P("mouse", "basket", "in")),
    case("Put something you'd need for a curry on the plate.", P("eggplant", "plate", "on")),
    case("Put something you'd wash the dishes with in the bucket.", P("bleach", "container", "in")),
    case("Give me something from the office.", H(sel(kinds_ge={"glue", "tape", "scissors"}))),
    case("Put all the electronics in the basket.", P(sel("mouse", quantity="all"), "basket", "in")),
    case("Drop the utensil into the basin.", P("knife", "bowl", "in")),
    case("I'm starving, give me something edible.", H(sel(FOOD))),
    case(
        "Put a soft cuddly toy on the plate.",
        P(sel(SOFT), "plate", "on"),
    ),
    case(
        "Which of these would a toddler play with? Put it in the hamper.",
        P(sel(TOYS), "basket", "in"),
    ),
    case(
        "Move the drinkware onto the plate.",
        P(sel(DRINKWARE, quantity="all"), "plate", "on"),
    ),
    case(
        "Put the sharp objects in the container, and keep the toys out of it.",
        P(
            sel(SHARP, quantity="all"),
            sel(kinds_ge={"container"}),
            "in",
            keep_out=[sel(TOYS, quantity=("one", "all"))],
        ),
    ),
    case("Pick up the thing you point and click with.", H("mouse")),
    case("Something for wrapping gifts - put it in the bowl.", P("tape", "bowl", "in")),
]

ATTRIBUTES = [
    case(
        "Put the scarlet block on the plate.",
        P(sel("block", colours={"red"}), "plate", "on"),
    ),
    case("Grab the brown banana.", H(sel("banana", colours={"brown"}))),
    case(
        "Put the black mouse in the small basket.",
        P(sel("mouse", colours={"black"}), sel("basket", size="small"), "in"),
    ),
    case(
        "Take the large green bowl and place it in the basket.",
        P(sel("bowl", colours={"green"}, size="large"), "basket", "in"),
    ),
    case(
        "Put the little white cup on the big plate.",
        P(sel("cup", colours={"white"}, size="small"), sel("plate", size="large"), "on"),
    ),
    case("Drop the pink or purple doll into the bowl.", P(sel("doll", colours={"pink", "purple"}), "bowl", "in")),
    case("Pick up the gray cube.", H(sel("block", colours={"grey"}))),
    case(
        "Put the green thing in the blue bowl.",
        P(sel("*", colours={"green"}), sel("bowl", colours={"blue"}), "in"),
    ),
    case(
        "Lift the medium-sized cup.",
        H(sel("cup", size="medium")),
    ),
    case("Set the orange toy on the plate.", P(sel(TOYS, colours={"orange"}), "plate", "on")),
    case(
        "Please put the tiny red cup inside the large blue bowl.",
        P(sel("cup", colours={"red"}, size="small"), sel("bowl", colours={"blue"}, size="large"), "in"),
    ),
    case("Could you hand me the big bowl?", H(sel("bowl", size="large"))),
    case("Put the grey or black bottle in the bin.", P(sel("bottle", colours={"grey", "black"}), "basket", "in")),
]

SUPERLATIVES = [
    case("Put the biggest cup in the basket.", P(sel("cup", superlative="max"), "basket", "in")),
    case("Hand me the smallest toy.", H(sel(TOYS, superlative="min"))),
    case("Put the largest thing on the table into the bin.", P(sel("*", superlative="max"), "basket", "in")),
    case(
        "Place the little block into the largest cup.",
        P(sel("block", size="small"), sel("cup", superlative="max"), "in"),
    ),
    case("Find the tallest bottle and hand it over.", H(sel("bottle", superlative="max"))),
    case("Put the banana into the smallest of the bowls.", P("banana", sel("bowl", superlative="min"), "in")),
    case("Drop the smallest animal in the basket.", P(sel(ANIMALS, superlative="min"), "basket", "in")),
    case("Which cup is the largest? Put it on the plate.", P(sel("cup", superlative="max"), "plate", "on")),
    case(
        "Put the elephant in the largest container.",
        P("elephant", sel(kinds_ge=CONTAINERS, superlative="max"), "in"),
    ),
]

EXCLUSION = [
    case(
        "Put all items except the plate in the basket.", P(sel("*", quantity="all", exclude=["plate"]), "basket", "in")
    ),
    case(
        "Move every object but the bowl onto the plate.", P(sel("*", quantity="all", exclude=["bowl"]), "plate", "on")
    ),
    case(
        "Everything goes in the bin, except the scissors and the knife.",
        P(sel("*", quantity="all", exclude=["scissors", "knife"]), "basket", "in"),
    ),
    case(
        "Put all the toys in the hamper other than the block.",
        P(sel(TOYS, quantity="all", exclude=["block"]), "basket", "in"),
    ),
    case(
        "Put all the blocks apart from the yellow one into the cup.",
        P(sel("block", quantity="all", exclude=[sel(colours={"yellow"})]), "cup", "in"),
    ),
    case(
        "With the exception of the mug, put everything on the plate.",
        P(sel("*", quantity="all", exclude=["cup"]), "plate", "on"),
    ),
    case(
        "Put everything that's not a toy into the box.",
        P(sel("*", quantity="all", exclude=[sel(TOYS, quantity=("one", "all"))]), "container", "in"),
    ),
    case(
        "Put all the food except the eggplant on the plate.",
        P(sel(FOOD, quantity="all", exclude=["eggplant"]), "plate", "on"),
    ),
    case(
        "Leave the doll where it is and put all the other toys in the basket.",
        P(sel(TOYS, quantity="all", exclude=["doll"]), "basket", "in"),
    ),
    case(
        "Put all of the cups except the green one on the plate.",
        P(sel("cup", quantity="all", exclude=[sel(colours={"green"})]), "plate", "on"),
    ),
    case(
        "Put every item on the table but the bleach into the crate.",
        P(sel("*", quantity="all", exclude=["bleach"]), "basket", "in"),
    ),
]

ODD_ONE_OUT = [
    case(
        "Put the object that stands out from the rest in the basket.",
        P(sel("*", odd=True), "basket", "in"),
    ),
    case("Hand me whatever doesn't belong here.", H(sel("*", odd=True))),
    case(
        "One of these items doesn't fit the group. Place it on the plate.",
        P(sel("*", odd=True), "plate", "on"),
    ),
    case(
        "Take the odd item and drop it into the bowl.",
        P(sel("*", odd=True), "bowl", "in"),
    ),
    case("Which thing is the odd one? Put it in the cup.", P(sel("*", odd=True), "cup", "in")),
    case(
        "Find the outlier and put it on the plate.",
        P(sel("*", odd=True), "plate", "on"),
    ),
    case(
        "Grab the item that is unlike the other objects.",
        H(sel("*", odd=True)),
    ),
]

QUANTITIES = [
    case("Put two cups on the plate.", P(sel("cup", quantity=2), "plate", "on")),
    case("Place three of the blocks in the basket.", P(sel("block", quantity=3), "basket", "in")),
    case("Put all five blocks in the bowl.", P(sel("block", quantity=("all", 5)), "bowl", "in")),
    case("Drop one toy into the cup.", P(sel(TOYS, quantity=("one", 1)), "cup", "in")),
    case("Put every doll on the plate.", P(sel("doll", quantity="all"), "plate", "on")),
    case("Put 2 items in the bowl.", P(sel("*", quantity=2), "bowl", "in")),
    case(
        "Grab both of the mugs and put them in the basket.",
        P(sel("cup", quantity=("all", 2)), "basket", "in"),
    ),
    case("Put four toys on the plate.", P(sel(TOYS, quantity=4), "plate", "on")),
    case(
        "Place only two objects in the basket, no more.",
        P(sel("*", quantity=2), "basket", "in"),
    ),
    case("Put all the bowls onto the plate.", P(sel("bowl", quantity="all"), "plate", "on")),
    case("Pick up a single block.", H(sel("block", quantity=("one", 1)))),
    case("Move the two dolls into the hamper.", P(sel("doll", quantity=("all", 2)), "basket", "in")),
    case("Put three things into the hamper.", P(sel("*", quantity=3), "basket", "in")),
]

CONDITIONS = [
    case(
        "If the plate is empty, put the mug on it; if not, put the mug in the basket.",
        C("empty", "plate", P("cup", "plate", "on"), P("cup", "basket", "in")),
    ),
    case(
        "Put the banana in the bowl if there's nothing in it.",
        C("empty", "bowl", P("banana", "bowl", "in")),
    ),
    case("If there is a bunny, put it on the plate.", C("exists", "bunny", P("bunny", "plate", "on"))),
    case("If there's no cup, put the block in the bowl.", C("absent", "cup", P("block", "bowl", "in"))),
    case("Unless the basket is empty, put the doll on the plate.", C("occupied", "basket", P("doll", "plate", "on"))),
    case(
        "If the cup holds something, put the bunny in the bowl; otherwise put it in the cup.",
        C("occupied", "cup", P("bunny", "bowl", "in"), P("bunny", "cup", "in")),
    ),
    case(
        "Should the bowl be occupied, move the banana to the plate.",
        C("occupied", "bowl", P("banana", "plate", "on")),
    ),
    case(
        "If the bowl is empty then place the doll inside it, else put the doll on the plate.",
        C("empty", "bowl", P("doll", "bowl", "in"), P("doll", "plate", "on")),
    ),
    case("In case there is a knife, put it in the tub.", C("exists", "knife", P("knife", "container", "in"))),
    case(
        "If the basket is not empty, put the elephant in the bowl.",
        C("occupied", "basket", P("elephant", "bowl", "in")),
    ),
    case(
        "If the mug is empty, drop the cube in it. If it isn't, put the cube on the plate.",
        C("empty", "cup", P("block", "cup", "in"), P("block", "plate", "on")),
    ),
    case(
        "Put the bottle on the plate if the plate is empty; otherwise put it in the basket.",
        C("empty", "plate", P("bottle", "plate", "on"), P("bottle", "basket", "in")),
    ),
    case(
        "If there is no banana, put the eggplant on the plate.",
        C("absent", "banana", P("eggplant", "plate", "on")),
    ),
    case(
        "Check whether the bowl is empty. If it is, put the mouse in it.",
        C("empty", "bowl", P("mouse", "bowl", "in")),
    ),
    case(
        "If you can see a blue cup, put the block in it; otherwise put the block in the red cup.",
        C(
            "exists",
            sel("cup", colours={"blue"}),
            P("block", sel("cup", colours={"blue"}), "in"),
            P("block", sel("cup", colours={"red"}), "in"),
        ),
    ),
]

ORDER = [
    case(
        "Put the mug in the basket, then the banana on the plate.",
        Q(P("cup", "basket", "in"), P("banana", "plate", "on")),
    ),
    case(
        "First the doll goes in the bowl, then the bunny goes on the plate.",
        Q(P("doll", "bowl", "in"), P("bunny", "plate", "on")),
    ),
    case(
        "Put the block in the cup. Then put the cup in the bowl.",
        Q(P("block", "cup", "in"), P("cup", "bowl", "in")),
    ),
    case(
        "Place the tape on the plate, and after that move the glue into the basket.",
        Q(P("tape", "plate", "on"), P("glue", "basket", "in")),
    ),
    case(
        "Once you've put the banana in the bowl, put the bowl in the basket.",
        Q(P("banana", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Before putting the doll on the plate, move the cup into the basket.",
        Q(P("cup", "basket", "in"), P("doll", "plate", "on")),
    ),
    case(
        "Put the scissors in the box, the knife in the box, and then the bleach in the bin.",
        Q(P("scissors", "container", "in"), P("knife", "container", "in"), P("bleach", "basket", "in")),
    ),
    case(
        "Step one: put the mug on the plate. Step two: put the block in the mug.",
        Q(P("cup", "plate", "on"), P("block", "cup", "in")),
    ),
    case(
        "Put the elephant in the basket and then put the bunny in the basket too.",
        Q(P("elephant", "basket", "in"), P("bunny", "basket", "in")),
    ),
    case(
        "Take the mouse to the plate, then take the glue to the bowl.",
        Q(P("mouse", "plate", "on"), P("glue", "bowl", "in")),
    ),
    case(
        "Put the eggplant on the plate. When that's done, put the banana in the bowl.",
        Q(P("eggplant", "plate", "on"), P("banana", "bowl", "in")),
    ),
    case(
        "Pick up the cup, set it on the plate, and then drop the doll into it.",
        Q(P("cup", "plate", "on"), P("doll", "cup", "in")),
    ),
]

RELATIONS = [
    case(
        "Drop the banana into the bowl that is next to the plate.",
        P("banana", sel("bowl", relations=[("next_to", "plate")]), "in"),
    ),
    case(
        "Put the block into whichever bowl holds the most items.",
        P("block", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Move the cube to the bowl containing the fewest objects.",
        P("block", sel("bowl", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Find the bowl the same colour as the bunny and put the bunny in it.",
        P("bunny", sel("bowl", relations=[("matches_colour", "bunny")]), "in"),
    ),
    case(
        "Put the block into the cup whose colour is the same as the block's.",
        P("block", sel("cup", relations=[("matches_colour", "block")]), "in"),
    ),
    case(
        "Put the tape into the tiniest bowl it will fit in.",
        P("tape", sel("bowl", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the elephant into the smallest container that can hold it.",
        P("elephant", sel(kinds_ge=CONTAINERS, superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the banana in the bowl furthest from the basket.",
        P("banana", sel("bowl", relations=[("far_from", "basket")]), "in"),
    ),
    case("Grab the cup nearest the plate.", H(sel("cup", relations=[("next_to", "plate")]))),
    case("Set the bunny on an empty plate.", P("bunny", sel("plate", relations=[("empty", None)]), "on")),
    case(
        "Put the glue into one of the bowls that isn't empty.",
        P("glue", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Drop the mouse into the least occupied basket.",
        P("mouse", sel("basket", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Take the block closest to the bowl and put it in the cup.",
        P(sel("block", relations=[("next_to", "bowl")]), "cup", "in"),
    ),
    case(
        "Which bowl has the most stuff? Put the doll in that one.",
        P("doll", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
]

SIDES = [
    case("Put the cube in the cup on the right.", P("block", sel("cup", words=("right",)), "in")),
    case("Pick up the leftmost block.", H(sel("block", words=("left",)))),
    case("Place the doll so it's to the left of the mug.", P("doll", "cup", "left_of")),
    case("Place the bottle to the right of the mug.", P("bottle", "cup", "right_of")),
    case("Put the elephant behind the plate.", P("elephant", "plate", "behind")),
    case("Place the banana in front of the basket.", P("banana", "basket", "in_front_of")),
    case("Put the glue beside the mug.", P("glue", "cup", "beside")),
    case("Set the block down next to the bowl.", P("block", "bowl", "beside")),
    case("Grab the cup at the back.", H(sel("cup", words=("back",)))),
    case("Put the doll in the basket on the left-hand side.", P("doll", sel("basket", words=("left",)), "in")),
    case("Take the middle block and drop it into the bowl.", P(sel("block", words=("middle",)), "bowl", "in")),
    case(
        "Take the cup that's in front of the bowl and put it in the basket.",
        P(sel("cup", relations=[("in_front_of", "bowl")]), "basket", "in"),
    ),
    case("Put the block on the far left on the plate.", P(sel("block", words=("left",)), "plate", "on")),
    case("Put the bunny behind the mug.", P("bunny", "cup", "behind")),
    case("Move the rightmost cup into the basket.", P(sel("cup", words=("right",)), "basket", "in")),
    case("Put the mouse in the basket on your left.", P("mouse", sel("basket", words=("left",)), "in")),
    case("Grab the block behind the bowl.", H(sel("block", relations=[("behind", "bowl")]))),
    case("Drop the elephant into the front bowl.", P("elephant", sel("bowl", words=("front",)), "in")),
    case(
        "Put the knife to the left of the cup that's on the right.",
        P("knife", sel("cup", words=("right",)), "left_of"),
    ),
    case("Place the scissors near the box.", P("scissors", "container", "beside")),
]

OCCLUSION = [
    case("The bunny is under the lid. Get it for me.", H("bunny")),
    case("There's a block hidden beneath the bucket; put it in the bowl.", P("block", "bowl", "in")),
    case(
        "I covered the mouse with the box. Take it out and put it on the plate.",
        P("mouse", "plate", "on"),
    ),
    case(
        "Lift the box, take the doll from under it, and put the doll in the basket.",
        P("doll", "basket", "in"),
    ),
    case(
        "Something's under the container: it's the elephant. Bring it to me.",
        H("elephant"),
    ),
    case("The tape is concealed under the tub. Put it in the cup.", P("tape", "cup", "in")),
    case("Find the banana under the cover and place it on the plate.", P("banana", "plate", "on")),
    case("The glue is under the box, I think. Please fetch it.", H("glue")),
]

STACKING = [
    case("Stack the cups on top of one another.", S(sel("cup", quantity="all"))),
    case("Stack every block.", S(sel("block", quantity="all"))),
    case("Make a stack of the bowls.", S(sel("bowl", quantity="all"))),
    case("Nest all the bowls.", S(sel("bowl", quantity="all"))),
    case(
        "Put the yellow block on top of the green block.",
        P(sel("block", colours={"yellow"}), sel("block", colours={"green"}), "on"),
    ),
    case("Stack the two cups.", S(sel("cup", quantity=("all", 2)))),
    case("Pile up the boxes.", S(sel("container", quantity="all"))),
    case("Please stack the mugs into a single tower.", S(sel("cup", quantity="all"))),
    case(
        "Stack the small cup inside the large cup.",
        P(sel("cup", size="small"), sel("cup", size="large"), "in"),
    ),
]

RESTORE = [
    case("I'll move some things around. Put them back afterwards.", R),
    case("Look at the table now; after I rearrange it, put everything back where it belongs.", R),
    case("Restore the scene once I've shuffled it.", R),
    case("Remember where each object is, then undo my changes.", R),
    case("Later I'll mix the objects up. Please return each one to where it started.", R),
    case(
        "After the shuffle, make the table look like it does now.",
        R,
    ),
    case("Put all objects back in their original places after I scramble them.", R),
]

IMITATE = [
    case("Watch me and do what I did.", I),
    case("I'm going to move some objects; copy me afterwards.", I),
    case("Repeat what I show you.", I),
    case("Watch my demonstration, then replicate it.", I),
    case("Imitate me.", I),
    case(
        "Look at how I rearrange things and then do it the same way.",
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
    ("Water the plants.", "water"),
    ("Wave at me.", "wave"),
    ("Turn off the radio.", "radio"),
    ("Give me the apple.", "apple"),
    ("Pick up the pencil and put it in the cup.", "pencil"),
    ("Put the eggplant into the oven.", "oven"),
    ("Shake the bottle.", "shake"),
    ("Hand me the remote control.", "remote"),
    ("Put the fork next to the plate.", "fork"),
    ("Write your name on the plate.", "write"),
    ("Put the doll in the bowl, then clap your hands.", "clap"),
    ("Tell me a joke.", "joke"),
    ("Put the block on the chair.", "chair"),
    ("Squeeze the bunny.", "squeeze"),
    ("Take the phone and put it in the basket.", "phone"),
    ("Put the cup in the sink.", "sink"),
]


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


# -- the battery is new -----------------------------------------------------------------------------


def test_battery_size():
    assert_battery_size(CASES, REJECTED, cases_at_least=200, rejected_at_least=15)


def test_no_case_repeats_a_probe_or_an_earlier_battery_instruction():
    """None identical or near-identical (``paraphrase_battery.near``) to a probe, a held-out task or
    an instruction of the first two batteries."""
    assert_nothing_repeated(CASES, REJECTED, [(FIRST_CASES, FIRST_REJECTED), (SECOND_CASES, SECOND_REJECTED)])
