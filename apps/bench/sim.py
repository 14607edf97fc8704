"""``pigey bench sim``: physics speed, and the real-time factor of a rendered 15 Hz control loop.

* ``physics_steps_per_s``: 2 ms steps of the tabletop scene through the robot backend, next to a
  bare ``mj_step`` loop on the same model in the same run (``raw_mujoco_steps_per_s``).
* ``control_loop_realtime_factor``: a DROID-style loop at 15 Hz (one ``step_action``, i.e. 33
  physics steps, plus a render of two 224x224 cameras per step), simulated seconds per wall
  second. Above 1 the simulation runs faster than real time.
"""

from __future__ import annotations

import time

import numpy as np

from pigey.task import load_scene, place
from services.robot_bridge.sim.mujoco_robot import MujocoRobot, mujoco
from services.robot_bridge.sim.world import build_world

CAMERAS = ("exterior_1", "wrist")


def run_sim_bench(physics_steps: int = 20_000, control_steps: int = 150, scene: str = "tabletop") -> dict:
    placements = place(load_scene(scene), seed=0)
    robot = MujocoRobot(build_world(placements), placements, width=224, height=224)
    try:
        m, d = robot.world.model, robot.world.data
        t0 = time.perf_counter()
        for _ in range(physics_steps):
            mujoco.mj_step(m, d)
        raw = physics_steps / (time.perf_counter() - t0)
        t0 = time.perf_counter()
        robot.step_physics(physics_steps)
        ours = physics_steps / (time.perf_counter() - t0)

        rng = np.random.default_rng(0)
        for name in CAMERAS:  # warm the renderers
            robot.render(name)
        sim_start = d.time
        t0 = time.perf_counter()
        for i in range(control_steps):
            action = np.zeros(8)
            action[:7] = 0.05 * np.sin(i / 10.0 + np.arange(7)) + rng.normal(0, 0.005, 7)
            robot.step_action(action, "joint_velocity")
            for name in CAMERAS:
                robot.render(name)
        wall = time.perf_counter() - t0
        simulated = d.time - sim_start
    finally:
        robot.close()
    return {
        "physics_steps_per_s": round(ours),
        "raw_mujoco_steps_per_s": round(raw),
        "physics_ratio": round(ours / raw, 3),
        "control_loop_realtime_factor": round(simulated / wall, 2),
        "control_loop_hz_wall": round(control_steps / wall, 1),
        "setup": {
            "scene": scene,
            "objects": len(placements),
            "timestep_s": float(m.opt.timestep),
            "cameras_per_step": list(CAMERAS),
            "image_size": [224, 224],
            "control_hz": 15,
        },
    }
