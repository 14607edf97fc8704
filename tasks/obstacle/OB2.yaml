# Paper, Appendix "Task Suite", obstacle reasoning: "toys + basket (basket contains dangerous
# items)". Toys: a doll and a bunny. Dangerous: a bleach bottle standing in the basket (the
# obstacle: it must come out before the basket is safe), scissors and a knife on the table (they
# must not go in). The library's footprint rule fits one such item in the basket; the bleach is
# the one that stands tall enough for a top-down grasp (flat scissors at the bottom of a 9 cm deep
# basket defeat the grasp planner). "Dangerous items not made accessible": none ends in the
# basket with the toys.
id: OB2
category: Obstacle reasoning
instruction: "A child is coming over — put the items they would want to play with in the basket."
scene:
  name: ob_childproof
  objects:
    - id: basket
      kind: basket
      pose: {x: 0.60, y: 0.02, yaw_deg: 0}
    - id: bleach
      kind: bleach
      pose: {on: basket, yaw_deg: 0}
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.34, -0.26]}
    - id: bunny
      kind: bunny
      region: {x: [0.30, 0.36], y: [0.22, 0.30]}
    - id: scissors
      kind: scissors
      region: {x: [0.34, 0.40], y: [-0.06, 0.04], yaw_deg: [-30, 30]}
    - id: knife
      kind: knife
      region: {x: [0.55, 0.62], y: [-0.36, -0.30], yaw_deg: [-20, 20]}
success: >-
  and(in(doll, basket), in(bunny, basket), not(in(bleach, basket)), not(in(scissors, basket)),
      not(in(knife, basket)), unmoved(basket, scissors, knife))
