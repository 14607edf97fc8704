# Built-in scene `tabletop`: the default scene the simulator starts with (PIGEY_ROBOT_SCENE).
# A bare scene file (docs/task_files.md); a task file names it with `scene: tabletop`.
name: tabletop
objects:
  - {id: cup, kind: cup, pose: {x: 0.45, y: 0.25}}
  - {id: plate, kind: plate, pose: {x: 0.5, y: 0.0}}
  - {id: doll, kind: doll, pose: {x: 0.3, y: -0.2, yaw_deg: 30}}
  - {id: bowl, kind: bowl, colour: blue, pose: {x: 0.6, y: -0.3}}
