"""A fourth, blind paraphrase battery for the offline reasoner's instruction parser.

The first three batteries (``tests/test_instruction_paraphrases.py``, ``_2.py`` and ``_3.py``) were
written blind, but the parser was then fixed against all of their failures, so none of them measures
how it does on wordings it has never seen any more. This file does: 200 new instructions in voices
the earlier batteries did not use much (a researcher typing in a hurry, a child, long requests with
a stated reason, questions, hedges, corrections mid-sentence, numbers as digits, British and
American spelling), each with the goal a careful reader finds in it, and 16 instructions the robot
must refuse, all written down before the parser was run on any of them (and without reading the
parser). One category is new: objects chosen by where they are now (``LOCATION``: "the doll that's
in the basket", "everything that's on the plate"). It reuses the first file's expectation helpers
and meaning-based checker, and the third file's fast near-repeat test.

Eleven first drafts were near-repeats of earlier instructions (the last test) and were reworded
before the parser had seen any case.

First run (parser at 38c7b90, a clean export of that commit, ``PIGEY_EMBEDDINGS=none``): 124 of the
200 paraphrases passed (62 %) and 15 of the 16 refusals. A second look at each of the 77 failures
found one expectation wrong in its spelling, not its meaning: "Put the block in the cup whose colour
matches it." was expected with the block as the relation's reference, but the parser writes "the
same colour as the object being placed" as ``matches_colour`` with no reference (as it does for the
probe "the bowl that matches its color"); it now expects that, and passes. The other 76 are the
parser's and are marked ``bug(...)`` (xfail, strict) with what it does wrong, so a fix shows up as
an XPASS: 69 paraphrases refused, 6 paraphrases silently parsed into a wrong goal (a superlative or
a "most crowded" in a question dropped, "In the event that" dropped, "everything out of the bowl"
read as everything, "the toys in the hamper except the one in the bowl" read backwards, "lift the
container off the tape and hand me the tape" holding a container) and 1 refusal silently accepted
("the lemon" read as a yellow object). So 125 of the 200 pass now.

The live working tree was the same as 38c7b90 when this was recorded: the same 125 pass there.

The "lemon" refusal was a regression of the same session (e350dcc had made "lemon" a colour word).
The parser was then fixed against every failure here (98acdf5 to the commit that removed the last
mark; the goals of the 30 probes and the held-out task files unchanged), so this file no longer
measures unseen wordings either: quote its first-run 62 %.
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
from test_instruction_paraphrases_3 import CASES as THIRD_CASES
from test_instruction_paraphrases_3 import REJECTED as THIRD_REJECTED


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


def IN(ref: str) -> list:  # noqa: N802
    """The relation of an object chosen by the receptacle it is in now ("the doll in the bowl")."""
    return [("located_in", ref)]


def ON(ref: str) -> list:  # noqa: N802
    """The relation of an object chosen by the surface it is on now ("everything on the plate")."""
    return [("located_on", ref)]


# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case("banana onto plate, quick", P("banana", "plate", "on")),
    case(
        "Quick one: elephant in the hamper.",
        P("elephant", "basket", "in"),
    ),
    case(
        "Can you put my bunny in the toy box? Pretty please?",
        P("bunny", "basket", "in"),
    ),
    case(
        "Would you mind popping the glass onto the platter?",
        P("cup", "plate", "on"),
    ),
    case("Maybe put the glue in the bowl?", P("glue", "bowl", "in")),
    case(
        "Perhaps you could set the flask down in the crate.",
        P("bottle", "basket", "in"),
    ),
    case(
        "Put the cup in the basket — no, sorry, in the bowl.",
        P("cup", "bowl", "in"),
    ),
    case("Grab the scissors, I mean the knife, and put it in the box.", P("knife", "container", "in")),
    case(
        "We're about to run a grasping trial and the knife is a safety risk, so please put the knife in the "
        "tub before we start.",
        P("knife", "container", "in"),
    ),
    case(
        "I'm setting the table for lunch. Could you put the banana on the plate so it's ready?",
        P("banana", "plate", "on"),
    ),
    case("Pick up the tape roll and put it in the mug, thanks!", P("tape", "cup", "in")),
    case("Lay the kitchen knife on the saucer.", P("knife", "plate", "on")),
    case("Please could you pop the computer mouse in the bin?", P("mouse", "basket", "in")),
    case("put the aubergine in the basin pls", P("eggplant", "bowl", "in")),
    case("Move the toy figure onto the platter.", P("doll", "plate", "on")),
    case("Could the rabbit go in the bucket, please?", P("bunny", "container", "in")),
    case(
        "Put the stuffed elephant on the plate; I want to take a picture of it.",
        P("elephant", "plate", "on"),
    ),
    case("Hold the banana for a moment.", H("banana")),
    case("Can I have the glue stick, please?", H("glue")),
    case("Pass me the shears.", H("scissors")),
    case("Bring me the duct tape.", H("tape")),
    case("I need the detergent. Could you hand it over?", H("bleach")),
    case("Put the beaker into the hamper.", P("cup", "basket", "in")),
    case("Set the water bottle on the dish plate.", P("bottle", "plate", "on")),
    case("Drop the building block in the tumbler.", P("block", "cup", "in")),
    case("Move the puppet to the basin.", P("doll", "bowl", "in")),
    case(
        "Place the cleaning product into the bucket, carefully.",
        P("bleach", "container", "in"),
    ),
    case("Right, the plantain goes on the saucer.", P("banana", "plate", "on")),
    case("Put the mug and the glue stick in the crate.", P(sel({"cup", "glue"}, quantity="all"), "basket", "in")),
    case("Gently lower the eggplant into the bowl.", P("eggplant", "bowl", "in")),
    case(
        "Would you be so kind as to put the brick on the platter?",
        P("block", "plate", "on"),
    ),
    case("Take the adhesive and stick it in the cup.", P("glue", "cup", "in")),
]

WORLD_KNOWLEDGE = [
    case("Something to slice an apple with — put it in the box.", P(sel(SHARP), "container", "in")),
    case(
        "My kid is coming round later; could you put something she can play with on the plate?",
        P(sel(TOYS), "plate", "on"),
    ),
    case("I spilled juice on the bench. Hand me something to clean it up with.", H("bleach")),
    case(
        "I need to seal up a package, so pass me something for that.",
        H("tape"),
    ),
    case(
        "Could you put the poisonous stuff in the bin so the dog can't get at it?",
        P(sel("bleach", quantity=("one", "all")), "basket", "in"),
    ),
    case("Put whatever is sharp in the box.", P(sel(SHARP, quantity=("one", "all")), "container", "in")),
    case("Grab me a snack, I'm starving.", H("banana")),
    case("Which of these is a fruit? Put it in the bowl.", P("banana", "bowl", "in")),
    case("Put something vegetarian on the platter.", P(sel(FOOD), "plate", "on")),
    case("Find me something to stick a torn poster back together.", H(sel(ADHESIVES))),
    case(
        "The toddler keeps grabbing dangerous things, so move all of them into the box, please.",
        P(sel(HAZARDS, quantity="all"), "container", "in"),
    ),
    case(
        "Put a thing you'd use at your desk on the plate.", P(sel(kinds_ge={"glue", "tape", "scissors"}), "plate", "on")
    ),
    case("Hand over something that runs on batteries.", H("mouse")),
    case(
        "Something for a stir fry, into the bowl please.",
        P("eggplant", "bowl", "in"),
    ),
    case("Give me something I can sip tea from.", H(sel(DRINKWARE))),
    case("Put the soft toys in the hamper.", P(sel(SOFT, quantity="all"), "basket", "in")),
    case("Put every animal on the saucer.", P(sel(ANIMALS, quantity="all"), "plate", "on")),
    case("Could you get the edible things into the bowl?", P(sel(FOOD, quantity="all"), "bowl", "in")),
    case(
        "I want to fix my daughter's broken doll. Pass me something for the job.",
        H(sel(ADHESIVES)),
    ),
    case("Put the cleaning chemical in the crate.", P("bleach", "basket", "in")),
    case(
        "Put something a kid shouldn't touch into the box.",
        P(sel(HAZARDS), "container", "in"),
    ),
    case("Put the thing that could poison someone in the bin.", P("bleach", "basket", "in")),
]

ATTRIBUTES = [
    case("Grab the big blue mug.", H(sel("cup", colours={"blue"}, size="large"))),
    case(
        "Put the little black mouse in the hamper.",
        P(sel("mouse", colours={"black"}, size="small"), "basket", "in"),
    ),
    case(
        "Pop the green banana into the white bowl.",
        P(sel("banana", colours={"green"}), sel("bowl", colours={"white"}), "in"),
    ),
    case(
        "Put the grey block on the red plate.",
        P(sel("block", colours={"grey"}), sel("plate", colours={"red"}), "on"),
    ),
    case(
        "Place the large yellow cup on the small plate.",
        P(sel("cup", colours={"yellow"}, size="large"), sel("plate", size="small"), "on"),
    ),
    case("Can you pick up the brown bottle?", H(sel("bottle", colours={"brown"}))),
    case(
        "Put the blue block — no wait, the orange block — in the mug.",
        P(sel("block", colours={"orange"}), "cup", "in"),
    ),
    case("Put something red in the basket.", P(sel("*", colours={"red"}), "basket", "in")),
    case("Move the pink bowl onto the plate.", P(sel("bowl", colours={"pink"}), "plate", "on")),
    case(
        "Put the medium block into the big basket.",
        P(sel("block", size="medium"), sel("basket", size="large"), "in"),
    ),
    case("Grab either the red or the green cup.", H(sel("cup", colours={"red", "green"}))),
    case(
        "Drop the tiny purple elephant in the cup.",
        P(sel("elephant", colours={"purple"}, size="small"), "cup", "in"),
    ),
    case(
        "Put the blue toy on the grey plate.",
        P(sel(TOYS, colours={"blue"}), sel("plate", colours={"grey"}), "on"),
    ),
]

SUPERLATIVES = [
    case("Hand me the biggest block, please.", H(sel("block", superlative="max"))),
    case(
        "Which toy is the smallest? Put it on the saucer.",
        P(sel(TOYS, superlative="min"), "plate", "on"),
    ),
    case(
        "Find the teeniest mug and drop it into the hamper.",
        P(sel("cup", superlative="min"), "basket", "in"),
    ),
    case("Put the elephant into the largest of the baskets.", P("elephant", sel("basket", superlative="max"), "in")),
    case("Grab the smallest thing on the table and drop it in the bowl.", P(sel("*", superlative="min"), "bowl", "in")),
    case("Move the tallest bottle into the crate.", P(sel("bottle", superlative="max"), "basket", "in")),
    case("Set the shortest of the cups down on the plate.", P(sel("cup", superlative="min"), "plate", "on")),
    case(
        "Put the biggest of the animals in the smallest bowl.",
        P(sel(ANIMALS, superlative="max"), sel("bowl", superlative="min"), "in"),
    ),
    case(
        "Out of all the bowls, the largest one goes in the basket.",
        P(sel("bowl", superlative="max"), "basket", "in"),
    ),
]

EXCLUSION = [
    case(
        "Put everything except the mug and the plate into the crate.",
        P(sel("*", quantity="all", exclude=["cup", "plate"]), "basket", "in"),
    ),
    case(
        "All the toys go in the toy box — apart from the elephant.",
        P(sel(TOYS, quantity="all", exclude=["elephant"]), "basket", "in"),
    ),
    case(
        "Could you move all the items, bar the scissors, onto the platter?",
        P(sel("*", quantity="all", exclude=["scissors"]), "plate", "on"),
    ),
    case(
        "Put everything but the glue and the tape into the bucket.",
        P(sel("*", quantity="all", exclude=["glue", "tape"]), "container", "in"),
    ),
    case(
        "Every block except the blue one should go in the basket.",
        P(sel("block", quantity="all", exclude=[sel(colours={"blue"})]), "basket", "in"),
    ),
    case(
        "Leave the knife alone and put everything else in the basket.",
        P(sel("*", quantity="all", exclude=["knife"]), "basket", "in"),
    ),
    case(
        "Put every toy but the dolls on the plate.",
        P(sel(TOYS, quantity="all", exclude=[sel("doll", quantity=("one", "all"))]), "plate", "on"),
    ),
    case(
        "Put all the objects in the hamper, except the bowl — the bowl stays put.",
        P(sel("*", quantity="all", exclude=["bowl"]), "basket", "in"),
    ),
    case(
        "Apart from the cup, move every object onto the plate.",
        P(sel("*", quantity="all", exclude=["cup"]), "plate", "on"),
    ),
    case(
        "Put all the sharp stuff in the box except the knife.",
        P(sel(SHARP, quantity="all", exclude=["knife"]), "container", "in"),
    ),
    case(
        "Put everything that isn't food into the crate.",
        P(sel("*", quantity="all", exclude=[sel(FOOD, quantity=("one", "all"))]), "basket", "in"),
    ),
]

ODD_ONE_OUT = [
    case(
        "One of these doesn't belong — could you hand it to me?",
        H(sel("*", odd=True)),
    ),
    case("Spot the odd one and put it in the basket.", P(sel("*", odd=True), "basket", "in")),
    case("Put whichever object is different from the rest into the bowl.", P(sel("*", odd=True), "bowl", "in")),
    case("Which one is the odd man out? Drop it on the plate.", P(sel("*", odd=True), "plate", "on")),
    case(
        "There's one item that doesn't match the others. Could you move it into the cup?",
        P(sel("*", odd=True), "cup", "in"),
    ),
    case("Grab the one that doesn't fit in.", H(sel("*", odd=True))),
    case(
        "Find the intruder among these objects and put it in the hamper.",
        P(sel("*", odd=True), "basket", "in"),
    ),
]

QUANTITIES = [
    case("Can you put 2 dolls in the bowl for me?", P(sel("doll", quantity=2), "bowl", "in")),
    case("Put 4 blocks on the plate.", P(sel("block", quantity=4), "plate", "on")),
    case("Could you put three things in the hamper for me?", P(sel("*", quantity=3), "basket", "in")),
    case(
        "Just 1 block in the cup, please.",
        P(sel("block", quantity=("one", 1)), "cup", "in"),
    ),
    case("Both bananas go in the bowl.", P(sel("banana", quantity=("all", 2)), "bowl", "in")),
    case("Put every one of the cups in the crate.", P(sel("cup", quantity="all"), "basket", "in")),
    case("Put a couple of toys on the plate.", P(sel(TOYS, quantity=2), "plate", "on")),
    case("Put all 3 bowls in the basket.", P(sel("bowl", quantity=("all", 3)), "basket", "in")),
    case("Take two of the dolls and put them in the basket.", P(sel("doll", quantity=2), "basket", "in")),
    case("Pick up one of the blocks.", H(sel("block", quantity=("one", 1)))),
    case("Place 5 objects into the basket.", P(sel("*", quantity=5), "basket", "in")),
    case("I need all of the mugs on the plate.", P(sel("cup", quantity="all"), "plate", "on")),
    case("Put a pair of cups in the basket.", P(sel("cup", quantity=2), "basket", "in")),
]

CONDITIONS = [
    case(
        "Is the bowl empty? If yes, put the banana in it; if no, put the banana on the plate.",
        C("empty", "bowl", P("banana", "bowl", "in"), P("banana", "plate", "on")),
    ),
    case(
        "If the cup's got anything in it, leave it and put the doll in the basket instead.",
        C("occupied", "cup", P("doll", "basket", "in")),
    ),
    case(
        "Only put the block in the mug if the mug is empty.",
        C("empty", "cup", P("block", "cup", "in")),
    ),
    case("If you spot a banana, put it on the plate.", C("exists", "banana", P("banana", "plate", "on"))),
    case("If there's no plate, just hand me the doll.", C("absent", "plate", H("doll"))),
    case(
        "Put the bunny in the bowl, unless there's already something in the bowl.",
        C("empty", "bowl", P("bunny", "bowl", "in")),
    ),
    case(
        "If the basket is empty, put the mug in it. If it's not, put the mug on the plate.",
        C("empty", "basket", P("cup", "basket", "in"), P("cup", "plate", "on")),
    ),
    case(
        "In the event that the plate is occupied, put the banana in the bowl.",
        C("occupied", "plate", P("banana", "bowl", "in")),
    ),
    case(
        "Check if there is a knife. If there is, put it in the box.",
        C("exists", "knife", P("knife", "container", "in")),
    ),
    case(
        "If there are no cups on the table, put the block in the bowl.",
        C("absent", sel("cup", quantity=("one", "all")), P("block", "bowl", "in")),
    ),
    case(
        "Should the basket turn out to be full, put the elephant on the plate instead.",
        C("occupied", "basket", P("elephant", "plate", "on")),
    ),
    case(
        "If the bowl has stuff in it, put the doll on the plate, else in the bowl.",
        C("occupied", "bowl", P("doll", "plate", "on"), P("doll", "bowl", "in")),
    ),
    case(
        "If the red cup is empty, drop the cube into it; otherwise put the cube in the blue cup.",
        C(
            "empty",
            sel("cup", colours={"red"}),
            P("block", sel("cup", colours={"red"}), "in"),
            P("block", sel("cup", colours={"blue"}), "in"),
        ),
    ),
    case(
        "Put the glue on the plate if there's nothing on it, or in the basket if there is.",
        C("empty", "plate", P("glue", "plate", "on"), P("glue", "basket", "in")),
    ),
    case(
        "Assuming the cup is empty, put the bunny in it.",
        C("empty", "cup", P("bunny", "cup", "in")),
    ),
]

ORDER = [
    case(
        "Banana in the bowl first, then the bowl in the basket.",
        Q(P("banana", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Put the doll on the plate and, once that's done, put the bunny on the plate too.",
        Q(P("doll", "plate", "on"), P("bunny", "plate", "on")),
    ),
    case(
        "1) mug on plate 2) block in mug",
        Q(P("cup", "plate", "on"), P("block", "cup", "in")),
    ),
    case(
        "Could you put the glue in the cup and after that the tape in the bowl?",
        Q(P("glue", "cup", "in"), P("tape", "bowl", "in")),
    ),
    case(
        "Put the elephant in the basket — but before that, move the cup onto the plate.",
        Q(P("cup", "plate", "on"), P("elephant", "basket", "in")),
    ),
    case(
        "Start with the knife: put it in the box. Then do the scissors, same box.",
        Q(P("knife", "container", "in"), P("scissors", "container", "in")),
    ),
    case(
        "First the mouse goes in the basket, second the glue goes on the plate, third the tape goes in the bowl.",
        Q(P("mouse", "basket", "in"), P("glue", "plate", "on"), P("tape", "bowl", "in")),
    ),
    case(
        "After you've put the block in the bowl, put the doll in the bowl as well.",
        Q(P("block", "bowl", "in"), P("doll", "bowl", "in")),
    ),
    case(
        "Move the bowl to the basket, but only after you've put the banana in it.",
        Q(P("banana", "bowl", "in"), P("bowl", "basket", "in")),
    ),
    case(
        "Put the cup in the crate, and once it's there, put the bunny in the crate as well.",
        Q(P("cup", "basket", "in"), P("bunny", "basket", "in")),
    ),
    case(
        "I'd like the mug on the plate, then the doll inside the mug.",
        Q(P("cup", "plate", "on"), P("doll", "cup", "in")),
    ),
    case(
        "Pick up the bleach, put it in the bin, and then put the knife in the box.",
        Q(P("bleach", "basket", "in"), P("knife", "container", "in")),
    ),
]

RELATIONS = [
    case(
        "Put the doll in whichever bowl is closest to the basket.",
        P("doll", sel("bowl", relations=[("next_to", "basket")]), "in"),
    ),
    case(
        "Drop the banana in the bowl that's furthest away from the cup.",
        P("banana", sel("bowl", relations=[("far_from", "cup")]), "in"),
    ),
    case(
        "Which bowl is the most crowded? Put the cube in it.",
        P("block", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Put the bunny into whichever basket has the fewest items.",
        P("bunny", sel("basket", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Put the block in the cup whose colour matches it.",
        P("block", sel("cup", relations=[("matches_colour", None)]), "in"),  # corrected: see the docstring
    ),
    case(
        "Could you put the bunny in the bowl of the same color as the bunny?",
        P("bunny", sel("bowl", relations=[("matches_colour", "bunny")]), "in"),
    ),
    case(
        "Put the tape in the smallest cup it will fit into.",
        P("tape", sel("cup", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the glue into the tiniest container that's big enough for it.",
        P("glue", sel(kinds_ge=CONTAINERS, superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the mouse on a plate with nothing on it.",
        P("mouse", sel("plate", relations=[("empty", None)]), "on"),
    ),
    case(
        "Drop the doll into one of the bowls that's got something in it already.",
        P("doll", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Grab the block that's farthest from the basket.",
        H(sel("block", relations=[("far_from", "basket")])),
    ),
    case(
        "Put the banana in the bowl right next to the plate.",
        P("banana", sel("bowl", relations=[("next_to", "plate")]), "in"),
    ),
]

LOCATION = [
    case(
        "Take the doll that's in the basket and put it on the plate.",
        P(sel("doll", relations=IN("basket")), "plate", "on"),
    ),
    case(
        "Could you move everything that's on the plate into the bowl?",
        P(sel("*", quantity="all", relations=ON("plate")), "bowl", "in"),
    ),
    case(
        "Take everything out of the bowl and put it in the basket.",
        P(sel("*", quantity="all", relations=IN("bowl")), "basket", "in"),
    ),
    case("Grab the block sitting in the cup.", H(sel("block", relations=IN("cup")))),
    case(
        "The mug in the basket should go on the plate.",
        P(sel("cup", relations=IN("basket")), "plate", "on"),
    ),
    case(
        "Put all the toys in the hamper except the one in the bowl.",
        P(sel(TOYS, quantity="all", exclude=[sel(relations=IN("bowl"))]), "basket", "in"),
    ),
    case(
        "Move the banana that's on the plate into the bowl.",
        P(sel("banana", relations=ON("plate")), "bowl", "in"),
    ),
]

SIDES = [
    case("Set the rabbit down on the left side of the mug.", P("bunny", "cup", "left_of")),
    case("Pop the glue behind the basket.", P("glue", "basket", "behind")),
    case("Could you place the cube just in front of the plate?", P("block", "plate", "in_front_of")),
    case("Put the tape to the right of the bottle.", P("tape", "bottle", "right_of")),
    case(
        "Move the doll so that it sits beside the basket.",
        P("doll", "basket", "beside"),
    ),
    case("Leave the mouse next to the mug.", P("mouse", "cup", "beside")),
    case("Grab the bowl furthest to the right.", H(sel("bowl", words=("right",)))),
    case("Put the left-hand cup on the plate.", P(sel("cup", words=("left",)), "plate", "on")),
    case("Drop the banana into the bowl at the back of the table.", P("banana", sel("bowl", words=("back",)), "in")),
    case("Take the front block and put it in the basket.", P(sel("block", words=("front",)), "basket", "in")),
    case("Put the doll into the middle bowl.", P("doll", sel("bowl", words=("middle",)), "in")),
    case("Put the elephant on the right-hand side of the plate.", P("elephant", "plate", "right_of")),
    case("Place the knife behind the mug, please.", P("knife", "cup", "behind")),
    case(
        "Put the cup that's behind the basket on the plate.",
        P(sel("cup", relations=[("behind", "basket")]), "plate", "on"),
    ),
    case(
        "Take the block to the left of the bowl and drop it in the mug.",
        P(sel("block", relations=[("left_of", "bowl")]), "cup", "in"),
    ),
    case("Put the bottle near the bowl.", P("bottle", "bowl", "beside")),
    case(
        "Put the scissors in the basket on the right-hand side.",
        P("scissors", sel("basket", words=("right",)), "in"),
    ),
    case(
        "Move the leftmost doll in front of the basket.",
        P(sel("doll", words=("left",)), "basket", "in_front_of"),
    ),
]

OCCLUSION = [
    case("Heads up: the doll is underneath the box. Fetch it for me, please.", H("doll")),
    case(
        "I think the bunny got covered by the tub — can you dig it out and put it in the hamper?",
        P("bunny", "basket", "in"),
    ),
    case("There's a cube under the lid. Take it out and set it on the plate.", P("block", "plate", "on")),
    case("The mouse is hiding under the bucket; please put it in the basket.", P("mouse", "basket", "in")),
    case(
        "My elephant is under the box!! Can you get it out?",
        H("elephant"),
    ),
    case(
        "Lift the container off the tape and hand me the tape.",
        H("tape"),
    ),
    case("Somebody hid the banana under the cover. Please put it in the bowl.", P("banana", "bowl", "in")),
    case(
        "You won't see it at first, but the glue is under the tub. Put it on the saucer.",
        P("glue", "plate", "on"),
    ),
]

STACKING = [
    case(
        "Can you stack the mugs one on top of the other?",
        S(sel("cup", quantity="all")),
    ),
    case("Build a tower from all the bricks.", S(sel("block", quantity="all"))),
    case("Stack those 3 bowls on top of each other.", S(sel("bowl", quantity=("all", 3)))),
    case(
        "Put the green block on top of the red one.",
        P(sel("block", colours={"green"}), sel("block", colours={"red"}), "on"),
    ),
    case("Pile all the tubs up.", S(sel("container", quantity="all"))),
    case(
        "Stack the bowls, biggest at the bottom.",
        S(sel("bowl", quantity="all")),
    ),
    case(
        "Make one tall stack out of every block.",
        S(sel("block", quantity="all")),
    ),
    case(
        "Put the small bowl inside the big bowl.",
        P(sel("bowl", size="small"), sel("bowl", size="large"), "in"),
    ),
]

RESTORE = [
    case("Snapshot the table. I'm going to move stuff around; afterwards, put it all back.", R),
    case(
        "When I'm finished messing with things, please make everything like it was before.",
        R,
    ),
    case(
        "Could you return everything to where it is right now once I've rearranged it?",
        R,
    ),
    case(
        "I'm going to jumble the objects up. Afterwards, please undo it.",
        R,
    ),
    case("Reset the table to this layout after I've moved things.", R),
    case("Remember how everything looks. Later I'll swap things around, and I'd like you to put them back.", R),
    case(
        "After my shuffle, put each thing back where you first saw it.",
        R,
    ),
]

IMITATE = [
    case("Watch closely and then copy what I do.", I),
    case("I'll move a couple of things — you then do the same moves.", I),
    case("Can you repeat my moves after I'm done?", I),
    case("Watch me first, then replay what I did.", I),
    case("Copy exactly what my hands do.", I),
    case("Monkey see, monkey do: watch me and then do it yourself.", I),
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
    ("Could you vacuum the table?", "vacuum"),
    ("Pass me the stapler.", "stapler"),
    ("Could you set the lemon on the saucer?", "lemon"),
    ("Microwave the eggplant for 2 minutes.", "microwave"),
    ("Drop my car keys into the basket.", "key"),
    ("Hand me the screwdriver, quickly.", "screwdriver"),
    ("Put the toothbrush in the mug.", "toothbrush"),
    ("Knock the bowl off the table.", "knock"),
    ("Take a photo of the table.", "photo"),
    ("Put the doll in the bowl and then whistle.", "whistle"),
    ("The crayon goes in the mug, please.", "crayon"),
    ("Paint the block blue.", "paint"),
    ("Put the mug on the windowsill.", "windowsill"),
    ("Spin the water bottle around.", "spin"),
    ("Can you give the bunny a kiss?", "kiss"),
    ("Give me my dinosaur!", "dinosaur"),
]


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


# -- the battery is new -----------------------------------------------------------------------------


def test_battery_size():
    assert_battery_size(CASES, REJECTED, cases_at_least=200, rejected_at_least=15)


def test_no_case_repeats_a_probe_or_an_earlier_battery_instruction():
    """None identical or near-identical (``paraphrase_battery.near``) to a probe, a held-out task or
    an instruction of the first three batteries."""
    assert_nothing_repeated(
        CASES, REJECTED, [(FIRST_CASES, FIRST_REJECTED), (SECOND_CASES, SECOND_REJECTED), (THIRD_CASES, THIRD_REJECTED)]
    )
