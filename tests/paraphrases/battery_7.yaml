name: battery_7
written: "2026-12-20, blind: by a helper who had read only NOTATION.md and OBJECTS.md, before any parser ran on it"
cases:
  # ---- voice 1: texting and typos ----
  - text: "pls put teh bananna in da bowl"
    goal: 'put(banana, in, bowl)'
  - text: "can u put the scisors in the baskit thx"
    goal: 'put(scissors, in, basket)'
  - text: "grab the elefant plz"
    goal: 'hold(elephant)'
  - text: "put da mugg on the plate"
    goal: 'put(cup, on, plate)'
  - text: "stack all teh blocks pls"
    goal: 'stack(all block)'
  - text: "dont put the knife in the bowl put it in the box"
    goal: 'put(knife, in, box)'
  - text: "theres a bunnie under the box get it 4 me"
    goal: 'hold(bunny)'
  - text: "put evrything thats on the plate in the baskit"
    goal: 'put(all * on[plate], in, basket)'
  - text: "hand me the biggest blok"
    goal: 'hold(largest block)'
  - text: "put the red blcok in the blue bowll"
    goal: 'put(red block, in, blue bowl)'
  - text: "if the cup is empty put the glue stik in it"
    goal: 'if(empty(cup), put(glue, in, cup))'
  - text: "put all the toys in the bin except the dol"
    goal: 'put(all toy except[doll], in, basket)'
  - text: "put teh eggplnt next to the bananna"
    goal: 'put(eggplant, beside, banana)'
  - text: "its ok just put the tape in the box lol"
    goal: 'put(tape, in, box)'
  - text: "plz put the small bottel behind the baskit"
    goal: 'put(small bottle, behind, basket)'
  - text: "gimme the knif thats on the plate"
    goal: 'hold(knife on[plate])'
  - text: "put the bleech in the box so da kids cant get it"
    goal: 'put(bleach, in, box)'
  - text: "put 2 blocks in da bowl k"
    goal: 'put(2 block, in, bowl)'
  - text: "thx now put the mous left of the tape"
    goal: 'put(mouse, left_of, tape)'
  - text: "put the dol in the bowl thats closest to the mugg"
    goal: 'put(doll, in, bowl next_to[cup])'
  - text: "put evrything back how it was b4 pls"
    goal: 'restore'
  - text: "watch wat i do then do the same thing ok"
    goal: 'imitate'
  - text: "put the elefant in whichever bowl has teh most stuff"
    goal: 'put(elephant, in, bowl most_items)'
  - text: "pick up da green thing on the left"
    goal: 'hold(left green *)'
  - text: "put da bananna on the plate n take everything else off it"
    goal: 'put(banana, on, plate, keep_out=*)'
  - text: "theres a bananna hiding under the box grab it pls"
    goal: 'hold(banana)'

  # ---- voice 2: numbered steps ----
  - text: "1. put the banana on the plate 2. put the eggplant on the plate"
    goal: 'seq(put(banana, on, plate), put(eggplant, on, plate))'
  - text: "1) Put the knife in the box. 2) Put the scissors in the box too."
    goal: 'seq(put(knife, in, box), put(scissors, in, box))'
  - text: "1. stack the red blocks 2. stack the blue blocks"
    goal: 'seq(stack(all red block), stack(all blue block))'
  - text: "1. If the bowl is empty, put the bunny in it. 2. Put the doll on the plate."
    goal: 'seq(if(empty(bowl), put(bunny, in, bowl)), put(doll, on, plate))'
  - text: "1) glue stick in the cup 2) tape in the basket 3) scissors in the box"
    goal: 'seq(put(glue, in, cup), put(tape, in, basket), put(scissors, in, box))'
  - text: "Step 1: put the mouse beside the tape. Step 2: hand me the scissors."
    goal: 'seq(put(mouse, beside, tape), hold(scissors))'
  - text: "1. Put the small bowl in the large bowl. 2. Put the banana in the small bowl."
    goal: 'seq(put(small bowl, in, large bowl), put(banana, in, small bowl))'
  - text: "1. move the elephant to the basket 2. if there is a bunny, move it to the basket as well"
    goal: 'seq(put(elephant, in, basket), if(exists(bunny), put(bunny, in, basket)))'
  - text: "1) Put the bleach behind the box. 2) Put the bottle in front of the box."
    goal: 'seq(put(bleach, behind, box), put(bottle, in_front_of, box))'
  - text: "1. Put all the food on the plate. 2. Put the toys in the basket."
    goal: 'seq(put(all food, on, plate), put(all toy, in, basket))'
  - text: "1. Put the cup on the right on the plate. 2. Put the cup on the left in the bowl."
    goal: 'seq(put(right cup, on, plate), put(left cup, in, bowl))'
  - text: "1) Put the yellow block on the green block 2) put the red block on the yellow block"
    goal: 'seq(put(yellow block, on, green block), put(red block, on, yellow block))'
  - text: "1. check if there's a knife on the table. 2. if there is, put it in the box. 3. if not, put the scissors in the box."
    goal: 'if(exists(knife), put(knife, in, box), put(scissors, in, box))'
  - text: "1. Put the doll in the cup. 2. Put the cup in the basket."
    goal: 'seq(put(doll, in, cup), put(cup, in, basket))'
  - text: "1) put the eggplant in the bowl unless the bowl already has something in it 2) put the banana on the plate"
    goal: 'seq(if(empty(bowl), put(eggplant, in, bowl)), put(banana, on, plate))'
  - text: "1. Put everything from the box into the basket. 2. Put the tape in the box."
    goal: 'seq(put(all * in[box], in, basket), put(tape, in, box))'
  - text: "1. Watch me. 2. Do what I did."
    goal: 'imitate'
  - text: "1) Put the largest bowl on the plate. 2) Put the smallest bowl inside it."
    goal: 'seq(put(largest bowl, on, plate), put(smallest bowl, in, largest bowl))'
  - text: "1. put three blocks in the basket 2. put the bunny in the basket too"
    goal: 'seq(put(3 block, in, basket), put(bunny, in, basket))'
  - text: "1. Put the mouse to the right of the tape. 2. Put the glue to the left of the tape."
    goal: 'seq(put(mouse, right_of, tape), put(glue, left_of, tape))'
  - text: "1. Put the pink doll in the bowl that is the same colour as it. 2. Hand me the bunny."
    goal: 'seq(put(pink doll, in, bowl matches_colour), hold(bunny))'
  - text: "1) bottle next to the cup 2) knife in the box, but only if the box is empty"
    goal: 'seq(put(bottle, beside, cup), if(empty(box), put(knife, in, box)))'
  - text: "1. Put the bunny in the basket. 2. Stack the blocks. 3. Give me the glue."
    goal: 'seq(put(bunny, in, basket), stack(all block), hold(glue))'
  - text: "1) Take whatever is in the cup and put it on the plate 2) then put the doll in the cup"
    goal: 'seq(put(* in[cup], on, plate), put(doll, in, cup))'
  - text: "1. The white elephant goes in the basket. 2. The grey elephant goes beside the basket."
    goal: 'seq(put(white elephant, in, basket), put(grey elephant, beside, basket))'

  # ---- voice 3: statements and wishes ----
  - text: "The banana belongs on the plate."
    goal: 'put(banana, on, plate)'
  - text: "The scissors go in the box."
    goal: 'put(scissors, in, box)'
  - text: "I'd like the doll in the basket."
    goal: 'put(doll, in, basket)'
  - text: "I want the toys in the bin."
    goal: 'put(all toy, in, basket)'
  - text: "Make the eggplant go in the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "It would be nice to have the mouse next to the tape."
    goal: 'put(mouse, beside, tape)'
  - text: "The blocks should all be in one stack."
    goal: 'stack(all block)'
  - text: "I'd love it if you handed me the glue stick."
    goal: 'hold(glue)'
  - text: "The bleach shouldn't be anywhere near the food; it goes in the box."
    goal: 'put(bleach, in, box)'
  - text: "My mug belongs on the plate, not in the bowl."
    goal: 'put(cup, on, plate)'
  - text: "Everything on the plate should end up in the basket."
    goal: 'put(all * on[plate], in, basket)'
  - text: "The cuddly toys live in the basket."
    goal: 'put(all soft, in, basket)'
  - text: "The red block wants to be on top of the blue one."
    goal: 'put(red block, on, blue block)'
  - text: "I'd prefer the bottle behind the bowl."
    goal: 'put(bottle, behind, bowl)'
  - text: "What I want is all the bowls in one pile."
    goal: 'stack(all bowl)'
  - text: "The doll that's in the cup ought to be in the bowl."
    goal: 'put(doll in[cup], in, bowl)'
  - text: "I wish the elephant were in the smallest box it fits in."
    goal: 'put(elephant, in, smallest box fits)'
  - text: "The tape's place is to the right of the glue."
    goal: 'put(tape, right_of, glue)'
  - text: "It'd be great if the kitchen knife ended up behind the basket."
    goal: 'put(knife, behind, basket)'
  - text: "The bunny needs to go in the bowl that has the fewest things in it."
    goal: 'put(bunny, in, bowl fewest_items)'
  - text: "The way it was before is how I want it."
    goal: 'restore'
  - text: "The yellow block should sit in the cup of the same colour."
    goal: 'put(yellow block, in, cup matches_colour)'
  - text: "I want the green block in front of the basket."
    goal: 'put(green block, in_front_of, basket)'
  - text: "The odd block out goes in the bowl."
    goal: 'put(odd block, in, bowl)'
  - text: "The bunny goes in the box, but the knife has to come out of there first."
    goal: 'put(bunny, in, box, keep_out=knife)'
    bug: "first run: refused: the offline reasoner did not understand 'the bunny in the box, but the knife has to come out of there' in 'The bunny goes in the box, but the knife has to come out of there first.': it names no destin"

  # ---- voice 4: hedges ----
  - text: "Maybe put the banana in the bowl?"
    goal: 'put(banana, in, bowl)'
  - text: "I guess the tape could go in the box."
    goal: 'put(tape, in, box)'
  - text: "If it's not too much trouble, could you hand me the scissors?"
    goal: 'hold(scissors)'
  - text: "Could you possibly stack the blocks?"
    goal: 'stack(all block)'
  - text: "Perhaps the elephant would look better beside the bunny."
    goal: 'put(elephant, beside, bunny)'
  - text: "Would you mind putting the mug in the basket, if you get a chance?"
    goal: 'put(cup, in, basket)'
  - text: "I think maybe the tape should go in the cup, if that's ok."
    goal: 'put(tape, in, cup)'
  - text: "I was sort of wondering if you could put the smallest block in the cup."
    goal: 'put(smallest block, in, cup)'
  - text: "If you don't mind, put everything except the bleach in the basket."
    goal: 'put(all * except[bleach], in, basket)'
  - text: "Could you maybe grab the purple doll for me?"
    goal: 'hold(purple doll)'
  - text: "Possibly put the bleach in the basket, I suppose."
    goal: 'put(bleach, in, basket)'
  - text: "Um, if possible, put the bottle to the left of the bowl?"
    goal: 'put(bottle, left_of, bowl)'
  - text: "Would it be too much to ask to put the toys in the basket, apart from the blocks?"
    goal: 'put(all toy except[block], in, basket)'
  - text: "I suppose you could put the glue in the empty cup."
    goal: 'put(glue, in, empty cup)'
  - text: "Could you perhaps put the doll in the bowl with the most things in it?"
    goal: 'put(doll, in, bowl most_items)'
  - text: "Maybe, if there's a banana somewhere, put it on the plate."
    goal: 'if(exists(banana), put(banana, on, plate))'
  - text: "I guess I'd like things back where they were, if you can manage."
    goal: 'restore'
  - text: "If you could, maybe watch what I do and copy it?"
    goal: 'imitate'
  - text: "Kind of hoping you'd put two blocks in the basket."
    goal: 'put(2 block, in, basket)'
  - text: "Could you possibly put the scissors behind the box, just to be safe?"
    goal: 'put(scissors, behind, box)'
  - text: "Not sure, but maybe put the large bunny in the largest basket?"
    goal: 'put(large bunny, in, largest basket)'
  - text: "If it's no bother, put the rabbit in the green bowl."
    goal: 'put(bunny, in, green bowl)'
  - text: "Perhaps pick up the cup nearest the plate?"
    goal: 'hold(cup next_to[plate])'
  - text: "I think the blue doll might be under the box; could you possibly fetch it for me?"
    goal: 'hold(blue doll)'

  # ---- voice 5: corrections mid-sentence ----
  - text: "Put the cup in the bowl, no wait, on the plate."
    goal: 'put(cup, on, plate)'
  - text: "Put two blocks, sorry, three, in the basket."
    goal: 'put(3 block, in, basket)'
  - text: "Hand me the knife, I mean the scissors."
    goal: 'hold(scissors)'
  - text: "Put the banana in the basket, actually make that the eggplant."
    goal: 'put(eggplant, in, basket)'
  - text: "Stack the bowls, er, no, the blocks."
    goal: 'stack(all block)'
  - text: "Put the doll in the bowl. Wait, not the doll, the bunny."
    goal: 'put(bunny, in, bowl)'
  - text: "Put the glue in the box, no, next to the box."
    goal: 'put(glue, beside, box)'
  - text: "Put the tape on the left of the mouse — sorry, on the right."
    goal: 'put(tape, right_of, mouse)'
  - text: "Put the red block in the cup, or rather the blue block."
    goal: 'put(blue block, in, cup)'
  - text: "Put the banana on the plate and then the eggplant, actually no, eggplant first."
    goal: 'seq(put(eggplant, on, plate), put(banana, on, plate))'
  - text: "Grab the bottle, scratch that, put the bottle in the basket."
    goal: 'put(bottle, in, basket)'
  - text: "Put the elephant in the large basket, I mean the small one."
    goal: 'put(elephant, in, small basket)'
  - text: "Put all the toys in the bin, um, all except the blocks."
    goal: 'put(all toy except[block], in, basket)'
  - text: "Put the knife in the bowl — no no, the box, knives don't go in bowls."
    goal: 'put(knife, in, box)'
    bug: "first run: refused: the offline reasoner did not understand 'the box, knives do not go in bowls' in \"Put the knife in the bowl \u2014 no no, the box, knives don't go in bowls.\": it names two objects ('box' and 'bowl')"
  - text: "Put one block, make it two, on the plate."
    goal: 'put(2 block, on, plate)'
  - text: "Pick up the mouse. Sorry, I meant put the mouse in the box."
    goal: 'put(mouse, in, box)'
  - text: "Put the bleach beside the bottle, correction: behind the bottle."
    goal: 'put(bleach, behind, bottle)'
  - text: "Put the leftmost cup in the basket, sorry, the rightmost one."
    goal: 'put(right cup, in, basket)'
  - text: "First the bunny in the basket, then the doll — no, reverse that."
    goal: 'seq(put(doll, in, basket), put(bunny, in, basket))'
  - text: "Put the yellow doll, no, the white doll, on the plate."
    goal: 'put(white doll, on, plate)'
  - text: "Put the scissors in the cup, wait, in the box, yes, the box."
    goal: 'put(scissors, in, box)'
  - text: "Put the glue stick in the basket — not the basket, the bowl — thanks."
    goal: 'put(glue, in, bowl)'
    bug: "first run: refused: the offline reasoner did not understand 'the basket, not the basket, the bowl -' in 'Put the glue stick in the basket \u2014 not the basket, the bowl \u2014 thanks.': it names two objects ('basket' and 'bowl')"
  - text: "Put three blocks in the bowl, hmm, no, just one block."
    goal: 'put(block, in, bowl)'
  - text: "Stack the cups. Oh, I meant the bowls, not the cups."
    goal: 'stack(all bowl)'

  # ---- voice 6: long requests with reasons and asides ----
  - text: "My daughter is coming over and she loves animals, so put the stuffed animals in the basket where she can find them."
    goal: 'put(all animal, in, basket)'
  - text: "I'm about to cook dinner and I'll need the eggplant, so could you put it on the plate for me?"
    goal: 'put(eggplant, on, plate)'
  - text: "The kids are visiting this afternoon and I don't want any accidents, so put everything sharp in the box."
    goal: 'put(all sharp, in, box)'
  - text: "I've been working at this desk all day and it's a mess, so please put all the office supplies in the basket."
    goal: 'put(all office, in, basket)'
  - text: "My mum's coming over and she hates clutter, so stack all the blocks into one tower before she gets here."
    goal: 'stack(all block)'
  - text: "I spilled a bit of water on the table earlier and I don't want the mouse to get wet, so move it onto the plate."
    goal: 'put(mouse, on, plate)'
  - text: "The cat keeps knocking things off the table, so could you put the bottle in the basket where it's safe?"
    goal: 'put(bottle, in, basket)'
  - text: "We're sealing up a parcel tonight and I can never find the thing for it, so please hand me the tape."
    goal: 'hold(tape)'
  - text: "My son broke his toy car and wants to fix it himself, so hand me the glue and I'll pass it on to him."
    goal: 'hold(glue)'
  - text: "Since the bowl on the left is already full of fruit, put the eggplant in the one on the right instead."
    goal: 'put(eggplant, in, right bowl)'
  - text: "I'm having friends over for lunch and the table needs to look tidy, so put the toys in the hamper and then the food on the plate."
    goal: 'seq(put(all toy, in, basket), put(all food, on, plate))'
  - text: "That bleach is really nasty and my toddler crawls around here, so put it behind the box where she can't see it."
    goal: 'put(bleach, behind, box)'
  - text: "I'm trying to photograph the elephant on its own, so put everything else that's on the plate into the basket."
    goal: 'put(all * on[plate] except[elephant], in, basket)'
    bug: "first run: silently wrong: goal.obj: 0 exclude, expected 1"
  - text: "Because the blue bowl is my favourite, I'd like the banana in it rather than in the white one."
    goal: 'put(banana, in, blue bowl)'
  - text: "I'm colour-coding my desk today, so the red block goes in whichever cup has the same colour as it."
    goal: 'put(red block, in, cup matches_colour)'
  - text: "The grey mouse is the one I use for work and I keep losing it, so put it right next to the tape where I'll see it."
    goal: 'put(grey mouse, beside, tape)'
  - text: "My little brother rearranged everything while I was out and now I can't find anything - can you put it all back how it was?"
    goal: 'restore'
  - text: "I want to teach you how I like the desk set up, so watch carefully what I do and then do exactly the same."
    goal: 'imitate'
  - text: "I think my nephew hid the doll - it's under the box, I believe - could you get it out for me?"
    goal: 'hold(doll)'
  - text: "Since the small box is too tiny for the elephant, put it in the smallest container it actually fits in."
    goal: 'put(elephant, in, smallest container fits)'
  - text: "My flatmate keeps stealing my snacks, so hide the banana in the box."
    goal: 'put(banana, in, box)'
  - text: "We're doing crafts with the kids later, so gather the arts and crafts things into the basket, except the scissors, which I'll hand out myself."
    goal: 'put(all craft except[scissors], in, basket)'
  - text: "The plate in the middle is the one the guests will use, so put the banana on the middle plate, not the others."
    goal: 'put(banana, on, middle plate)'
  - text: "I'm about to put my shopping down and need room, so before you stack the bowls, move the eggplant out of the bowl and onto the plate."
    goal: 'seq(put(eggplant in[bowl], on, plate), stack(all bowl))'
    bug: "first run: silently wrong: goal: expected steps in order, got Place(obj='the eggplant out of the bowl and' ..."

  # ---- voice 7: words after the destination ----
  - text: "Put the cup on the plate, from where you stand."
    goal: 'put(cup, on, plate)'
  - text: "Put the bunny in the basket again."
    goal: 'put(bunny, in, basket)'
  - text: "Put the block in the basket, so nobody trips."
    goal: 'put(block, in, basket)'
  - text: "Put the scissors in the box where they belong."
    goal: 'put(scissors, in, box)'
  - text: "Place the eggplant on the plate for now."
    goal: 'put(eggplant, on, plate)'
  - text: "Put the elephant beside the doll, please and thank you."
    goal: 'put(elephant, beside, doll)'
  - text: "Set the bottle behind the bowl, out of the way."
    goal: 'put(bottle, behind, bowl)'
  - text: "Put the knife in the box, for safety's sake."
    goal: 'put(knife, in, box)'
  - text: "Put the glue in the cup once more."
    goal: 'put(glue, in, cup)'
  - text: "Drop the tape in the basket when you get a sec."
    goal: 'put(tape, in, basket)'
  - text: "Put the eggplant in the large bowl, like yesterday."
    goal: 'put(eggplant, in, large bowl)'
  - text: "Put the mouse to the left of the tape, same as always."
    goal: 'put(mouse, left_of, tape)'
  - text: "Stack the blocks, nice and neat."
    goal: 'stack(all block)'
  - text: "Put the doll in the cup, carefully, it's fragile."
    goal: 'put(doll, in, cup)'
  - text: "Hand me the bleach, slowly, with the cap up."
    goal: 'hold(bleach)'
  - text: "Put all the toys in the basket before bedtime."
    goal: 'put(all toy, in, basket)'
  - text: "Put the banana in front of the cup so I remember to eat it."
    goal: 'put(banana, in_front_of, cup)'
  - text: "Put the small block on the big block, just like in the picture."
    goal: 'put(small block, on, large block)'
  - text: "Put the bunny in the bowl nearest the basket, as you did before."
    goal: 'put(bunny, in, bowl next_to[basket])'
  - text: "Put the bottle to the right of the cup, on the table there."
    goal: 'put(bottle, right_of, cup)'
  - text: "Put the bunny on the plate and leave it there."
    goal: 'put(bunny, on, plate)'
  - text: "Put the red bowl on the plate, right in the centre of it."
    goal: 'put(red bowl, on, plate)'
  - text: "Put everything from the bowl into the basket, all of it, don't leave anything behind."
    goal: 'put(all * in[bowl], in, basket)'
  - text: "Put the tape in the box, then the glue in the box, in that order, thanks."
    goal: 'seq(put(tape, in, box), put(glue, in, box))'

  # ---- voice 8: plain polite or terse commands ----
  - text: "Cup in basket."
    goal: 'put(cup, in, basket)'
  - text: "Please stack the bowls."
    goal: 'stack(all bowl)'
  - text: "Give me the banana."
    goal: 'hold(banana)'
  - text: "Glue in the basket. Now."
    goal: 'put(glue, in, basket)'
  - text: "Please put the eggplant in the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "Pick up the blue cup."
    goal: 'hold(blue cup)'
  - text: "Put the doll beside the bottle, please."
    goal: 'put(doll, beside, bottle)'
  - text: "Grab the largest bowl."
    goal: 'hold(largest bowl)'
  - text: "Put the tape behind the mouse."
    goal: 'put(tape, behind, mouse)'
  - text: "Kindly place the elephant in the basket."
    goal: 'put(elephant, in, basket)'
  - text: "Put every block in the bowl."
    goal: 'put(all block, in, bowl)'
  - text: "Stack three blocks."
    goal: 'stack(3 block)'
  - text: "Put the medium bowl on the plate."
    goal: 'put(medium bowl, on, plate)'
  - text: "Bunny on plate."
    goal: 'put(bunny, on, plate)'
  - text: "Please hand me the odd one out among the blocks."
    goal: 'hold(odd block)'
  - text: "Put the bleach to the left of the bottle."
    goal: 'put(bleach, left_of, bottle)'
  - text: "Put the cup farthest from the plate into the basket."
    goal: 'put(cup far_from[plate], in, basket)'
  - text: "Put the block that's left of the bowl into the cup."
    goal: 'put(block left_of[bowl], in, cup)'
  - text: "Put the banana on the empty plate."
    goal: 'put(banana, on, empty plate)'
  - text: "Give me the thing in the cup."
    goal: 'hold(* in[cup])'
  - text: "Put the green and the yellow blocks in the basket."
    goal: 'put(all green|yellow block, in, basket)'
  - text: "Stack all the cups, please."
    goal: 'stack(all cup)'
  - text: "Put the front cup on the plate."
    goal: 'put(front cup, on, plate)'
  - text: "Doll in the bowl that matches the bunny's colour."
    goal: 'put(doll, in, bowl matches_colour[bunny])'
  - text: "Put the smallest orange block behind the bowl."
    goal: 'put(smallest orange block, behind, bowl)'
  - text: "Hand me the bottle in front of the basket."
    goal: 'hold(bottle in_front_of[basket])'

  # ---- voice 9: conditions ----
  - text: "If the bowl's already got something in it, put the banana on the plate, otherwise in the bowl."
    goal: 'if(occupied(bowl), put(banana, on, plate), put(banana, in, bowl))'
  - text: "If there's nothing inside the cup, put the glue in it."
    goal: 'if(empty(cup), put(glue, in, cup))'
  - text: "Put the doll in the basket as long as there's no knife in there."
    goal: 'if(absent(knife in[basket]), put(doll, in, basket))'
  - text: "Hand me the scissors if you can see a pair anywhere."
    goal: 'if(exists(scissors), hold(scissors))'
    bug: "first run: refused: the offline reasoner did not understand 'you can see a pair anywhere' in 'Hand me the scissors if you can see a pair anywhere.': conditions can test 'the X is empty/full', 'there is (no) X'"
  - text: "Put the bunny in the bowl unless the bowl has something in it."
    goal: 'if(empty(bowl), put(bunny, in, bowl))'
  - text: "Put the eggplant in the red bowl if there is one, otherwise the plate."
    goal: 'if(exists(red bowl), put(eggplant, in, red bowl), put(eggplant, on, plate))'
  - text: "If there's a bleach bottle on the table, put it in the box."
    goal: 'if(exists(bleach), put(bleach, in, box))'
  - text: "If the basket is empty, put the blocks in it; otherwise stack them."
    goal: 'if(empty(basket), put(all block, in, basket), stack(all block))'
  - text: "When there's no banana, just hand me the eggplant."
    goal: 'if(absent(banana), hold(eggplant))'
  - text: "If the box is occupied, put the knife in the basket, else in the box."
    goal: 'if(occupied(box), put(knife, in, basket), put(knife, in, box))'
  - text: "Should there be a mouse here, put it next to the tape."
    goal: 'if(exists(mouse), put(mouse, beside, tape))'
  - text: "Unless there's already something on the plate, put the banana on it."
    goal: 'if(empty(plate), put(banana, on, plate))'
  - text: "If there's a blue cup, give me that; otherwise give me any cup."
    goal: 'if(exists(blue cup), hold(blue cup), hold(cup))'
  - text: "Put the elephant in the large box if it's empty, or else in the basket."
    goal: 'if(empty(large box), put(elephant, in, large box), put(elephant, in, basket))'
  - text: "If there aren't any blocks in the bowl, put two in."
    goal: 'if(absent(block in[bowl]), put(2 block, in, bowl))'
    bug: "first run: refused: the offline reasoner did not understand 'two in' in \"If there aren't any blocks in the bowl, put two in.\": it names no destination, and no placement before it says where"
  - text: "In case the cup is empty, drop the doll in it; if it isn't, put the doll beside the cup."
    goal: 'if(empty(cup), put(doll, in, cup), put(doll, beside, cup))'
  - text: "As long as there's nothing sharp in the basket, put the bunny in it."
    goal: 'if(absent(sharp in[basket]), put(bunny, in, basket))'
    bug: "first run: silently wrong: goal.condition: selects kinds [], expected ['knife', 'scissors']; goal.condition: relations [], expected ['located_in']; goal.then: expected nothing, got Place(obj='the bunny' ..."
  - text: "If there's any bleach, put it in the box; if there isn't, put the bottle in the box."
    goal: 'if(exists(bleach), put(bleach, in, box), put(bottle, in, box))'
  - text: "If the green bowl is empty put the banana in it, otherwise the yellow bowl."
    goal: 'if(empty(green bowl), put(banana, in, green bowl), put(banana, in, yellow bowl))'
  - text: "If you can find a knife, hide it in the box."
    goal: 'if(exists(knife), put(knife, in, box))'
  - text: "If the doll is in the cup, take it out and put it on the plate."
    goal: 'if(exists(doll in[cup]), put(doll in[cup], on, plate))'
  - text: "If there's a yellow block, stack the yellow blocks; if not, stack the red ones."
    goal: 'if(exists(yellow block), stack(all yellow block), stack(all red block))'
  - text: "Put the tape in the small box, provided the small box is empty."
    goal: 'if(empty(small box), put(tape, in, small box))'
  - text: "If there are no toys in the basket, put the elephant in it, or on the plate if there are."
    goal: 'if(absent(toy in[basket]), put(elephant, in, basket), put(elephant, on, plate))'

  # ---- voice 10: recovery wording, "or", anything/everything ----
  - text: "Oops, the cup fell - put it back on the plate."
    goal: 'put(cup, on, plate)'
  - text: "Whoops, I knocked the bunny off the plate; stick it back on there."
    goal: 'put(bunny, on, plate)'
    bug: "first run: refused: the offline reasoner did not understand 'it on there' in 'Whoops, I knocked the bunny off the plate; stick it back on there.': it names no destination, and no placement before it says where"
  - text: "Put anything sharp or poisonous in the box."
    goal: 'put(all scissors|knife|bleach, in, box)'
  - text: "Anything edible goes on the plate."
    goal: 'put(all food, on, plate)'
  - text: "Ugh, the blocks fell over. Stack them again."
    goal: 'stack(all block)'
  - text: "Sorry, I dropped the banana; could you put it back in the bowl?"
    goal: 'put(banana, in, bowl)'
  - text: "Put everything that's a toy or food in the basket."
    goal: 'put(all toy|food, in, basket)'
  - text: "Put anything sticky in the basket."
    goal: 'put(all sticky, in, basket)'
  - text: "I messed up the whole table, put everything back the way it was before I messed it up."
    goal: 'restore'
  - text: "The cat knocked the elephant into the bowl; move it back into the basket."
    goal: 'put(elephant, in, basket)'
  - text: "Oh no, the knife slid off the plate. Put it in the box this time."
    goal: 'put(knife, in, box)'
  - text: "Put any doll or bunny you see into the basket."
    goal: 'put(all doll|bunny, in, basket)'
  - text: "Everything in the basket should come out and go on the plate."
    goal: 'put(all * in[basket], on, plate)'
    bug: "first run: refused: the offline reasoner did not understand 'the basket should come out and on the plate' in 'Everything in the basket should come out and go on the plate.': the word 'should' is not an attribute the reas"
  - text: "Oops, I tipped the bowl and the eggplant rolled out - put it back in the bowl."
    goal: 'put(eggplant, in, bowl)'
  - text: "Put anything red or blue in the bin."
    goal: 'put(all red|blue *, in, basket)'
  - text: "My bad, I moved the tape. Put it back beside the glue."
    goal: 'put(tape, beside, glue)'
  - text: "Something knocked everything over; set the table back to how it was at the start."
    goal: 'restore'
  - text: "Put everything except the food and the toys in the box."
    goal: 'put(all * except[food, toy], in, box)'
  - text: "Anything dangerous - knives, scissors, bleach - goes behind the basket."
    goal: 'put(all dangerous, behind, basket)'
    bug: "first run: refused: the offline reasoner did not understand 'anything dangerous, knives, scissors, bleach' in 'Anything dangerous - knives, scissors, bleach - goes behind the basket.': it names two objects ('knives' and "
  - text: "Argh, the tower fell. Stack the bowls again."
    goal: 'stack(all bowl)'
  - text: "Damn, the bottle tipped over. Stand it up next to the bowl."
    goal: 'put(bottle, beside, bowl)'
  - text: "Put anything electronic or used for cleaning into the box."
    goal: 'put(all mouse|bleach, in, box)'
    bug: "first run: refused: the offline reasoner did not understand 'anything electronic or used for cleaning' in 'Put anything electronic or used for cleaning into the box.': no known object, category or description in it (unkn"
  - text: "Oops, the doll fell out of the bowl; it's under the box now, can you get it?"
    goal: 'hold(doll)'
  - text: "The glue rolled off - put it in the cup, or the bowl if the cup is taken."
    goal: 'if(occupied(cup), put(glue, in, bowl), put(glue, in, cup))'
    bug: "first run: refused: the offline reasoner did not understand 'the cup, or the bowl if the cup is taken' in 'The glue rolled off - put it in the cup, or the bowl if the cup is taken.': no known object, category or descript"

  # ---- extra coverage: keep_out, order words, relations ----
  - text: "Put the banana in the bowl, and if there's anything else in the bowl take it out first."
    goal: 'put(banana, in, bowl, keep_out=*)'
  - text: "Put the doll in the basket, but clear any sharp things out of the basket."
    goal: 'put(doll, in, basket, keep_out=sharp)'
  - text: "Put the doll in the basket, but first put the bunny there."
    goal: 'seq(put(bunny, in, basket), put(doll, in, basket))'
  - text: "Put the knife in the box. Before that, put the scissors in the box."
    goal: 'seq(put(scissors, in, box), put(knife, in, box))'
  - text: "Hand me the tape last; first put the glue in the cup."
    goal: 'seq(put(glue, in, cup), hold(tape))'
  - text: "Stack the blocks after you've put the banana on the plate."
    goal: 'seq(put(banana, on, plate), stack(all block))'
  - text: "Put the eggplant in the bowl farthest from the knife."
    goal: 'put(eggplant, in, bowl far_from[knife])'
  - text: "Put the block that's right of the box on the plate."
    goal: 'put(block right_of[box], on, plate)'
  - text: "Put the bunny behind the elephant, and do that last; start by putting the elephant in front of the basket."
    goal: 'seq(put(elephant, in_front_of, basket), put(bunny, behind, elephant))'
    bug: "first run: refused: the offline reasoner did not understand 'the elephant, and do that' in 'Put the bunny behind the elephant, and do that last; start by putting the elephant in front of the basket.': no known object, ca"
  - text: "Put the large red block into the occupied bowl."
    goal: 'put(large red block, in, occupied bowl)'
  - text: "Take the bunny behind the box and put it in the basket."
    goal: 'put(bunny behind[box], in, basket)'
  - text: "Put the odd cup out on the plate."
    goal: 'put(odd cup, on, plate)'
  - text: "Put the brown elephant in the bowl with the fewest things."
    goal: 'put(brown elephant, in, bowl fewest_items)'
  - text: "Put the black mouse in the smallest bowl it fits in."
    goal: 'put(black mouse, in, smallest bowl fits)'

