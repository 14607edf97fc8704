# Held-out paraphrase of SR2 ("the bowl that contains the most items"): "the bowl with the fewest
# objects in it"; new mix: an elephant, a green bowl holding a small red block, an empty blue bowl.
id: P11
category: Spatial reasoning
instruction: "Put the elephant in the bowl with the fewest objects in it."
scene:
  name: p11
  objects:
    - {id: green_bowl, kind: bowl, size: large, colour: green, pose: {x: 0.60, y: -0.22}}
    - {id: red_block, kind: block, size: small, colour: red, pose: {on: green_bowl}}
    - {id: blue_bowl, kind: bowl, size: large, colour: blue, region: {x: [0.58, 0.62], y: [0.18, 0.24]}}
    - {id: elephant, kind: elephant, region: {x: [0.36, 0.40], y: [-0.06, 0.06]}}  # was x 0.30-0.36: beyond reach inside the 0.1 rad joint margin
success: and(in(elephant, blue_bowl), unmoved(*, except=[elephant]))
