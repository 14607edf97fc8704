name: battery_3
written: "2026-12-14 (10cac8b): blind, 200 instructions in the voices of different users and 16 refusals, all written before the parser was run on any of them; seven near-repeat drafts reworded before the parser saw any case"
at_least: {cases: 195, refuse: 18}  # 200 as written; 2 saucer rows became refusals on 2026-12-20; 1 jar row on 2026-12-21; 2 glass/tumbler/beaker rows on 2026-12-21
cases:
  # ---- pick and place ----
  - text: "Put the water bottle in the crate."
    goal: 'put(bottle, in, basket)'
  - text: "Stick the toy block on the plate."
    goal: 'put(block, on, plate)'
  - text: "Pick the kitchen knife up and lay it in the tub."
    goal: 'put(knife, in, box)'
  - text: "Would you put the sticky tape in the basin, please?"
    goal: 'put(tape, in, bowl)'
  - text: "Take the puppet out of the basket and set it on the plate."
    goal: 'put(doll in[basket], on, plate)'
  - text: "I'd appreciate it if you moved the aubergine into the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "Move the cleaning product to the bin."
    goal: 'put(bleach, in, basket)'
  - text: "Grab the glue bottle."
    goal: 'hold(glue)'
  - text: "Pick up the toy elephant."
    goal: 'hold(elephant)'
  - text: "Give me the flask, please."
    goal: 'hold(bottle)'
  - text: "Put mouse on plate."
    goal: 'put(mouse, on, plate)'
  - text: "Please, the scissors into the box."
    goal: 'put(scissors, in, box)'
  - text: "Can you place the building block inside the mug?"
    goal: 'put(block, in, cup)'
  - text: "Now put the stuffed bunny in the toy box."
    goal: 'put(bunny, in, basket)'
  - text: "The eggplant, put that in the bucket."
    goal: 'put(eggplant, in, box)'
  - text: "Lay the banana down on the dish plate."
    goal: 'put(banana, on, plate)'
  - text: "Hi robot! Please place the cube on the platter."
    goal: 'put(block, on, plate)'
  - text: "Put the bleach bottle inside the tub."
    goal: 'put(bleach, in, box)'
  - text: "I want you to take the shears and put them in the basket."
    goal: 'put(scissors, in, basket)'
  - text: "Fetch the action figure for me."
    goal: 'hold(doll)'
  - text: "Please you put the roll of tape in bowl."
    goal: 'put(tape, in, bowl)'
  - text: "Take the computer mouse and pop it in the hamper."
    goal: 'put(mouse, in, basket)'
  - text: "Would you mind dropping the brick into the bucket?"
    goal: 'put(block, in, box)'
  - text: "Retrieve the cleaner and place it in the crate."
    goal: 'put(bleach, in, basket)'
  - text: "Set the doll on the plate. Thank you!"
    goal: 'put(doll, on, plate)'
  - text: "Please lift the banana."
    goal: 'hold(banana)'
  - text: "Place the mug and the bottle in the basket."
    goal: 'put(all drinkware, in, basket)'
  - text: "Take the glue stick off the plate and put it into the bowl."
    goal: 'put(glue on[plate], in, bowl)'

  # ---- world knowledge ----
  - text: "Put something you can cut with into the bucket."
    goal: 'put(sharp, in, box)'
  - text: "I'm thirsty. Hand me something to drink from."
    goal: 'hold(drinkware)'
  - text: "I'm peckish, put some fruit on the plate."
    goal: 'put(one|all banana, on, plate)'
  - text: "Give me a tool for trimming paper."
    goal: 'hold(sharp)'
  - text: "Put every toxic thing in the box."
    goal: 'put(all bleach, in, box)'
  - text: "Move the things a kid could get hurt by into the bin."
    goal: 'put(all dangerous, in, basket)'
  - text: "Grab me something I could seal a box with."
    goal: 'hold(tape)'
  - text: "All the produce goes in the bowl."
    goal: 'put(all food, in, bowl)'
  - text: "Hand me something to mend a cracked vase."
    goal: 'hold(sticky)'
  - text: "Put a vegetarian food item in the bowl."
    goal: 'put(food, in, bowl)'
  - text: "Pick up the gadget and place it in the basket."
    goal: 'put(mouse, in, basket)'
  - text: "Put something you'd need for a curry on the plate."
    goal: 'put(eggplant, on, plate)'
  - text: "Put something you'd wash the dishes with in the bucket."
    goal: 'put(bleach, in, box)'
  - text: "Give me something from the office."
    goal: 'hold(craft+)'
  - text: "Put all the electronics in the basket."
    goal: 'put(all mouse, in, basket)'
  - text: "Drop the utensil into the basin."
    goal: 'put(knife, in, bowl)'
  - text: "I'm starving, give me something edible."
    goal: 'hold(food)'
  - text: "Put a soft cuddly toy on the plate."
    goal: 'put(soft, on, plate)'
  - text: "Which of these would a toddler play with? Put it in the hamper."
    goal: 'put(toy, in, basket)'
  - text: "Move the drinkware onto the plate."
    goal: 'put(all drinkware, on, plate)'
  - text: "Put the sharp objects in the container, and keep the toys out of it."
    goal: 'put(all sharp, in, box+, keep_out=one|all toy)'
  - text: "Pick up the thing you point and click with."
    goal: 'hold(mouse)'
  - text: "Something for wrapping gifts - put it in the bowl."
    goal: 'put(tape, in, bowl)'

  # ---- attributes ----
  - text: "Put the scarlet block on the plate."
    goal: 'put(red block, on, plate)'
  - text: "Grab the brown banana."
    goal: 'hold(brown banana)'
  - text: "Put the black mouse in the small basket."
    goal: 'put(black mouse, in, small basket)'
  - text: "Take the large green bowl and place it in the basket."
    goal: 'put(large green bowl, in, basket)'
  - text: "Put the little white cup on the big plate."
    goal: 'put(small white cup, on, large plate)'
  - text: "Drop the pink or purple doll into the bowl."
    goal: 'put(pink|purple doll, in, bowl)'
  - text: "Pick up the gray cube."
    goal: 'hold(grey block)'
  - text: "Put the green thing in the blue bowl."
    goal: 'put(green *, in, blue bowl)'
  - text: "Lift the medium-sized cup."
    goal: 'hold(medium cup)'
  - text: "Set the orange toy on the plate."
    goal: 'put(orange toy, on, plate)'
  - text: "Please put the tiny red cup inside the large blue bowl."
    goal: 'put(small red cup, in, large blue bowl)'
  - text: "Could you hand me the big bowl?"
    goal: 'hold(large bowl)'
  - text: "Put the grey or black bottle in the bin."
    goal: 'put(black|grey bottle, in, basket)'

  # ---- superlatives ----
  - text: "Put the biggest cup in the basket."
    goal: 'put(largest cup, in, basket)'
  - text: "Hand me the smallest toy."
    goal: 'hold(smallest toy)'
  - text: "Put the largest thing on the table into the bin."
    goal: 'put(largest *, in, basket)'
  - text: "Place the little block into the largest cup."
    goal: 'put(small block, in, largest cup)'
  - text: "Find the tallest bottle and hand it over."
    goal: 'hold(largest bottle)'
  - text: "Put the banana into the smallest of the bowls."
    goal: 'put(banana, in, smallest bowl)'
  - text: "Drop the smallest animal in the basket."
    goal: 'put(smallest animal, in, basket)'
  - text: "Which cup is the largest? Put it on the plate."
    goal: 'put(largest cup, on, plate)'
  - text: "Put the elephant in the largest container."
    goal: 'put(elephant, in, largest cup|bowl|basket|box+)'

  # ---- exclusion ----
  - text: "Put all items except the plate in the basket."
    goal: 'put(all * except[plate], in, basket)'
  - text: "Move every object but the bowl onto the plate."
    goal: 'put(all * except[bowl], on, plate)'
  - text: "Everything goes in the bin, except the scissors and the knife."
    goal: 'put(all * except[scissors, knife], in, basket)'
  - text: "Put all the toys in the hamper other than the block."
    goal: 'put(all toy except[block], in, basket)'
  - text: "Put all the blocks apart from the yellow one into the cup."
    goal: 'put(all block except[yellow], in, cup)'
  - text: "With the exception of the mug, put everything on the plate."
    goal: 'put(all * except[cup], on, plate)'
  - text: "Put everything that's not a toy into the box."
    goal: 'put(all * except[one|all toy], in, box)'
  - text: "Put all the food except the eggplant on the plate."
    goal: 'put(all food except[eggplant], on, plate)'
  - text: "Leave the doll where it is and put all the other toys in the basket."
    goal: 'put(all toy except[doll], in, basket)'
  - text: "Put all of the cups except the green one on the plate."
    goal: 'put(all cup except[green], on, plate)'
  - text: "Put every item on the table but the bleach into the crate."
    goal: 'put(all * except[bleach], in, basket)'

  # ---- odd one out ----
  - text: "Put the object that stands out from the rest in the basket."
    goal: 'put(odd *, in, basket)'
  - text: "Hand me whatever doesn't belong here."
    goal: 'hold(odd *)'
  - text: "One of these items doesn't fit the group. Place it on the plate."
    goal: 'put(odd *, on, plate)'
  - text: "Take the odd item and drop it into the bowl."
    goal: 'put(odd *, in, bowl)'
  - text: "Which thing is the odd one? Put it in the cup."
    goal: 'put(odd *, in, cup)'
  - text: "Find the outlier and put it on the plate."
    goal: 'put(odd *, on, plate)'
  - text: "Grab the item that is unlike the other objects."
    goal: 'hold(odd *)'

  # ---- quantities ----
  - text: "Put two cups on the plate."
    goal: 'put(2 cup, on, plate)'
  - text: "Place three of the blocks in the basket."
    goal: 'put(3 block, in, basket)'
  - text: "Put all five blocks in the bowl."
    goal: 'put(all|5 block, in, bowl)'
  - text: "Drop one toy into the cup."
    goal: 'put(one|1 toy, in, cup)'
  - text: "Put every doll on the plate."
    goal: 'put(all doll, on, plate)'
  - text: "Put 2 items in the bowl."
    goal: 'put(2 *, in, bowl)'
  - text: "Grab both of the mugs and put them in the basket."
    goal: 'put(all|2 cup, in, basket)'
  - text: "Put four toys on the plate."
    goal: 'put(4 toy, on, plate)'
  - text: "Place only two objects in the basket, no more."
    goal: 'put(2 *, in, basket)'
  - text: "Put all the bowls onto the plate."
    goal: 'put(all bowl, on, plate)'
  - text: "Pick up a single block."
    goal: 'hold(one|1 block)'
  - text: "Move the two dolls into the hamper."
    goal: 'put(all|2 doll, in, basket)'
  - text: "Put three things into the hamper."
    goal: 'put(3 *, in, basket)'

  # ---- conditions ----
  - text: "If the plate is empty, put the mug on it; if not, put the mug in the basket."
    goal: 'if(empty(plate), put(cup, on, plate), put(cup, in, basket))'
  - text: "Put the banana in the bowl if there's nothing in it."
    goal: 'if(empty(bowl), put(banana, in, bowl))'
  - text: "If there is a bunny, put it on the plate."
    goal: 'if(exists(bunny), put(bunny, on, plate))'
  - text: "If there's no cup, put the block in the bowl."
    goal: 'if(absent(cup), put(block, in, bowl))'
  - text: "Unless the basket is empty, put the doll on the plate."
    goal: 'if(occupied(basket), put(doll, on, plate))'
  - text: "If the cup holds something, put the bunny in the bowl; otherwise put it in the cup."
    goal: 'if(occupied(cup), put(bunny, in, bowl), put(bunny, in, cup))'
  - text: "Should the bowl be occupied, move the banana to the plate."
    goal: 'if(occupied(bowl), put(banana, on, plate))'
  - text: "If the bowl is empty then place the doll inside it, else put the doll on the plate."
    goal: 'if(empty(bowl), put(doll, in, bowl), put(doll, on, plate))'
  - text: "In case there is a knife, put it in the tub."
    goal: 'if(exists(knife), put(knife, in, box))'
  - text: "If the basket is not empty, put the elephant in the bowl."
    goal: 'if(occupied(basket), put(elephant, in, bowl))'
  - text: "If the mug is empty, drop the cube in it. If it isn't, put the cube on the plate."
    goal: 'if(empty(cup), put(block, in, cup), put(block, on, plate))'
  - text: "Put the bottle on the plate if the plate is empty; otherwise put it in the basket."
    goal: 'if(empty(plate), put(bottle, on, plate), put(bottle, in, basket))'
  - text: "If there is no banana, put the eggplant on the plate."
    goal: 'if(absent(banana), put(eggplant, on, plate))'
  - text: "Check whether the bowl is empty. If it is, put the mouse in it."
    goal: 'if(empty(bowl), put(mouse, in, bowl))'
  - text: "If you can see a blue cup, put the block in it; otherwise put the block in the red cup."
    goal: 'if(exists(blue cup), put(block, in, blue cup), put(block, in, red cup))'

  # ---- order ----
  - text: "Put the mug in the basket, then the banana on the plate."
    goal: 'seq(put(cup, in, basket), put(banana, on, plate))'
  - text: "First the doll goes in the bowl, then the bunny goes on the plate."
    goal: 'seq(put(doll, in, bowl), put(bunny, on, plate))'
  - text: "Put the block in the cup. Then put the cup in the bowl."
    goal: 'seq(put(block, in, cup), put(cup, in, bowl))'
  - text: "Place the tape on the plate, and after that move the glue into the basket."
    goal: 'seq(put(tape, on, plate), put(glue, in, basket))'
  - text: "Once you've put the banana in the bowl, put the bowl in the basket."
    goal: 'seq(put(banana, in, bowl), put(bowl, in, basket))'
  - text: "Before putting the doll on the plate, move the cup into the basket."
    goal: 'seq(put(cup, in, basket), put(doll, on, plate))'
  - text: "Put the scissors in the box, the knife in the box, and then the bleach in the bin."
    goal: 'seq(put(scissors, in, box), put(knife, in, box), put(bleach, in, basket))'
  - text: "Step one: put the mug on the plate. Step two: put the block in the mug."
    goal: 'seq(put(cup, on, plate), put(block, in, cup))'
  - text: "Put the elephant in the basket and then put the bunny in the basket too."
    goal: 'seq(put(elephant, in, basket), put(bunny, in, basket))'
  - text: "Take the mouse to the plate, then take the glue to the bowl."
    goal: 'seq(put(mouse, on, plate), put(glue, in, bowl))'
  - text: "Put the eggplant on the plate. When that's done, put the banana in the bowl."
    goal: 'seq(put(eggplant, on, plate), put(banana, in, bowl))'
  - text: "Pick up the cup, set it on the plate, and then drop the doll into it."
    goal: 'seq(put(cup, on, plate), put(doll, in, cup))'

  # ---- relations ----
  - text: "Drop the banana into the bowl that is next to the plate."
    goal: 'put(banana, in, bowl next_to[plate])'
  - text: "Put the block into whichever bowl holds the most items."
    goal: 'put(block, in, bowl most_items)'
  - text: "Move the cube to the bowl containing the fewest objects."
    goal: 'put(block, in, bowl fewest_items)'
  - text: "Find the bowl the same colour as the bunny and put the bunny in it."
    goal: 'put(bunny, in, bowl matches_colour[bunny])'
  - text: "Put the block into the cup whose colour is the same as the block's."
    goal: 'put(block, in, cup matches_colour[block])'
  - text: "Put the tape into the tiniest bowl it will fit in."
    goal: 'put(tape, in, smallest bowl fits)'
  - text: "Put the elephant into the smallest container that can hold it."
    goal: 'put(elephant, in, smallest cup|bowl|basket|box+ fits)'
  - text: "Put the banana in the bowl furthest from the basket."
    goal: 'put(banana, in, bowl far_from[basket])'
  - text: "Grab the cup nearest the plate."
    goal: 'hold(cup next_to[plate])'
  - text: "Set the bunny on an empty plate."
    goal: 'put(bunny, on, plate empty)'
  - text: "Put the glue into one of the bowls that isn't empty."
    goal: 'put(glue, in, bowl occupied)'
  - text: "Drop the mouse into the least occupied basket."
    goal: 'put(mouse, in, basket fewest_items)'
  - text: "Take the block closest to the bowl and put it in the cup."
    goal: 'put(block next_to[bowl], in, cup)'
  - text: "Which bowl has the most stuff? Put the doll in that one."
    goal: 'put(doll, in, bowl most_items)'

  # ---- sides ----
  - text: "Put the cube in the cup on the right."
    goal: 'put(block, in, right cup)'
  - text: "Pick up the leftmost block."
    goal: 'hold(left block)'
  - text: "Place the doll so it's to the left of the mug."
    goal: 'put(doll, left_of, cup)'
  - text: "Place the bottle to the right of the mug."
    goal: 'put(bottle, right_of, cup)'
  - text: "Put the elephant behind the plate."
    goal: 'put(elephant, behind, plate)'
  - text: "Place the banana in front of the basket."
    goal: 'put(banana, in_front_of, basket)'
  - text: "Put the glue beside the mug."
    goal: 'put(glue, beside, cup)'
  - text: "Set the block down next to the bowl."
    goal: 'put(block, beside, bowl)'
  - text: "Grab the cup at the back."
    goal: 'hold(back cup)'
  - text: "Put the doll in the basket on the left-hand side."
    goal: 'put(doll, in, left basket)'
  - text: "Take the middle block and drop it into the bowl."
    goal: 'put(middle block, in, bowl)'
  - text: "Take the cup that's in front of the bowl and put it in the basket."
    goal: 'put(cup in_front_of[bowl], in, basket)'
  - text: "Put the block on the far left on the plate."
    goal: 'put(left block, on, plate)'
  - text: "Put the bunny behind the mug."
    goal: 'put(bunny, behind, cup)'
  - text: "Move the rightmost cup into the basket."
    goal: 'put(right cup, in, basket)'
  - text: "Put the mouse in the basket on your left."
    goal: 'put(mouse, in, left basket)'
  - text: "Grab the block behind the bowl."
    goal: 'hold(block behind[bowl])'
  - text: "Drop the elephant into the front bowl."
    goal: 'put(elephant, in, front bowl)'
  - text: "Put the knife to the left of the cup that's on the right."
    goal: 'put(knife, left_of, right cup)'
  - text: "Place the scissors near the box."
    goal: 'put(scissors, beside, box)'

  # ---- occlusion ----
  - text: "The bunny is under the lid. Get it for me."
    goal: 'hold(bunny)'
  - text: "There's a block hidden beneath the bucket; put it in the bowl."
    goal: 'put(block, in, bowl)'
  - text: "I covered the mouse with the box. Take it out and put it on the plate."
    goal: 'put(mouse, on, plate)'
  - text: "Lift the box, take the doll from under it, and put the doll in the basket."
    goal: 'put(doll, in, basket)'
  - text: "Something's under the container: it's the elephant. Bring it to me."
    goal: 'hold(elephant)'
  - text: "The tape is concealed under the tub. Put it in the cup."
    goal: 'put(tape, in, cup)'
  - text: "Find the banana under the cover and place it on the plate."
    goal: 'put(banana, on, plate)'
  - text: "The glue is under the box, I think. Please fetch it."
    goal: 'hold(glue)'

  # ---- stacking ----
  - text: "Stack the cups on top of one another."
    goal: 'stack(all cup)'
  - text: "Stack every block."
    goal: 'stack(all block)'
  - text: "Make a stack of the bowls."
    goal: 'stack(all bowl)'
  - text: "Nest all the bowls."
    goal: 'stack(all bowl)'
  - text: "Put the yellow block on top of the green block."
    goal: 'put(yellow block, on, green block)'
  - text: "Stack the two cups."
    goal: 'stack(all|2 cup)'
  - text: "Pile up the boxes."
    goal: 'stack(all box)'
  - text: "Please stack the mugs into a single tower."
    goal: 'stack(all cup)'
  - text: "Stack the small cup inside the large cup."
    goal: 'put(small cup, in, large cup)'

  # ---- restore ----
  - text: "I'll move some things around. Put them back afterwards."
    goal: 'restore'
  - text: "Look at the table now; after I rearrange it, put everything back where it belongs."
    goal: 'restore'
  - text: "Restore the scene once I've shuffled it."
    goal: 'restore'
  - text: "Remember where each object is, then undo my changes."
    goal: 'restore'
  - text: "Later I'll mix the objects up. Please return each one to where it started."
    goal: 'restore'
  - text: "After the shuffle, make the table look like it does now."
    goal: 'restore'
  - text: "Put all objects back in their original places after I scramble them."
    goal: 'restore'

  # ---- imitate ----
  - text: "Watch me and do what I did."
    goal: 'imitate'
  - text: "I'm going to move some objects; copy me afterwards."
    goal: 'imitate'
  - text: "Repeat what I show you."
    goal: 'imitate'
  - text: "Watch my demonstration, then replicate it."
    goal: 'imitate'
  - text: "Imitate me."
    goal: 'imitate'
  - text: "Look at how I rearrange things and then do it the same way."
    goal: 'imitate'

