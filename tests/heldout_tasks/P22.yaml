# Held-out paraphrase of SR4 ("the bowl that matches its color"): "the cup of the same colour",
# drop ... into, British spelling. New mix: a small purple block and three cups (purple, orange,
# white) instead of a doll and bowls; the cups share one sampling area, so the purple one's slot
# changes with the seed.
id: P22
category: Spatial reasoning
instruction: "Drop the block into the cup of the same colour."
scene:
  name: p22
  objects:
    - {id: block, kind: block, size: small, colour: purple, region: {x: [0.30, 0.36], y: [-0.06, 0.06]}}
    - {id: purple_cup, kind: cup, colour: purple, region: {x: [0.50, 0.68], y: [-0.36, 0.36]}}
    - {id: orange_cup, kind: cup, colour: orange, region: {x: [0.50, 0.68], y: [-0.36, 0.36]}}
    - {id: white_cup, kind: cup, colour: white, region: {x: [0.50, 0.68], y: [-0.36, 0.36]}}
success: and(in(block, purple_cup), unmoved(*, except=[block]))
