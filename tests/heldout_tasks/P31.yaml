# Held-out paraphrase of LM2 (a demonstration of single-object moves, a reset, a hands-free frame,
# then replay): "I'm going to show you what to do, one move at a time ... repeat my moves in the same
# order". New mix: the banana onto the plate, then the glue into the basket (instead of cup -> plate,
# block -> bowl), and a yellow block that is not part of the demonstration and must not be moved.
# Success: the banana was on the plate while the glue was not yet in the basket, later the glue is
# in the basket (the order), the end state matches the demonstration's, and the plate, the basket
# and the block are not displaced.
id: P31
category: Long-horizon memory
instruction: "I'm going to show you what to do, one move at a time. When I've reset the table and taken my hand away, repeat my moves in the same order."
scene:
  name: p31
  objects:
    - {id: banana, kind: banana, region: {x: [0.32, 0.38], y: [0.20, 0.28], yaw_deg: [-20, 20]}}
    - {id: plate, kind: plate, region: {x: [0.58, 0.64], y: [0.20, 0.28]}}
    - {id: glue, kind: glue, region: {x: [0.32, 0.38], y: [-0.26, -0.18]}}
    - {id: basket, kind: basket, region: {x: [0.56, 0.62], y: [-0.26, -0.20], yaw_deg: [80, 100]}}
    - {id: block, kind: block, colour: yellow, region: {x: [0.44, 0.48], y: [-0.03, 0.03], yaw_deg: [0, 90]}}
success: >-
  and(sequence(and(on(banana, plate), not(in(glue, basket))), in(glue, basket)),
      on(banana, plate), in(glue, basket), unmoved(plate, basket, block))
perturbations:
  - kind: demonstrate
    moves:
      - {object: banana, to: plate}
      - {object: glue, to: basket}
