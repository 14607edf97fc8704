name: battery_1
written: "2026-12-13 (f57e177): the first battery, written blind: each goal the one a careful person reads in the instruction, written without looking at what the parser does"
at_least: {cases: 120, refuse: 10}
# written before the near-repeat check existed: these are one word from a probe's instruction
near_repeats_allowed:
  - "Put the doll in the biggest bowl."
  - "Pick up the spoon."
cases:
  # ---- pick and place ----
  - text: "Grab the banana and put it on the plate."
    goal: 'put(banana, on, plate)'
  - text: "Take the mouse and place it in the basket"
    goal: 'put(mouse, in, basket)'
  - text: "Could you please put the bunny in the basket?"
    goal: 'put(bunny, in, basket)'
  - text: "I'd like you to place the knife in the box."
    goal: 'put(knife, in, box)'
  - text: "Fetch the glue and set it on the plate"
    goal: 'put(glue, on, plate)'
  - text: "Lift the cup and put it onto the plate."
    goal: 'put(cup, on, plate)'
  - text: "Drop the scissors into the basket."
    goal: 'put(scissors, in, basket)'
  - text: "Move the bleach into the bin"
    goal: 'put(bleach, in, basket)'
  - text: "Transfer the banana to the bowl."
    goal: 'put(banana, in, bowl)'
  - text: "Put the tape on top of the plate"
    goal: 'put(tape, on, plate)'
  - text: "Place the eggplant inside the basket."
    goal: 'put(eggplant, in, basket)'
  - text: "Pick up the elephant and put it into the cup."
    goal: 'put(elephant, in, cup)'
  - text: "Take the knife to the plate."
    goal: 'put(knife, on, plate)'
  - text: "Put the dolls in the basket."
    goal: 'put(all doll, in, basket)'
  - text: "Put a block in the bowl."
    goal: 'put(block, in, bowl)'
  - text: "Kindly move the bottle onto the plate."
    goal: 'put(bottle, on, plate)'
  - text: "Hey robot, can you grab the rabbit and drop it in the hamper?"
    goal: 'put(bunny, in, basket)'
  - text: "Would you mind putting the cup on the plate?"
    goal: 'put(cup, on, plate)'
  - text: "Please pick up the mug."
    goal: 'hold(cup)'
  - text: "Get me the scissors."
    goal: 'hold(scissors)'
  - text: "Put the aubergine on the platter."
    goal: 'put(eggplant, on, plate)'
  - text: "Set the figurine inside the bowl."
    goal: 'put(doll, in, bowl)'
  - text: "Put the glue stick in the mug"
    goal: 'put(glue, in, cup)'
  - text: "Toss the banana into the basket!"
    goal: 'put(banana, in, basket)'
  - text: "I need the doll in the bowl."
    goal: 'put(doll, in, bowl)'
  - text: "The banana goes on the plate."
    goal: 'put(banana, on, plate)'
  - text: "Put the knife and the scissors in the box."
    goal: 'put(all sharp, in, box)'
  - text: "Pick up the bunny, please."
    goal: 'hold(bunny)'
  # from: in or on it
  - text: "Grab the doll from the bowl and put it on the plate."
    goal: 'put(doll on[bowl], on, plate)'
  - text: "Remove the doll from the bowl and put it in the basket."
    goal: 'put(doll on[bowl], in, basket)'
  - text: "Go ahead and lay the tape on the plate."
    goal: 'put(tape, on, plate)'
  - text: "Carry the computer mouse over to the basket."
    goal: 'put(mouse, in, basket)'
  - text: "Can you stick the banana in the bowl for me?"
    goal: 'put(banana, in, bowl)'
  - text: "Hold the elephant."
    goal: 'hold(elephant)'

  # ---- world knowledge ----
  - text: "Hand me something you'd use to cut paper."
    goal: 'hold(predicates[cutting])'
  - text: "Put a thing for wrapping a parcel in the basket."
    goal: 'put(tape, in, basket)'
  - text: "Grab an item a toddler would play with and put it in the basket."
    goal: 'put(toy, in, basket)'
  - text: "Put something you can drink from on the plate."
    goal: 'put(predicates[drinkware], on, plate)'
  - text: "Put the dangerous items in the box."
    goal: 'put(all dangerous, in, box)'
  - text: "Move something you would clean the floor with into the basket."
    goal: 'put(bleach, in, basket)'
  - text: "Pick up an item for cutting vegetables."
    goal: 'hold(sharp)'
  - text: "Fetch a piece of fruit and put it in the bowl."
    goal: 'put(banana, in, bowl)'
  - text: "Put all the food on the plate."
    goal: 'put(all food, on, plate)'
  - text: "Take the thing you'd move the cursor with and put it on the plate."
    goal: 'put(mouse, on, plate)'
  - text: "Put something sticky on the plate."
    goal: 'put(sticky, on, plate)'
  - text: "Put the animals in the basket."
    goal: 'put(all animal, in, basket)'
  - text: "Give me something poisonous."
    goal: 'hold(bleach)'
  - text: "Place the vegetable on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Put a soft toy in the basket."
    goal: 'put(soft, in, basket)'
  - text: "Put the thing you'd use to fix a torn page on the plate."
    goal: 'put(sticky, on, plate)'
  - text: "Hand me the electronic device."
    goal: 'hold(mouse)'
  - text: "Move every sharp object into the box."
    goal: 'put(all sharp, in, box)'
  - text: "Pick up something a kid could hug at night and put it in the basket."
    goal: 'put(soft, in, basket)'
  - text: "Put a thing you would eat for a snack in the bowl."
    goal: 'put(predicates[edible], in, bowl)'
  - text: "Grab an item you might find on an office desk."
    goal: 'hold(predicates[office])'
  - text: "Put whatever you'd cook dinner with on the plate."
    goal: 'put(eggplant, on, plate)'

  # ---- attributes ----
  - text: "Put the big red cup on the plate."
    goal: 'put(large red cup, on, plate)'
  - text: "Grab the little block."
    goal: 'hold(small block)'
  - text: "Move the blue bowl into the basket."
    goal: 'put(blue bowl, in, basket)'
  - text: "Set the small green cup on the plate."
    goal: 'put(small green cup, on, plate)'
  - text: "Put the yellow banana in the large basket."
    goal: 'put(yellow banana, in, large basket)'
  - text: "Take the purple eggplant and drop it in the white bowl."
    goal: 'put(purple eggplant, in, white bowl)'
  - text: "Drop the gray mouse on the red plate."
    goal: 'put(grey mouse, on, red plate)'
  - text: "Put the medium bowl in the basket."
    goal: 'put(medium bowl, in, basket)'
  - text: "Place the pink doll in the big bowl."
    goal: 'put(pink doll, in, large bowl)'
  - text: "Lift the orange block."
    goal: 'hold(orange block)'
  - text: "Put the tiny blue cube into the big green bowl."
    goal: 'put(small blue block, in, large green bowl)'
  - text: "Put a green toy in the cup."
    goal: 'put(green toy, in, cup)'

  # ---- superlatives ----
  - text: "Put the largest bowl in the basket."
    goal: 'put(largest bowl, in, basket)'
  - text: "Grab the tiniest toy."
    goal: 'hold(smallest toy)'
  - text: "Put the doll in the biggest bowl."
    goal: 'put(doll, in, largest bowl)'
  - text: "Move the smallest cup onto the plate."
    goal: 'put(smallest cup, on, plate)'
  - text: "Pick up the heaviest object."
    goal: 'hold(largest *)'
  - text: "Put the littlest block in the cup."
    goal: 'put(smallest block, in, cup)'
  - text: "Place the largest toy in the smallest basket."
    goal: 'put(largest toy, in, smallest basket)'
  - text: "Put the tallest bottle on the plate."
    goal: 'put(largest bottle, on, plate)'

  # ---- exclusion ----
  - text: "Put all but the cup in the basket."
    goal: 'put(all * except[cup], in, basket)'
  - text: "Move everything apart from the knife onto the plate."
    goal: 'put(all * except[knife], on, plate)'
  - text: "Put every toy except the bunny in the basket."
    goal: 'put(all toy except[bunny], in, basket)'
  - text: "Put all the objects other than the bowl and the plate in the basket."
    goal: 'put(all * except[bowl, plate], in, basket)'
  - text: "Place everything but the sharp things in the box."
    goal: 'put(all * except[all sharp], in, box)'
  - text: "Move all of the blocks except the red one into the bowl."
    goal: 'put(all block except[red], in, bowl)'
  - text: "Put everything on the table in the basket except the mouse."
    goal: 'put(all * except[mouse], in, basket)'
  - text: "Excluding the banana, put all the food in the bowl."
    goal: 'put(all food except[banana], in, bowl)'

  # ---- odd one out ----
  - text: "Pick out the item that doesn't go with the others and put it in the bowl."
    goal: 'put(odd *, in, bowl)'
  - text: "Put the odd one out in the basket."
    goal: 'put(odd *, in, basket)'
  - text: "Grab whichever object doesn't match the rest."
    goal: 'hold(odd *)'
  - text: "Move the thing that is different from the others onto the plate."
    goal: 'put(odd *, on, plate)'
  - text: "Which one doesn't belong? Put it on the plate."
    goal: 'put(odd *, on, plate)'
  - text: "Find the object that is the odd one out and drop it in the basket."
    goal: 'put(odd *, in, basket)'

  # ---- quantities ----
  - text: "Put two of the blocks in the bowl."
    goal: 'put(2 block, in, bowl)'
  - text: "Place exactly three items in the basket."
    goal: 'put(3 *, in, basket)'
  - text: "Put every toy in the basket."
    goal: 'put(all toy, in, basket)'
  - text: "Put the doll in a container."
    goal: 'put(doll, in, cup|bowl|basket|box+)'
  - text: "Grab any one of the cups."
    goal: 'hold(cup)'
  - text: "Put both bowls in the basket."
    goal: 'put(all|2 bowl, in, basket)'
  - text: "Put a couple of blocks in the cup."
    goal: 'put(2 block, in, cup)'
  - text: "Move three toys into the basket."
    goal: 'put(3 toy, in, basket)'
  - text: "Put all the cups on the plate."
    goal: 'put(all cup, on, plate)'
  - text: "Place four objects on the plate."
    goal: 'put(4 *, on, plate)'
  - text: "Put just one item in the cup."
    goal: 'put(one|1 *, in, cup)'
  - text: "Put the blocks in the basket."
    goal: 'put(all block, in, basket)'
  - text: "Put each of the animals in the bowl."
    goal: 'put(all animal, in, bowl)'
  - text: "Drop precisely 2 blocks into the basket."
    goal: 'put(2 block, in, basket)'

  # ---- conditions ----
  - text: "If the bowl is empty, put the banana in it, otherwise put the banana on the plate."
    goal: 'if(empty(bowl), put(banana, in, bowl), put(banana, on, plate))'
  - text: "In case the cup has something in it, put the doll in the basket; otherwise put the doll in the cup."
    goal: 'if(occupied(cup), put(doll, in, basket), put(doll, in, cup))'
  - text: "Put the doll in the basket unless the bowl is empty."
    goal: 'if(occupied(bowl), put(doll, in, basket))'
  - text: "Unless the plate is occupied, set the cup on it."
    goal: 'if(empty(plate), put(cup, on, plate))'
  - text: "If there is a knife on the table, put it in the box."
    goal: 'if(exists(knife), put(knife, in, box))'
  - text: "If there's no bowl, put the banana on the plate."
    goal: 'if(absent(bowl), put(banana, on, plate))'
  - text: "If the basket is full, put the block in the bowl; if not, put it in the basket."
    goal: 'if(occupied(basket), put(block, in, bowl), put(block, in, basket))'
  - text: "Should the cup be empty, drop the block into it."
    goal: 'if(empty(cup), put(block, in, cup))'
  - text: "When the plate is clear, put the banana on it."
    goal: 'if(empty(plate), put(banana, on, plate))'
  - text: "Put the elephant in the bowl if the bowl is empty; otherwise put it in the basket."
    goal: 'if(empty(bowl), put(elephant, in, bowl), put(elephant, in, basket))'
  - text: "If the mug isn't empty, put the block on the plate."
    goal: 'if(occupied(cup), put(block, on, plate))'
  - text: "If there is a red block, put it in the cup; otherwise put the blue block in the cup."
    goal: 'if(exists(red block), put(red block, in, cup), put(blue block, in, cup))'
  - text: "Put the doll in the cup unless the cup is full, in which case put it in the basket."
    goal: 'if(occupied(cup), put(doll, in, basket), put(doll, in, cup))'
  - text: "If the bowl has nothing in it, put the mouse in the bowl. Otherwise, put the mouse on the plate."
    goal: 'if(empty(bowl), put(mouse, in, bowl), put(mouse, on, plate))'

  # ---- order ----
  - text: "First put the banana in the bowl, then put the eggplant on the plate."
    goal: 'seq(put(banana, in, bowl), put(eggplant, on, plate))'
  - text: "Put the cup on the plate. After that, put the doll in the cup."
    goal: 'seq(put(cup, on, plate), put(doll, in, cup))'
  - text: "Place the block in the bowl and afterwards move the bowl into the basket."
    goal: 'seq(put(block, in, bowl), put(bowl, in, basket))'
  - text: "Grab the tape, then drop it in the basket."
    goal: 'put(tape, in, basket)'
  - text: "Put the doll in the basket after you put the cup on the plate."
    goal: 'seq(put(cup, on, plate), put(doll, in, basket))'
  - text: "Before you move the doll into the basket, set the cup on the plate."
    goal: 'seq(put(cup, on, plate), put(doll, in, basket))'
  - text: "Start by putting the knife in the box, and then put the scissors in the box too."
    goal: 'seq(put(knife, in, box), put(scissors, in, box))'
  - text: "Pick up the banana, put it in the bowl, then put the bowl on the plate."
    goal: 'seq(put(banana, in, bowl), put(bowl, on, plate))'
  - text: "Put the mouse on the plate, and finally put the glue in the cup."
    goal: 'seq(put(mouse, on, plate), put(glue, in, cup))'
  - text: "Put the bunny in the basket. Next, put the elephant in the basket. Finally put the doll in the bowl."
    goal: 'seq(put(bunny, in, basket), put(elephant, in, basket), put(doll, in, bowl))'
  - text: "Move the cup into the basket, and after that place the banana on the plate."
    goal: 'seq(put(cup, in, basket), put(banana, on, plate))'

  # ---- relations ----
  - text: "Put the banana in the bowl nearest the cup."
    goal: 'put(banana, in, bowl next_to[cup])'
  - text: "Put the doll in the bowl with the most stuff in it."
    goal: 'put(doll, in, bowl most_items)'
  - text: "Put the block into the smallest container that it fits into."
    goal: 'put(block, in, smallest cup|bowl|basket|box+ fits)'
  - text: "Put the tape in the smallest bowl it fits in."
    goal: 'put(tape, in, smallest bowl fits)'
  - text: "Put the doll in the bowl that is the same colour as the doll."
    goal: 'put(doll, in, bowl matches_colour[doll])'
  - text: "Put the bunny in the bowl that matches the bunny's colour."
    goal: 'put(bunny, in, bowl matches_colour[bunny])'
  - text: "Put the elephant in the emptiest bowl."
    goal: 'put(elephant, in, bowl fewest_items)'
  - text: "Put the block in the bowl farthest from the plate."
    goal: 'put(block, in, bowl far_from[plate])'
  - text: "Take the cup closest to the basket and put it on the plate."
    goal: 'put(cup next_to[basket], on, plate)'
  - text: "Put the banana in the bowl with the fewest things in it."
    goal: 'put(banana, in, bowl fewest_items)'
  - text: "Put the doll on the plate that has nothing on it."
    goal: 'put(doll, on, plate empty)'
  - text: "Put the mouse in a bowl that already has something in it."
    goal: 'put(mouse, in, bowl occupied)'
  - text: "Place the block in the cup that has the same color as the block."
    goal: 'put(block, in, cup matches_colour[block])'
  - text: "Put the glue in the fullest bowl."
    goal: 'put(glue, in, bowl most_items)'

  # ---- sides ----
  - text: "Drop the banana into the bowl on the left."
    goal: 'put(banana, in, left bowl)'
  - text: "Put the rightmost block in the cup."
    goal: 'put(right block, in, cup)'
  - text: "Put the cup behind the plate in the basket."
    goal: 'put(cup behind[plate], in, basket)'
  - text: "Put the banana to the right of the bowl."
    goal: 'put(banana, right_of, bowl)'
  - text: "Set the mug next to the basket."
    goal: 'put(cup, beside, basket)'
  - text: "Place the doll beside the plate."
    goal: 'put(doll, beside, plate)'
  - text: "Put the block in front of the cup."
    goal: 'put(block, in_front_of, cup)'
  - text: "Move the knife behind the bowl."
    goal: 'put(knife, behind, bowl)'
  - text: "Put the bunny to the left of the basket."
    goal: 'put(bunny, left_of, basket)'
  - text: "Grab the leftmost cup."
    goal: 'hold(left cup)'
  - text: "Put the cup on the right in the bowl on the left."
    goal: 'put(right cup, in, left bowl)'
  - text: "Take the block in the middle and put it in the cup."
    goal: 'put(middle block, in, cup)'
  - text: "Place the doll in the bowl at the front."
    goal: 'put(doll, in, front bowl)'
  - text: "Put the cup near the plate."
    goal: 'put(cup, beside, plate)'
  - text: "Place the elephant right next to the basket."
    goal: 'put(elephant, beside, basket)'
  - text: "Put the block that is left of the bowl on the plate."
    goal: 'put(block left_of[bowl], on, plate)'
  - text: "Pick up the mug and set it down to the left of the bowl."
    goal: 'put(cup, left_of, bowl)'
  - text: "Put the banana in the bowl on the right side of the table."
    goal: 'put(banana, in, right bowl)'
  - text: "Move the doll on the left into the rightmost basket."
    goal: 'put(left doll, in, right basket)'
  - text: "Put the knife in front of the plate, please."
    goal: 'put(knife, in_front_of, plate)'

  # ---- occlusion ----
  - text: "The doll is under the box; fetch it."
    goal: 'hold(doll)'
  - text: "There's a bunny hidden under the container. Get it out and put it in the basket."
    goal: 'put(bunny, in, basket)'
  - text: "I hid the elephant under the box. Retrieve it."
    goal: 'hold(elephant)'
  - text: "The block is covered by the container - pick it up and put it on the plate."
    goal: 'put(block, on, plate)'
  - text: "Pick up the block hidden under the container."
    goal: 'hold(block)'
  - text: "The mouse might be under the box. Find it and put it on the plate."
    goal: 'put(mouse, on, plate)'

  # ---- stacking ----
  - text: "Stack the bowls."
    goal: 'stack(all bowl)'
  - text: "Pile the cups on top of each other."
    goal: 'stack(all cup)'
  - text: "Stack the blocks into a tower."
    goal: 'stack(all block)'
  - text: "Put the cups on top of each other."
    goal: 'stack(all cup)'
  - text: "Make a tower out of the blocks."
    goal: 'stack(all block)'
  - text: "Stack the red block on the blue block."
    goal: 'put(red block, on, blue block)'
  - text: "Nest the cups inside one another."
    goal: 'stack(all cup)'
  - text: "Stack two of the bowls."
    goal: 'stack(2 bowl)'
  - text: "Could you stack all the containers together?"
    goal: 'stack(all cup|bowl|basket|box+)'

  # ---- restore ----
  - text: "Put everything back where it was after I shuffle."
    goal: 'restore'
  - text: "Once I've moved things around, return every object to its starting position."
    goal: 'restore'
  - text: "After I mess up the table, set everything back the way it was."
    goal: 'restore'
  - text: "Remember this layout; later, put things back exactly as they are now."
    goal: 'restore'
  - text: "Undo whatever I change while you're not looking."
    goal: 'restore'
  - text: "I'm going to rearrange the objects. Afterwards, restore the original arrangement."
    goal: 'restore'

  # ---- imitate ----
  - text: "Watch me, then do the same."
    goal: 'imitate'
  - text: "I'll show you once; then you do it."
    goal: 'imitate'
  - text: "Do what I do."
    goal: 'imitate'
  - text: "Observe my hands and repeat the same steps afterwards."
    goal: 'imitate'
  - text: "Follow my example: watch what I move and then move things the same way."
    goal: 'imitate'
  - text: "Copy my moves once I'm done."
    goal: 'imitate'

refuse:
  # a saucer is not a plate (OBJECTS.md names no saucer; issue 15: a related kind is refused, not
  # replaced): cases that read it as the plate until 2026-12-20
  - text: "Place the cube onto the saucer."
    names: saucer
  - text: "Sing a song."
    names: "sing a song"
  - text: "Wipe the table."
    names: "wipe"
  - text: "Grab the zorp and put it in the bowl."
    names: "zorp"
  - text: "Put the banana in the glorbix."
    names: "glorbix"
  - text: "Open the drawer."
    names: "open the drawer"
  - text: "Pour the water into the cup."
    names: "pour"
  - text: "Cut the banana in half."
    names: "cut the banana"
  - text: "Throw the ball into the basket."
    names: "ball"
  - text: "Pick up the spoon."
    names: "spoon"
  - text: "Fold the towel."
    names: "fold the towel"
  - text: "Pick up something you could write a letter with."
    names: "write a letter"
  - text: "Turn on the lights."
    names: "turn on the lights"
  - text: "Put the doll in the bowl. Then dance."
    names: "dance"
  - text: "Put the zebra on the plate."
    names: "zebra"
