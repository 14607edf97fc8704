# Held-out, spatial reasoning by placement beside a reference: "in front of the bowl" is between the
# bowl and the robot (smaller x in the base frame), on the table. "Set it down" wording; a doll that
# must stay.
id: P34
category: Spatial reasoning
instruction: "Grab the banana and set it down in front of the bowl."
scene:
  name: p34
  objects:
    - {id: bowl, kind: bowl, colour: blue, region: {x: [0.58, 0.62], y: [-0.04, 0.04]}}
    - {id: banana, kind: banana, region: {x: [0.36, 0.42], y: [0.22, 0.30]}}
    - {id: doll, kind: doll, region: {x: [0.36, 0.42], y: [-0.30, -0.22]}}
success: and(in_front_of(banana, bowl), near(banana, bowl, 0.25), unmoved(bowl, doll))
