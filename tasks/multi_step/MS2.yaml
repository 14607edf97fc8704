# Paper, Appendix "Task Suite", multi-step reasoning: "doll, cup (empty or filled), basket".
# Substitutions: the doll is the bunny kind labelled "doll" (pink, 5.4 cm across, 11 cm tall)
# because our doll kind (0.155 m long) cannot fit in a cup; the cup is the large size. The task
# file format has no per-seed choice of contents, so this file is the "filled" variant (a small
# red block in the cup): the answer is the basket. The predicate states the whole conditional
# against the initial state, so an "empty" variant (delete cup_block) runs unchanged.
id: MS2
category: Multi-step reasoning
instruction: "If the cup is empty, put the doll in it; otherwise put it in the basket."
scene:
  name: ms_conditional
  objects:
    - id: doll
      kind: bunny
      colour: pink
      label: doll
      region: {x: [0.30, 0.38], y: [-0.30, -0.10]}
    - id: cup
      kind: cup
      size: large
      region: {x: [0.40, 0.46], y: [0.22, 0.30]}
    - id: cup_block
      kind: block
      size: small
      colour: red
      pose: {on: cup}
    - id: basket
      kind: basket
      region: {x: [0.60, 0.66], y: [-0.12, 0.0], yaw_deg: [80, 100]}
success: >-
  and(or(and(initially(count(in(*, cup)) == 0), in(doll, cup)),
         and(initially(count(in(*, cup)) >= 1), in(doll, basket))),
      unmoved(*, except=[doll]))
