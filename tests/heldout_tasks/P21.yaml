# Held-out paraphrase of SR3 ("the smallest container it still fits in"): "the smallest container
# that it can fit in", into, "tape roll". New mix: the grey tape roll (6.8 cm across) does not fit
# the small red cup (5.4 cm inside), fits the small green bowl (10 cm floor: the answer), the large
# blue bowl and the basket. The medium cup (7.0 cm inside) is left out: too close a call.
id: P21
category: Spatial reasoning
instruction: "Put the tape roll into the smallest container that it can fit in."
scene:
  name: p21
  objects:
    - {id: cup, kind: cup, size: small, colour: red, region: {x: [0.46, 0.52], y: [0.04, 0.10]}}
    - {id: small_bowl, kind: bowl, size: small, colour: green, region: {x: [0.62, 0.68], y: [0.22, 0.30]}}
    - {id: large_bowl, kind: bowl, size: large, colour: blue, region: {x: [0.60, 0.66], y: [-0.10, -0.02]}}
    - {id: basket, kind: basket, region: {x: [0.48, 0.54], y: [-0.36, -0.30], yaw_deg: [-10, 10]}}
    - {id: tape, kind: tape, region: {x: [0.35, 0.37], y: [-0.06, 0.06]}}  # was x 0.30-0.34: beyond reach inside the 0.1 rad joint margin
success: and(in(tape, small_bowl), unmoved(*, except=[tape]))
