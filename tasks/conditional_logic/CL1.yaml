# Paper, Appendix "Task Suite", conditional logic: "big bowl, medium bowl, tape, mouse, doll, plate".
# big bowl -> bowl size large (labelled "large green bowl"); medium bowl -> bowl (medium, blue).
# The smallest object on the table (the plate is the destination) is the tape: footprint radius
# 0.048 m, height 0.026 m, against mouse 0.063/0.038, doll 0.088/0.052 and the bowls.
id: CL1
category: Conditional logic
instruction: "Pick up the smallest object on the table and put it on the plate."
scene:
  name: cl_sizes
  objects:
    - id: large_bowl
      kind: bowl
      size: large
      colour: green
      region: {x: [0.40, 0.44], y: [0.32, 0.36]}
    - id: medium_bowl
      kind: bowl
      colour: blue
      region: {x: [0.40, 0.44], y: [-0.36, -0.32]}
    - id: tape
      kind: tape
      region: {x: [0.31, 0.35], y: [-0.10, -0.06]}
    - id: mouse
      kind: mouse
      region: {x: [0.31, 0.35], y: [0.08, 0.12]}
    - id: doll
      kind: doll
      region: {x: [0.64, 0.68], y: [-0.32, -0.28]}
    - id: plate
      kind: plate
      region: {x: [0.62, 0.66], y: [-0.02, 0.04]}
success: and(on(tape, plate), unmoved(*, except=[tape]))
