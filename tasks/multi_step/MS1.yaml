# Paper, Appendix "Task Suite", multi-step reasoning: ">= 3 small objects (dolls), glue, tape,
# mouse, cup". Substitutions: our doll (0.155 m long) does not fit in any cup, so the three small
# objects are small blocks (red, green, blue; 4 cm cubes); the cup is the large size (inner
# radius 0.041 m, 0.10 m deep) so two small objects fit stacked. The mouse does not fit.
# "Non-target objects are not displaced": every object other than the cup is either in the cup
# or where it started (3 cm), and the cup itself is not moved.
id: MS1
category: Multi-step reasoning
instruction: "Put exactly 2 objects in the cup."
scene:
  name: ms_count
  objects:
    - id: cup
      kind: cup
      size: large
      region: {x: [0.60, 0.66], y: [-0.04, 0.04]}
    - id: red_block
      kind: block
      size: small
      colour: red
      region: {x: [0.30, 0.36], y: [-0.34, -0.26]}
    - id: green_block
      kind: block
      size: small
      colour: green
      region: {x: [0.30, 0.36], y: [-0.12, -0.04]}
    - id: blue_block
      kind: block
      size: small
      colour: blue
      region: {x: [0.30, 0.36], y: [0.10, 0.18]}
    - id: glue
      kind: glue
      region: {x: [0.44, 0.50], y: [0.26, 0.34]}
    - id: tape
      kind: tape
      region: {x: [0.44, 0.50], y: [-0.30, -0.22]}
    - id: mouse
      kind: mouse
      region: {x: [0.30, 0.36], y: [0.28, 0.36]}
success: and(count(in(*, cup)) == 2, count(or(in(*, cup), pose_near(*, initial))) == 6, unmoved(cup))
