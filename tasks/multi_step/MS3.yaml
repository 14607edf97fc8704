# Paper, Appendix "Task Suite", multi-step reasoning: "multiple stackable containers": three
# nesting bowls (large red, medium green, small blue). "Every container belongs to one connected
# stack": for some order bottom -> middle -> top, each rests in or on the one below (all six
# orders are listed; only small-in-medium-in-large nests physically).
id: MS3
category: Multi-step reasoning
instruction: "Stack all the containers. Every container must be in the stack."
scene:
  name: ms_stack
  objects:
    - id: large_bowl
      kind: bowl
      size: large
      colour: red
      region: {x: [0.55, 0.62], y: [-0.30, -0.20]}
    - id: medium_bowl
      kind: bowl
      colour: green
      region: {x: [0.38, 0.46], y: [0.0, 0.10]}
    - id: small_bowl
      kind: bowl
      size: small
      colour: blue
      region: {x: [0.55, 0.62], y: [0.22, 0.32]}
success: >-
  or(and(or(in(medium_bowl, large_bowl), on(medium_bowl, large_bowl)), or(in(small_bowl, medium_bowl), on(small_bowl, medium_bowl))), and(or(in(small_bowl, large_bowl), on(small_bowl, large_bowl)), or(in(medium_bowl, small_bowl), on(medium_bowl, small_bowl))), and(or(in(large_bowl, medium_bowl), on(large_bowl, medium_bowl)), or(in(small_bowl, large_bowl), on(small_bowl, large_bowl))), and(or(in(small_bowl, medium_bowl), on(small_bowl, medium_bowl)), or(in(large_bowl, small_bowl), on(large_bowl, small_bowl))), and(or(in(large_bowl, small_bowl), on(large_bowl, small_bowl)), or(in(medium_bowl, large_bowl), on(medium_bowl, large_bowl))), and(or(in(medium_bowl, small_bowl), on(medium_bowl, small_bowl)), or(in(large_bowl, medium_bowl), on(large_bowl, medium_bowl))))
