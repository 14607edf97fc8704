# Held-out probe H04: world knowledge — "the thing that goes with my computer" is the mouse,
# among office supplies and a bottle; it goes on the plate, nothing else moves.
# Voice: a hedge ("maybe ... if you don't mind").
id: H04
category: World knowledge
instruction: "maybe put the thing that goes with my computer on the plate, if you don't mind"
scene:
  objects:
    - id: plate
      kind: plate
      colour: white
      pose: {x: 0.60, y: 0.22}
    - id: mouse
      kind: mouse
      colour: grey
      region: {x: [0.33, 0.40], y: [-0.28, -0.18], yaw_deg: [0, 90]}
    - id: tape
      kind: tape
      pose: {x: 0.36, y: 0.08}
    - id: glue
      kind: glue
      pose: {x: 0.60, y: -0.05}
    - id: bottle
      kind: bottle
      colour: blue
      pose: {x: 0.60, y: -0.30}
success: and(on(mouse, plate), unmoved(*, except=[mouse]))
