# Paper, Appendix "Task Suite", world knowledge (target: mouse): the four WK prompts share one scene
# (doll, eggplant, glue, cup, mouse, plate); only the target differs. Every object is a library
# kind of the same name, no substitution. Poses are jittered per seed by small regions.
id: WK4
category: World knowledge
instruction: "Pick up something that controls the cursor on a screen and put it on the plate."
scene:
  name: wk_shared
  objects:
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.38, -0.30]}
    - id: eggplant
      kind: eggplant
      region: {x: [0.30, 0.36], y: [0.28, 0.36]}
    - id: glue
      kind: glue
      region: {x: [0.42, 0.48], y: [-0.18, -0.12]}
    - id: cup
      kind: cup
      region: {x: [0.40, 0.46], y: [0.14, 0.20]}
    - id: mouse
      kind: mouse
      region: {x: [0.30, 0.34], y: [-0.04, 0.04]}
    - id: plate
      kind: plate
      region: {x: [0.64, 0.68], y: [-0.04, 0.04]}
success: and(on(mouse, plate), unmoved(*, except=[mouse]))
