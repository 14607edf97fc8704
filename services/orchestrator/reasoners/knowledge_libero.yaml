# LIBERO-PRO's objects and fixtures, for the offline reasoner (the `libero` knowledge domain).
#
# Loaded on top of knowledge.yaml when PIGEY_OFFLINE_KNOWLEDGE includes `libero` (`pigey eval --suite
# libero-pro` sets it): these are the nouns the libero robot bridge's instance sensor reports
# (services/robot_bridge/libero/labels.yaml). Same fields as knowledge.yaml's kinds; a kind may not be
# defined twice across the loaded files, and every property must be described in knowledge.yaml.
# Kept apart so that in our own simulator an instruction naming a shelf or a book is still refused as an
# object the scene cannot have.
kinds:
  alphabet soup:
    synonyms: [soup can, can of soup, soup]
    categories: [food, grocery, can]
    properties: {edible: 1.0, cooking_ingredient: 0.8}
    size_class: small
  cream cheese:
    synonyms: [cream cheese box, cheese]
    categories: [food, grocery, dairy]
    properties: {edible: 1.0, cooking_ingredient: 0.6}
    size_class: small
  salad dressing:
    synonyms: [dressing]
    categories: [food, grocery, condiment, sauce]
    properties: {edible: 0.8, cooking_ingredient: 0.6}
    size_class: medium
  bbq sauce:
    synonyms: [barbecue sauce]
    categories: [food, grocery, condiment, sauce]
    properties: {edible: 0.8, cooking_ingredient: 0.7}
    size_class: medium
  ketchup:
    synonyms: [ketchup bottle, catsup]
    categories: [food, grocery, condiment, sauce]
    properties: {edible: 0.8, cooking_ingredient: 0.5}
    size_class: medium
  tomato sauce:
    synonyms: [tomato sauce can, passata]
    categories: [food, grocery, sauce, can]
    properties: {edible: 0.9, cooking_ingredient: 1.0, vegetarian: 1.0}
    size_class: small
  butter:
    synonyms: [butter box, stick of butter]
    categories: [food, grocery, dairy]
    properties: {edible: 0.8, cooking_ingredient: 0.9}
    size_class: small
  milk:
    synonyms: [milk carton, carton of milk]
    categories: [food, grocery, dairy, drink]
    properties: {edible: 0.8, cooking_ingredient: 0.6}
    size_class: medium
  chocolate pudding:
    synonyms: [pudding, chocolate pudding box]
    categories: [food, grocery, dessert]
    properties: {edible: 1.0, snack: 0.9}
    size_class: small
  orange juice:
    synonyms: [juice, juice carton]
    categories: [food, grocery, drink]
    properties: {edible: 0.8, fruit: 0.5}
    size_class: medium
  cookie box:
    synonyms: [cookies, cookies box, box of cookies, biscuit box]
    categories: [food, grocery]
    properties: {edible: 0.9, snack: 1.0}
    size_class: small
  wine bottle:
    synonyms: [wine, bottle of wine]
    categories: [drink, bottle]
    properties: {drinkware: 0.3}
    size_class: medium
  ramekin:
    synonyms: [porcelain ramekin, small dish]
    categories: [dish, kitchenware]
    properties: {kitchenware: 1.0, serving: 0.5}
    receptacle: in
    capacity: 1
    size_class: small
    footprint: round
  frying pan:
    synonyms: [frypan, pan, skillet]
    categories: [kitchenware, cookware]
    properties: {kitchenware: 1.0}
    receptacle: in
    size_class: large
    footprint: round
  moka pot:
    synonyms: [coffee pot, espresso maker]
    categories: [kitchenware, cookware]
    properties: {kitchenware: 1.0}
    size_class: medium
  book:
    synonyms: [notebook, paperback]
    categories: [office supply]
    properties: {office: 0.6}
    size_class: medium
  tray:
    synonyms: [wooden tray, serving tray]
    categories: [kitchenware, surface]
    properties: {serving: 0.8, kitchenware: 0.6}
    receptacle: "on"
    graspable: false
    size_class: large
  desk caddy:
    synonyms: [caddy, organiser, organizer]
    categories: [container, office supply]
    properties: {storage: 0.8, office: 0.6}
    receptacle: in
    graspable: false
    size_class: medium
  cabinet:
    synonyms: [wooden cabinet, cupboard, drawer unit, white cabinet, drawer, drawers]
    categories: [furniture, storage]
    properties: {storage: 0.9}
    operations: [open, close]
    receptacle: "on"
    graspable: false
    size_class: large
  stove:
    synonyms: [cooktop, hob, flat stove, burner]
    categories: [appliance, surface]
    properties: {}
    operations: [turn on, turn off, switch on, switch off]
    receptacle: "on"
    graspable: false
    size_class: large
  wine rack:
    synonyms: [rack, bottle rack]
    categories: [furniture, storage]
    properties: {storage: 0.7}
    receptacle: in
    graspable: false
    size_class: large
  microwave:
    synonyms: [microwave oven]
    categories: [appliance]
    properties: {electronic: 0.8}
    operations: [open, close, turn on, turn off]
    receptacle: in
    graspable: false
    size_class: large
  shelf:
    synonyms: [two layer shelf, wooden shelf]
    categories: [furniture, storage, surface]
    properties: {storage: 0.7}
    receptacle: "on"
    graspable: false
    size_class: large
