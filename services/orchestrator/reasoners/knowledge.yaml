# Object knowledge for the offline reasoner: what a person knows about each kind of object.
#
# kinds: one entry per category noun perception reports (the simulator's 18-kind library), keyed
#   by the canonical noun. Fields:
#   synonyms     other nouns (one or several words) a detector or a user may use for it
#   categories   broader nouns an instruction may use ("toy", "container", "utensil", ...)
#   properties   knowledge predicates with a strength in (0, 1]: 1 = a typical member, lower = a
#                weaker member (tape can mend a mug, glue is what you would use). Absent = 0.
#   receptacle   things can be put in it (in) or on it (on); cover: an upside-down container that
#                can hide an object under it; capacity: how many objects it sensibly holds
#                (a cup takes one toy; 0 = unlimited)
#   graspable    TAMP can lift it (a plate cannot)
#   size_class   small | medium | large (typical, before measuring)
#   operations   skills it affords besides pick and place, handed to the VLA whole (open, close, turn on,
#                turn off, ...; none here: knowledge_libero.yaml's cabinet and stove have some)
#   footprint    round | box (default): its outline seen from above. Perception fits a box to
#                every object, and a box fitted to a disc has an arbitrary yaw whose corners lie
#                outside the disc; containment in a round receptacle uses the inscribed ellipse.
#
# phrases: rules from words in an instruction to knowledge predicates. A descriptive clause
#   ("something you would put in ratatouille", "what a child would sleep with") selects the
#   objects with the predicates of every rule whose words occur in it (all words of a rule's
#   entry must occur; entries are alternatives). Rules are by keyword, never by task.
#
# predicates: a short description, in plain words, of every predicate a kind's properties use
#   (loading fails when one is missing). The optional embedding fallback
#   (Knowledge.predicates_by_meaning, reasoners/embedding.py) compares a clause no phrase rule
#   covers with these descriptions, never with object labels: the clause picks a predicate, and
#   the predicate's strengths pick the object (glue 1.0 before tape 0.6 for "repair"). Write each
#   one as a person would ask for such a thing ("something to ..."), and do not let two
#   predicates with different members read alike (an ambiguous clause then finds nothing);
#   tests/test_knowledge_embeddings.py measures them.
kinds:
  doll:
    synonyms: [figurine, figure, toy figure, action figure, puppet, dolly, dollie]
    categories: [toy, doll]
    properties: {toy: 1.0, soft_toy: 0.9, child_safe: 1.0}
    size_class: small
  bunny:
    synonyms: [rabbit, toy bunny, stuffed bunny, plush bunny]
    categories: [toy, animal, stuffed animal]
    properties: {toy: 1.0, soft_toy: 1.0, child_safe: 1.0, animal: 1.0}
    size_class: small
  elephant:
    synonyms: [toy elephant, stuffed elephant]
    categories: [toy, animal, stuffed animal]
    properties: {toy: 1.0, soft_toy: 0.9, child_safe: 1.0, animal: 1.0}
    size_class: small
  block:
    synonyms: [cube, brick, toy block, building block]
    categories: [toy]
    properties: {toy: 0.9, child_safe: 0.9, stackable: 0.5}
    size_class: small
  eggplant:
    synonyms: [aubergine]
    categories: [vegetable, veg, veggie, food, produce]
    properties: {edible: 1.0, vegetable: 1.0, vegetarian: 1.0, cooking_ingredient: 1.0, ratatouille: 1.0}
    size_class: medium
  banana:
    synonyms: [plantain]
    categories: [fruit, food, produce]
    properties: {edible: 1.0, fruit: 1.0, vegetarian: 1.0, snack: 1.0, cooking_ingredient: 0.3}
    size_class: medium
  glue:
    synonyms: [glue stick, adhesive, glue bottle]
    categories: [office supply, tool, stationery]
    properties: {adhesive: 1.0, repair: 1.0, office: 0.8, craft: 0.9, hazard: 0.2}
    size_class: small
  tape:
    synonyms: [tape roll, roll of tape, roll, duct tape, sticky tape]
    categories: [office supply, stationery]
    properties: {adhesive: 0.6, repair: 0.6, office: 0.8, craft: 0.7, wrap: 1.0}
    size_class: small
  mouse:
    synonyms: [computer mouse]
    categories: [electronics, computer accessory, device, office supply]
    properties: {computer_input: 1.0, electronic: 1.0, office: 0.6}
    size_class: small
  cup:
    synonyms: [mug]  # not a glass, a beaker or a tumbler: OBJECTS.md says a cup or mug; a related kind is refused
    categories: [container, dish, drinkware, kitchenware]
    properties: {drinkware: 1.0, kitchenware: 1.0, stackable: 1.0}
    receptacle: in
    capacity: 1
    size_class: small
    footprint: round
  plate:
    synonyms: [platter, dish plate]
    categories: [dish, kitchenware, surface]
    properties: {kitchenware: 1.0, serving: 1.0}
    receptacle: "on"
    graspable: false
    size_class: large
    footprint: round
  bowl:
    synonyms: [dish, basin]
    categories: [container, dish, kitchenware]
    properties: {kitchenware: 1.0, serving: 0.8, stackable: 1.0}
    receptacle: in
    size_class: medium
    footprint: round
  basket:
    synonyms: [bin, hamper, crate, toy box]
    categories: [container, storage]
    properties: {storage: 1.0, stackable: 0.3}
    receptacle: in
    size_class: large
  container:
    synonyms: [box, tub, cover, bucket]  # not a lid: OBJECTS.md says a box; a lid on a cup is refused
    categories: [container, storage]
    properties: {storage: 1.0, stackable: 1.0}
    receptacle: in
    cover: true
    size_class: medium
  scissors:
    synonyms: [shears, pair of scissors, scissor]
    categories: [tool, office supply, sharp object]
    properties: {sharp: 1.0, hazard: 1.0, cutting: 1.0, office: 0.6, craft: 0.6}
    size_class: small
  knife:
    synonyms: [blade, kitchen knife]
    categories: [utensil, tool, sharp object, kitchenware]
    properties: {sharp: 1.0, hazard: 1.0, cutting: 1.0, kitchenware: 0.6}
    size_class: small
  bleach:
    synonyms: [cleaner bottle, cleaner, detergent, bleach bottle, cleaning product]
    categories: [chemical, cleaning product]
    properties: {toxic: 1.0, hazard: 1.0, cleaning: 1.0}
    size_class: medium
  bottle:
    synonyms: [flask, water bottle]  # not a jar: a related kind is refused, not replaced
    categories: [container, drinkware]
    properties: {drinkware: 0.8}
    size_class: medium
