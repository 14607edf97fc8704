# Paper, Appendix "Task Suite", conditional logic: "bowl, medium bowl, tape, mouse, doll, plate"
# (the same scene as CL1). The biggest object (the plate being the destination) is the large bowl
# (bowl size large, rim radius 0.13 m). The bowl rests on the plate when its centre is over it.
id: CL2
category: Conditional logic
instruction: "Pick up the biggest object on the table and put it on the plate."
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
success: and(on(large_bowl, plate), unmoved(*, except=[large_bowl]))
