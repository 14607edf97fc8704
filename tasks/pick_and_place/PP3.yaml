# Paper, Appendix "Task Suite", pick-and-place (control): cup -> basket.
id: PP3
category: Pick-and-place
instruction: "Pick up the cup and put it in the basket."
scene:
  name: pp3
  objects:
    - id: cup
      kind: cup
      region: {x: [0.32, 0.45], y: [-0.3, -0.1]}
    - id: basket
      kind: basket
      region: {x: [0.5, 0.62], y: [0.12, 0.3], yaw_deg: [80, 100]}
success: and(in(cup, basket), unmoved(*, except=[cup]))
