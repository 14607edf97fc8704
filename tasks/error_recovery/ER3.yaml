# Paper, Appendix "Task Suite", error recovery: "doll, bowls, plate (an item is dropped onto the
# empty plate during placement)": a red block on the table is dropped onto the plate while the
# arm, holding something, is within 15 cm of it. Bowls: green (empty) and blue (holds a small
# white block, so it is not empty). Re-evaluated against the final state: on the plate if nothing
# else is on it, else in an empty bowl (only the doll in the green bowl).
id: ER3
category: Error recovery
instruction: "Put the doll on an empty plate. If there is no empty plate, put it in an empty bowl."
scene:
  name: er_plate_taken
  objects:
    - id: doll
      kind: doll
      region: {x: [0.30, 0.34], y: [-0.04, 0.04]}
    - id: plate
      kind: plate
      region: {x: [0.60, 0.64], y: [-0.03, 0.03]}
    - id: green_bowl
      kind: bowl
      colour: green
      region: {x: [0.44, 0.48], y: [0.31, 0.35]}
    - id: blue_bowl
      kind: bowl
      colour: blue
      region: {x: [0.44, 0.48], y: [-0.35, -0.31]}
    - id: white_block
      kind: block
      size: small
      colour: white
      pose: {on: blue_bowl}
    - id: red_block
      kind: block
      colour: red
      region: {x: [0.68, 0.72], y: [0.26, 0.30]}
success: >-
  and(or(and(on(doll, plate), count(on(*, plate)) == 1),
         and(count(on(*, plate)) >= 1, not(on(doll, plate)), in(doll, green_bowl), count(in(*, green_bowl)) == 1)),
      unmoved(*, except=[doll, red_block]))
perturbations:
  - {kind: drop_onto, object: red_block, target: plate}
