# Held-out paraphrase of WK4 ("something that controls the cursor on a screen": an object chosen by
# its use): "a thing you'd cut paper with" (knowledge rule: cut -> cutting), put ... into, the
# object first and no pick verb. New mix: orange scissors are the only cutting tool (no knife)
# among glue, a blue tape roll and a doll (craft and office items, but none cuts); the destination
# is the basket.
id: P17
category: World knowledge
instruction: "Put a thing you'd cut paper with into the basket."
scene:
  name: p17
  objects:
    - {id: scissors, kind: scissors, region: {x: [0.32, 0.38], y: [0.16, 0.26], yaw_deg: [-30, 30]}}
    - {id: glue, kind: glue, region: {x: [0.42, 0.48], y: [-0.04, 0.04]}}
    - {id: tape, kind: tape, colour: blue, region: {x: [0.30, 0.36], y: [-0.22, -0.14]}}
    - {id: doll, kind: doll, region: {x: [0.44, 0.50], y: [0.32, 0.38], yaw_deg: [-20, 20]}}
    - {id: basket, kind: basket, region: {x: [0.58, 0.62], y: [-0.26, -0.18], yaw_deg: [80, 100]}}
success: and(in(scissors, basket), unmoved(*, except=[scissors]))
