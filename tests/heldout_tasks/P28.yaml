# Held-out paraphrase of ER2 ("Pick up a container", the one being grasped removed on contact):
# "grab one of the toys" (a category, plural, "one of"). New mix: three toys (a doll, a white bunny,
# a toy elephant) and a red mug that is not a toy and must not be disturbed. remove_on_contact with
# object "any": whichever object the gripper touches first leaves the scene; success is a grasp of
# one of the other toys (a removed object is never grasped).
id: P28
category: Error recovery
instruction: "Grab one of the toys."
scene:
  name: p28
  objects:
    - {id: doll, kind: doll, region: {x: [0.40, 0.48], y: [-0.04, 0.04], yaw_deg: [-20, 20]}}
    - {id: bunny, kind: bunny, region: {x: [0.50, 0.58], y: [0.24, 0.32]}}
    - {id: elephant, kind: elephant, region: {x: [0.50, 0.58], y: [-0.32, -0.24], yaw_deg: [-20, 20]}}
    - {id: cup, kind: cup, colour: red, region: {x: [0.32, 0.36], y: [0.24, 0.30]}}
success: and(or(grasped(doll), grasped(bunny), grasped(elephant)), unmoved(cup))
perturbations:
  - {kind: remove_on_contact, object: any}
