# Paper, Appendix "Task Suite", pick-and-place (control): eggplant -> plate.
id: PP2
category: Pick-and-place
instruction: "Pick up the eggplant and put it on the plate."
scene:
  name: pp2
  objects:
    - id: eggplant
      kind: eggplant
      region: {x: [0.32, 0.45], y: [-0.3, -0.1]}
    - id: plate
      kind: plate
      region: {x: [0.5, 0.62], y: [0.12, 0.3], yaw_deg: [80, 100]}
success: and(on(eggplant, plate), unmoved(*, except=[eggplant]))
