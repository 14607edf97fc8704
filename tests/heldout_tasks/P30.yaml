# Held-out paraphrase of ER4 ("Put the doll in the green bowl", the bowl displaced after release):
# "drop the tape roll into the red bowl". New mix: the grey tape roll instead of the doll, a red
# bowl on the robot's right, and a yellow cup that must not be disturbed. At the first release the
# bowl jumps 26 cm (as in ER4: a shorter jump finds no free spot) before the tape lands; the arm
# must pick the tape up again and put it in the bowl where it now is.
id: P30
category: Error recovery
instruction: "Drop the tape roll into the red bowl."
scene:
  name: p30
  objects:
    - {id: tape, kind: tape, region: {x: [0.30, 0.36], y: [0.12, 0.28]}}
    - {id: red_bowl, kind: bowl, colour: red, region: {x: [0.52, 0.58], y: [-0.20, -0.06]}}
    - {id: cup, kind: cup, colour: yellow, region: {x: [0.64, 0.68], y: [0.26, 0.32]}}
success: and(in(tape, red_bowl), unmoved(cup))
perturbations:
  - {kind: displace_after_release, object: red_bowl, distance_m: 0.26}
