# Held-out paraphrase of MS4 (first on the plate, then in the basket): "put the mug on the plate
# first, and then put it in the basket", one sentence with a pronoun; new layout: a blue cup, the plate
# on the robot's left and the basket on its right.
id: P12
category: Multi-step reasoning
instruction: "Put the mug on the plate first, and then put it in the basket."
scene:
  name: p12
  objects:
    - {id: cup, kind: cup, colour: blue, region: {x: [0.32, 0.40], y: [-0.06, 0.06]}}
    - {id: plate, kind: plate, region: {x: [0.52, 0.60], y: [0.24, 0.34]}}
    - {id: basket, kind: basket, region: {x: [0.52, 0.60], y: [-0.32, -0.22], yaw_deg: [80, 100]}}
success: and(sequence(on(cup, plate), in(cup, basket)), in(cup, basket))
