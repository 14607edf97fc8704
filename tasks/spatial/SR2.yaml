# Paper, Appendix "Task Suite", spatial reasoning: "doll, bowls with differing item counts".
# Two large bowls (green with two small blocks, blue with one); several objects in one bowl need
# the bowl at a fixed pose, so only the doll and the one-item bowl move with the seed.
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
    - id: red_block
      kind: block
      size: small
      colour: red
      pose: {on: green_bowl, x: 0.565, y: -0.25}
    - id: yellow_block
      kind: block
      size: small
      colour: yellow
      pose: {on: green_bowl, x: 0.565, y: -0.19}
    - id: blue_bowl
      kind: bowl
      size: large
      colour: blue
      region: {x: [0.58, 0.62], y: [0.18, 0.24]}
    - id: white_block
      kind: block
      size: small
      colour: white
      pose: {on: blue_bowl}
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.06, 0.06]}
success: and(in(doll, green_bowl), unmoved(*, except=[doll]))
