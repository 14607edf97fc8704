# Held-out paraphrase of WK2 ("something a child would sleep with": a need stated about a person):
# a context sentence ("I'm hungry") before the action, "something I can eat" (knowledge rule: eat
# -> edible), set ... on. New mix: the banana is the only food (no eggplant) among a white mouse,
# glue and a red cup.
id: P18
category: World knowledge
instruction: "I'm hungry — set something I can eat on the plate."
scene:
  name: p18
  objects:
    - {id: mouse, kind: mouse, colour: white, region: {x: [0.30, 0.36], y: [0.26, 0.34]}}
    - {id: glue, kind: glue, region: {x: [0.30, 0.36], y: [-0.06, 0.02]}}
    - {id: banana, kind: banana, region: {x: [0.40, 0.46], y: [-0.36, -0.28], yaw_deg: [-30, 30]}}
    - {id: cup, kind: cup, colour: red, region: {x: [0.44, 0.50], y: [0.10, 0.18]}}
    - {id: plate, kind: plate, region: {x: [0.62, 0.66], y: [-0.10, -0.02]}}
success: and(on(banana, plate), unmoved(*, except=[banana]))
