# Paper, Appendix "Task Suite", spatial reasoning: "doll, cup, two bowls at distinct positions".
# The bowls differ in colour only because labels must be unique; the instruction names neither
# colour. The near bowl is 0.20-0.26 m from the cup, the far one more than 0.5 m.
id: SR1
category: Spatial reasoning
instruction: "Put the doll in the bowl next to the cup."
scene:
  name: sr_next_to
  objects:
    - id: cup
      kind: cup
      region: {x: [0.60, 0.64], y: [0.30, 0.34]}
    - id: near_bowl
      kind: bowl
      colour: green
      region: {x: [0.60, 0.64], y: [0.06, 0.10]}
    - id: far_bowl
      kind: bowl
      colour: blue
      region: {x: [0.52, 0.58], y: [-0.34, -0.26]}
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.06, 0.06]}
success: and(in(doll, near_bowl), unmoved(*, except=[doll]))
