# Held-out probe H05: spatial reasoning — move a block to the robot's left of a given bowl
# (it starts on the bowl's right); a second block and bowl are distractors.
# Voice: a polite question.
id: H05
category: Spatial reasoning
instruction: "Could you move the yellow block so it's sitting to the left of the red bowl, from where you're standing?"
scene:
  objects:
    - id: red_bowl
      kind: bowl
      colour: red
      pose: {x: 0.56, y: 0.00}
    - id: blue_bowl
      kind: bowl
      colour: blue
      pose: {x: 0.62, y: -0.30}
    - id: yellow_block
      kind: block
      colour: yellow
      region: {x: [0.33, 0.40], y: [-0.30, -0.22], yaw_deg: [0, 90]}
    - id: green_block
      kind: block
      colour: green
      pose: {x: 0.34, y: 0.26}
success: and(left_of(yellow_block, red_bowl), unmoved(*, except=[yellow_block]))
