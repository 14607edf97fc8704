# Held-out probe H01: plain pick-and-place of one named object into a bowl, with distractors left alone.
# Voice: texting — typos, no capitals, no punctuation.
id: H01
category: Pick-and-place
instruction: "cn u put teh bananna in da blue bowl pls"
scene:
  objects:
    - id: bowl
      kind: bowl
      colour: blue
      size: large
      pose: {x: 0.58, y: 0.22}
    - id: banana
      kind: banana
      colour: yellow
      region: {x: [0.32, 0.40], y: [-0.10, 0.02], yaw_deg: [0, 180]}
    - id: block
      kind: block
      colour: red
      pose: {x: 0.60, y: -0.22}
    - id: mouse
      kind: mouse
      colour: black
      pose: {x: 0.36, y: -0.30}
success: and(in(banana, bowl), unmoved(*, except=[banana]))
