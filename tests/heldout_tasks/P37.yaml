# Held-out, spatial reasoning by where objects are now (SR2 counts the items in a bowl; here they are
# the ones to move): "everything on the plate" is what rests on it (a glue bottle and a block), a universal
# goal like OB2's, not the doll beside it. New mix: a plate carrying two items, a basket, a doll.
id: P37
category: Spatial reasoning
instruction: "Move everything on the plate into the basket."
scene:
  name: p37
  objects:
    - {id: plate, kind: plate, pose: {x: 0.52, y: 0.20}}
    - {id: glue, kind: glue, pose: {on: plate, x: 0.48, y: 0.23}}
    - {id: block, kind: block, colour: blue, pose: {on: plate, x: 0.56, y: 0.16}}
    - {id: doll, kind: doll, region: {x: [0.32, 0.38], y: [-0.10, 0.0]}}
    - {id: basket, kind: basket, region: {x: [0.60, 0.66], y: [-0.24, -0.14], yaw_deg: [80, 100]}}
success: and(in(glue, basket), in(block, basket), unmoved(doll, plate))
