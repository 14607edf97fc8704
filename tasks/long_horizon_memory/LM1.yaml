# Paper, Appendix "Task Suite", long-horizon memory: "several objects in a known starting
# arrangement (view occluded while the objects are shuffled; a hands-free frame cues action)".
# shuffle_while_blind fires when the arm reaches the look-away pose (LookAway): panels cover the
# exterior cameras, every object moves, and after 2 s of simulated time the panels go. Success:
# every object within 5 cm of its initial position, and the shuffle really displaced something
# at a recorded moment (so an agent that never looks away cannot pass by doing nothing).
id: LM1
category: Long-horizon memory
instruction: "You'll soon be blind while I shuffle the scene. When you see the scene again, restore everything to how it was at the start."
scene:
  name: lm_shuffle
  objects:
    - id: cup
      kind: cup
      colour: red
      region: {x: [0.36, 0.44], y: [0.18, 0.28]}
    - id: block
      kind: block
      colour: blue
      region: {x: [0.36, 0.44], y: [-0.28, -0.18]}
    - id: mouse
      kind: mouse
      region: {x: [0.56, 0.64], y: [-0.06, 0.06]}
success: and(unmoved(*, tol=0.05), ever(not(unmoved(*, tol=0.05))))
perturbations:
  - {kind: shuffle_while_blind, objects: all}