refuse:
  # a glass, a tumbler or a beaker is not a cup (OBJECTS.md: a cup or mug; issue 15: a related kind is refused), since 2026-12-21
  - text: "Could you drop the glass into the hamper?"
    names: glass
  - text: "Put the tumbler into the crate, cheers."
    names: tumbler
  # a jar is not a bottle (OBJECTS.md names no jar; issue 15: a related kind is refused), since 2026-12-21
  - text: "Move the jar onto the plate."
    names: jar
  # a saucer is not a plate (OBJECTS.md names no saucer; issue 15: a related kind is refused, not
  # replaced): cases that read it as the plate until 2026-12-20
  - text: "Place the rabbit on the saucer."
    names: saucer
  - text: "Could you set the detergent down on the saucer?"
    names: saucer
  - text: "Water the plants."
    names: "water"
  - text: "Wave at me."
    names: "wave"
  - text: "Turn off the radio."
    names: "radio"
  - text: "Give me the apple."
    names: "apple"
  - text: "Pick up the pencil and put it in the cup."
    names: "pencil"
  - text: "Put the eggplant into the oven."
    names: "oven"
  - text: "Shake the bottle."
    names: "shake"
  - text: "Hand me the remote control."
    names: "remote"
  - text: "Put the fork next to the plate."
    names: "fork"
  - text: "Write your name on the plate."
    names: "write"
  - text: "Put the doll in the bowl, then clap your hands."
    names: "clap"
  - text: "Tell me a joke."
    names: "joke"
  - text: "Put the block on the chair."
    names: "chair"
  - text: "Squeeze the bunny."
    names: "squeeze"
  - text: "Take the phone and put it in the basket."
    names: "phone"
  - text: "Put the cup in the sink."
    names: "sink"
