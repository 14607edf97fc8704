id: P10
instruction: "Place exactly one item in the bowl."
scene:
  name: p10
  objects:
    - {id: bowl, kind: bowl, region: {x: [0.60, 0.66], y: [-0.04, 0.04]}}
    - {id: mouse, kind: mouse, region: {x: [0.30, 0.36], y: [-0.34, -0.26]}}
    - {id: banana, kind: banana, region: {x: [0.30, 0.36], y: [0.22, 0.30]}}
success: and(count(in(*, bowl)) == 1, unmoved(bowl))
