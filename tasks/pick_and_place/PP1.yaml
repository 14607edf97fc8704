# Paper, Appendix "Task Suite", pick-and-place (control): doll -> bowl.
id: PP1
category: Pick-and-place
instruction: "Pick up the doll and put it in the bowl."
scene:
  name: pp1
  objects:
    - id: doll
      kind: doll
      region: {x: [0.32, 0.45], y: [-0.3, -0.1]}
    - id: bowl
      kind: bowl
      region: {x: [0.5, 0.62], y: [0.12, 0.3], yaw_deg: [80, 100]}
success: and(in(doll, bowl), unmoved(*, except=[doll]))
