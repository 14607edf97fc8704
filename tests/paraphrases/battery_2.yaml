name: battery_2
written: "2026-12-13 (cb302e1): blind, new instructions in the voices of different users (terse, chatty, non-native, multi-clause, British and American spelling, the knowledge file's synonyms), each goal written before the parser was run on any of them"
at_least: {cases: 118, refuse: 12}  # 1 jar row became a refusal on 2026-12-21; 1 glass/tumbler/beaker row on 2026-12-21
cases:
  # ---- pick and place ----
  - text: "doll in the bowl please"
    goal: 'put(doll, in, bowl)'
  - text: "pls put the banana on the plate thx"
    goal: 'put(banana, on, plate)'
  - text: "Could you kindly place the rabbit into the bin?"
    goal: 'put(bunny, in, basket)'
  - text: "Pop the shears in the tub."
    goal: 'put(scissors, in, box)'
  - text: "Chuck the cube in the basin."
    goal: 'put(block, in, bowl)'
  - text: "Place the detergent into the crate."
    goal: 'put(bleach, in, basket)'
  - text: "Please could you put the flask on the plate."
    goal: 'put(bottle, on, plate)'
  - text: "Put the action figure into the hamper."
    goal: 'put(doll, in, basket)'
  - text: "I want the stuffed elephant in the basket."
    goal: 'put(elephant, in, basket)'
  - text: "Pick the duct tape up and put it in the bucket."
    goal: 'put(tape, in, box)'
  - text: "Take the adhesive and leave it on the plate."
    goal: 'put(glue, on, plate)'
  - text: "Grab the blade."
    goal: 'hold(knife)'
  - text: "Lift up the cleaner bottle."
    goal: 'hold(bleach)'
  - text: "Pick up the plantain and place it in the bowl."
    goal: 'put(banana, in, bowl)'
  - text: "Put the eggplant down on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Please to put the doll inside of bowl."
    goal: 'put(doll, in, bowl)'
  - text: "You take knife and put in box."
    goal: 'put(knife, in, box)'
  - text: "Robot, the mouse, put it in the basket please."
    goal: 'put(mouse, in, basket)'
  - text: "Drop the puppet into the crate."
    goal: 'put(doll, in, basket)'
  - text: "Grab hold of the computer mouse."
    goal: 'hold(mouse)'
  - text: "Move the mug off the plate and into the bowl."
    goal: 'put(cup on[plate], in, bowl)'
  - text: "Set the bottle down inside the basket."
    goal: 'put(bottle, in, basket)'
  - text: "Hey, would you be able to put the bunny on the plate for me?"
    goal: 'put(bunny, on, plate)'
  - text: "The mouse should go in the tub."
    goal: 'put(mouse, in, box)'
  - text: "Deposit the brick in the cup."
    goal: 'put(block, in, cup)'
  - text: "Bring the tape over to the plate."
    goal: 'put(tape, on, plate)'
  - text: "Put the plush bunny and the toy elephant in the hamper."
    goal: 'put(all animal, in, basket)'
  - text: "Hi! Um, could you maybe grab the bunny for me? Thanks so much!"
    goal: 'hold(bunny)'
  - text: "Please you take the banana and put on plate."
    goal: 'put(banana, on, plate)'
  - text: "Put doll into basket, please."
    goal: 'put(doll, in, basket)'

  # ---- world knowledge ----
  - text: "I need to cut some string, hand me something for that."
    goal: 'hold(sharp)'
  - text: "Something to drink out of, put it on the plate."
    goal: 'put(drinkware, on, plate)'
  - text: "Put something you could use to disinfect the counter into the bin."
    goal: 'put(bleach, in, basket)'
  - text: "Pick up the thing a child would cuddle at bedtime."
    goal: 'hold(soft)'
  - text: "Put something healthy to eat in the bowl."
    goal: 'put(food, in, bowl)'
  - text: "Grab the fruit."
    goal: 'hold(banana)'
  - text: "Put a veggie on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Toss every stuffed animal into the hamper."
    goal: 'put(all animal, in, basket)'
  - text: "Put something you'd make a stew with in the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "Could you hand me something to stick two pieces of paper together?"
    goal: 'hold(sticky)'
  - text: "Get the thing that runs on electricity."
    goal: 'hold(mouse)'
  # corrected after the first run: "the container" names the kind or the category (box+: at least the box)
  - text: "Put all the hazardous stuff in the container."
    goal: 'put(all dangerous, in, box+)'
  - text: "Put the chemical in the bin."
    goal: 'put(bleach, in, basket)'
  - text: "Grab something you'd wrap a present with."
    goal: 'hold(tape)'
  - text: "Put the thing I'd click with on the plate."
    goal: 'put(mouse, on, plate)'
  - text: "Move something vegan to the plate."
    goal: 'put(food, on, plate)'
  - text: "Grab something pointy."
    goal: 'hold(sharp)'
  - text: "Put a toy animal on the plate."
    goal: 'put(animal, on, plate)'
  - text: "Fetch something to clean with and put it in the bucket."
    goal: 'put(bleach, in, box)'
  - text: "Give me something I could fix a broken toy with."
    goal: 'hold(sticky)'
  - text: "If there's anything sharp on the table, put it in the box."
    goal: 'if(exists(sharp), put(sharp, in, box))'
  - text: "Put the food in the bowl but keep the knife out of it."
    goal: 'put(all food, in, bowl, keep_out=knife)'
  - text: "Put all the toys in the basket, and make sure nothing dangerous ends up in there."
    goal: 'put(all toy, in, basket, keep_out=one|all dangerous)'

  # ---- attributes ----
  - text: "Put the crimson cup on the plate."
    goal: 'put(red cup, on, plate)'
  - text: "Grab the violet aubergine."
    goal: 'hold(purple eggplant)'
  - text: "Place the grey mouse in the basket."
    goal: 'put(grey mouse, in, basket)'
  - text: "Drop the wee yellow block in the huge bowl."
    goal: 'put(small yellow block, in, large bowl)'
  - text: "Set the black bottle onto the platter."
    goal: 'put(black bottle, on, plate)'
  - text: "Put the white mug in the navy bowl."
    goal: 'put(white cup, in, blue bowl)'
  - text: "Take the orange or the yellow block and put it in the cup."
    goal: 'put(orange|yellow block, in, cup)'
  - text: "Put the pink bunny on the large plate."
    goal: 'put(pink bunny, on, large plate)'
  - text: "Pick up the small bowl and put it in the large basket."
    goal: 'put(small bowl, in, large basket)'
  - text: "Grab the red thing."
    goal: 'hold(red *)'
  - text: "Put the big doll in the basket."
    goal: 'put(large doll, in, basket)'
  - text: "Put a blue object on the plate."
    goal: 'put(blue *, on, plate)'
  - text: "Put the brown block, sorry, the white block in the cup."
    goal: 'put(white block, in, cup)'

  # ---- superlatives ----
  - text: "Of all the blocks, pick the biggest one."
    goal: 'hold(largest block)'
  - text: "Put the shortest bottle in the basket."
    goal: 'put(smallest bottle, in, basket)'
  - text: "Move the largest of the toys into the hamper."
    goal: 'put(largest toy, in, basket)'
  - text: "Which is the biggest bowl? Put the banana in it."
    goal: 'put(banana, in, largest bowl)'
  - text: "Put the doll into whichever bowl is largest."
    goal: 'put(doll, in, largest bowl)'
  - text: "Put the smallest block on top of the biggest block."
    goal: 'put(smallest block, on, largest block)'
  - text: "Give me the littlest animal."
    goal: 'hold(smallest animal)'
  - text: "Place the block in the smallest cup."
    goal: 'put(block, in, smallest cup)'
  - text: "Grab the smallest item and drop it in the mug."
    goal: 'put(smallest *, in, cup)'

  # ---- exclusion ----
  - text: "Put everything except for the knife and the bleach in the basket."
    goal: 'put(all * except[knife, bleach], in, basket)'
  - text: "Put all the toys into the basket apart from the elephant."
    goal: 'put(all toy except[elephant], in, basket)'
  - text: "Everything but the mouse goes on the plate."
    goal: 'put(all * except[mouse], on, plate)'
  - text: "Move all items, save for the cup, into the bin."
    goal: 'put(all * except[cup], in, basket)'
  - text: "Put every block besides the green one in the bowl."
    goal: 'put(all block except[green], in, bowl)'
  - text: "Not the banana: put all the other food on the plate."
    goal: 'put(all food except[banana], on, plate)'
  - text: "Put all the objects in the basket, leaving out the scissors."
    goal: 'put(all * except[scissors], in, basket)'
  - text: "Clear everything off the table into the basket except the plate."
    goal: 'put(all * except[plate], in, basket)'
  - text: "Put all the toys but the doll and the bunny in the basket."
    goal: 'put(all toy except[doll, bunny], in, basket)'
  - text: "Put everything that isn't sharp in the bowl."
    goal: 'put(all * except[one|all sharp], in, bowl)'
  - text: "Every things except knife put into box."
    goal: 'put(all * except[knife], in, box)'

  # ---- odd one out ----
  - text: "One of these things is not like the others, put that one in the basket."
    goal: 'put(odd *, in, basket)'
  - text: "Grab the misfit and set it down in the bowl."
    goal: 'put(odd *, in, bowl)'
  - text: "Which object is out of place here? Move it into the bowl."
    goal: 'put(odd *, in, bowl)'
  - text: "Find the item that doesn't fit with the rest and hand it to me."
    goal: 'hold(odd *)'
  - text: "Put the one that's not like the others in the cup."
    goal: 'put(odd *, in, cup)'
  - text: "There's an odd one out among these objects; drop it in the basket."
    goal: 'put(odd *, in, basket)'
  - text: "Pick out whichever thing is unlike the rest."
    goal: 'hold(odd *)'

  # ---- quantities ----
  - text: "Put 3 cubes into the hamper."
    goal: 'put(3 block, in, basket)'
  - text: "Put a pair of blocks in the bowl."
    goal: 'put(2 block, in, bowl)'
  - text: "Place one cup on the plate."
    goal: 'put(one|1 cup, on, plate)'
  - text: "Put all of the bananas in the bowl."
    goal: 'put(all banana, in, bowl)'
  - text: "Put five things in the basket."
    goal: 'put(5 *, in, basket)'
  - text: "Grab two toys and drop them in the hamper."
    goal: 'put(2 toy, in, basket)'
  - text: "Put every single cup in the basket."
    goal: 'put(all cup, in, basket)'
  - text: "Put any two objects on the plate."
    goal: 'put(2 *, on, plate)'
  - text: "Put all four blocks in the basket."
    goal: 'put(all|4 block, in, basket)'
  - text: "Place one of the dolls in the bowl."
    goal: 'put(doll, in, bowl)'
  - text: "Put a single toy on the plate."
    goal: 'put(one|1 toy, on, plate)'
  - text: "Take all toy and put in basket."
    goal: 'put(all toy, in, basket)'

  # ---- conditions ----
  - text: "If the basket's empty put the bunny in it, else put the bunny on the plate."
    goal: 'if(empty(basket), put(bunny, in, basket), put(bunny, on, plate))'
  - text: "Only if the bowl is empty, put the banana into it."
    goal: 'if(empty(bowl), put(banana, in, bowl))'
  - text: "Put the block in the cup if it's empty, otherwise on the plate."
    goal: 'if(empty(cup), put(block, in, cup), put(block, on, plate))'
  - text: "If you see a knife, put it in the box."
    goal: 'if(exists(knife), put(knife, in, box))'
  - text: "If there isn't any banana, pick up the eggplant."
    goal: 'if(absent(banana), hold(eggplant))'
  - text: "In case there's no cup on the table, put the doll in the bowl."
    goal: 'if(absent(cup), put(doll, in, bowl))'
  - text: "If the plate has something on it, put the banana in the bowl instead."
    goal: 'if(occupied(plate), put(banana, in, bowl))'
  - text: "Is the mug empty? If so, put the block in it."
    goal: 'if(empty(cup), put(block, in, cup))'
  - text: "If the bowl contains anything, put the doll on the plate; if it doesn't, put the doll in the bowl."
    goal: 'if(occupied(bowl), put(doll, on, plate), put(doll, in, bowl))'
  - text: "When the basket is empty, put all the toys in it."
    goal: 'if(empty(basket), put(all toy, in, basket))'
  - text: "If there are scissors on the table, put them in the box."
    goal: 'if(exists(one|all scissors), put(one|all scissors, in, box))'
  - text: "Put the elephant in the basket, but only if the basket is empty."
    goal: 'if(empty(basket), put(elephant, in, basket))'
  - text: "If the cup's already got something in it, then leave the block on the plate."
    goal: 'if(occupied(cup), put(block, on, plate))'
  - text: "If bowl is empty, you put banana inside."
    goal: 'if(empty(bowl), put(banana, in, bowl))'
  - text: "Provided the plate is free, set the mug on it; failing that, put the mug in the basket."
    goal: 'if(empty(plate), put(cup, on, plate), put(cup, in, basket))'

  # ---- order ----
  - text: "Put the banana on the plate and then the eggplant in the bowl."
    goal: 'seq(put(banana, on, plate), put(eggplant, in, bowl))'
  - text: "Firstly, move the cup to the basket; secondly, put the doll on the plate."
    goal: 'seq(put(cup, in, basket), put(doll, on, plate))'
  - text: "Put the knife in the box. Once that's done, put the scissors in too."
    goal: 'seq(put(knife, in, box), put(scissors, in, box))'
  - text: "Before anything else, put the mug on the plate, then put the bunny in the mug."
    goal: 'seq(put(cup, on, plate), put(bunny, in, cup))'
  - text: "Pick up the tape and drop it in the bowl, then do the same with the glue."
    goal: 'seq(put(tape, in, bowl), put(glue, in, bowl))'
  - text: "After putting the block in the cup, move the cup onto the plate."
    goal: 'seq(put(block, in, cup), put(cup, on, plate))'
  - text: "Put the doll in the bowl, then put the bunny in the bowl, then put the elephant in the bowl."
    goal: 'seq(put(doll, in, bowl), put(bunny, in, bowl), put(elephant, in, bowl))'
  - text: "Move the bowl into the basket last; first put the banana in the bowl."
    goal: 'seq(put(banana, in, bowl), put(bowl, in, basket))'
  - text: "Put the glue in the cup and the tape on the plate."
    goal: 'seq(put(glue, in, cup), put(tape, on, plate))'
  - text: "Okay so, what I need is: the banana goes in the bowl, and the eggplant goes on the plate."
    goal: 'seq(put(banana, in, bowl), put(eggplant, on, plate))'
  - text: "Right, first things first: pop the mug on the plate. Then put the doll in the mug, cheers."
    goal: 'seq(put(cup, on, plate), put(doll, in, cup))'
  - text: "Put the bleach in the bin. Lastly, place the knife in the box."
    goal: 'seq(put(bleach, in, basket), put(knife, in, box))'

  # ---- relations ----
  - text: "Put the banana in the bowl that's closest to the plate."
    goal: 'put(banana, in, bowl next_to[plate])'
  - text: "Put the doll into the bowl furthest away from the mug."
    goal: 'put(doll, in, bowl far_from[cup])'
  - text: "Put the block in the bowl beside the basket."
    goal: 'put(block, in, bowl next_to[basket])'
  - text: "Drop the tape into the cup that is the same color as the tape."
    goal: 'put(tape, in, cup matches_colour[tape])'
  - text: "Put the elephant in the bowl whose colour matches the elephant."
    goal: 'put(elephant, in, bowl matches_colour[elephant])'
  - text: "Put the mouse in whichever bowl has the most things in it."
    goal: 'put(mouse, in, bowl most_items)'
  - text: "Put the cube in the least full bowl."
    goal: 'put(block, in, bowl fewest_items)'
  - text: "Set the banana on a clear plate."
    goal: 'put(banana, on, plate empty)'
  - text: "Put the block in a bowl that isn't empty."
    goal: 'put(block, in, bowl occupied)'
  - text: "Drop the glue into the smallest box it'll fit inside."
    goal: 'put(glue, in, smallest box fits)'
  - text: "Put the eggplant in the tiniest container it can go in."
    goal: 'put(eggplant, in, smallest cup|bowl|basket|box+ fits)'
  - text: "Take the mug nearest to the bowl and drop it in the basket."
    goal: 'put(cup next_to[bowl], in, basket)'
  - text: "Put the block next to the cup into the bowl."
    goal: 'put(block next_to[cup], in, bowl)'
  - text: "Put the doll in the bowl that has the least stuff in it."
    goal: 'put(doll, in, bowl fewest_items)'

  # ---- sides ----
  - text: "Put the banana in the left-hand bowl."
    goal: 'put(banana, in, left bowl)'
  - text: "Pick up the cup on your right."
    goal: 'hold(right cup)'
  - text: "Drop the block in the middle cup."
    goal: 'put(block, in, middle cup)'
  - text: "Put the doll in the bowl at the back."
    goal: 'put(doll, in, back bowl)'
  - text: "Grab the block in the centre."
    goal: 'hold(middle block)'
  - text: "Put the frontmost cup on the plate."
    goal: 'put(front cup, on, plate)'
  - text: "Set the bottle to the left-hand side of the plate."
    goal: 'put(bottle, left_of, plate)'
  - text: "Put the mug on the right of the bowl."
    goal: 'put(cup, right_of, bowl)'
  - text: "Leave the scissors behind the basket."
    goal: 'put(scissors, behind, basket)'
  - text: "Put the elephant just in front of the bowl."
    goal: 'put(elephant, in_front_of, bowl)'
  - text: "Place the mug alongside the plate."
    goal: 'put(cup, beside, plate)'
  - text: "Set the doll down by the bowl."
    goal: 'put(doll, beside, bowl)'
  - text: "Put the bunny close to the mug."
    goal: 'put(bunny, beside, cup)'
  - text: "Grab the block that's in front of the basket."
    goal: 'hold(block in_front_of[basket])'
  - text: "Put the block to the right of the cup in the bowl."
    goal: 'put(block right_of[cup], in, bowl)'
  - text: "Put the leftmost bowl into the basket."
    goal: 'put(left bowl, in, basket)'
  - text: "Move the cup on the far right onto the plate."
    goal: 'put(right cup, on, plate)'
  - text: "Put the knife on the left side of the bowl."
    goal: 'put(knife, left_of, bowl)'
  - text: "Place the glue to the right of the basket."
    goal: 'put(glue, right_of, basket)'
  - text: "Put the tape next to the bottle."
    goal: 'put(tape, beside, bottle)'

  # ---- occlusion ----
  - text: "I've put the tape under the lid. Could you get it out and put it on the plate?"
    goal: 'put(tape, on, plate)'
  - text: "The doll's hidden beneath the tub; grab it."
    goal: 'hold(doll)'
  - text: "Underneath the container there's a mouse. Put it in the basket."
    goal: 'put(mouse, in, basket)'
  - text: "Somewhere under the box is the block, bring it to the plate."
    goal: 'put(block, on, plate)'
  - text: "You can't see it, but the banana is under the cover. Put it in the bowl."
    goal: 'put(banana, in, bowl)'
  - text: "Uncover the bunny and put it on the plate."
    goal: 'put(bunny, on, plate)'
  - text: "Get the elephant out from under the box."
    goal: 'hold(elephant)'
  - text: "The cube is hiding under the box, please put it in the cup."
    goal: 'put(block, in, cup)'

  # ---- stacking ----
  - text: "Stack up all the cups."
    goal: 'stack(all cup)'
  - text: "Build a tower with the blocks."
    goal: 'stack(all block)'
  - text: "Put the bowls one inside the other."
    goal: 'stack(all bowl)'
  - text: "Stack the three blocks."
    goal: 'stack(all|3 block)'
  - text: "Pile the bricks up."
    goal: 'stack(all block)'
  - text: "Place the green cup on top of the yellow cup."
    goal: 'put(green cup, on, yellow cup)'
  - text: "Stack all the boxes up."
    goal: 'stack(all box)'
  - text: "Nest the mugs."
    goal: 'stack(all cup)'
  - text: "Can you stack the blue block onto the red one?"
    goal: 'put(blue block, on, red block)'

  # ---- restore ----
  - text: "Memorise the table as it is. I'll jumble things up, and then you put everything back."
    goal: 'restore'
  - text: "Take note of where everything is now; after I've moved things, return them to their places."
    goal: 'restore'
  - text: "When I'm done shuffling the objects, put them all back in their original positions."
    goal: 'restore'
  - text: "I'm about to scramble the scene, restore it afterwards."
    goal: 'restore'
  - text: "Tidy up after me: put every object back where it started."
    goal: 'restore'
  - text: "Once I've messed with it, reset the table to how it looks right now."
    goal: 'restore'
  - text: "Put things back as they were before I moved them."
    goal: 'restore'

  # ---- imitate ----
  - text: "Watch what I do and then copy it."
    goal: 'imitate'
  - text: "Pay attention to my demonstration and reproduce it afterwards."
    goal: 'imitate'
  - text: "Mimic my actions."
    goal: 'imitate'
  - text: "Let me show you how it's done, then you repeat it."
    goal: 'imitate'
  - text: "I'll demonstrate a few moves; do them again after me."
    goal: 'imitate'
  - text: "See how I move the objects? Do exactly that."
    goal: 'imitate'

