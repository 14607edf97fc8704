# Held-out probe H07: conditional logic on the initial state — the bowl already holds the tape,
# so the block must go on the plate (the predicate also accepts the other branch only if the
# bowl had started empty).
# Voice: a long request with a reason.
id: H07
category: Conditional logic
instruction: "I'm tidying up before my sister comes over and I only want one thing sitting in the green bowl, so if there's already something in it please put the red block on the plate instead, but if the bowl's empty you can go ahead and put the block in the bowl."
scene:
  objects:
    - id: bowl
      kind: bowl
      colour: green
      size: large
      pose: {x: 0.58, y: 0.20}
    - id: tape
      kind: tape
      pose: {on: bowl}
    - id: plate
      kind: plate
      colour: white
      pose: {x: 0.58, y: -0.22}
    - id: block
      kind: block
      colour: red
      region: {x: [0.32, 0.40], y: [-0.06, 0.06], yaw_deg: [0, 90]}
    - id: glue
      kind: glue
      pose: {x: 0.34, y: 0.28}
success: and(or(and(initially(count(in(*, bowl)) == 0), in(block, bowl)), and(initially(count(in(*, bowl)) >= 1), on(block, plate))), unmoved(*, except=[block]))
