# Held-out probe H08: multi-step — three placements given as an ordered list; all three must hold
# at the end, they must have been achieved in the listed order, and nothing else moves.
# Voice: numbered steps.
id: H08
category: Multi-step reasoning
instruction: |-
  1. put the banana on the plate
  2. put the glue stick in the red bowl
  3. last, the blue block goes in the basket
scene:
  objects:
    - id: plate
      kind: plate
      colour: white
      pose: {x: 0.60, y: -0.32}
    - id: bowl
      kind: bowl
      colour: red
      size: large
      pose: {x: 0.64, y: 0.02}
    - id: basket
      kind: basket
      colour: brown
      pose: {x: 0.55, y: 0.33}
    - id: banana
      kind: banana
      colour: yellow
      region: {x: [0.32, 0.38], y: [-0.26, -0.16], yaw_deg: [0, 180]}
    - id: glue
      kind: glue
      pose: {x: 0.36, y: 0.03}
    - id: block
      kind: block
      colour: blue
      pose: {x: 0.35, y: 0.23}
success: and(on(banana, plate), in(glue, bowl), in(block, basket), sequence(on(banana, plate), in(glue, bowl), in(block, basket)), unmoved(*, except=[banana, glue, block]))
