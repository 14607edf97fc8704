# Paper, Appendix "Task Suite", conditional logic: "dolls of mixed colors incl. >= 1 blue, plate".
# Dolls blue, green, yellow and pink: the blue one is the only red-or-blue object, so the
# predicate's "color(x) in {red, blue}" is on(blue_doll, plate). Positions are sampled per seed.
id: CL4
category: Conditional logic
instruction: "Pick up a red or a blue object and put it on the plate."
scene:
  name: cl_colour
  objects:
    - id: plate
      kind: plate
      region: {x: [0.62, 0.68], y: [-0.08, 0.08]}
    - id: blue_doll
      kind: doll
      colour: blue
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: green_doll
      kind: doll
      colour: green
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: yellow_doll
      kind: doll
      colour: yellow
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: pink_doll
      kind: doll
      colour: pink
      region: {x: [0.56, 0.70], y: [0.22, 0.38]}
success: and(on(blue_doll, plate), unmoved(*, except=[blue_doll]))
