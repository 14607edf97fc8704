# Held-out, spatial reasoning by placement beside a reference on any side: "next to the basket" is a
# table spot beside it (within 25 cm of its centre), not in it. New mix: a cup that must stay.
id: P35
category: Spatial reasoning
instruction: "Place the doll next to the basket."
scene:
  name: p35
  objects:
    - {id: basket, kind: basket, region: {x: [0.56, 0.60], y: [0.10, 0.16]}}
    - {id: doll, kind: doll, region: {x: [0.34, 0.40], y: [-0.30, -0.22]}}
    - {id: cup, kind: cup, region: {x: [0.36, 0.42], y: [0.30, 0.34]}}
success: and(near(doll, basket, 0.25), on(doll, table), not(in(doll, basket)), unmoved(basket, cup))
