# Held-out paraphrase of MS2 ("If the cup is empty, put the doll in it; otherwise ..."): "if the mug
# has nothing in it", two sentences, place/put; new mix: a small green block, an empty large cup and a
# plate as the alternative (the empty variant: the answer is the cup).
id: P5
category: Multi-step reasoning
instruction: "If the mug has nothing in it, place the block in it. Otherwise put it on the plate."
scene:
  name: p5
  objects:
    - {id: block, kind: block, size: small, colour: green, region: {x: [0.30, 0.38], y: [-0.30, -0.10]}}
    - {id: cup, kind: cup, size: large, region: {x: [0.40, 0.46], y: [0.22, 0.30]}}
    - {id: plate, kind: plate, region: {x: [0.60, 0.66], y: [-0.12, 0.0]}}
success: and(in(block, cup), unmoved(*, except=[block]))
