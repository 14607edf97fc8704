# Held-out paraphrase of SR1 ("the bowl next to the cup"): "the bowl closest to the mug", into;
# new mix and layout: a bunny, a red mug on the robot's right, yellow (near) and green (far) bowls.
id: P4
category: Spatial reasoning
instruction: "Put the bunny into the bowl closest to the mug."
scene:
  name: p4
  objects:
    - {id: cup, kind: cup, colour: red, region: {x: [0.60, 0.64], y: [-0.34, -0.30]}}
    - {id: near_bowl, kind: bowl, colour: yellow, region: {x: [0.60, 0.64], y: [-0.10, -0.06]}}
    - {id: far_bowl, kind: bowl, colour: green, region: {x: [0.52, 0.58], y: [0.26, 0.34]}}
    - {id: bunny, kind: bunny, region: {x: [0.30, 0.36], y: [-0.06, 0.06]}}
success: and(in(bunny, near_bowl), unmoved(*, except=[bunny]))
