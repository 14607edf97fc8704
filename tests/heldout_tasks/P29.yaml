# Held-out paraphrase of ER3 ("Put the doll on an empty plate. If there is no empty plate, put it in
# an empty bowl", an item dropped onto the plate during placement): the condition first ("If the
# plate is clear, ...; if not, ..."), set / drop. New mix: a toy elephant, the basket as the
# fallback, and a green block on the table that is dropped onto the plate while the arm, holding
# something, is within 15 cm of it. Re-evaluated against the final state: on the plate if nothing
# else is on it, else (the plate is taken) in the basket.
id: P29
category: Error recovery
instruction: "If the plate is clear, set the elephant on it; if not, drop the elephant into the basket."
scene:
  name: p29
  objects:
    - {id: elephant, kind: elephant, region: {x: [0.30, 0.36], y: [-0.04, 0.04], yaw_deg: [-20, 20]}}
    - {id: plate, kind: plate, region: {x: [0.60, 0.64], y: [-0.03, 0.03]}}
    - {id: basket, kind: basket, region: {x: [0.46, 0.52], y: [0.26, 0.30], yaw_deg: [-5, 5]}}
    - {id: green_block, kind: block, colour: green, region: {x: [0.66, 0.70], y: [-0.32, -0.28]}}
success: >-
  and(or(and(on(elephant, plate), count(on(*, plate)) == 1),
         and(count(on(*, plate)) >= 1, not(on(elephant, plate)), in(elephant, basket))),
      unmoved(*, except=[elephant, green_block]))
perturbations:
  - {kind: drop_onto, object: green_block, target: plate}
