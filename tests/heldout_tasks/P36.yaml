# Held-out paraphrase of SR1 (a bowl chosen by a relation), the relation now choosing the object: "the block
# that's sitting in the bowl" is the one of two red blocks (labelled by size only) that lies in the bowl, not the
# bowl and not the other block. New mix: two same-coloured blocks, one inside a bowl, and a plate.
id: P36
category: Spatial reasoning
instruction: "Take the block that's sitting in the bowl and put it on the plate."
scene:
  name: p36
  objects:
    - {id: bowl, kind: bowl, colour: green, region: {x: [0.58, 0.62], y: [-0.26, -0.20]}}
    - {id: bowl_block, kind: block, colour: red, size: small, pose: {on: bowl}}
    - {id: table_block, kind: block, colour: red, size: large, region: {x: [0.34, 0.40], y: [0.02, 0.10]}}
    - {id: plate, kind: plate, region: {x: [0.56, 0.62], y: [0.20, 0.28]}}
success: and(on(bowl_block, plate), unmoved(*, except=[bowl_block]))
