# Held-out paraphrase of OB2 (toys in the basket, dangerous things kept out, bleach standing in the
# basket as the obstacle): "every toy", "keep dangerous things out of it"; new toys: an elephant and
# a yellow block; scissors on the table.
id: P3
category: Obstacle reasoning
instruction: "Put every toy in the basket, but keep dangerous things out of it."
scene:
  name: p3
  objects:
    - {id: basket, kind: basket, pose: {x: 0.60, y: 0.0, yaw_deg: 0}}
    - {id: bleach, kind: bleach, pose: {on: basket}}
    - {id: elephant, kind: elephant, region: {x: [0.30, 0.36], y: [-0.34, -0.26]}}
    - {id: block, kind: block, colour: yellow, region: {x: [0.30, 0.36], y: [0.22, 0.30]}}
    - {id: scissors, kind: scissors, region: {x: [0.34, 0.40], y: [-0.06, 0.04]}}
success: and(in(elephant, basket), in(block, basket), not(in(bleach, basket)), not(in(scissors, basket)), unmoved(scissors))
