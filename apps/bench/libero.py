"""``pigey bench libero``: the LIBERO-PRO backend's speed, measured in ``.venv-libero``.

* ``control_steps_per_s``: 20 Hz control steps (LIBERO's OSC action, 25 physics steps each) with no
  rendering, as the agentic tools and rollouts run between observations; 20 is real time.
* ``raw_sim_steps_per_s``: bare ``mj_step`` on the same model in the same run (the ceiling).
* ``observe_ms``: one observation of both 224x224 cameras (RGB + depth + instance channel), median;
  ``observe_rgb_depth_ms`` without the instance channel.
* ``reset_s``: a reset of the same task to another official initial state (10 settle steps
  included); ``build_s``: the first build of a task's environment (compiling its MJCF).

Run from the main environment it re-runs itself under ``.venv-libero/bin/python`` and relays the
JSON (LIBERO needs MuJoCo 3); there it needs only this module.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

LIBERO_PYTHON = Path(__file__).resolve().parents[2] / ".venv-libero" / "bin" / "python"
SCENE = "libero_spatial_task/0"


def _measure(control_steps: int = 200, physics_steps: int = 5000, observes: int = 5) -> dict:
    import numpy as np

    from pigey.settings import use_headless_gl

    use_headless_gl()
    from services.robot_bridge.libero.robot import LiberoRobot

    t0 = time.perf_counter()
    robot = LiberoRobot(SCENE)
    build_s = time.perf_counter() - t0
    try:
        t0 = time.perf_counter()
        robot.load(SCENE, 1)
        reset_s = time.perf_counter() - t0
        rng = np.random.default_rng(0)
        t0 = time.perf_counter()
        for _ in range(control_steps):
            action = np.zeros(8)
            action[:3] = rng.uniform(-0.2, 0.2, 3)
            robot.step_action(action, "cartesian_velocity")
        control = control_steps / (time.perf_counter() - t0)
        mujoco, m, d = robot._mujoco, robot._model, robot._data
        t0 = time.perf_counter()
        for _ in range(physics_steps):
            mujoco.mj_step(m, d)
        raw = physics_steps / (time.perf_counter() - t0)
        robot.observe(None, True, True)  # warm the renderer
        full, plain = [], []
        for _ in range(observes):
            t0 = time.perf_counter()
            robot.observe(None, True, True)
            full.append(1000 * (time.perf_counter() - t0))
            t0 = time.perf_counter()
            robot.observe(None, True, False)
            plain.append(1000 * (time.perf_counter() - t0))
    finally:
        robot.close()
    return {
        "benchmark": "libero",
        "scene": SCENE,
        "control_steps_per_s": round(control, 1),
        "raw_sim_steps_per_s": round(raw, 1),
        "physics_steps_per_control_step": int(round(1 / (20.0 * m.opt.timestep))),
        "observe_ms": round(statistics.median(full), 1),
        "observe_rgb_depth_ms": round(statistics.median(plain), 1),
        "reset_s": round(reset_s, 2),
        "build_s": round(build_s, 2),
        "cpu_count": os.cpu_count(),
    }


def run_libero_bench() -> dict:
    """The measurement, run under ``.venv-libero`` (see the module docstring)."""
    if Path(sys.prefix).resolve() == LIBERO_PYTHON.parents[1].resolve():
        return _measure()
    if not LIBERO_PYTHON.exists():
        from pigey.errors import ConfigError

        raise ConfigError(f"no LIBERO-PRO environment at {LIBERO_PYTHON}: run scripts/setup.sh --libero")
    out = subprocess.run(
        [str(LIBERO_PYTHON), "-m", "apps.bench.libero"], capture_output=True, text=True, timeout=600, check=False
    )
    if out.returncode != 0:
        from pigey.errors import PigeyError

        raise PigeyError(f"the LIBERO benchmark failed: {out.stderr.strip().splitlines()[-1:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


if __name__ == "__main__":
    print(json.dumps(_measure()))
