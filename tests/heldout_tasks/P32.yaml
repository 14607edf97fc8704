# Held-out paraphrase of LM1 (shuffle while blind, then restore): "I'll cover your eyes and rearrange
# the objects ... put each one back in its original spot". New mix: a toy elephant, a glue bottle and
# an orange block (instead of cup, block, mouse). Success as LM1: every object within 5 cm of its
# initial position, and the shuffle really displaced something at a recorded moment.
id: P32
category: Long-horizon memory
instruction: "In a moment I'll cover your eyes and rearrange the objects. Once you can see again, put each one back in its original spot."
scene:
  name: p32
  objects:
    - {id: elephant, kind: elephant, region: {x: [0.34, 0.42], y: [0.18, 0.28], yaw_deg: [-20, 20]}}
    - {id: glue, kind: glue, region: {x: [0.34, 0.42], y: [-0.28, -0.18]}}
    - {id: block, kind: block, colour: orange, region: {x: [0.56, 0.64], y: [-0.06, 0.06], yaw_deg: [0, 90]}}
success: and(unmoved(*, tol=0.05), ever(not(unmoved(*, tol=0.05))))
perturbations:
  - {kind: shuffle_while_blind, objects: all}
