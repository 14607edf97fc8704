# The words of instructions the offline reasoner reads, beside knowledge.yaml (which holds the
# objects: kinds, synonyms, categories, properties). Loaded and checked by lexicon.py; the
# instruction reader, its spelling tolerance and grounding all take their word lists from here.
#
# verbs        the verbs of each frame, as phrases. hold: the goal is to hold the object ("pick up",
#              "hand me"); place: move it somewhere ("put", "drop"); stack: build one stack;
#              unsupported: actions the robot cannot do (refused by name, never guessed).
# prepositions the words that introduce a destination, by the placement they ask for.
# colours      canonical colour -> other words for it; sizes: canonical size -> words;
# superlatives min / max -> words (by size); sides: side word -> canonical side.
# generic      nouns that name any object ("thing", "item"); universal / existential: quantity words;
# numbers      number words -> value; pronouns; mass_nouns (a "the" before them means all of it);
# fillers      words a noun phrase may carry that say nothing about which object it is.
# texting      texting forms and common misspellings of function words -> their plain spelling
#              (whole tokens only).
# contractions contractions written without an apostrophe -> their expansion (whole tokens only).
# known_words  real words the spelling tolerance must never "correct" into a known object or word,
#              beside the system dictionary (/usr/share/dict/words, Debian's wamerican, when
#              installed): chiefly household objects the robot does not have, so "jug" is refused as
#              an unknown object instead of read as "mug".

verbs:
  hold: [grab hold of, take hold of, get hold of, catch hold of, pick up, pick out, spot, identify, rescue, pick, grab,
         take, lift up, lift, grasp, fetch, get, hold, retrieve, collect, hand me, give me, remove, find, locate,
         uncover, pass]
  place: [put, place, set, drop, move, leave, lay, tuck, transfer, stick, toss, store, deposit, bring, carry, relocate,
          shift, pop, chuck, lower, slide, plop, stash, park, return]
  stack: [stack, nest, pile]
  unsupported: [throw, spray, squirt, splash, sprinkle, wipe, pour, open, close, fold, cut, chop, slice, sing, dance, wash, clean, cook, boil, fry, eat, drink,
                throw away, turn on, turn off, switch on, switch off, unlock, lock, write, draw, paint, peel, squeeze,
                shake, spin, kick, sweep, mop, iron, charge, plug in, tie, untie, sew, knit, type, call, weigh, measure,
                smash, break, tear, rip, light, burn, heat, microwave, freeze, melt, feed, pet, wrap, unwrap]

prepositions:
  in: [in, into, inside, within]
  on: [on, onto, atop, over, upon]
  to: [to]

colours:
  red: [crimson, scarlet, ruby, maroon, reddish]
  orange: [orangish]
  yellow: [golden, gold, yellowish]
  green: [greenish]
  blue: [navy, azure, cyan, bluish, blueish]
  purple: [violet, lilac, lavender, purplish]
  pink: [magenta, pinkish]
  white: [ivory]
  grey: [gray, silver, charcoal grey, greyish, grayish]
  black: [charcoal]
  brown: [tan, beige, brownish]

sizes:
  small: [small, little, tiny, wee, mini, smallish, teeny]
  medium: [medium, mid, med, middle-sized, average]
  large: [large, big, huge, giant, massive, biggish, largish]

superlatives:
  # a comparative names the one of a pair ("there are two bowls, the bigger one"): read as the superlative
  min: [smallest, tiniest, teeniest, weeniest, littlest, least big, shortest, lightest, smaller, tinier, littler]
  max: [biggest, largest, tallest, heaviest, hugest, bigger, larger, taller, heavier]

sides:
  left: [left, leftmost]
  right: [right, rightmost]
  front: [front, frontmost]
  back: [back, backmost, rear]
  middle: [middle, middlemost, central, center, centre]

