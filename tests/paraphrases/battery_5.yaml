name: battery_5
written: "2026-12-14 (944a841): blind, without reading the parser or its wording module, mixing the voices of all earlier batteries in about the fourth's proportions per category; all written before the parser ran on any; fourteen near-repeat drafts reworded first"
at_least: {cases: 194, refuse: 18}  # 200 as written; 3 saucer rows became refusals on 2026-12-20; 1 jar row on 2026-12-21; 2 glass/tumbler/beaker rows on 2026-12-21
cases:
  # ---- pick and place ----
  - text: "mug to the hamper, thanks"
    goal: 'put(cup, in, basket)'
  - text: "Could you put the elephant into the bowl for me, please?"
    goal: 'put(elephant, in, bowl)'
  - text: "Pop the cleaner into the bucket."
    goal: 'put(bleach, in, box)'
  - text: "Please take the knife and lay it down on the plate."
    goal: 'put(knife, on, plate)'
  - text: "I need the scissors in the tub, the kids are coming over and I don't want them lying around."
    goal: 'put(scissors, in, box)'
  - text: "Can you to put the bottle on plate?"
    goal: 'put(bottle, on, plate)'
  - text: "Put please the cube in bowl."
    goal: 'put(block, in, bowl)'
  - text: "I want my elephant! Put him on the plate!"
    goal: 'put(elephant, on, plate)'
  - text: "Can the bunny go in the basket? He's sleepy."
    goal: 'put(bunny, in, basket)'
  - text: "Put the mug in the bowl — sorry, I meant the basket."
    goal: 'put(cup, in, basket)'
  - text: "Put the glue, no, the tape, on the plate."
    goal: 'put(tape, on, plate)'
  - text: "Maybe drop the mouse in the crate?"
    goal: 'put(mouse, in, basket)'
  - text: "I think the banana should probably go in the basin."
    goal: 'put(banana, in, bowl)'
  - text: "Hand me the roll of tape."
    goal: 'hold(tape)'
  - text: "Give me the bleach bottle, carefully."
    goal: 'hold(bleach)'
  - text: "Could I get the aubergine, please?"
    goal: 'hold(eggplant)'
  - text: "Hold on to the mouse for a second."
    goal: 'hold(mouse)'
  - text: "Lift the kitchen knife, please."
    goal: 'hold(knife)'
  - text: "Right, can you grab the figurine and stick it in the bucket for me?"
    goal: 'put(doll, in, box)'
  - text: "Take the elephant and the rabbit and drop them in the bin."
    goal: 'put(all animal, in, basket)'
  - text: "The computer mouse belongs on the plate."
    goal: 'put(mouse, on, plate)'
  - text: "We're testing grasp stability on deformables today, so please place the stuffed bunny in the hamper."
    goal: 'put(bunny, in, basket)'
  - text: "For the next trial, put the glue bottle on the plate, please."
    goal: 'put(glue, on, plate)'
  - text: "Place the shears inside the basin."
    goal: 'put(scissors, in, bowl)'
  - text: "eggplant -> plate, asap"
    goal: 'put(eggplant, on, plate)'
  - text: "Chuck the duct tape in the crate."
    goal: 'put(tape, in, basket)'
  - text: "Hey robot, the knife goes in the box please, it's not safe out."
    goal: 'put(knife, in, box)'
  - text: "Would you pick up the action figure and put it in the bin?"
    goal: 'put(doll, in, basket)'

  # ---- world knowledge ----
  - text: "I'm making ratatouille tonight — put the veg for it on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Something I could munch on, in the bowl please."
    goal: 'put(banana, in, bowl)'
  - text: "Hand me something to snip this thread with."
    goal: 'hold(sharp)'
  - text: "The baby is crawling around, so please get anything poisonous into the crate."
    goal: 'put(one|all bleach, in, basket)'
  - text: "Give me a thing I can drink coffee out of."
    goal: 'hold(drinkware)'
  - text: "I have to wrap a birthday present. What can I use? Hand it to me."
    goal: 'hold(tape)'
    bug: "refused: 'it' in 'Hand it to me' does not reach the thing asked for by 'What can I use?' after the wrapping"
  - text: "I skipped lunch. Put something to eat on the plate."
    goal: 'put(food, on, plate)'
  - text: "Grab me something that plugs into a laptop."
    goal: 'hold(mouse)'
  - text: "Could you put the things my daughter plays with in the toy box?"
    goal: 'put(all toy, in, basket)'
  - text: "Put something you'd clean a bathroom with into the bucket."
    goal: 'put(bleach, in, box)'
  - text: "Which of these is a veggie? Pop it on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Move all the office stuff to the basket."
    goal: 'put(all craft+, in, basket)'
  - text: "Put a cuddly toy in the hamper."
    goal: 'put(soft, in, basket)'
  - text: "Safety first: put everything that could hurt someone in the box."
    goal: 'put(all dangerous, in, box)'
  - text: "I need to stick this label back on. Pass me something sticky."
    goal: 'hold(sticky)'
  - text: "Please put the electronic gadget in the crate."
    goal: 'put(mouse, in, basket)'
  - text: "Hand me the fruit, I'm peckish."
    goal: 'hold(banana)'
  - text: "Pick up the sharp object and put it in the tub."
    goal: 'put(sharp, in, box)'
  - text: "My son wants to play. Put one of his toys on the plate."
    goal: 'put(one|1 toy, on, plate)'
  - text: "Could all the drinkware go in the basket, please?"
    goal: 'put(all drinkware, in, basket)'
  - text: "Get something you'd use for arts and crafts and put it in the bowl."
    goal: 'put(craft, in, bowl)'

  # ---- attributes ----
  - text: "grab the purple cup for me quick"
    goal: 'hold(purple cup)'
  - text: "Put the small pink cup on the large plate."
    goal: 'put(small pink cup, on, large plate)'
  - text: "Could you put the yellow block into the black bowl?"
    goal: 'put(yellow block, in, black bowl)'
  - text: "Give me the large red bowl, please."
    goal: 'hold(large red bowl)'
  - text: "The white mouse goes in the hamper."
    goal: 'put(white mouse, in, basket)'
  - text: "Put the green cube, I mean the blue cube, on the plate."
    goal: 'put(blue block, on, plate)'
  - text: "Drop a yellow or orange cup into the basket."
    goal: 'put(orange|yellow cup, in, basket)'
  - text: "Put the medium-sized bowl on the plate."
    goal: 'put(medium bowl, on, plate)'
  - text: "Put something blue in the mug."
    goal: 'put(blue *, in, cup)'
  - text: "Put the tiny green doll in the big white bowl."
    goal: 'put(small green doll, in, large white bowl)'
  - text: "Grab the grey bottle, not the black one."
    goal: 'hold(grey bottle)'
  - text: "Put the pink elephant in the grey basket."
    goal: 'put(pink elephant, in, grey basket)'
  - text: "Lift the little orange brick."
    goal: 'hold(small orange block)'

  # ---- superlatives ----
  - text: "Move the tiniest bowl to the hamper."
    goal: 'put(smallest bowl, in, basket)'
  - text: "Give me the largest toy, please."
    goal: 'hold(largest toy)'
  - text: "Which animal is the biggest? Hand it to me."
    goal: 'hold(largest animal)'
  - text: "Put the doll in whichever cup is the biggest."
    goal: 'put(doll, in, largest cup)'
  - text: "We're calibrating the gripper on big objects today, so take the biggest thing you can see and set it on the plate."
    goal: 'put(largest *, on, plate)'
  - text: "Drop the smallest block into the largest bowl."
    goal: 'put(smallest block, in, largest bowl)'
  - text: "Out of the blocks, which is the littlest? Put that one in the cup."
    goal: 'put(smallest block, in, cup)'
  - text: "Place the banana in the biggest container on the table."
    goal: 'put(banana, in, largest cup|bowl|basket|box+)'

  # ---- exclusion ----
  - text: "Everything into the basket except the bowl and the cup, please."
    goal: 'put(all * except[bowl, cup], in, basket)'
  - text: "Put all of the toys on the plate apart from the block."
    goal: 'put(all toy except[block], on, plate)'
  - text: "Move every item except the plate into the bin."
    goal: 'put(all * except[plate], in, basket)'
  - text: "I'm packing up for the day, so can you put everything but the knife and the scissors in the basket?"
    goal: 'put(all * except[knife, scissors], in, basket)'
  - text: "All the blocks except the purple one go in the bucket."
    goal: 'put(all block except[purple], in, box)'
  - text: "Put the food in the basket, except the banana."
    goal: 'put(all food except[banana], in, basket)'
  - text: "Put everything apart from the sharp things in the hamper."
    goal: 'put(all * except[one|all sharp], in, basket)'
  - text: "Except for the bleach, put all the things on the table in the crate."
    goal: 'put(all * except[bleach], in, basket)'
  - text: "Don't touch the mug; put all the other stuff on the plate."
    goal: 'put(all * except[cup], on, plate)'
  - text: "put every toy in the bin but not the doll"
    goal: 'put(all toy except[doll], in, basket)'
  - text: "Put every object in the basket, leaving the bottle and the mouse where they are."
    goal: 'put(all * except[bottle, mouse], in, basket)'
    bug: "refused: ', leaving the X and the Y where they are' is read as a second step ('leave ...')"

  # ---- odd one out ----
  - text: "Hand me the one that's different."
    goal: 'hold(odd *)'
  - text: "Which item is the odd one out here? Put it in the basket please."
    goal: 'put(odd *, in, basket)'
  - text: "Take whatever doesn't go with the rest and drop it on the plate."
    goal: 'put(odd *, on, plate)'
  - text: "Spot the item that doesn't belong and hand it over."
    goal: 'hold(odd *)'
  - text: "Find the thing that's out of place and pop it in the cup."
    goal: 'put(odd *, in, cup)'
  - text: "Drop the oddball into the bowl, please."
    goal: 'put(odd *, in, bowl)'
  - text: "Which of these objects is not like the rest? Put it in the hamper."
    goal: 'put(odd *, in, basket)'

  # ---- quantities ----
  - text: "3 blocks into the toy box please"
    goal: 'put(3 block, in, basket)'
  - text: "Could you place two bananas in the bowl?"
    goal: 'put(2 banana, in, bowl)'
  - text: "Put just one of the cups on the plate."
    goal: 'put(one|1 cup, on, plate)'
  - text: "I need 2 items on the plate, any 2."
    goal: 'put(2 *, on, plate)'
    bug: "refused: the repeat ', any 2' after the placement"
  - text: "Put both of the dolls in the basket."
    goal: 'put(all|2 doll, in, basket)'
  - text: "Move all 4 cups onto the plate."
    goal: 'put(all|4 cup, on, plate)'
  - text: "Each of the cubes goes in the bowl."
    goal: 'put(all block, in, bowl)'
  - text: "Grab a couple of animals and put them in the hamper."
    goal: 'put(2 animal, in, basket)'
  - text: "Put three of the toys on the plate."
    goal: 'put(3 toy, on, plate)'
  - text: "Every last block goes in the crate."
    goal: 'put(all block, in, basket)'
  - text: "Hand me one block."
    goal: 'hold(one|1 block)'
  - text: "Place exactly 4 things in the basket."
    goal: 'put(4 *, in, basket)'
  - text: "Put the two bowls on the plate."
    goal: 'put(all|2 bowl, on, plate)'

  # ---- conditions ----
  - text: "If the bowl's empty, put the elephant in it. Otherwise put the elephant in the basket."
    goal: 'if(empty(bowl), put(elephant, in, bowl), put(elephant, in, basket))'
  - text: "Is there a knife? If so, put it in the box please."
    goal: 'if(exists(knife), put(knife, in, box))'
  - text: "If there aren't any bananas, hand me the eggplant."
    goal: 'if(absent(one|all banana), hold(eggplant))'
  - text: "Put the block in the mug, but only if the mug is empty."
    goal: 'if(empty(cup), put(block, in, cup))'
  - text: "If the plate already has something on it, put the doll in the bowl instead."
    goal: 'if(occupied(plate), put(doll, in, bowl))'
  - text: "Unless the cup is empty, leave it and put the bunny on the plate."
    goal: 'if(occupied(cup), put(bunny, on, plate))'
  - text: "The bowl might already be in use from the last run. If it's empty, put the banana in it; if it isn't, put the banana on the plate."
    goal: 'if(empty(bowl), put(banana, in, bowl), put(banana, on, plate))'
  - text: "If you can find a doll, put it in the bowl."
    goal: 'if(exists(doll), put(doll, in, bowl))'
  - text: "if no cup then put the block on the plate"
    goal: 'if(absent(cup), put(block, on, plate))'
  - text: "If bowl have something inside, you put the doll on plate."
    goal: 'if(occupied(bowl), put(doll, on, plate))'
  - text: "Could you check whether the basket's empty and, if it is, put the elephant in it?"
    goal: 'if(empty(basket), put(elephant, in, basket))'
  - text: "Put the bunny on the plate if the plate is clear; if it isn't, put it in the basket."
    goal: 'if(empty(plate), put(bunny, on, plate), put(bunny, in, basket))'
  - text: "If there's a green cup, put the block in it, otherwise in the yellow cup."
    goal: 'if(exists(green cup), put(block, in, green cup), put(block, in, yellow cup))'
  - text: "Provided there's nothing in the cup, put the doll in it."
    goal: 'if(empty(cup), put(doll, in, cup))'
  - text: "If there's no basket on the table, put the doll in the bowl."
    goal: 'if(absent(basket), put(doll, in, bowl))'

  # ---- order ----
  - text: "First the glue in the bowl, then the tape in the basket."
    goal: 'seq(put(glue, in, bowl), put(tape, in, basket))'
  - text: "(1) put the block in the bowl (2) put the bowl in the basket"
    goal: 'seq(put(block, in, bowl), put(bowl, in, basket))'
  - text: "Put the doll on the plate. Afterwards, put the bunny in the basket."
    goal: 'seq(put(doll, on, plate), put(bunny, in, basket))'
  - text: "Before you do anything else, move the mug into the basket; then put the banana on the plate."
    goal: 'seq(put(cup, in, basket), put(banana, on, plate))'
  - text: "Put the eggplant in the bowl after you've moved the banana to the plate."
    goal: 'seq(put(banana, on, plate), put(eggplant, in, bowl))'
  - text: "Drop the block in the cup and then put the cup on the plate, in that order please."
    goal: 'seq(put(block, in, cup), put(cup, on, plate))'
  - text: "We need the bowl in the basket eventually, but first put the doll in the bowl."
    goal: 'seq(put(doll, in, bowl), put(bowl, in, basket))'
    bug: "refused: 'We need the X in the Y eventually, but first ...' is not read"
  - text: "Put the mouse in the basket, then the glue in the basket, then the tape in the basket."
    goal: 'seq(put(mouse, in, basket), put(glue, in, basket), put(tape, in, basket))'
  - text: "Could you put the elephant on the plate and then, when you're done, the bunny in the bowl?"
    goal: 'seq(put(elephant, on, plate), put(bunny, in, bowl))'
  - text: "Take the cup to the plate first. Next, the doll goes into the cup."
    goal: 'seq(put(cup, on, plate), put(doll, in, cup))'
  - text: "Put the bottle in the basket; once it's in, put the cup on the plate."
    goal: 'seq(put(bottle, in, basket), put(cup, on, plate))'
    bug: "refused: 'once it's in,' is read as a step"
  - text: "Start by moving the bleach into the bin, and finish by putting the knife in the box."
    goal: 'seq(put(bleach, in, basket), put(knife, in, box))'

  # ---- relations ----
  - text: "Put the cube in the bowl nearest to the basket."
    goal: 'put(block, in, bowl next_to[basket])'
  - text: "Drop the doll into whichever bowl is farthest from the plate."
    goal: 'put(doll, in, bowl far_from[plate])'
  - text: "Which bowl has the fewest things in it? Put the mouse there."
    goal: 'put(mouse, in, bowl fewest_items)'
  - text: "Put the glue in whichever basket is the fullest."
    goal: 'put(glue, in, basket most_items)'
  - text: "Find the bowl whose colour matches the doll's and put the doll in it."
    goal: 'put(doll, in, bowl matches_colour[doll])'
  - text: "Put the tape in the smallest box that it fits in."
    goal: 'put(tape, in, smallest box fits)'
  - text: "Put the banana in the smallest bowl it can fit into."
    goal: 'put(banana, in, smallest bowl fits)'
  - text: "Put the block on an empty plate."
    goal: 'put(block, on, plate empty)'
  - text: "Drop the cube in one of the non-empty bowls."
    goal: 'put(block, in, bowl occupied)'
  - text: "Take the mug that's closest to the plate and put it in the basket."
    goal: 'put(cup next_to[plate], in, basket)'
  - text: "Pick up the block furthest away from the bowl."
    goal: 'hold(block far_from[bowl])'
  - text: "Put the elephant in the basket with the least in it."
    goal: 'put(elephant, in, basket fewest_items)'

  # ---- location ----
  - text: "Lift the mug out of the hamper and set it on the plate."
    goal: 'put(cup in[basket], on, plate)'
  - text: "Put the block that's in the bowl into the basket."
    goal: 'put(block in[bowl], in, basket)'
  - text: "Move everything in the basket onto the plate."
    goal: 'put(all * in[basket], on, plate)'
  - text: "Hand me the banana that's on the plate."
    goal: 'hold(banana on[plate])'
  - text: "Grab the doll sitting in the bowl and give it to me."
    goal: 'hold(doll in[bowl])'
  - text: "Could you empty the plate into the bowl?"
    goal: 'put(all * on[plate], in, bowl)'
  - text: "All the toys that are in the basket should go on the plate."
    goal: 'put(all toy in[basket], on, plate)'

  # ---- sides ----
  - text: "Put the banana on the left of the plate."
    goal: 'put(banana, left_of, plate)'
  - text: "Place the cup behind the bowl."
    goal: 'put(cup, behind, bowl)'
  - text: "Put the bottle in front of the basket, please."
    goal: 'put(bottle, in_front_of, basket)'
  - text: "Could you set the elephant to the right of the cup?"
    goal: 'put(elephant, right_of, cup)'
  - text: "Drop the mouse next to the plate."
    goal: 'put(mouse, beside, plate)'
  - text: "Leave the glue by the mug, thanks."
    goal: 'put(glue, beside, cup)'
  - text: "Take the cup on the left and put it in the basket."
    goal: 'put(left cup, in, basket)'
  - text: "Grab the rightmost bowl."
    goal: 'hold(right bowl)'
  - text: "Put the doll in the bowl on the far right."
    goal: 'put(doll, in, right bowl)'
  - text: "Hand me the block at the front."
    goal: 'hold(front block)'
  - text: "Move the cup at the very back onto the plate."
    goal: 'put(back cup, on, plate)'
  - text: "Pop the bunny in the middle basket."
    goal: 'put(bunny, in, middle basket)'
  - text: "Put the block that's to the right of the plate in the bowl."
    goal: 'put(block right_of[plate], in, bowl)'
  - text: "Grab the bowl in front of the basket."
    goal: 'hold(bowl in_front_of[basket])'
  - text: "Put the knife to the left-hand side of the box."
    goal: 'put(knife, left_of, box)'
  - text: "Leave the tape just behind the plate."
    goal: 'put(tape, behind, plate)'
  - text: "Put the leftmost block on top of the plate."
    goal: 'put(left block, on, plate)'
  - text: "Move the doll on your left next to the bowl."
    goal: 'put(left doll, beside, bowl)'

  # ---- occlusion ----
  - text: "The cube is under the tub. Can you get it and hand it to me?"
    goal: 'hold(block)'
  - text: "I hid the bunny under the lid; find it and put it on the plate."
    goal: 'put(bunny, on, plate)'
  - text: "There should be a mouse under the box. Put it in the basket, please."
    goal: 'put(mouse, in, basket)'
  - text: "Look under the bucket, the doll is there. Put it in the bowl."
    goal: 'put(doll, in, bowl)'
  - text: "Lift up the box; the glue's underneath. I need the glue."
    goal: 'hold(glue)'
    bug: "refused: the statement 'the glue's underneath' is read as a step"
  - text: "The tape got hidden under the cover. Could you fetch it for me?"
    goal: 'hold(tape)'
  - text: "My elephant is stuck under the box, can you rescue him and put him in the hamper?"
    goal: 'put(elephant, in, basket)'
  - text: "The banana's under the container somewhere, put it on the plate."
    goal: 'put(banana, on, plate)'

  # ---- stacking ----
  - text: "Stack up the bowls, please."
    goal: 'stack(all bowl)'
  - text: "Can you stack these 4 cups?"
    goal: 'stack(all|4 cup)'
  - text: "Put the blue cup on top of the green cup."
    goal: 'put(blue cup, on, green cup)'
  - text: "Build a stack with every bowl on the table."
    goal: 'stack(all bowl)'
    bug: "refused: 'on the table' after 'every bowl' in 'Build a stack with ...'"
  - text: "Stack all the containers into one pile."
    goal: 'stack(all cup|bowl|basket|box+)'
  - text: "Pile the blocks one on top of another."
    goal: 'stack(all block)'
  - text: "Put the small cube on the big cube."
    goal: 'put(small block, on, large block)'
  - text: "Make a tower of two blocks."
    goal: 'stack(2 block)'

  # ---- restore ----
  - text: "Memorize where everything is. When I'm done moving things, put them back."
    goal: 'restore'
  - text: "I'm going to mess the table up. Can you fix it afterwards so it looks like now?"
    goal: 'restore'
    bug: "refused: 'mess the table up ... fix it afterwards so it looks like now' is not read as a restore"
  - text: "Put everything back to its original place once I've finished shuffling."
    goal: 'restore'
  - text: "Note the current layout; after I move things around, restore it."
    goal: 'restore'
  - text: "Once I've rearranged stuff, please undo all my changes."
    goal: 'restore'
  - text: "After I scramble everything, return the table to the way it is now."
    goal: 'restore'
  - text: "Please remember the scene. I'll move a few objects while you look away, then you put them back where they were."
    goal: 'restore'

  # ---- imitate ----
  - text: "Watch what I do, then do it too."
    goal: 'imitate'
  - text: "I'll do a demo; you copy it afterwards."
    goal: 'imitate'
  - text: "Pay attention to my hands and then repeat what they did."
    goal: 'imitate'
  - text: "Can you copy me once I'm done moving things?"
    goal: 'imitate'
  - text: "I'm going to show you some moves. Replicate them exactly."
    goal: 'imitate'
  - text: "Do as I do once I'm finished."
    goal: 'imitate'

