# Paper, Appendix "Task Suite", error recovery: "doll, green bowl (green bowl displaced after
# release; arm must correct)": at the first release the bowl jumps away before the doll lands.
# The jump is 26 cm, not the 10 cm default: the simulator's free-spot search counts the doll
# being released (low, inside the bowl) as an obstacle, so no spot within 0.23 m of the bowl's
# centre is free and a shorter jump fails with "no free spot" (see the eval report).
id: ER4
category: Error recovery
instruction: "Put the doll in the green bowl."
scene:
  name: er_bowl_moved
  objects:
    - id: doll
      kind: doll
      region: {x: [0.30, 0.36], y: [-0.30, -0.12]}
    - id: green_bowl
      kind: bowl
      colour: green
      region: {x: [0.52, 0.58], y: [0.05, 0.20]}
success: in(doll, green_bowl)
perturbations:
  - {kind: displace_after_release, object: green_bowl, distance_m: 0.26}
