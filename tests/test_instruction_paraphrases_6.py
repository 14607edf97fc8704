"""A sixth, blind paraphrase battery for the offline reasoner's instruction parser.

The first five batteries (``tests/test_instruction_paraphrases.py`` and ``_2.py`` to ``_5.py``)
were written blind, but the parser was then fixed against all of their failures, so none of them
measures how it does on wordings it has never seen any more. This file does: 200 new instructions
that mix the voices of the earlier batteries (terse, chatty, polite, non-native, a child, a
researcher in a hurry, long requests with a stated reason, questions, hedges, corrections
mid-sentence, numbers as digits), in about the fifth battery's proportions per category
(``LOCATION`` included), each with the goal a careful reader finds in it, and 16 instructions the
robot must refuse, all written down before the parser was run on any of them (and without reading
the parser or its wording module). It reuses the first file's expectation helpers and
meaning-based checker, the second file's category sets, the fourth file's ``IN``/``ON`` and the
third file's fast near-repeat test, extended to the fifth battery.

Five first drafts (all cases) were near-repeats of earlier instructions (the last test) and were
reworded before the parser had seen any case.

First run (parser at 4ed1457, a clean export of that commit, ``PIGEY_EMBEDDINGS=none``): 154 of the
200 paraphrases passed (77 %) and 16 of the 16 refusals. A second look at each of the 46 failures
found no expectation wrong; all 46 are the parser's and are marked ``bug(...)`` (xfail, strict)
with what it does wrong, so a fix shows up as an XPASS: 39 paraphrases refused and 7 silently
parsed into a wrong goal ("her toys" read as one toy, "Of the bottles, ... the tallest one" losing
the bottles, "The bowl that's the smallest" losing the superlative, "No banana? Then ..." made
unconditional, "After the cube is in the cup, put the cup on the plate" losing the first step,
"put it there" after "the smallest bowl the block will fit in" putting the bowl into itself, and
"it" after "The tape's been covered up by the box" read as "up by the box"). The refusals are
mostly frames, asides and tags around an otherwise known instruction ("Mommy says", "trial 3:",
"Okay robot,", ", would you?", ", I guess", "for the next photo", ", any will do", "We're
resetting ..., so", "I need two things done:"), corrections ("— actually, no, put it in the box",
"— wait, I meant the elephant"), statements as the frame of a request ("Anything toxic goes in
...", "All 3 blocks go in ...", "The mouse goes to the right of ...", "I want the X!", "I need
exactly one X in Y", "Let's get ..."), condition wordings ("if you see one", "nothing is in the
cup", "is taken", "when it isn't", "something inside", "have no things inside"), "there" for the
receptacle of a condition, odd-one-out told as a statement or a question, "put away", "leave the
X out", "holding the most", "whichever bowl isn't empty" and one restore wording.

The live working tree differed from 4ed1457 only in an uncommitted README.md when this was
recorded: the same 154 pass there.

Afterwards only the silently wrong goals were fixed (the next commit): six now parse as meant, and
"put it there" after "the smallest bowl the block will fit in" is refused instead (a placement of
an object into itself is never meant). The 39 refusals stay marked: this battery remains the
measurement of wordings the parser was not fixed against (its first-run 77 % is the figure to quote).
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
from test_instruction_paraphrases_5 import CASES as FIFTH_CASES
from test_instruction_paraphrases_5 import REJECTED as FIFTH_REJECTED


@pytest.fixture(autouse=True)
def _no_embeddings(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")


# -- the battery ------------------------------------------------------------------------------------

PICK_AND_PLACE = [
    case("Bunny on the plate.", P("bunny", "plate", "on")),
    case("could you move the glue to the bucket", P("glue", "container", "in")),
    case("Please place the banana in the basin.", P("banana", "bowl", "in")),
    case("I'd like the scissors on the platter, please.", P("scissors", "plate", "on")),
    case("Robot, take the mug and put it in the crate.", P("cup", "basket", "in")),
    case("Can you pick up the water bottle and put it in the hamper?", P("bottle", "basket", "in")),
    case("You put the knife inside the tub, please.", P("knife", "container", "in")),
    bug(
        "refused: the non-native aside ', is for recycling' is read as part of the destination",
        "Put bottle in the basket please, is for recycling.",
        P("bottle", "basket", "in"),
    ),
    case("Robot please give me the toy elephant.", H("elephant")),
    bug(
        "refused: the frame 'Mommy says' before the instruction is not read",
        "Mommy says put the rabbit in the toy box.",
        P("bunny", "basket", "in"),
    ),
    case("Can the figurine go on the plate now?", P("doll", "plate", "on")),
    bug(
        "refused: 'Let's get the X into the Y' is not read as an action",
        "Let's get the eggplant into the bowl.",
        P("eggplant", "bowl", "in"),
    ),
    case("Please move the adhesive onto the saucer.", P("glue", "plate", "on")),
    bug(
        "refused: the label 'trial 3:' before a verbless 'X into Y' is not read",
        "trial 3: mouse into crate",
        P("mouse", "basket", "in"),
    ),
    bug(
        "refused: the tag question ', would you?' is read as part of the destination",
        "Put the tumbler in the bowl, would you?",
        P("cup", "bowl", "in"),
    ),
    bug(
        "refused: the reason 'I'm clearing up, so' and 'the X needs to go in the Y' are not read",
        "I'm clearing up, so the detergent needs to go in the bucket.",
        P("bleach", "container", "in"),
    ),
    case("Put the banana on the plate. Thanks a lot!", P("banana", "plate", "on")),
    case("Could you please hand me the puppet?", H("doll")),
    case("Grab the duct tape for me.", H("tape")),
    case("Get the cleaning product, please, and put it in the crate.", P("bleach", "basket", "in")),
    bug(
        "refused: the hedge ', I guess' is read as part of the destination",
        "Hmm, put the glass in the basket, I guess.",
        P("cup", "basket", "in"),
    ),
    bug(
        "refused: the correction '— actually, no, put it in the box' is read as part of the destination",
        "Put the knife on the plate — actually, no, put it in the box.",
        P("knife", "container", "in"),
    ),
    bug(
        "refused: the correction '— wait, I meant the elephant' is read as part of the destination",
        "Put the stuffed bunny in the basket — wait, I meant the elephant.",
        P("elephant", "basket", "in"),
    ),
    case("Move the shears and the knife into the tub.", P(sel(SHARP, quantity="all"), "container", "in")),
    case("Put the banana and the aubergine in the bowl.", P(sel(FOOD, quantity="all"), "bowl", "in")),
    case("Take the brick, put it in the mug.", P("block", "cup", "in")),
    case("Would it be possible for you to place the flask on the plate?", P("bottle", "plate", "on")),
    case("Hold the jar for me, please.", H("bottle")),
    case("Where's the tape? Hand it to me.", H("tape")),
    bug(
        "refused: the purpose 'for the next photo' is read as part of the destination",
        "I need the computer mouse on the plate for the next photo.",
        P("mouse", "plate", "on"),
    ),
    case("Please put the doll in the bowl. Don't drop it!", P("doll", "bowl", "in")),
    bug(
        "refused: the address 'Okay robot,' before 'next the X goes in the Y' is not read",
        "Okay robot, next the cube goes in the basin.",
        P("block", "bowl", "in"),
    ),
]

WORLD_KNOWLEDGE = [
    case(
        "I want to cut out some pictures from a magazine. Could you hand me something for that?",
        H(sel(SHARP)),
    ),
    bug(
        "refused: 'could' in the description 'something a baby could cuddle' is an unknown word",
        "Put something a baby could cuddle in the hamper.",
        P(sel(SOFT), "basket", "in"),
    ),
    case("Pass me the thing I use with my laptop.", H("mouse")),
    case(
        "Put anything that's dangerous for kids in the bucket.",
        P(sel(HAZARDS, quantity=("one", "all")), "container", "in"),
    ),
    case("Grab me something I can wash the counter with.", H("bleach")),
    case("Put a piece of fruit on the saucer.", P("banana", "plate", "on")),
    case("Put what I'd need for a vegetable soup in the bowl.", P("eggplant", "bowl", "in")),
    case("I broke a vase. Can you pass me something to fix it?", H(sel(ADHESIVES))),
    case("Put the thing you'd plug into a computer in the basket.", P("mouse", "basket", "in")),
    case("Pass me something to seal an envelope.", H("tape")),
    case("Put all the stuff a kid could play with on the platter.", P(sel(TOYS, quantity="all"), "plate", "on")),
    case("Could you put every animal toy in the crate?", P(sel(ANIMALS, quantity="all"), "basket", "in")),
    bug(
        "refused: 'Anything X goes in the Y' is not read as an action",
        "Anything toxic goes in the bucket.",
        P(sel("bleach", quantity=("one", "all")), "container", "in"),
    ),
    case("Put something sweet to snack on in the bowl.", P("banana", "bowl", "in")),
    case("Hand me something I can drink water from.", H(sel(DRINKWARE))),
    case("The electronic thing should go in the crate.", P("mouse", "basket", "in")),
    bug(
        "refused: 'Put away' is read with 'away' as an attribute (and the reason 'so nobody cuts themselves' after it)",
        "Put away anything sharp in the box so nobody cuts themselves.",
        P(sel(SHARP, quantity=("one", "all")), "container", "in"),
    ),
    case(
        "My niece is visiting; please put her toys in the hamper.",
        P(sel(TOYS, quantity="all"), "basket", "in"),
    ),
    case("Put the cutting tools in the tub.", P(sel(SHARP, quantity="all"), "container", "in")),
    case(
        "Could you hand me something pointy? I need to poke a hole in this box.",
        H(sel(SHARP)),
    ),
    case("Give me a stuffed animal.", H(sel(ANIMALS))),
    case(
        "Put the hazardous chemicals in the bin.",
        P(sel("bleach", quantity=("one", "all")), "basket", "in"),
    ),
]

ATTRIBUTES = [
    case(
        "Put the green mug on the pink plate.",
        P(sel("cup", colours={"green"}), sel("plate", colours={"pink"}), "on"),
    ),
    case("Hand me the brown block.", H(sel("block", colours={"brown"}))),
    case(
        "I want the big yellow bowl in the basket.",
        P(sel("bowl", colours={"yellow"}, size="large"), "basket", "in"),
    ),
    case("Can you grab the small black bottle?", H(sel("bottle", colours={"black"}, size="small"))),
    case(
        "Move the grey elephant onto the blue plate.",
        P(sel("elephant", colours={"grey"}), sel("plate", colours={"blue"}), "on"),
    ),
    case(
        "Put the red bunny in the purple bowl, please.",
        P(sel("bunny", colours={"red"}), sel("bowl", colours={"purple"}), "in"),
    ),
    case(
        "put the small orange cup in the big bowl",
        P(sel("cup", colours={"orange"}, size="small"), sel("bowl", size="large"), "in"),
    ),
    case(
        "The blue doll — put it in the yellow basket.",
        P(sel("doll", colours={"blue"}), sel("basket", colours={"yellow"}), "in"),
    ),
    case("Grab a pink or white bowl.", H(sel("bowl", colours={"pink", "white"}))),
    case("Set the medium-sized mug down on the plate.", P(sel("cup", size="medium"), "plate", "on")),
    case("Pass me any green object.", H(sel("*", colours={"green"}))),
    case(
        "Put the yellow banana on the plate, not the green one.",
        P(sel("banana", colours={"yellow"}), "plate", "on"),
    ),
    case(
        "We're testing colour recognition, so please put the purple block in the white bowl.",
        P(sel("block", colours={"purple"}), sel("bowl", colours={"white"}), "in"),
    ),
]

SUPERLATIVES = [
    case("Grab the biggest of the mugs for me.", H(sel("cup", superlative="max"))),
    case("Put the smallest doll in the mug.", P(sel("doll", superlative="min"), "cup", "in")),
    case("The elephant goes in the biggest basket.", P("elephant", sel("basket", superlative="max"), "in")),
    case("Could you hand me the tiniest block, please?", H(sel("block", superlative="min"))),
    bug(
        "refused: 'I want the X!' is not read as a request to hand it over",
        "I want the biggest bunny!",
        H(sel("bunny", superlative="max")),
    ),
    case(
        "Of the bottles, put the tallest one in the basket.",
        P(sel("bottle", superlative="max"), "basket", "in"),
    ),
    case(
        "put the smallest item in the largest bowl",
        P(sel("*", superlative="min"), sel("bowl", superlative="max"), "in"),
    ),
    case(
        "Put the smallest toy in the biggest cup.",
        P(sel(TOYS, superlative="min"), sel("cup", superlative="max"), "in"),
    ),
    case(
        "The bowl that's the smallest — put it on the plate.",
        P(sel("bowl", superlative="min"), "plate", "on"),
    ),
]

EXCLUSION = [
    case(
        "Put everything except the glue in the bucket.",
        P(sel("*", quantity="all", exclude=["glue"]), "container", "in"),
    ),
    case(
        "All the toys on the plate, but not the bunny.",
        P(sel(TOYS, quantity="all", exclude=["bunny"]), "plate", "on"),
    ),
    case(
        "Please put everything in the crate, except the plate and the bowl.",
        P(sel("*", quantity="all", exclude=["plate", "bowl"]), "basket", "in"),
    ),
    case(
        "Put all the animals in the basket except the elephant.",
        P(sel(ANIMALS, quantity="all", exclude=["elephant"]), "basket", "in"),
    ),
    bug(
        "refused: a fronted 'Except for the X,' before 'all the Ys go on the Z' is not read",
        "Except for the white block, all the blocks go on the plate.",
        P(sel("block", quantity="all", exclude=[sel("block", colours={"white"})]), "plate", "on"),
    ),
    bug(
        "refused: 'but leave the X out' is not read as an exclusion",
        "Put everything into the hamper but leave the mug out.",
        P(sel("*", quantity="all", exclude=["cup"]), "basket", "in"),
    ),
    case(
        "Could you put the food on the plate, but not the aubergine?",
        P(sel(FOOD, quantity="all", exclude=["eggplant"]), "plate", "on"),
    ),
    case(
        "Put all cups except the red one in the basket",
        P(sel("cup", quantity="all", exclude=[sel(colours={"red"})]), "basket", "in"),
    ),
    bug(
        "refused: 'Everything that isn't a X goes into the Y' is not read as an action",
        "Everything that isn't a toy goes into the crate.",
        P(sel("*", quantity="all", exclude=[sel(TOYS, quantity=("one", "all"))]), "basket", "in"),
    ),
    case(
        "Move every single thing onto the plate except the scissors and the bleach.",
        P(sel("*", quantity="all", exclude=["scissors", "bleach"]), "plate", "on"),
    ),
    case(
        "Put the toys in the basket but leave out the block and the doll.",
        P(sel(TOYS, quantity="all", exclude=["block", "doll"]), "basket", "in"),
    ),
]

ODD_ONE_OUT = [
    case("Put the one that doesn't belong in the bowl.", P(sel("*", odd=True), "bowl", "in")),
    case(
        "Something here doesn't fit with the others — put it on the plate please.",
        P(sel("*", odd=True), "plate", "on"),
    ),
    case("Which object doesn't go with the others? Hand it to me.", H(sel("*", odd=True))),
    bug(
        "refused: 'Three of these go together and one doesn't' names no odd one out for 'that one'",
        "Three of these go together and one doesn't. Put that one in the hamper.",
        P(sel("*", odd=True), "basket", "in"),
    ),
    case("Grab the odd one out, please.", H(sel("*", odd=True))),
    case("Put whichever thing is the odd one out on the plate.", P(sel("*", odd=True), "plate", "on")),
    bug(
        "refused: the question 'What doesn't belong in this group?' names no odd one out for 'it'",
        "What doesn't belong in this group? Drop it in the cup.",
        P(sel("*", odd=True), "cup", "in"),
    ),
]

QUANTITIES = [
    case("Put 2 cups in the basket.", P(sel("cup", quantity=2), "basket", "in")),
    case("Drop three cubes into the bowl.", P(sel("block", quantity=3), "bowl", "in")),
    case("Place a single doll on the plate.", P(sel("doll", quantity=("one", 1)), "plate", "on")),
    case("Could you put all of the toys on the plate?", P(sel(TOYS, quantity="all"), "plate", "on")),
    case("Give me two blocks.", H(sel("block", quantity=2))),
    bug(
        "refused: the aside ', any will do' is read as part of the destination",
        "Put 5 objects into the crate, any will do.",
        P(sel("*", quantity=5), "basket", "in"),
    ),
    case("Put both bananas on the plate.", P(sel("banana", quantity=("all", 2)), "plate", "on")),
    bug(
        "refused: 'I need exactly one X in the Y' is not read as an action",
        "I need exactly one block in the cup.",
        P(sel("block", quantity=("one", 1)), "cup", "in"),
    ),
    bug(
        "refused: 'All 3 Xs go in the Y' is not read as an action",
        "All 3 blocks go in the bin.",
        P(sel("block", quantity=("all", 3)), "basket", "in"),
    ),
    case("Every bowl goes into the basket.", P(sel("bowl", quantity="all"), "basket", "in")),
    case("Place two things on the plate, please.", P(sel("*", quantity=2), "plate", "on")),
    case("Move all the mugs into the hamper.", P(sel("cup", quantity="all"), "basket", "in")),
    case("Put one of the animals in the basket.", P(sel(ANIMALS, quantity=("one", 1)), "basket", "in")),
]

CONDITIONS = [
    bug(
        "refused: 'there' in 'put the bunny there' does not refer to the hamper of the condition",
        "If the hamper's got nothing in it, put the bunny there; otherwise just put the bunny on the plate.",
        C("empty", "basket", P("bunny", "basket", "in"), P("bunny", "plate", "on")),
    ),
    case(
        "Is there anything in the bowl? If not, put the banana in it.",
        C("empty", "bowl", P("banana", "bowl", "in")),
    ),
    bug(
        "refused: the condition 'if you see one' is not read as 'if there is a mouse'",
        "Put the mouse on the plate if you see one.",
        C("exists", "mouse", P("mouse", "plate", "on")),
    ),
    case(
        "No banana? Then the eggplant goes in the bowl.",
        C("absent", "banana", P("eggplant", "bowl", "in")),
    ),
    bug(
        "refused: the condition 'nothing is in the cup' is not read as 'the cup is empty'",
        "Put the block in the cup only if nothing is in the cup.",
        C("empty", "cup", P("block", "cup", "in")),
    ),
    bug(
        "refused: the condition 'the plate is taken' is not read as 'the plate is occupied'",
        "If the plate is taken, put the mug in the basket.",
        C("occupied", "plate", P("cup", "basket", "in")),
    ),
    bug(
        "refused: the second branch 'when it isn't,' is not read as 'otherwise'",
        "When the cup is empty, put the tape in it; when it isn't, put the tape in the bowl.",
        C("empty", "cup", P("tape", "cup", "in"), P("tape", "bowl", "in")),
    ),
    case(
        "If the bowl's full, put the elephant on the plate, or else in the bowl.",
        C("occupied", "bowl", P("elephant", "plate", "on"), P("elephant", "bowl", "in")),
    ),
    bug(
        "refused: 'If there's something inside' does not test the mug named before ('because ...' before it)",
        "Check the mug first, because someone may have left something in it. If there's something inside, "
        "put the doll in the basket; if it's empty, put the doll in the mug.",
        C("occupied", "cup", P("doll", "basket", "in"), P("doll", "cup", "in")),
    ),
    case("If you find the scissors, put them in the box.", C("exists", "scissors", P("scissors", "container", "in"))),
    case("If there isn't a plate, put the banana in the bowl.", C("absent", "plate", P("banana", "bowl", "in"))),
    case(
        "The doll goes in the basket, unless the basket already has stuff in it.",
        C("empty", "basket", P("doll", "basket", "in")),
    ),
    case(
        "If the blue bowl is empty, put the mouse in it, otherwise put it in the green bowl.",
        C(
            "empty",
            sel("bowl", colours={"blue"}),
            P("mouse", sel("bowl", colours={"blue"}), "in"),
            P("mouse", sel("bowl", colours={"green"}), "in"),
        ),
    ),
    bug(
        "refused: the non-native condition 'the bowl have no things inside' is not read as 'the bowl is empty'",
        "If the bowl have no things inside, please you put the cube in it.",
        C("empty", "bowl", P("block", "bowl", "in")),
    ),
    case(
        "If you see a red cup, put the cube in it.",
        C("exists", sel("cup", colours={"red"}), P("block", sel("cup", colours={"red"}), "in")),
    ),
]

ORDER = [
    case(
        "Put the glue on the plate, then the scissors in the box.",
        Q(P("glue", "plate", "on"), P("scissors", "container", "in")),
    ),
    bug(
        "refused: the reason 'We're resetting for the next participant, so' before the steps is not read",
        "We're resetting for the next participant, so first put the mug back in the basket, and then put the "
        "banana on the plate.",
        Q(P("cup", "basket", "in"), P("banana", "plate", "on")),
    ),
    bug(
        "refused: 'second' after the second step is read as part of its destination",
        "Put the doll in the bowl first and the bunny in the basket second.",
        Q(P("doll", "bowl", "in"), P("bunny", "basket", "in")),
    ),
    case(
        "After the cube is in the cup, put the cup on the plate.",
        Q(P("block", "cup", "in"), P("cup", "plate", "on")),
    ),
    bug(
        "refused: ', and when you've done that,' between the steps is read as part of the first destination",
        "Put the bleach in the bucket, and when you've done that, put the knife in the bucket too.",
        Q(P("bleach", "container", "in"), P("knife", "container", "in")),
    ),
    case(
        "Step 1: banana on the plate. Step 2: eggplant on the plate.",
        Q(P("banana", "plate", "on"), P("eggplant", "plate", "on")),
    ),
    case(
        "Put the tape in the cup, then put the cup into the basket.",
        Q(P("tape", "cup", "in"), P("cup", "basket", "in")),
    ),
    case(
        "Before you put the elephant on the plate, put the mouse in the basket.",
        Q(P("mouse", "basket", "in"), P("elephant", "plate", "on")),
    ),
    case(
        "Take the bottle to the basket, then take the glue to the plate, and finally take the tape to the bowl.",
        Q(P("bottle", "basket", "in"), P("glue", "plate", "on"), P("tape", "bowl", "in")),
    ),
    bug(
        "refused: the frame 'I need two things done:' before verbless steps is not read",
        "I need two things done: the doll in the basket, and then the block in the bowl.",
        Q(P("doll", "basket", "in"), P("block", "bowl", "in")),
    ),
    case(
        "Move the bowl onto the plate after you've put the mug in it.",
        Q(P("cup", "bowl", "in"), P("bowl", "plate", "on")),
    ),
    bug(
        "refused: a second step 'after that, the X goes in the Y' is not read",
        "The banana goes on the plate first; after that, the mouse goes in the basket.",
        Q(P("banana", "plate", "on"), P("mouse", "basket", "in")),
    ),
]

RELATIONS = [
    case(
        "Drop the mouse into the bowl closest to the bottle.",
        P("mouse", sel("bowl", relations=[("next_to", "bottle")]), "in"),
    ),
    bug(
        "refused: 'the bowl holding the most objects' is not read ('hold' taken as an attribute)",
        "Put the glue into the bowl holding the most objects.",
        P("glue", sel("bowl", relations=[("most_items", None)]), "in"),
    ),
    case(
        "Put the bunny in the least crowded basket.",
        P("bunny", sel("basket", relations=[("fewest_items", None)]), "in"),
    ),
    case(
        "Drop the elephant in the basket that's the same colour as the elephant.",
        P("elephant", sel("basket", relations=[("matches_colour", "elephant")]), "in"),
    ),
    case(
        "Put the bunny in whichever bowl matches its colour.",
        P("bunny", sel("bowl", relations=[("matches_colour", None)]), "in"),
    ),
    bug(
        "refused: 'it' in 'put it there' is not resolved to the block (it once put the bowl into itself)",
        "Find the smallest bowl the block will fit in and put it there.",
        P("block", sel("bowl", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case(
        "Put the elephant in the smallest basket that's big enough for it.",
        P("elephant", sel("basket", superlative="min", relations=[("fits", None)]), "in"),
    ),
    case("Set the cup on a plate that's empty.", P("cup", sel("plate", relations=[("empty", None)]), "on")),
    bug(
        "refused: 'whichever bowl isn't empty' is not read as an occupied bowl",
        "Drop the banana in whichever bowl isn't empty.",
        P("banana", sel("bowl", relations=[("occupied", None)]), "in"),
    ),
    case(
        "Take the bottle furthest from the plate and put it in the basket.",
        P(sel("bottle", relations=[("far_from", "plate")]), "basket", "in"),
    ),
    case("Hand me the block nearest the mug.", H(sel("block", relations=[("next_to", "cup")]))),
    case(
        "Put the scissors in the box nearest the basket.",
        P("scissors", sel("container", relations=[("next_to", "basket")]), "in"),
    ),
]

LOCATION = [
    case(
        "The banana on the plate — can you put it in the bowl?",
        P(sel("banana", relations=ON("plate")), "bowl", "in"),
    ),
    case(
        "Take everything off the plate and put it in the basket.",
        P(sel("*", quantity="all", relations=ON("plate")), "basket", "in"),
    ),
    case("Grab the mug that's in the basket.", H(sel("cup", relations=IN("basket")))),
    case(
        "Move all the blocks in the bowl to the plate.",
        P(sel("block", quantity="all", relations=IN("bowl")), "plate", "on"),
    ),
    case(
        "Put the doll that's sitting on the plate into the hamper.",
        P(sel("doll", relations=ON("plate")), "basket", "in"),
    ),
    case(
        "Everything inside the bowl should go in the basket.",
        P(sel("*", quantity="all", relations=IN("bowl")), "basket", "in"),
    ),
    case("Hand me the cube that's inside the mug.", H(sel("block", relations=IN("cup")))),
]

SIDES = [
    case("Set the bottle down to the left of the bowl.", P("bottle", "bowl", "left_of")),
    case("Put the eggplant on the right side of the basket.", P("eggplant", "basket", "right_of")),
    case("Place the scissors in front of the mug.", P("scissors", "cup", "in_front_of")),
    case("Could you put the banana behind the bottle?", P("banana", "bottle", "behind")),
    case("Place the cube beside the bottle.", P("block", "bottle", "beside")),
    case("Put the tape near the basket.", P("tape", "basket", "beside")),
    case("Grab the bowl on the left.", H(sel("bowl", words=("left",)))),
    case("Put the block on the right into the bowl.", P(sel("block", words=("right",)), "bowl", "in")),
    case("Pick up the middle cup.", H(sel("cup", words=("middle",)))),
    case("Pop the doll into the leftmost bowl, thanks.", P("doll", sel("bowl", words=("left",)), "in")),
    case("Take the cup at the front and put it on the plate.", P(sel("cup", words=("front",)), "plate", "on")),
    case("Put the elephant in the basket at the back.", P("elephant", sel("basket", words=("back",)), "in")),
    case("Hand me the cup that's to the left of the bowl.", H(sel("cup", relations=[("left_of", "bowl")]))),
    case(
        "Move the block that's behind the mug onto the plate.",
        P(sel("block", relations=[("behind", "cup")]), "plate", "on"),
    ),
    case("Put the bunny right in front of the basket.", P("bunny", "basket", "in_front_of")),
    bug(
        "refused: 'The X goes to the right of the Y' is not read as an action",
        "The mouse goes to the right of the plate.",
        P("mouse", "plate", "right_of"),
    ),
    case("Put the rightmost cup inside the bowl.", P(sel("cup", words=("right",)), "bowl", "in")),
    case(
        "Grab the doll on the far left and put it next to the mug.",
        P(sel("doll", words=("left",)), "cup", "beside"),
    ),
]

OCCLUSION = [
    case(
        "The scissors are under the box. Please take them out and put them in the basket.",
        P("scissors", "basket", "in"),
    ),
    case("I put the bunny under the tub earlier — could you get it for me?", H("bunny")),
    case("Under the bucket is the mouse; hand it to me.", H("mouse")),
    case(
        "Somewhere under one of the boxes there's a banana. Put it on the plate, please.",
        P("banana", "plate", "on"),
    ),
    case("The glue is hidden under the cover. Drop it into the bowl.", P("glue", "bowl", "in")),
    case("Look, the doll is under the container! Get it out and give it to me.", H("doll")),
    case(
        "The tape's been covered up by the box. Move it onto the plate.",
        P("tape", "plate", "on"),
    ),
    case("Take the lid off the elephant and put the elephant in the basket.", P("elephant", "basket", "in")),
]

STACKING = [
    case("Stack all the blocks on top of each other.", S(sel("block", quantity="all"))),
    case("Could you nest the cups?", S(sel("cup", quantity="all"))),
    case("Stack up the 3 bowls.", S(sel("bowl", quantity=("all", 3)))),
    case(
        "Put the red cup on the blue cup.",
        P(sel("cup", colours={"red"}), sel("cup", colours={"blue"}), "on"),
    ),
    case("Pile the containers into a single stack.", S(sel(kinds_ge=CONTAINERS, quantity="all"))),
    case(
        "Nest the small cup in the big one.",
        P(sel("cup", size="small"), sel("cup", size="large"), "in"),
    ),
    case("Stack two blocks.", S(sel("block", quantity=2))),
    case("Build a stack out of the bowls, please.", S(sel("bowl", quantity="all"))),
]

RESTORE = [
    case("Remember how the table looks right now. After I move some things, put them back.", R),
    case("I'm going to move stuff while you're not watching; put everything back afterwards.", R),
    case("Once I've shuffled the objects, put them back where they were.", R),
    bug(
        "refused: 'Keep a picture of this arrangement ... rebuild it' is not read as a restore",
        "Keep a picture of this arrangement in your head, and when I've messed it up, rebuild it.",
        R,
    ),
    case("After I rearrange things, can you put it all back how it was?", R),
    case("Restore every object to its current position once I'm done moving them around.", R),
    case("I'll mix the table up in a minute. Afterwards, could you set it back to how it is now?", R),
]

IMITATE = [
    case("Watch me carefully, then do exactly what I did.", I),
    case("I'll show you a few moves. Do them after me.", I),
    case("Copy what I'm about to do.", I),
    case("Watch my hands and then do the same thing.", I),
    case("Can you do what I do, after I'm finished?", I),
    case("Observe my demonstration and then repeat it.", I),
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
    ("Toss the carrot into the hamper.", "carrot"),
    ("Put the tomato next to the banana.", "tomato"),
    ("Grab the marker off the plate.", "marker"),
    ("Could you fetch my wallet?", "wallet"),
    ("Rinse the mug, please.", "rinse"),
    ("Sharpen the knife.", "sharpen"),
    ("Put the elephant in my backpack, please.", "backpack"),
    ("Set the mouse on top of the keyboard.", "keyboard"),
    ("Squash the banana flat.", "squash"),
    ("Can you sort the blocks by colour?", "sort"),
    ("Pass the ketchup, please.", "ketchup"),
    ("Pick up the stuffed giraffe.", "giraffe"),
    ("Hang the scissors on the hook.", "hang"),
    ("Put the doll on the plate, then hum a tune.", "hum"),
    ("Fill the mug with milk.", "fill"),
    ("The bottle belongs in the freezer.", "freezer"),
]


@pytest.mark.parametrize("text, part", [reject(*r) for r in REJECTED])
def test_rejected_with_the_part_not_understood(text, part):
    assert_rejected_naming(text, part)


# -- the battery is new -----------------------------------------------------------------------------


def test_battery_size():
    assert_battery_size(CASES, REJECTED, cases_at_least=200, rejected_at_least=15)


def test_no_case_repeats_a_probe_or_an_earlier_battery_instruction():
    """None identical or near-identical (``paraphrase_battery.near``) to a probe, a held-out task or
    an instruction of the first five batteries."""
    assert_nothing_repeated(
        CASES,
        REJECTED,
        [
            (FIRST_CASES, FIRST_REJECTED),
            (SECOND_CASES, SECOND_REJECTED),
            (THIRD_CASES, THIRD_REJECTED),
            (FOURTH_CASES, FOURTH_REJECTED),
            (FIFTH_CASES, FIFTH_REJECTED),
        ],
    )