generic: [object, item, thing, something, anything, everything, stuff, one, ones, supply]
universal: [all, every, each, everything]
existential: [a, an, any, some, something, anything, one]
numbers: {one: 1, two: 2, three: 3, four: 4, five: 5, six: 6}
pronouns: [it, them, this, that, one, itself, him, her]
mass_nouns: [food, stuff, produce, cutlery, stationery, kitchenware, laundry, drinkware, tableware, dishware, crockery,
             glassware, silverware]

fillers: [the, of, that, which, is, are, table, scene, here, there, please, also, other, remaining, rest, available,
          visible, from, in, on, this, these, those, just, only, single, exactly, precisely, you, see, can, lying,
          sitting, placed, currently, now, down, me, up, my, your, our, their, his, her, else, own, little, favourite,
          favorite]

texting:
  u: you
  ya: you
  yu: you
  ur: your
  r: are
  pls: please
  plz: please
  plse: please
  pleas: please
  pleae: please
  pleaes: please
  thx: thanks
  thnx: thanks
  ty: thanks
  da: the
  teh: the
  hte: the
  th: the
  tha: the
  thr: the
  n: and
  nd: and
  an': and
  "&": and
  w/: with
  w: with
  w/o: without
  wit: with
  b4: before
  bc: because
  cuz: because
  coz: because
  abt: about
  thru: through
  rn: now
  nvm: never mind
  k: okay
  ok: okay
  kk: okay
  wat: what
  wht: what
  sumthing: something
  smth: something
  somethings: something is
  anythings: anything is
  # speech-to-text slips of object words (a dictated "blue" written "blew")
  blew: blue
  bowel: bowl
  bowels: bowls
  seizures: scissors
  sizzors: scissors
  sth: something
  evrything: everything
  everythin: everything
  evrythin: everything
  anythin: anything
  nothin: nothing
  somethin: something
  gimme: give me
  gimmie: give me
  gonna: going to
  gotta: have to
  outta: out of
  ontop: onto
  insde: inside
  intothe: into the
  inthe: in the
  onthe: on the
  tothe: to the
  2nd: second
  1st: first
  3rd: third
  frist: first
  firts: first
  fisrt: first
  thne: then
  thn: then
  hten: then
  aftr: after
  befor: before
  otherwse: otherwise
  otherwize: otherwise
  othewise: otherwise
  els: else
  incase: in case
  pleeease: please
  pleeeease: please
  plzz: please
  plss: please
  bowlz: bowls
  blox: blocks
  mv: move
  blu: blue
  grn: green
  ylw: yellow
  prpl: purple
  pnk: pink
  whatevs: whatever
  whateva: whatever
  smol: small
  lrg: large
  sml: small
  in2: into
  on2: onto
  bsides: beside
  blk: black
  orng: orange
  gry: grey
  brwn: brown
  hav: have
  xcept: except
  exept: except
  waterbottle: water bottle
  gluestick: glue stick
  sellotape: tape
  pik: pick
  pikc: pick
  wats: what is
  farest: farthest
  furtherst: farthest
  lil: little
  rght: right
  infront: in front
  bck: back
  nein: "no"
  nee: "no"
  perdon: sorry
  pardon: sorry
  scusa: sorry
  entschuldigung: sorry
  aehm: um
  ahm: um
  ehm: um
  emm: um
  bitte: please
  por favor: please
  merci: thanks
  gracias: thanks
  danke: thanks
  cn: can
  cld: could
  cud: could
  wud: would
  shud: should
  shld: should
  bx: box
  lft: left
  rgt: right
  rt: right
  nr: near
  btwn: between
  frnt: front
  obj: object
  dat: that
  dis: this
  dem: them
  em: them
  "'em": them
  w/e: whatever
  wateva: whatever
  watever: whatever
  whatev: whatever
  wanna: want to
  ppl: people
  bcuz: because
  becuz: because
  u're: you are
  ya'll: you all
  dunno: do not know
  lemme: let me
  rite: right
  ryt: right
  thers: there is
  ther: there
  carefull: carefully
  carefuly: carefully
  nxt: next
  colr: colour
  colur: colour
  clr: colour

