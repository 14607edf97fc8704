# Held-out paraphrase of CL4 ("a red or a blue object"): "either a yellow or an orange item", grab
# ... into the bowl. New mix: two objects qualify (a yellow mouse and an orange tape roll) and
# either one is accepted, exactly one of them (the other stays put); a green block, a pink bunny and
# the grey bowl match neither colour.
id: P20
category: Conditional logic
instruction: "Grab either a yellow or an orange item and put it in the bowl."
scene:
  name: p20
  objects:
    - {id: bowl, kind: bowl, colour: grey, region: {x: [0.60, 0.66], y: [-0.06, 0.06]}}
    - {id: mouse, kind: mouse, colour: yellow, region: {x: [0.30, 0.46], y: [-0.38, 0.38]}}
    - {id: tape, kind: tape, colour: orange, region: {x: [0.30, 0.46], y: [-0.38, 0.38]}}
    - {id: block, kind: block, colour: green, region: {x: [0.30, 0.46], y: [-0.38, 0.38]}}
    - {id: bunny, kind: bunny, colour: pink, region: {x: [0.30, 0.46], y: [-0.38, 0.38]}}
success: >-
  or(and(in(mouse, bowl), unmoved(*, except=[mouse])),
     and(in(tape, bowl), unmoved(*, except=[tape])))
