# Held-out probe H03: world knowledge — "sharp" must be grounded to the knife and the scissors
# (not the toys); both go into the basket, the toys stay where they are.
# Voice: a statement of how things should be, not a command.
id: H03
category: World knowledge
instruction: "Anything sharp belongs in the basket, not lying out where the kids play."
scene:
  objects:
    - id: basket
      kind: basket
      colour: brown
      pose: {x: 0.60, y: 0.28}
    - id: knife
      kind: knife
      region: {x: [0.33, 0.40], y: [-0.04, 0.04], yaw_deg: [0, 30]}
    - id: scissors
      kind: scissors
      colour: red
      pose: {x: 0.60, y: -0.26}
    - id: bunny
      kind: bunny
      colour: pink
      pose: {x: 0.36, y: -0.28}
    - id: block
      kind: block
      colour: green
      pose: {x: 0.36, y: 0.26}
success: and(in(knife, basket), in(scissors, basket), unmoved(*, except=[knife, scissors]))
