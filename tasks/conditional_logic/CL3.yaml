# Paper, Appendix "Task Suite", conditional logic: "dolls, mouse, plate"; the odd one out is the
# mouse. Three dolls of distinct colours (labels must be unique) and the mouse share one sampling
# area, so which slot the mouse takes changes with the seed.
id: CL3
category: Conditional logic
instruction: "Pick up the object that doesn't belong with the others and put it on the plate."
scene:
  name: cl_odd_one_out
  objects:
    - id: plate
      kind: plate
      region: {x: [0.62, 0.68], y: [-0.08, 0.08]}
    - id: red_doll
      kind: doll
      colour: red
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: blue_doll
      kind: doll
      colour: blue
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: yellow_doll
      kind: doll
      colour: yellow
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
    - id: mouse
      kind: mouse
      region: {x: [0.28, 0.46], y: [-0.38, 0.38]}
success: and(on(mouse, plate), unmoved(*, except=[mouse]))