refuse:
  - text: "Pick up the laptop."
    names: laptop
  - text: "pls hand me a spoon"
    names: spoon
  - text: "Wipe the plate clean."
    names: wipe
  - text: "Pour the water from the bottle into the cup."
    names: pour
  - text: "Open the box."
    names: open
  - text: "Cut the eggplant in half with the knife."
    names: cut
  - text: "Sing me a song, please."
    names: sing
  - text: "1. put the cup in the bowl 2. grab my phone"
    names: phone
  - text: "I'd like the apple on the plate."
    names: apple
  - text: "Maybe put the pen in the cup?"
    names: pen
  - text: "Peel the banana for me."
    names: peel
  - text: "Wash the mug, it's dirty."
    names: wash
  - text: "Hand me my wallet, if it's not too much trouble."
    names: wallet
  - text: "plz put teh book in da baskit"
    names: book
  - text: "Light the candle on the plate."
    names: candle
  - text: "Eat the banana."
    names: eat
  - text: "Put the pencil in the cup, where it belongs."
    names: pencil
  - text: "Throw me the ball."
    names: ball
  - text: "My kids are hungry, so cook the eggplant for them."
    names: cook
  - text: "Fold the tape in half."
    names: fold
# near repeats of a probe, a held-out task or an earlier battery (the writer had seen none of them); the
# first-run figure is quoted with and without them (RESULTS.md)
near_repeats_allowed:
  - "Bunny on plate."
  - "Eat the banana."
  - "Give me the banana."
  - "Grab the largest bowl."
  - "Maybe put the banana in the bowl?"
  - "Open the box."
  - "Pick up the blue cup."
  - "Pick up the laptop."
  - "Please stack the bowls."
  - "Put every block in the bowl."
  - "Put the front cup on the plate."
  - "Put the medium bowl on the plate."
  - "Stack three blocks."
  - "The banana belongs on the plate."
  - "Wipe the plate clean."
