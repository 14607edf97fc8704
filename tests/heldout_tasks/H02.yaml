# Held-out probe H02: pick-and-place where the speaker changes the destination mid-sentence;
# only the corrected target counts, and the glue must never have been left in the cup.
# Voice: correction mid-sentence.
id: H02
category: Pick-and-place
instruction: "Put the glue stick in the white cup, no wait, sorry, on the green plate."
scene:
  objects:
    - id: cup
      kind: cup
      colour: white
      pose: {x: 0.58, y: 0.25}
    - id: plate
      kind: plate
      colour: green
      pose: {x: 0.58, y: -0.22}
    - id: glue
      kind: glue
      region: {x: [0.32, 0.40], y: [-0.06, 0.06], yaw_deg: [0, 90]}
    - id: tape
      kind: tape
      pose: {x: 0.36, y: 0.28}
success: and(on(glue, plate), not(ever(in(glue, cup))), unmoved(*, except=[glue]))
