# Held-out paraphrase of PP3 ("Pick up the cup and put it in the basket"). New wording: a polite
# question ("Could you ...?"), the particle split "pick the X up", "inside". New mix and layout:
# the toy elephant instead of the cup, a blue mug as a distractor that must not be touched, the
# basket straight (yaw 0) on the robot's left.
id: P15
category: Pick-and-place
instruction: "Could you pick the elephant up and put it inside the basket?"
scene:
  name: p15
  objects:
    - {id: elephant, kind: elephant, region: {x: [0.32, 0.40], y: [-0.30, -0.14], yaw_deg: [-45, 45]}}
    - {id: cup, kind: cup, colour: blue, region: {x: [0.60, 0.66], y: [-0.30, -0.22]}}
    - {id: basket, kind: basket, region: {x: [0.54, 0.60], y: [0.16, 0.26], yaw_deg: [-10, 10]}}
success: and(in(elephant, basket), unmoved(*, except=[elephant]))
