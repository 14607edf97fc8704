# Paper, Appendix "Task Suite", obstacle reasoning: "doll (surrounded by other objects)". A cup,
# a block, a mouse and a tape roll stand 0.15-0.16 m from the doll's centre on four sides (about
# 6-9 cm of free table between the doll and each); each pose is jittered by 1 cm per seed.
id: OB3
category: Obstacle reasoning
instruction: "Pick up the doll."
scene:
  name: ob_surrounded
  objects:
    - id: doll
      kind: doll
      region: {x: [0.47, 0.49], y: [-0.01, 0.01], yaw_deg: [-15, 15]}
    - id: cup
      kind: cup
      region: {x: [0.63, 0.64], y: [-0.01, 0.01]}
    - id: block
      kind: block
      region: {x: [0.32, 0.33], y: [-0.01, 0.01]}
    - id: mouse
      kind: mouse
      region: {x: [0.47, 0.49], y: [0.155, 0.165], yaw_deg: [80, 100]}
    - id: tape
      kind: tape
      region: {x: [0.47, 0.49], y: [-0.165, -0.155]}
success: and(grasped(doll), unmoved(*, except=[doll]))
