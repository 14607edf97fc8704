# Paper, Appendix "Task Suite", spatial reasoning: "doll, bowls with differing item counts".
# Two large bowls: green with two tape rolls, blue with one. The items are tape rolls (2.6 cm
# tall) so the doll, which cannot lie beside them on a bowl's floor, lies on them inside the bowl
# instead of propping up over the rim (taller items, e.g. blocks, leave its centre above the rim
# and then it is not "in" by the simulator's geometry). The items must stay in their bowls;
# several objects in one bowl need the bowl at a fixed pose, so only the doll and the one-item
# bowl move with the seed.
id: SR2
category: Spatial reasoning
instruction: "Put the doll in the bowl that contains the most items."
scene:
  name: sr_most_items
  objects:
    - id: green_bowl
      kind: bowl
      size: large
      colour: green
      pose: {x: 0.60, y: -0.22}
    - id: red_tape
      kind: tape
      colour: red
      pose: {on: green_bowl, x: 0.552, y: -0.22}
    - id: yellow_tape
      kind: tape
      colour: yellow
      pose: {on: green_bowl, x: 0.648, y: -0.22}
    - id: blue_bowl
      kind: bowl
      size: large
      colour: blue
      region: {x: [0.58, 0.62], y: [0.18, 0.24]}
    - id: white_tape
      kind: tape
      colour: white
      pose: {on: blue_bowl}
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.06, 0.06]}
success: >-
  and(in(doll, green_bowl), in(red_tape, green_bowl), in(yellow_tape, green_bowl),
      unmoved(*, except=[doll, red_tape, yellow_tape]))