contractions:
  dont: do not
  doesnt: does not
  didnt: did not
  isnt: is not
  arent: are not
  wasnt: was not
  werent: were not
  cant: can not
  wont: will not
  wouldnt: would not
  shouldnt: should not
  couldnt: could not
  hasnt: has not
  havent: have not
  hadnt: had not
  mustnt: must not
  theres: there is
  thats: that is
  wheres: where is
  whats: what is
  heres: here is
  im: i am
  ive: i have
  youre: you are
  youve: you have
  youll: you will
  theyre: they are
  weve: we have
  lets: let us
  itll: it will
  ill: i will
  id: i would
  wed: we would
  whos: who is
  hows: how is

known_words: [jug, pan, pot, kettle, spoon, fork, chopsticks, ladle, spatula, whisk, tray, mat, napkin, towel, sponge,
              pen, pencil, marker, crayon, eraser, ruler, stapler, notebook, book, paper, folder, envelope, letter,
              phone, laptop, tablet, keyboard, monitor, screen, remote, charger, cable, battery, headphones, camera,
              keys, key, wallet, coin, coins, glasses, watch, ring, hat, sock, socks, shoe, shoes, shirt, glove,
              ball, car, truck, train, teddy, puzzle, dice, card, cards, balloon, kite, robot, dog, cat, fish,
              apple, orange, lemon, lime, grape, grapes, pear, peach, carrot, potato, tomato, onion, pepper, egg,
              eggs, bread, cheese, cake, cookie, candy, sandwich, pizza, water, milk, juice, coffee, tea, soup,
              soap, shampoo, toothbrush, comb, brush, mirror, candle, lamp, vase, flower, flowers, plant, pillow,
              blanket, chair, sofa, drawer, shelf, door, window, floor, sink, fridge, oven, stove, microwave,
              dishwasher, bin, bag, backpack, jar, glass, tumbler, beaker, can, tin, lid, cork, straw, bucket, hammer, screwdriver, wrench,
              nail, screw, drill, saw, rope, string, thread, needle, button, zipper, sticker, stamp, clip, pin,
              magnet, sponge, rag, cloth, doll, bunny, mouse, cube, mug, cup, plate, bowl, basket, box, knife,
              scissors, glue, tape, banana, eggplant, bottle, bleach]

# skippable    words that may follow the noun of a phrase without saying which object it is
#              ("the plate again", "the basket too"): skipped, with a note in the trace.
# clause_openers words that start a clause after a noun phrase ("the basket where it belongs",
#              "the box so nobody trips"): the phrase ends before them.
skippable: [sometime, someday, bro, bruh, fam, ja, yah, again, too, also, now, please, carefully, gently, tonight, tomorrow, later, meanwhile, thanks, there, here, back, away, already, anymore, today, right, quickly,
            carefully, gently, slowly, soon, asap, properly, nicely, neatly, safely, instead, then, first, later, ok,
            okay, pronto, real, quick, thx, thank, cheers, anywhere, somewhere, over, together, all, both, yet,
            again, mate, buddy, robot, bot, dude, sir, kindly, hey, hi, lol, haha, pal]
clause_openers: [where, so, because, since, for, like, without, cause, coz, cuz, thanks, thank, before, after, this,
                 once, right, same, nice, as, its, it, they, she, he, we, you, i, theyre, whichever, just, to, with,
                 from, away, near, until, till, while]

