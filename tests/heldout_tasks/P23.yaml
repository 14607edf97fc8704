# Held-out, spatial reasoning by left/right (SR1's "the bowl next to the cup" family of relative
# position): "the bowl on the left", place ... into. Frame: the robot base frame (x forward over the
# table, +y to the robot's LEFT); "left" is the robot's (its camera's) view, as for a person standing
# at the robot facing the table, so the left bowl is the one with larger y. New mix: a pink doll
# between a yellow bowl (left, y > 0.18) and a red bowl (right, y < -0.18); the instruction names no
# colour.
id: P23
category: Spatial reasoning
instruction: "Place the doll into the bowl on the left."
scene:
  name: p23
  objects:
    - {id: doll, kind: doll, region: {x: [0.30, 0.36], y: [-0.05, 0.05], yaw_deg: [-20, 20]}}
    - {id: left_bowl, kind: bowl, colour: yellow, region: {x: [0.52, 0.62], y: [0.20, 0.30]}}
    - {id: right_bowl, kind: bowl, colour: red, region: {x: [0.52, 0.62], y: [-0.30, -0.20]}}
success: and(in(doll, left_bowl), unmoved(*, except=[doll]))
