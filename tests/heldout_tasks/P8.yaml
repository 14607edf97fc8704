# Held-out paraphrase of MS3 ("Stack all the containers"): "nest the bowls inside each other"; new
# mix: two bowls (large yellow, small red).
id: P8
category: Multi-step reasoning
instruction: "Nest the bowls inside each other."
scene:
  name: p8
  objects:
    - {id: a, kind: bowl, size: large, colour: yellow, region: {x: [0.55, 0.62], y: [0.20, 0.30]}}
    - {id: b, kind: bowl, size: small, colour: red, region: {x: [0.38, 0.46], y: [-0.25, -0.15]}}
success: or(in(b, a), on(b, a))