# hedges       phrases that soften a request without changing it, removed wherever they stand
#              (whole words only; longest first).
hedges: [excuse me, is it alright if you, is it all right if you, is it ok if you, is it okay if you, do the needful and, whenever you feel ready, and with a soft breath, if it were up to me, if it was up to me, if you could be so kind, if you would be so kind, 'if you could,', 'if you can,', 'if you are able,', "if you're able,", if it is possible for you, if it's possible for you, if you'd be so kind, if you would be so kind, and i mean only if you can, if it's not a bother, if it is not a bother, po, when you are ready, when you're ready, whenever you are ready, whenever you're ready, if you are not busy, if you're not busy, krub, krap, for the record, if it isn't a bother, if it isn't any bother, if it is not any bother, if it's not any bother, if it is not a bother, if it is not too much trouble, if it's not too much trouble, if that is not too much trouble, if you do not mind,
         if you don't mind, if you dont mind, if you would not mind, if that is okay, if that is ok, if that's ok,
         if that's okay, this time, no hurry at all, no rush at all, it might be best to, it would be best to, it'd be best to, it's best to,
         it is best to, i'd really appreciate it if you, i would really appreciate it if you,
         whenever you're done with whatever you're doing, whenever you are done with whatever you are doing,
         when you're done with what you're doing, when you are done with what you are doing, what are you waiting for, what r u waiting for, only if you want to, only if you want,
         if you want to, if you want, while you're at it, while you are at it, if you've got a moment,
         if you have got a moment, lol, lmao, haha, if that's all right, if that is all right, if it's all right, if it is all right,
         if that's fine, if that is fine, if that works, just this once, if possible, when you have a moment,
         when you get a chance, when you get a sec, by any chance, i guess, i think, i suppose, i reckon, i believe,
         probably, possibly, perhaps, maybe, kind of, sort of, please and thank you, thank you very much, thank you,
         thanks a lot, thanks a bunch, thanks so much, thanks, cheers, for me, real quick, quickly, if you like,
         no rush, no hurry, at your convenience, whenever you can, if you please, pretty please,
         i was wondering if you could, i was wondering whether you could, i was wondering whether you might,
         i was wondering if you might, i wonder if you could, do you think you could, do you think you can,
         might i ask you to, may i ask you to, would it be too much to ask to, would it be too much to ask you to,
         i am hoping you would, i'm hoping you'd, hoping you would, hoping you'd, i was hoping you could,
         i was hoping you would, sorry to bother you but, sorry to bother you, sorry to bother,
         it would be great if you could, it'd be great if you could, it would be nice if you could,
         it'd be nice if you could, it would be lovely if you could, would you be able to, are you able to,
         if it is no bother, if it's no bother, if it is alright with you, if it's alright with you,
         if it is okay with you, if it's okay with you, if that's alright, if that is alright, when you get a moment,
         when you have a sec, if you get a chance, if you have a chance, if that makes sense, you're the best,
         you are the best, thanks a million, thank you so much, much appreciated, appreciate it, just to be safe,
         to be safe, to be on the safe side, if you would be so kind, would you kindly, kindly, um, umm, uh, erm,
         hmm, hmmm, oh, ah, you know, right away, straight away, at once, asap, like i said, as i said, okay so, ok so, alright so, so yeah,
         i'd love it if you, i would love it if you, i'd like it if you, i would like it if you,
         i'd appreciate it if you, i would appreciate it if you, i'd love it if you could, i would love it if you could,
         i'd like it if you could, i would like it if you could, i'd appreciate it if you could,
         i would appreciate it if you could, i'd love it if you would, i would appreciate it if you would, just,
         if you wouldn't mind, if you would not mind, if it is not too much to ask, if it's not too much to ask,
         when you are free, when you're free, when you have time, no exceptions, and let's go, let's go,
         please do, any chance you could, any chance you can, is there any chance you could, could i trouble you to,
         could i bother you to, might you, would you be good enough to, would you be so good as to,
         would you be kind enough to, be good enough to, be so good as to, if you would, if you'd, no pressure,
         only if you can, if it is not too much bother, if it isn't too much bother, if it's not too much bother,
         if it is no trouble, if it's no trouble, it is fine if not but, it's fine if not but, it's fine if not,
         it is fine if not, dear robot, dear, it would help if you could, it would help if you,
         it would really help if you, it'd help if you, i'd be grateful if you could, i would be grateful if you could,
         i'd be grateful if you would, i would be grateful if you, i'd be grateful if you, when you can,
         if you get a moment, if you have a moment, carefully, gently, for me please]
