# Held-out paraphrase of WK1 ("something you would put in ratatouille"): "something that goes in a
# salad" (knowledge rule: salad -> cooking ingredient), grab / drop ... into. New mix: the eggplant
# is the only food among a red tape roll, a bunny and a mouse (no banana: a fruit salad would make
# it ambiguous); the destination is a large white bowl instead of the plate.
id: P16
category: World knowledge
instruction: "Grab something that goes in a salad and drop it into the large bowl."
scene:
  name: p16
  objects:
    - {id: tape, kind: tape, colour: red, region: {x: [0.30, 0.36], y: [-0.36, -0.28]}}
    - {id: bunny, kind: bunny, region: {x: [0.30, 0.36], y: [0.26, 0.34]}}
    - {id: eggplant, kind: eggplant, region: {x: [0.38, 0.44], y: [-0.10, 0.04], yaw_deg: [-30, 30]}}
    - {id: mouse, kind: mouse, region: {x: [0.48, 0.54], y: [0.14, 0.22]}}
    - {id: bowl, kind: bowl, size: large, colour: white, region: {x: [0.62, 0.66], y: [-0.22, -0.14]}}
success: and(in(eggplant, bowl), unmoved(*, except=[eggplant]))
