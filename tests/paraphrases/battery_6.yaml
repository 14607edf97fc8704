name: battery_6
written: "2026-12-14 (f8a73c9): blind, without reading the parser or its wording module, mixing the voices of the earlier batteries in about the fifth's proportions per category; all written before the parser ran on any; five near-repeat drafts reworded first"
at_least: {cases: 194, refuse: 19}  # 200 as written; 2 saucer rows became refusals on 2026-12-20; 1 jar row on 2026-12-21; 2 glass/tumbler/beaker rows on 2026-12-21; 1 lid row on 2026-12-21
cases:
  # ---- pick and place ----
  - text: "Bunny on the plate."
    goal: 'put(bunny, on, plate)'
  - text: "could you move the glue to the bucket"
    goal: 'put(glue, in, box)'
  - text: "Please place the banana in the basin."
    goal: 'put(banana, in, bowl)'
  - text: "I'd like the scissors on the platter, please."
    goal: 'put(scissors, on, plate)'
  - text: "Robot, take the mug and put it in the crate."
    goal: 'put(cup, in, basket)'
  - text: "Can you pick up the water bottle and put it in the hamper?"
    goal: 'put(bottle, in, basket)'
  - text: "You put the knife inside the tub, please."
    goal: 'put(knife, in, box)'
  - text: "Put bottle in the basket please, is for recycling."
    goal: 'put(bottle, in, basket)'
  - text: "Robot please give me the toy elephant."
    goal: 'hold(elephant)'
  - text: "Mommy says put the rabbit in the toy box."
    goal: 'put(bunny, in, basket)'
  - text: "Can the figurine go on the plate now?"
    goal: 'put(doll, on, plate)'
  - text: "Let's get the eggplant into the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "trial 3: mouse into crate"
    goal: 'put(mouse, in, basket)'
  - text: "I'm clearing up, so the detergent needs to go in the bucket."
    goal: 'put(bleach, in, box)'
  - text: "Put the banana on the plate. Thanks a lot!"
    goal: 'put(banana, on, plate)'
  - text: "Could you please hand me the puppet?"
    goal: 'hold(doll)'
  - text: "Grab the duct tape for me."
    goal: 'hold(tape)'
  - text: "Get the cleaning product, please, and put it in the crate."
    goal: 'put(bleach, in, basket)'
  - text: "Put the knife on the plate — actually, no, put it in the box."
    goal: 'put(knife, in, box)'
  - text: "Put the stuffed bunny in the basket — wait, I meant the elephant."
    goal: 'put(elephant, in, basket)'
  - text: "Move the shears and the knife into the tub."
    goal: 'put(all sharp, in, box)'
  - text: "Put the banana and the aubergine in the bowl."
    goal: 'put(all food, in, bowl)'
  - text: "Take the brick, put it in the mug."
    goal: 'put(block, in, cup)'
  - text: "Would it be possible for you to place the flask on the plate?"
    goal: 'put(bottle, on, plate)'
  - text: "Where's the tape? Hand it to me."
    goal: 'hold(tape)'
  - text: "I need the computer mouse on the plate for the next photo."
    goal: 'put(mouse, on, plate)'
  - text: "Please put the doll in the bowl. Don't drop it!"
    goal: 'put(doll, in, bowl)'
  - text: "Okay robot, next the cube goes in the basin."
    goal: 'put(block, in, bowl)'

  # ---- world knowledge ----
  - text: "I want to cut out some pictures from a magazine. Could you hand me something for that?"
    goal: 'hold(sharp)'
  - text: "Put something a baby could cuddle in the hamper."
    goal: 'put(soft, in, basket)'
    bug: "refused: 'could' in the description 'something a baby could cuddle' is an unknown word"
  - text: "Pass me the thing I use with my laptop."
    goal: 'hold(mouse)'
  - text: "Put anything that's dangerous for kids in the bucket."
    goal: 'put(one|all dangerous, in, box)'
  - text: "Grab me something I can wash the counter with."
    goal: 'hold(bleach)'
  - text: "Put what I'd need for a vegetable soup in the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "I broke a vase. Can you pass me something to fix it?"
    goal: 'hold(sticky)'
  - text: "Put the thing you'd plug into a computer in the basket."
    goal: 'put(mouse, in, basket)'
  - text: "Pass me something to seal an envelope."
    goal: 'hold(tape)'
  - text: "Put all the stuff a kid could play with on the platter."
    goal: 'put(all toy, on, plate)'
  - text: "Could you put every animal toy in the crate?"
    goal: 'put(all animal, in, basket)'
  - text: "Anything toxic goes in the bucket."
    goal: 'put(one|all bleach, in, box)'
  - text: "Put something sweet to snack on in the bowl."
    goal: 'put(banana, in, bowl)'
  - text: "Hand me something I can drink water from."
    goal: 'hold(drinkware)'
  - text: "The electronic thing should go in the crate."
    goal: 'put(mouse, in, basket)'
  - text: "Put away anything sharp in the box so nobody cuts themselves."
    goal: 'put(one|all sharp, in, box)'
    bug: "refused: 'Put away' is read with 'away' as an attribute (and the reason 'so nobody cuts themselves' after it)"
  - text: "My niece is visiting; please put her toys in the hamper."
    goal: 'put(all toy, in, basket)'
  - text: "Put the cutting tools in the tub."
    goal: 'put(all sharp, in, box)'
  - text: "Could you hand me something pointy? I need to poke a hole in this box."
    goal: 'hold(sharp)'
  - text: "Give me a stuffed animal."
    goal: 'hold(animal)'
  - text: "Put the hazardous chemicals in the bin."
    goal: 'put(one|all bleach, in, basket)'

  # ---- attributes ----
  - text: "Put the green mug on the pink plate."
    goal: 'put(green cup, on, pink plate)'
  - text: "Hand me the brown block."
    goal: 'hold(brown block)'
  - text: "I want the big yellow bowl in the basket."
    goal: 'put(large yellow bowl, in, basket)'
  - text: "Can you grab the small black bottle?"
    goal: 'hold(small black bottle)'
  - text: "Move the grey elephant onto the blue plate."
    goal: 'put(grey elephant, on, blue plate)'
  - text: "Put the red bunny in the purple bowl, please."
    goal: 'put(red bunny, in, purple bowl)'
  - text: "put the small orange cup in the big bowl"
    goal: 'put(small orange cup, in, large bowl)'
  - text: "The blue doll — put it in the yellow basket."
    goal: 'put(blue doll, in, yellow basket)'
  - text: "Grab a pink or white bowl."
    goal: 'hold(pink|white bowl)'
  - text: "Set the medium-sized mug down on the plate."
    goal: 'put(medium cup, on, plate)'
  - text: "Pass me any green object."
    goal: 'hold(green *)'
  - text: "Put the yellow banana on the plate, not the green one."
    goal: 'put(yellow banana, on, plate)'
  - text: "We're testing colour recognition, so please put the purple block in the white bowl."
    goal: 'put(purple block, in, white bowl)'

  # ---- superlatives ----
  - text: "Grab the biggest of the mugs for me."
    goal: 'hold(largest cup)'
  - text: "Put the smallest doll in the mug."
    goal: 'put(smallest doll, in, cup)'
  - text: "The elephant goes in the biggest basket."
    goal: 'put(elephant, in, largest basket)'
  - text: "Could you hand me the tiniest block, please?"
    goal: 'hold(smallest block)'
  - text: "I want the biggest bunny!"
    goal: 'hold(largest bunny)'
  - text: "Of the bottles, put the tallest one in the basket."
    goal: 'put(largest bottle, in, basket)'
  - text: "put the smallest item in the largest bowl"
    goal: 'put(smallest *, in, largest bowl)'
  - text: "Put the smallest toy in the biggest cup."
    goal: 'put(smallest toy, in, largest cup)'
  - text: "The bowl that's the smallest — put it on the plate."
    goal: 'put(smallest bowl, on, plate)'

  # ---- exclusion ----
  - text: "Put everything except the glue in the bucket."
    goal: 'put(all * except[glue], in, box)'
  - text: "All the toys on the plate, but not the bunny."
    goal: 'put(all toy except[bunny], on, plate)'
  - text: "Please put everything in the crate, except the plate and the bowl."
    goal: 'put(all * except[plate, bowl], in, basket)'
  - text: "Put all the animals in the basket except the elephant."
    goal: 'put(all animal except[elephant], in, basket)'
  - text: "Except for the white block, all the blocks go on the plate."
    goal: 'put(all block except[white block], on, plate)'
    bug: "refused: a fronted 'Except for the X,' before 'all the Ys go on the Z' is not read"
  - text: "Put everything into the hamper but leave the mug out."
    goal: 'put(all * except[cup], in, basket)'
  - text: "Could you put the food on the plate, but not the aubergine?"
    goal: 'put(all food except[eggplant], on, plate)'
  - text: "Put all cups except the red one in the basket"
    goal: 'put(all cup except[red], in, basket)'
  - text: "Everything that isn't a toy goes into the crate."
    goal: 'put(all * except[one|all toy], in, basket)'
  - text: "Move every single thing onto the plate except the scissors and the bleach."
    goal: 'put(all * except[scissors, bleach], on, plate)'
  - text: "Put the toys in the basket but leave out the block and the doll."
    goal: 'put(all toy except[block, doll], in, basket)'

  # ---- odd one out ----
  - text: "Put the one that doesn't belong in the bowl."
    goal: 'put(odd *, in, bowl)'
  - text: "Something here doesn't fit with the others — put it on the plate please."
    goal: 'put(odd *, on, plate)'
  - text: "Which object doesn't go with the others? Hand it to me."
    goal: 'hold(odd *)'
  - text: "Three of these go together and one doesn't. Put that one in the hamper."
    goal: 'put(odd *, in, basket)'
    bug: "refused: 'Three of these go together and one doesn't' names no odd one out for 'that one'"
  - text: "Grab the odd one out, please."
    goal: 'hold(odd *)'
  - text: "Put whichever thing is the odd one out on the plate."
    goal: 'put(odd *, on, plate)'
  - text: "What doesn't belong in this group? Drop it in the cup."
    goal: 'put(odd *, in, cup)'

  # ---- quantities ----
  - text: "Put 2 cups in the basket."
    goal: 'put(2 cup, in, basket)'
  - text: "Drop three cubes into the bowl."
    goal: 'put(3 block, in, bowl)'
  - text: "Place a single doll on the plate."
    goal: 'put(one|1 doll, on, plate)'
  - text: "Could you put all of the toys on the plate?"
    goal: 'put(all toy, on, plate)'
  - text: "Give me two blocks."
    goal: 'hold(2 block)'
  - text: "Put 5 objects into the crate, any will do."
    goal: 'put(5 *, in, basket)'
  - text: "Put both bananas on the plate."
    goal: 'put(all|2 banana, on, plate)'
  - text: "I need exactly one block in the cup."
    goal: 'put(one|1 block, in, cup)'
  - text: "All 3 blocks go in the bin."
    goal: 'put(all|3 block, in, basket)'
  - text: "Every bowl goes into the basket."
    goal: 'put(all bowl, in, basket)'
  - text: "Place two things on the plate, please."
    goal: 'put(2 *, on, plate)'
  - text: "Move all the mugs into the hamper."
    goal: 'put(all cup, in, basket)'
  - text: "Put one of the animals in the basket."
    goal: 'put(one|1 animal, in, basket)'

  # ---- conditions ----
  - text: "If the hamper's got nothing in it, put the bunny there; otherwise just put the bunny on the plate."
    goal: 'if(empty(basket), put(bunny, in, basket), put(bunny, on, plate))'
  - text: "Is there anything in the bowl? If not, put the banana in it."
    goal: 'if(empty(bowl), put(banana, in, bowl))'
  - text: "Put the mouse on the plate if you see one."
    goal: 'if(exists(mouse), put(mouse, on, plate))'
    bug: "refused: the condition 'if you see one' is not read as 'if there is a mouse'"
  - text: "No banana? Then the eggplant goes in the bowl."
    goal: 'if(absent(banana), put(eggplant, in, bowl))'
  - text: "Put the block in the cup only if nothing is in the cup."
    goal: 'if(empty(cup), put(block, in, cup))'
  - text: "If the plate is taken, put the mug in the basket."
    goal: 'if(occupied(plate), put(cup, in, basket))'
  - text: "When the cup is empty, put the tape in it; when it isn't, put the tape in the bowl."
    goal: 'if(empty(cup), put(tape, in, cup), put(tape, in, bowl))'
    bug: "refused: the second branch 'when it isn't,' is not read as 'otherwise'"
  - text: "If the bowl's full, put the elephant on the plate, or else in the bowl."
    goal: 'if(occupied(bowl), put(elephant, on, plate), put(elephant, in, bowl))'
  - text: "Check the mug first, because someone may have left something in it. If there's something inside, put the doll in the basket; if it's empty, put the doll in the mug."
    goal: 'if(occupied(cup), put(doll, in, basket), put(doll, in, cup))'
    bug: "refused: 'If there's something inside' does not test the mug named before ('because ...' before it)"
  - text: "If you find the scissors, put them in the box."
    goal: 'if(exists(scissors), put(scissors, in, box))'
  - text: "If there isn't a plate, put the banana in the bowl."
    goal: 'if(absent(plate), put(banana, in, bowl))'
  - text: "The doll goes in the basket, unless the basket already has stuff in it."
    goal: 'if(empty(basket), put(doll, in, basket))'
  - text: "If the blue bowl is empty, put the mouse in it, otherwise put it in the green bowl."
    goal: 'if(empty(blue bowl), put(mouse, in, blue bowl), put(mouse, in, green bowl))'
  - text: "If the bowl have no things inside, please you put the cube in it."
    goal: 'if(empty(bowl), put(block, in, bowl))'
    bug: "refused: the non-native condition 'the bowl have no things inside' is not read as 'the bowl is empty'"
  - text: "If you see a red cup, put the cube in it."
    goal: 'if(exists(red cup), put(block, in, red cup))'

  # ---- order ----
  - text: "Put the glue on the plate, then the scissors in the box."
    goal: 'seq(put(glue, on, plate), put(scissors, in, box))'
  - text: "We're resetting for the next participant, so first put the mug back in the basket, and then put the banana on the plate."
    goal: 'seq(put(cup, in, basket), put(banana, on, plate))'
    bug: "refused: the reason 'We're resetting for the next participant, so' before the steps is not read"
  - text: "Put the doll in the bowl first and the bunny in the basket second."
    goal: 'seq(put(doll, in, bowl), put(bunny, in, basket))'
    bug: "refused: 'second' after the second step is read as part of its destination"
  - text: "After the cube is in the cup, put the cup on the plate."
    goal: 'seq(put(block, in, cup), put(cup, on, plate))'
  - text: "Put the bleach in the bucket, and when you've done that, put the knife in the bucket too."
    goal: 'seq(put(bleach, in, box), put(knife, in, box))'
  - text: "Step 1: banana on the plate. Step 2: eggplant on the plate."
    goal: 'seq(put(banana, on, plate), put(eggplant, on, plate))'
  - text: "Put the tape in the cup, then put the cup into the basket."
    goal: 'seq(put(tape, in, cup), put(cup, in, basket))'
  - text: "Before you put the elephant on the plate, put the mouse in the basket."
    goal: 'seq(put(mouse, in, basket), put(elephant, on, plate))'
  - text: "Take the bottle to the basket, then take the glue to the plate, and finally take the tape to the bowl."
    goal: 'seq(put(bottle, in, basket), put(glue, on, plate), put(tape, in, bowl))'
  - text: "I need two things done: the doll in the basket, and then the block in the bowl."
    goal: 'seq(put(doll, in, basket), put(block, in, bowl))'
  - text: "Move the bowl onto the plate after you've put the mug in it."
    goal: 'seq(put(cup, in, bowl), put(bowl, on, plate))'
  - text: "The banana goes on the plate first; after that, the mouse goes in the basket."
    goal: 'seq(put(banana, on, plate), put(mouse, in, basket))'
    bug: "refused: a second step 'after that, the X goes in the Y' is not read"

  # ---- relations ----
  - text: "Drop the mouse into the bowl closest to the bottle."
    goal: 'put(mouse, in, bowl next_to[bottle])'
  - text: "Put the glue into the bowl holding the most objects."
    goal: 'put(glue, in, bowl most_items)'
    bug: "refused: 'the bowl holding the most objects' is not read ('hold' taken as an attribute)"
  - text: "Put the bunny in the least crowded basket."
    goal: 'put(bunny, in, basket fewest_items)'
  - text: "Drop the elephant in the basket that's the same colour as the elephant."
    goal: 'put(elephant, in, basket matches_colour[elephant])'
  - text: "Put the bunny in whichever bowl matches its colour."
    goal: 'put(bunny, in, bowl matches_colour)'
  - text: "Find the smallest bowl the block will fit in and put it there."
    goal: 'put(block, in, smallest bowl fits)'
    bug: "refused: 'it' in 'put it there' is not resolved to the block (it once put the bowl into itself)"
  - text: "Put the elephant in the smallest basket that's big enough for it."
    goal: 'put(elephant, in, smallest basket fits)'
  - text: "Set the cup on a plate that's empty."
    goal: 'put(cup, on, plate empty)'
  - text: "Drop the banana in whichever bowl isn't empty."
    goal: 'put(banana, in, bowl occupied)'
    bug: "refused: 'whichever bowl isn't empty' is not read as an occupied bowl"
  - text: "Take the bottle furthest from the plate and put it in the basket."
    goal: 'put(bottle far_from[plate], in, basket)'
  - text: "Hand me the block nearest the mug."
    goal: 'hold(block next_to[cup])'
  - text: "Put the scissors in the box nearest the basket."
    goal: 'put(scissors, in, box next_to[basket])'

  # ---- location ----
  - text: "The banana on the plate — can you put it in the bowl?"
    goal: 'put(banana on[plate], in, bowl)'
  - text: "Take everything off the plate and put it in the basket."
    goal: 'put(all * on[plate], in, basket)'
  - text: "Grab the mug that's in the basket."
    goal: 'hold(cup in[basket])'
  - text: "Move all the blocks in the bowl to the plate."
    goal: 'put(all block in[bowl], on, plate)'
  - text: "Put the doll that's sitting on the plate into the hamper."
    goal: 'put(doll on[plate], in, basket)'
  - text: "Everything inside the bowl should go in the basket."
    goal: 'put(all * in[bowl], in, basket)'
  - text: "Hand me the cube that's inside the mug."
    goal: 'hold(block in[cup])'

  # ---- sides ----
  - text: "Set the bottle down to the left of the bowl."
    goal: 'put(bottle, left_of, bowl)'
  - text: "Put the eggplant on the right side of the basket."
    goal: 'put(eggplant, right_of, basket)'
  - text: "Place the scissors in front of the mug."
    goal: 'put(scissors, in_front_of, cup)'
  - text: "Could you put the banana behind the bottle?"
    goal: 'put(banana, behind, bottle)'
  - text: "Place the cube beside the bottle."
    goal: 'put(block, beside, bottle)'
  - text: "Put the tape near the basket."
    goal: 'put(tape, beside, basket)'
  - text: "Grab the bowl on the left."
    goal: 'hold(left bowl)'
  - text: "Put the block on the right into the bowl."
    goal: 'put(right block, in, bowl)'
  - text: "Pick up the middle cup."
    goal: 'hold(middle cup)'
  - text: "Pop the doll into the leftmost bowl, thanks."
    goal: 'put(doll, in, left bowl)'
  - text: "Take the cup at the front and put it on the plate."
    goal: 'put(front cup, on, plate)'
  - text: "Put the elephant in the basket at the back."
    goal: 'put(elephant, in, back basket)'
  - text: "Hand me the cup that's to the left of the bowl."
    goal: 'hold(cup left_of[bowl])'
  - text: "Move the block that's behind the mug onto the plate."
    goal: 'put(block behind[cup], on, plate)'
  - text: "Put the bunny right in front of the basket."
    goal: 'put(bunny, in_front_of, basket)'
  - text: "The mouse goes to the right of the plate."
    goal: 'put(mouse, right_of, plate)'
  - text: "Put the rightmost cup inside the bowl."
    goal: 'put(right cup, in, bowl)'
  - text: "Grab the doll on the far left and put it next to the mug."
    goal: 'put(left doll, beside, cup)'

  # ---- occlusion ----
  - text: "The scissors are under the box. Please take them out and put them in the basket."
    goal: 'put(scissors, in, basket)'
  - text: "I put the bunny under the tub earlier — could you get it for me?"
    goal: 'hold(bunny)'
  - text: "Under the bucket is the mouse; hand it to me."
    goal: 'hold(mouse)'
  - text: "Somewhere under one of the boxes there's a banana. Put it on the plate, please."
    goal: 'put(banana, on, plate)'
  - text: "The glue is hidden under the cover. Drop it into the bowl."
    goal: 'put(glue, in, bowl)'
  - text: "Look, the doll is under the container! Get it out and give it to me."
    goal: 'hold(doll)'
  - text: "The tape's been covered up by the box. Move it onto the plate."
    goal: 'put(tape, on, plate)'

  # ---- stacking ----
  - text: "Stack all the blocks on top of each other."
    goal: 'stack(all block)'
  - text: "Could you nest the cups?"
    goal: 'stack(all cup)'
  - text: "Stack up the 3 bowls."
    goal: 'stack(all|3 bowl)'
  - text: "Put the red cup on the blue cup."
    goal: 'put(red cup, on, blue cup)'
  - text: "Pile the containers into a single stack."
    goal: 'stack(all cup|bowl|basket|box+)'
  - text: "Nest the small cup in the big one."
    goal: 'put(small cup, in, large cup)'
  - text: "Stack two blocks."
    goal: 'stack(2 block)'
  - text: "Build a stack out of the bowls, please."
    goal: 'stack(all bowl)'

  # ---- restore ----
  - text: "Remember how the table looks right now. After I move some things, put them back."
    goal: 'restore'
  - text: "I'm going to move stuff while you're not watching; put everything back afterwards."
    goal: 'restore'
  - text: "Once I've shuffled the objects, put them back where they were."
    goal: 'restore'
  - text: "Keep a picture of this arrangement in your head, and when I've messed it up, rebuild it."
    goal: 'restore'
    bug: "refused: 'Keep a picture of this arrangement ... rebuild it' is not read as a restore"
  - text: "After I rearrange things, can you put it all back how it was?"
    goal: 'restore'
  - text: "Restore every object to its current position once I'm done moving them around."
    goal: 'restore'
  - text: "I'll mix the table up in a minute. Afterwards, could you set it back to how it is now?"
    goal: 'restore'

  # ---- imitate ----
  - text: "Watch me carefully, then do exactly what I did."
    goal: 'imitate'
  - text: "I'll show you a few moves. Do them after me."
    goal: 'imitate'
  - text: "Copy what I'm about to do."
    goal: 'imitate'
  - text: "Watch my hands and then do the same thing."
    goal: 'imitate'
  - text: "Can you do what I do, after I'm finished?"
    goal: 'imitate'
  - text: "Observe my demonstration and then repeat it."
    goal: 'imitate'

