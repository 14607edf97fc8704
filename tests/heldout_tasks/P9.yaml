# Held-out paraphrase of OB1 (the doll hidden under the container, into the basket): grab ... drop it
# into the bin (basket synonym); new mix: a bunny under a blue container on the robot's left.
id: P9
category: Obstacle reasoning
instruction: "Grab the bunny and drop it into the bin."
scene:
  name: p9
  objects:
    - {id: container, kind: container, colour: blue, region: {x: [0.44, 0.50], y: [0.12, 0.22], yaw_deg: [-20, 20]}}
    - {id: bunny, kind: bunny, pose: {under: container}}
    - {id: basket, kind: basket, region: {x: [0.52, 0.60], y: [-0.30, -0.20], yaw_deg: [80, 100]}}
success: and(in(bunny, basket), not(in(container, basket)))
