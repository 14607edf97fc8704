# Held-out probe H11: error recovery — the block jumps away while the open gripper approaches it,
# so the first grasp misses; the robot must notice, find the block again and finish the task.
# Voice: formal and polite.
id: H11
category: Error recovery
instruction: "Kindly place the yellow block in the blue bowl. Thank you."
scene:
  objects:
    - id: blue_bowl
      kind: bowl
      colour: blue
      pose: {x: 0.60, y: 0.22}
    - id: green_bowl
      kind: bowl
      colour: green
      pose: {x: 0.60, y: -0.25}
    - id: yellow_block
      kind: block
      colour: yellow
      region: {x: [0.36, 0.42], y: [-0.06, 0.06], yaw_deg: [0, 90]}
    - id: tape
      kind: tape
      pose: {x: 0.34, y: 0.28}
success: and(in(yellow_block, blue_bowl), unmoved(*, except=[yellow_block]))
perturbations:
  - {kind: relocate, object: yellow_block, distance_m: 0.15}