refuse:
  # a case until 2026-12-21: OBJECTS.md has no lid (the knowledge file had it as a word for the box); refused since
  - text: "Take the lid off the elephant and put the elephant in the basket."
    names: lid
  # a glass, a tumbler or a beaker is not a cup (OBJECTS.md: a cup or mug; issue 15: a related kind is refused), since 2026-12-21
  - text: "Put the tumbler in the bowl, would you?"
    names: tumbler
  - text: "Hmm, put the glass in the basket, I guess."
    names: glass
  # a jar is not a bottle (OBJECTS.md names no jar; issue 15: a related kind is refused), since 2026-12-21
  - text: "Hold the jar for me, please."
    names: jar
  # a saucer is not a plate (OBJECTS.md names no saucer; issue 15: a related kind is refused, not
  # replaced): cases that read it as the plate until 2026-12-20
  - text: "Please move the adhesive onto the saucer."
    names: saucer
  - text: "Put a piece of fruit on the saucer."
    names: saucer
  - text: "Toss the carrot into the hamper."
    names: "carrot"
  - text: "Put the tomato next to the banana."
    names: "tomato"
  - text: "Grab the marker off the plate."
    names: "marker"
  - text: "Could you fetch my wallet?"
    names: "wallet"
  - text: "Rinse the mug, please."
    names: "rinse"
  - text: "Sharpen the knife."
    names: "sharpen"
  - text: "Put the elephant in my backpack, please."
    names: "backpack"
  - text: "Set the mouse on top of the keyboard."
    names: "keyboard"
  - text: "Squash the banana flat."
    names: "squash"
  - text: "Can you sort the blocks by colour?"
    names: "sort"
  - text: "Pass the ketchup, please."
    names: "ketchup"
  - text: "Pick up the stuffed giraffe."
    names: "giraffe"
  - text: "Hang the scissors on the hook."
    names: "hang"
  - text: "Put the doll on the plate, then hum a tune."
    names: "hum"
  - text: "Fill the mug with milk."
    names: "fill"
  - text: "The bottle belongs in the freezer."
    names: "freezer"
