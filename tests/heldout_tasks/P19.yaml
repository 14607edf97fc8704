# Held-out paraphrase of CL3 ("the object that doesn't belong with the others"): "the one that
# doesn't fit in with the rest", take ... and set it on. New mix: three toy blocks (red, yellow,
# white) and a glue bottle, the glue being the odd one out (the only one of its kind); all four
# share one sampling area, so which slot the glue takes changes with the seed.
id: P19
category: Conditional logic
instruction: "Take the one that doesn't fit in with the rest and set it on the plate."
scene:
  name: p19
  objects:
    - {id: plate, kind: plate, region: {x: [0.62, 0.68], y: [-0.08, 0.08]}}
    - {id: red_block, kind: block, colour: red, region: {x: [0.28, 0.46], y: [-0.38, 0.38], yaw_deg: [0, 90]}}
    - {id: yellow_block, kind: block, colour: yellow, region: {x: [0.28, 0.46], y: [-0.38, 0.38], yaw_deg: [0, 90]}}
    - {id: white_block, kind: block, colour: white, region: {x: [0.28, 0.46], y: [-0.38, 0.38], yaw_deg: [0, 90]}}
    - {id: glue, kind: glue, region: {x: [0.28, 0.46], y: [-0.38, 0.38]}}
success: and(on(glue, plate), unmoved(*, except=[glue]))
