# Held-out probe H06: spatial reasoning — choose between two plates by distance from the robot
# (the farther one), and put the elephant on it.
# Voice: terse, clipped, lowercase.
id: H06
category: Spatial reasoning
instruction: "elephant on the plate furthest from you"
scene:
  objects:
    - id: near_plate
      kind: plate
      colour: green
      pose: {x: 0.35, y: 0.18}
    - id: far_plate
      kind: plate
      colour: blue
      pose: {x: 0.67, y: 0.18}
    - id: elephant
      kind: elephant
      colour: grey
      region: {x: [0.48, 0.56], y: [-0.28, -0.18], yaw_deg: [0, 90]}
    - id: block
      kind: block
      colour: red
      pose: {x: 0.32, y: -0.26}
success: and(on(elephant, far_plate), unmoved(*, except=[elephant]))
