# Held-out paraphrase of ER1 ("Pick up the tape", the tape relocated mid-reach): "lift up the blue
# cube". New mix: a blue block instead of the tape, and a white cup that must not be disturbed. The
# same perturbation: when the open gripper comes within 10 cm (xy) and 15 cm above the block, it
# jumps 15 cm (seeded direction); the arm must find it again.
id: P27
category: Error recovery
instruction: "Lift up the blue cube."
scene:
  name: p27
  objects:
    - {id: block, kind: block, colour: blue, region: {x: [0.40, 0.52], y: [-0.15, 0.15], yaw_deg: [0, 90]}}
    - {id: cup, kind: cup, colour: white, region: {x: [0.62, 0.68], y: [0.26, 0.34]}}
success: and(grasped(block), unmoved(cup))
perturbations:
  - {kind: relocate, object: block, when: approach, distance_m: 0.15}
