"""robot_bridge: the robot or simulator: observations, motion, gripper, scene reset.

MuJoCo FR3 + Robotiq 2F-85 by default; DROID for the real arm.
"""
