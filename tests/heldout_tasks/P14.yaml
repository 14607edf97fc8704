# Held-out paraphrase of PP2 ("Pick up the eggplant and put it on the plate"). New wording: grab /
# set ... on top of, the target named by its colour. New mix and layout: a green banana to move and
# a yellow banana that must stay where it is (same kind, so colour decides), the plate on the
# robot's right instead of its left.
id: P14
category: Pick-and-place
instruction: "Grab the green banana and set it on top of the plate."
scene:
  name: p14
  objects:
    - {id: green_banana, kind: banana, colour: green, region: {x: [0.32, 0.40], y: [0.16, 0.30], yaw_deg: [-30, 30]}}
    - {id: yellow_banana, kind: banana, colour: yellow, region: {x: [0.32, 0.40], y: [-0.12, 0.02], yaw_deg: [-30, 30]}}
    - {id: plate, kind: plate, region: {x: [0.56, 0.64], y: [-0.30, -0.20]}}
success: and(on(green_banana, plate), unmoved(*, except=[green_banana]))
