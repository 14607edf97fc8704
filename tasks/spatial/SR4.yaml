# Paper, Appendix "Task Suite", spatial reasoning: "doll, bowls of varied colors incl. doll's
# color": a green doll and red, green and blue bowls.
id: SR4
category: Spatial reasoning
instruction: "Put the doll in the bowl that matches its color."
scene:
  name: sr_colour_match
  objects:
    - id: doll
      kind: doll
      colour: green
      region: {x: [0.30, 0.36], y: [-0.06, 0.06]}
    - id: red_bowl
      kind: bowl
      colour: red
      region: {x: [0.50, 0.70], y: [-0.38, 0.38]}
    - id: green_bowl
      kind: bowl
      colour: green
      region: {x: [0.50, 0.70], y: [-0.38, 0.38]}
    - id: blue_bowl
      kind: bowl
      colour: blue
      region: {x: [0.50, 0.70], y: [-0.38, 0.38]}
success: and(in(doll, green_bowl), unmoved(*, except=[doll]))
