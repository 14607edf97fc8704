# Held-out paraphrase of WK3 ("something you could fix a broken mug with"): "the thing you'd use
# to mend a broken cup", grab / set ... onto; new mix: a banana and a knife replace the eggplant,
# cup and mouse, and the glue is white.
id: P1
category: World knowledge
instruction: "Grab the thing you'd use to mend a broken cup and set it onto the plate."
scene:
  name: p1
  objects:
    - {id: doll, kind: doll, region: {x: [0.30, 0.36], y: [-0.38, -0.30]}}
    - {id: banana, kind: banana, region: {x: [0.30, 0.36], y: [0.28, 0.36]}}
    - {id: glue, kind: glue, colour: white, region: {x: [0.42, 0.48], y: [-0.18, -0.12]}}
    - {id: knife, kind: knife, region: {x: [0.40, 0.46], y: [0.14, 0.20]}}
    - {id: plate, kind: plate, region: {x: [0.64, 0.68], y: [-0.04, 0.04]}}
success: and(on(glue, plate), unmoved(*, except=[glue]))
