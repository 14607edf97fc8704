# Paper, Appendix "Task Suite", multi-step reasoning: "cup, plate, basket". Ordered: the cup rests
# on the plate at some recorded moment, later it is in the basket, and it ends in the basket.
id: MS4
category: Multi-step reasoning
instruction: "First pick up the cup and put it on the plate. Then pick up the cup and put it in the basket."
scene:
  name: ms_ordered
  objects:
    - id: cup
      kind: cup
      region: {x: [0.32, 0.40], y: [-0.06, 0.06]}
    - id: plate
      kind: plate
      region: {x: [0.52, 0.60], y: [-0.34, -0.24]}
    - id: basket
      kind: basket
      region: {x: [0.52, 0.60], y: [0.22, 0.32], yaw_deg: [80, 100]}
success: and(sequence(on(cup, plate), in(cup, basket)), in(cup, basket), unmoved(*, except=[cup]))
