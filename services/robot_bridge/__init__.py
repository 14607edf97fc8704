"""robot_bridge: the robot or simulator: observations, motion, gripper, scene reset (MuJoCo FR3 + 2F-85; DROID for the real arm)."""
