# What the LIBERO robot bridge's simulated instance sensor calls each LIBERO object category: the
# words a person would use, the way an open-vocabulary detector names what it sees. A category not
# listed here is named by the default rule: drop the instance number, underscores become spaces
# ("alphabet_soup_1" -> "alphabet soup"). Keys are LIBERO categories (object names without "_N").
akita_black_bowl: black bowl
glazed_rim_porcelain_ramekin: ramekin
wooden_cabinet: cabinet
white_cabinet: white cabinet
flat_stove: stove
wine_rack: wine rack
wooden_tray: tray
chefmate_8_frypan: frying pan
porcelain_mug: white mug
white_yellow_mug: yellow and white mug
red_coffee_mug: red mug
black_book: black book
yellow_book: yellow book
desk_caddy: desk caddy
microwave: microwave
moka_pot: moka pot
new_salad_dressing: salad dressing
bbq_sauce: bbq sauce
wooden_two_layer_shelf: shelf
plate: plate
basket: basket
cookies: cookie box
