# Held-out paraphrase of LM1 (shuffle while blind, then restore): "mix things up while you cannot
# see", "put every object back where it was at the start"; new mix: a banana and a red tape roll.
id: P13
category: Long-horizon memory
instruction: "Soon I will mix things up while you cannot see. Afterwards put every object back where it was at the start."
scene:
  name: p13
  objects:
    - {id: banana, kind: banana, region: {x: [0.36, 0.44], y: [0.18, 0.28]}}
    - {id: tape, kind: tape, colour: red, region: {x: [0.36, 0.44], y: [-0.28, -0.18]}}
success: and(unmoved(*, tol=0.05), ever(not(unmoved(*, tol=0.05))))
perturbations:
  - {kind: shuffle_while_blind, objects: all}
