# Held-out probe H12: long-horizon memory — remember the layout, look away while three objects
# are shuffled, then put everything back where it was (the shuffle must have happened).
# Voice: spoken-style run-on sentence, casual.
id: H12
category: Long-horizon memory
instruction: "ok so take a good look at where everything is, then look away for a sec while I mess things up, and when you look back put it all back exactly how it was"
scene:
  objects:
    - id: plate
      kind: plate
      colour: green
      pose: {x: 0.38, y: 0.12}
    - id: block
      kind: block
      colour: red
      pose: {x: 0.36, y: -0.22}
    - id: banana
      kind: banana
      colour: yellow
      pose: {x: 0.60, y: 0.26, yaw_deg: 30}
    - id: tape
      kind: tape
      pose: {x: 0.60, y: -0.18}
success: and(unmoved(*, tol=0.05), ever(not(unmoved(*, tol=0.05))))
perturbations:
  - {kind: shuffle_while_blind, objects: [block, banana, tape]}