phrases:
  - words: [[ratatouille], [stew], [soup], [salad], [curry], [stir, fry], [cook], [recipe], [ingredient], [dinner], [vegetable], [veggie], [veg]]
    predicates: [cooking_ingredient]
  - words: [[eat], [edible], [food], [hungry], [lunch], [breakfast]]
    predicates: [edible]
  - words: [[snack], [nibble], [munch]]
    predicates: [snack]
  - words: [[fruit]]
    predicates: [fruit]
  - words: [[vegetarian], [vegan]]
    predicates: [vegetarian]
  - words: [[sleep], [bed], [cuddle], [cuddly], [snuggle], [hug], [plush], [stuffed], [soft], [nap], [bedtime], [teddy]]
    predicates: [soft_toy]
  - words: [[play], [toy], [fun], [game]]
    predicates: [toy]
  - words: [[fix], [repair], [mend], [broken], [glue], [stick, together], [attach], [adhesive]]
    predicates: [repair]
  - words: [[cursor], [computer], [click], [pointer], [screen], [laptop]]
    predicates: [computer_input]
  - words: [[electricity], [electric], [electronic], [battery], [batteries], [plug], [gadget]]
    predicates: [electronic]
  - words: [[cut], [slice], [trim], [snip]]
    predicates: [cutting]
  - words: [[clean], [disinfect], [wash], [laundry]]
    predicates: [cleaning]
  - words: [[dangerous], [unsafe], [hazard], [hazardous], [harmful], [childproof], [hurt], [risky], [should, not, touch], [must, not, touch]]
    predicates: [hazard]
  - words: [[toxic], [poison], [poisonous], [chemical]]
    predicates: [toxic]
  - words: [[sharp], [pointy], [bladed]]
    predicates: [sharp]
  - words: [[sticky], [tacky]]
    predicates: [adhesive]
  - words: [[drink], [coffee], [tea], [beverage]]
    predicates: [drinkware]
  - words: [[wrap], [seal], [package]]
    predicates: [wrap]
  - words: [[animal]]
    predicates: [animal]
  - words: [[office], [desk], [stationery]]
    predicates: [office]
  - words: [[craft], [crafts], [arts]]
    predicates: [craft]

predicates:
  toy: a toy that children play with for fun
  soft_toy: a soft cuddly plush toy a child hugs in bed at bedtime
  child_safe: a harmless, gentle object that is safe to handle
  animal: a figure of an animal
  stackable: something that can be stacked on top of another
  edible: food that you can eat
  vegetable: a vegetable
  vegetarian: meat-free food for vegetarians
  cooking_ingredient: an ingredient you cook with to make a meal or dish
  ratatouille: a vegetable for ratatouille, the French stew
  fruit: a piece of fruit
  snack: a snack to nibble on between meals
  adhesive: something sticky that bonds surfaces together
  repair: something to fix, mend or glue the pieces of broken things back together
  office: an office supply found on a desk at work
  craft: a supply for arts and crafts projects
  hazard: something dangerous that could hurt, cut or poison a person
  wrap: something to wrap, seal or package a parcel
  computer_input: a device for moving the cursor and clicking on a computer
  electronic: an electronic gadget that runs on electricity
  drinkware: a cup, mug or glass you pour a drink into and drink from
  kitchenware: kitchenware, the dishes and utensils of a kitchen
  serving: a plate or platter to serve food on at the table
  storage: a container, box or bin to store, keep or put away things in
  sharp: something with a sharp blade or point
  cutting: a tool you cut, chop or slice things with
  toxic: a toxic chemical that is poisonous if swallowed
  cleaning: a product for cleaning, washing or disinfecting
