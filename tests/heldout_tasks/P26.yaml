# Held-out paraphrase of OB4 ("Put the doll in the cup", the cup already occupied by a bottle):
# "drop the little yellow cube into the mug" (size word, synonyms cube / mug). New mix: a small
# yellow block (4 cm cube) instead of the bunny-doll, a large blue cup with a green bottle standing
# in it (the bottle sticks out of the cup, as OB4's does, and leaves no room for the block), and a
# red tape roll on the table that must not be disturbed. The bottle must come out (anywhere but
# the cup) before the block goes in.
id: P26
category: Obstacle reasoning
instruction: "Drop the little yellow cube into the mug."
scene:
  name: p26
  objects:
    - {id: block, kind: block, size: small, colour: yellow, region: {x: [0.30, 0.38], y: [0.12, 0.30], yaw_deg: [0, 90]}}
    - {id: cup, kind: cup, size: large, colour: blue, region: {x: [0.52, 0.60], y: [-0.22, -0.10]}}
    - {id: bottle, kind: bottle, colour: green, pose: {on: cup}}
    - {id: tape, kind: tape, colour: red, region: {x: [0.60, 0.66], y: [0.22, 0.30]}}
success: and(in(block, cup), not(in(bottle, cup)), unmoved(cup, tape))
