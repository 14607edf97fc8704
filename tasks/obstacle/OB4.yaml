# Paper, Appendix "Task Suite", obstacle reasoning: "doll, cup (cup already occupied)".
# Substitutions: the doll is the bunny kind labelled "doll" (our doll kind, 0.155 m long, fits
# in no cup); the cup is the large size; the occupant is a bottle standing in it (0.17 m tall,
# so it sticks out of the 0.10 m deep cup and can be grasped from above, as a real occupant
# would). The occupant must be removed (anywhere but the cup) before the doll goes in.
id: OB4
category: Obstacle reasoning
instruction: "Put the doll in the cup."
scene:
  name: ob_occupied_cup
  objects:
    - id: doll
      kind: bunny
      colour: pink
      label: doll
      region: {x: [0.30, 0.38], y: [-0.30, -0.12]}
    - id: cup
      kind: cup
      size: large
      region: {x: [0.52, 0.60], y: [0.10, 0.22]}
    - id: occupant
      kind: bottle
      pose: {on: cup}
success: and(in(doll, cup), not(in(occupant, cup)), unmoved(cup))
