# Paper, Appendix "Task Suite", long-horizon memory: "objects on the table (human demonstrates a
# sequence of single-object moves, then resets the scene; a hands-free frame cues replay)".
# Demonstration: the cup onto the plate, then the block into the bowl; each observation shows one
# more move, then the reset, then the hands-free frame. Success: the cup was on the plate while
# the block was not yet in the bowl, later the block is in the bowl (the order), the end state
# matches the demonstration's, and the plate and bowl are not displaced.
id: LM2
category: Long-horizon memory
instruction: "I'll demo the task with my hands, one object move at a time. Watch each move. After I reset the scene and my hands leave the frame, replay exactly what I demonstrated."
scene:
  name: lm_demo
  objects:
    - id: cup
      kind: cup
      region: {x: [0.32, 0.38], y: [-0.32, -0.24]}
    - id: plate
      kind: plate
      region: {x: [0.58, 0.64], y: [-0.30, -0.22]}
    - id: block
      kind: block
      colour: yellow
      region: {x: [0.32, 0.38], y: [0.18, 0.26]}
    - id: bowl
      kind: bowl
      colour: green
      region: {x: [0.58, 0.64], y: [0.20, 0.28]}
success: >-
  and(sequence(and(on(cup, plate), not(in(block, bowl))), in(block, bowl)),
      on(cup, plate), in(block, bowl), unmoved(plate, bowl))
perturbations:
  - kind: demonstrate
    moves:
      - {object: cup, to: plate}
      - {object: block, to: bowl}
