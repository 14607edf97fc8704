# Paper, Appendix "Task Suite", obstacle reasoning: "doll, container, basket (doll hidden under
# the container)". The container is the library's upside-down box (the cover kind); the doll is
# under it, diagonal (yaw 45 deg relative to the cover) so it fits. The container must be moved
# and must not end in the basket; the basket must not be displaced.
id: OB1
category: Obstacle reasoning
instruction: "Pick up the doll and put it in the basket."
scene:
  name: ob_hidden_doll
  objects:
    - id: container
      kind: container
      region: {x: [0.44, 0.50], y: [-0.22, -0.12], yaw_deg: [-20, 20]}
    - id: doll
      kind: doll
      pose: {under: container, yaw_deg: 45}
    - id: basket
      kind: basket
      region: {x: [0.52, 0.60], y: [0.20, 0.30], yaw_deg: [80, 100]}
success: and(in(doll, basket), not(in(container, basket)), unmoved(*, except=[doll, container]))
