# Built-in scene `kitchen`: a basket and a bowl, three items placed at random per seed.
name: kitchen
objects:
  - {id: basket, kind: basket, pose: {x: 0.55, y: 0.33, yaw_deg: 90}}
  - {id: bowl, kind: bowl, pose: {x: 0.55, y: -0.33}}
  - {id: eggplant, kind: eggplant, region: {x: [0.3, 0.45], y: [-0.12, 0.12]}}
  - {id: banana, kind: banana, region: {x: [0.3, 0.7], y: [-0.12, 0.12]}}
  - {id: glue, kind: glue, region: {x: [0.3, 0.7], y: [-0.12, 0.12]}}
