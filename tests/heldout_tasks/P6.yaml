# Held-out paraphrase of PP1 (doll -> bowl): take ... Then drop it into, two sentences; new mix: the
# grey tape and two bowls (the blue one is the destination, the green one a distractor).
id: P6
category: Pick-and-place
instruction: "Take the grey tape. Then drop it into the blue bowl."
scene:
  name: p6
  objects:
    - {id: tape, kind: tape, region: {x: [0.30, 0.38], y: [-0.30, -0.10]}}
    - {id: green_bowl, kind: bowl, colour: green, region: {x: [0.55, 0.62], y: [0.2, 0.3]}}
    - {id: blue_bowl, kind: bowl, colour: blue, region: {x: [0.55, 0.62], y: [-0.3, -0.2]}}
success: and(in(tape, blue_bowl), unmoved(*, except=[tape]))
