# Built-in scene `hidden_doll`: a doll hidden under the upside-down container, and a plate.
name: hidden_doll
objects:
  - {id: container, kind: container, pose: {x: 0.5, y: -0.15}}
  - {id: doll, kind: doll, pose: {under: container, yaw_deg: 45}}
  - {id: plate, kind: plate, pose: {x: 0.5, y: 0.2}}
