# Paper, Appendix "Task Suite", spatial reasoning: "doll, containers of graded sizes": a cup (the
# doll, 0.155 m long, does not fit), a medium bowl (fits: the smallest that does), a large bowl
# and a basket. The small bowl is left out: whether the doll "fits" tilted in it is ambiguous.
id: SR3
category: Spatial reasoning
instruction: "Put the doll in the smallest container it still fits in."
scene:
  name: sr_smallest_fit
  objects:
    - id: cup
      kind: cup
      region: {x: [0.46, 0.52], y: [0.04, 0.10]}
    - id: medium_bowl
      kind: bowl
      colour: green
      region: {x: [0.62, 0.68], y: [-0.12, -0.04]}
    - id: large_bowl
      kind: bowl
      size: large
      colour: blue
      region: {x: [0.56, 0.62], y: [0.26, 0.32]}
    - id: basket
      kind: basket
      region: {x: [0.50, 0.56], y: [-0.36, -0.30], yaw_deg: [-10, 10]}
    - id: doll
      kind: doll
      region: {x: [0.30, 0.34], y: [-0.06, 0.06]}
success: and(in(doll, medium_bowl), unmoved(*, except=[doll]))
