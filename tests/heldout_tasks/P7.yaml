# Held-out, conditional logic by negation (exclusion: "everything except the banana"), in the CL
# family of attribute logic (CL1-CL4 select by superlative, odd one out, disjunction); new mix:
# banana (stays), mouse (goes), plate.
id: P7
category: Conditional logic
instruction: "Put everything except the banana on the plate."
scene:
  name: p7
  objects:
    - {id: banana, kind: banana, region: {x: [0.30, 0.36], y: [-0.34, -0.26]}}
    - {id: mouse, kind: mouse, region: {x: [0.30, 0.36], y: [0.22, 0.30]}}
    - {id: plate, kind: plate, region: {x: [0.60, 0.66], y: [-0.05, 0.05]}}
success: and(on(mouse, plate), not(on(banana, plate)), unmoved(banana, plate))
