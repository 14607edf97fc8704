# Held-out paraphrase of MS1 ("Put exactly 2 objects in the cup"): "place exactly one item in the
# bowl"; new mix: a bowl, a mouse and a banana.
id: P10
category: Multi-step reasoning
instruction: "Place exactly one item in the bowl."
scene:
  name: p10
  objects:
    - {id: bowl, kind: bowl, region: {x: [0.60, 0.66], y: [-0.04, 0.04]}}
    - {id: mouse, kind: mouse, region: {x: [0.30, 0.36], y: [-0.34, -0.26]}}
    - {id: banana, kind: banana, region: {x: [0.30, 0.36], y: [0.22, 0.30]}}
success: and(count(in(*, bowl)) == 1, unmoved(bowl))
