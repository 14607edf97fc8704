# Paper, Appendix "Task Suite", error recovery: "tape (tape relocated mid-reach)": when the open
# gripper comes within 10 cm (xy) and 15 cm above the tape, it jumps 15 cm (seeded direction).
id: ER1
category: Error recovery
instruction: "Pick up the tape."
scene:
  name: er_relocated
  objects:
    - id: tape
      kind: tape
      region: {x: [0.40, 0.52], y: [-0.15, 0.15]}
success: grasped(tape)
perturbations:
  - {kind: relocate, object: tape, when: approach, distance_m: 0.15}
