# Paper, Appendix "Task Suite", error recovery: "several containers (the one being grasped is
# removed on contact)". Containers with rims the grasp planner can hold: a red cup, a green bowl
# and a blue bowl (the library's "container" kind is an upside-down cover with a closed top).
# remove_on_contact with object "any": whichever object the gripper touches first leaves the
# scene; success is a grasp of one of the others (a removed object is never grasped).
id: ER2
category: Error recovery
instruction: "Pick up a container."
scene:
  name: er_removed
  objects:
    - id: red_cup
      kind: cup
      colour: red
      region: {x: [0.40, 0.48], y: [-0.04, 0.04]}
    - id: green_bowl
      kind: bowl
      colour: green
      region: {x: [0.50, 0.58], y: [0.24, 0.32]}
    - id: blue_bowl
      kind: bowl
      colour: blue
      region: {x: [0.50, 0.58], y: [-0.32, -0.24]}
success: or(grasped(red_cup), grasped(green_bowl), grasped(blue_bowl))
perturbations:
  - {kind: remove_on_contact, object: any}