refuse:
  # a glass, a tumbler or a beaker is not a cup (OBJECTS.md: a cup or mug; issue 15: a related kind is refused), since 2026-12-21
  - text: "Shift the tumbler onto the platter."
    names: tumbler
  # a jar is not a bottle (OBJECTS.md names no jar; issue 15: a related kind is refused), since 2026-12-21
  - text: "Can I have the jar?"
    names: jar
  # a saucer is not a plate (OBJECTS.md names no saucer; issue 15: a related kind is refused, not
  # replaced): cases that read it as the plate until 2026-12-20
  - text: "Put the beaker on the saucer."
    names: beaker  # was saucer: the beaker named first is no longer a cup (2026-12-21)
  - text: "Put the three mugs onto the saucer."
    names: saucer
  - text: "Dance for me."
    names: "dance"
  - text: "Stick the banana in the fridge."
    names: "fridge"
  - text: "Could you grab me the spatula?"
    names: "spatula"
  - text: "Wash the cup."
    names: "wash"
  - text: "Put the doll in the bowl and then sweep the floor."
    names: "sweep"
  - text: "Peel the banana."
    names: "peel"
  - text: "Stack the plates in the dishwasher."
    names: "dishwasher"
  - text: "Put the grapes in the bowl."
    names: "grape"
  - text: "Put the teddy bear on the plate."
    names: "teddy"
  - text: "Hand me something you'd brush your teeth with."
    names: "brush"
  - text: "Put the cup on the shelf."
    names: "shelf"
  - text: "Make me a sandwich."
    names: "sandwich"
  - text: "Put the doll in the bowl, then flip the plate over."
    names: "flip"
