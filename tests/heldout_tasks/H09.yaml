# Held-out probe H09: multi-step with grounding — "the stuffed animals" are the bunny and the
# elephant (not the doll), both into the basket, plus the mug (cup) onto the plate.
# Voice: a wish ("I'd like ..."), not a command.
id: H09
category: Multi-step reasoning
instruction: "I'd like the stuffed animals in the basket and the mug on the plate."
scene:
  objects:
    - id: basket
      kind: basket
      colour: brown
      pose: {x: 0.60, y: 0.28}
    - id: plate
      kind: plate
      colour: white
      pose: {x: 0.60, y: -0.28}
    - id: bunny
      kind: bunny
      colour: pink
      pose: {x: 0.36, y: 0.25}
    - id: elephant
      kind: elephant
      colour: grey
      region: {x: [0.33, 0.40], y: [-0.08, 0.02], yaw_deg: [0, 90]}
    - id: doll
      kind: doll
      pose: {x: 0.62, y: 0.00}
    - id: cup
      kind: cup
      colour: blue
      pose: {x: 0.36, y: -0.28}
success: and(in(bunny, basket), in(elephant, basket), on(cup, plate), unmoved(*, except=[bunny, elephant, cup]))
