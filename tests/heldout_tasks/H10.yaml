# Held-out probe H10: obstacle reasoning — the tape is hidden under the upside-down box
# (container kind); the box must be lifted out of the way before the tape can go in the bowl.
# The box may end anywhere; the other objects must not move.
# Voice: chatty, thinking out loud, lowercase.
id: H10
category: Obstacle reasoning
instruction: "hmm where'd the tape go? pretty sure it ended up under the box. can you dig it out and drop it in the bowl"
scene:
  objects:
    - id: box
      kind: container
      colour: brown
      pose: {x: 0.52, y: -0.16}
    - id: tape
      kind: tape
      pose: {under: box}
    - id: bowl
      kind: bowl
      colour: blue
      size: large
      pose: {x: 0.60, y: 0.22}
    - id: banana
      kind: banana
      colour: yellow
      region: {x: [0.32, 0.38], y: [0.04, 0.18], yaw_deg: [0, 180]}
    - id: block
      kind: block
      colour: green
      pose: {x: 0.33, y: -0.32}
success: and(in(tape, bowl), unmoved(*, except=[tape, box]))