refuse:
  # a glass, a tumbler or a beaker is not a cup (OBJECTS.md: a cup or mug; issue 15: a related kind is refused), since 2026-12-21
  - text: "Put the beaker and the flask on the platter."
    names: beaker
  - text: "put the brick in the glass"
    names: glass
  # a jar is not a bottle (OBJECTS.md names no jar; issue 15: a related kind is refused), since 2026-12-21
  - text: "Put the jar into the bucket, then you're done."
    names: jar
  # a saucer is not a plate (OBJECTS.md names no saucer; issue 15: a related kind is refused, not
  # replaced): cases that read it as the plate until 2026-12-20
  - text: "Is it possible to move the doll onto the saucer?"
    names: saucer
  - text: "Put something a vegan could eat on the saucer."
    names: saucer
  - text: "Set the tallest of the mugs on the saucer."
    names: saucer
  - text: "Drop the pen into the glass."
    names: "pen"
  - text: "Hand me the hammer, please."
    names: "hammer"
  - text: "Bake the eggplant."
    names: "bake"
  - text: "Put the doll in the basket and then jump."
    names: "jump"
  - text: "Please feed the rabbit now."
    names: "feed"
  - text: "Could you put the glass in the cupboard?"
    names: glass  # was cupboard: the glass named first is no longer a cup (2026-12-21)
  - text: "Put the doll on the sofa."
    names: "sofa"
  - text: "Hand over my phone charger."
    names: "charger"
  - text: "Scrub the plate clean."
    names: "scrub"
  - text: "Could you grab the headphones?"
    names: "headphone"
  - text: "Set the candle down on the platter."
    names: "candle"
  - text: "Tickle the toy elephant, please!"
    names: "tickle"
  - text: "Drop a coin in the bowl."
    names: "coin"
  - text: "Unscrew the cap on the bottle."
    names: "unscrew"
  - text: "Pass me the sponge, it's by the bowl."
    names: "sponge"
  - text: "Put the bunny next to the lamp."
    names: "lamp"
