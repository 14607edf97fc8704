# Held-out, spatial reasoning by left/right relative to a reference object (SR1's "next to the cup"
# family): "the block to the right of the mug", take ... and place it on. Frame: the robot base
# frame (x forward, +y to the robot's LEFT); "right of" is the robot's (its camera's) view, as for a
# person standing at the robot facing the table, so the block to the right of the mug has the
# smaller y. New mix and layout: a white mug left of centre (y 0.12-0.16) between a red block to its
# right (y about 0, 12-16 cm away) and a blue block to its left (y about 0.30); the plate is on the
# robot's right. The instruction names no colour.
id: P24
category: Spatial reasoning
instruction: "Take the block to the right of the mug and place it on the plate."
scene:
  name: p24
  objects:
    - {id: cup, kind: cup, colour: white, region: {x: [0.44, 0.48], y: [0.12, 0.16]}}
    - {id: red_block, kind: block, colour: red, region: {x: [0.44, 0.48], y: [-0.02, 0.02], yaw_deg: [0, 90]}}
    - {id: blue_block, kind: block, colour: blue, region: {x: [0.44, 0.48], y: [0.28, 0.32], yaw_deg: [0, 90]}}
    - {id: plate, kind: plate, region: {x: [0.62, 0.66], y: [-0.26, -0.20]}}
success: and(on(red_block, plate), unmoved(*, except=[red_block]))
