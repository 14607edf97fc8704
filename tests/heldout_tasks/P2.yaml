# Held-out paraphrase of CL1 (superlative: "the smallest object"): "the tiniest item", place ... on;
# new mix: bunny, glue, cup, banana (the glue is the smallest).
id: P2
category: Conditional logic
instruction: "Place the tiniest item on the plate."
scene:
  name: p2
  objects:
    - {id: bunny, kind: bunny, region: {x: [0.30, 0.36], y: [-0.38, -0.30]}}
    - {id: glue, kind: glue, region: {x: [0.30, 0.36], y: [0.28, 0.36]}}
    - {id: cup, kind: cup, region: {x: [0.42, 0.48], y: [-0.18, -0.12]}}
    - {id: banana, kind: banana, region: {x: [0.40, 0.46], y: [0.14, 0.20]}}
    - {id: plate, kind: plate, region: {x: [0.64, 0.68], y: [-0.04, 0.04]}}
success: and(on(glue, plate), unmoved(*, except=[glue]))
