# Held-out, spatial reasoning by placement beside a reference (SR1's relative position, used for the
# destination instead of the choice): "to the left of the plate" means a table spot on the robot's
# left of it (+y in the base frame), not on it. New mix: a red cup to move, a banana that must stay.
id: P33
category: Spatial reasoning
instruction: "Put the cup to the left of the plate."
scene:
  name: p33
  objects:
    - {id: plate, kind: plate, region: {x: [0.52, 0.56], y: [-0.04, 0.04]}}
    - {id: cup, kind: cup, colour: red, region: {x: [0.34, 0.40], y: [-0.30, -0.22]}}
    - {id: banana, kind: banana, region: {x: [0.36, 0.42], y: [0.22, 0.30]}}
success: and(left_of(cup, plate), near(cup, plate, 0.25), on(cup, table), unmoved(plate, banana))
