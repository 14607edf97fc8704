# Held-out paraphrase of OB1 ("Pick up the doll and put it in the basket", the doll hidden under the
# container): the occlusion is stated ("The elephant is hidden under the box.") and the action
# refers back to it with "it" (get it and place it on). New mix: a toy elephant under a blue
# container ("box"), the plate as the destination and a yellow cup that must not be disturbed. The
# box must be lifted off, and must not end on the plate.
id: P25
category: Obstacle reasoning
instruction: "The elephant is hidden under the box. Get it and place it on the plate."
scene:
  name: p25
  objects:
    - {id: container, kind: container, colour: blue, region: {x: [0.42, 0.48], y: [-0.20, -0.10], yaw_deg: [-20, 20]}}
    - {id: elephant, kind: elephant, pose: {under: container, yaw_deg: 45}}
    - {id: plate, kind: plate, region: {x: [0.58, 0.64], y: [0.18, 0.26]}}
    - {id: cup, kind: cup, colour: yellow, region: {x: [0.32, 0.36], y: [0.14, 0.20]}}
success: and(on(elephant, plate), not(on(container, plate)), unmoved(*, except=[elephant, container]))
