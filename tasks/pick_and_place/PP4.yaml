# Paper, Appendix "Task Suite", pick-and-place (control): mouse -> plate.
id: PP4
category: Pick-and-place
instruction: "Pick up the mouse and put it on the plate."
scene:
  name: pp4
  objects:
    - id: mouse
      kind: mouse
      region: {x: [0.32, 0.45], y: [-0.3, -0.1]}
    - id: plate
      kind: plate
      region: {x: [0.5, 0.62], y: [0.12, 0.3], yaw_deg: [80, 100]}
success: and(on(mouse, plate), unmoved(*, except=[mouse]))
