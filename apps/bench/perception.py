"""``pigey bench perception``: perceive time and centroid accuracy on 10-object scenes.

* ``perceive_median_ms`` / ``perceive_p90_ms``: one ``perceive`` of the default cameras (three
  320x240 RGB-D + segmentation renders, detection, fusion and geometry), in-process, on scenes
  of 10 library objects placed at random (seeded). The same run reports ``observe_median_ms``
  (the renders alone) so the cost of perception proper is visible next to it.
* ``centroid_error_cm_mean`` / ``_max``: distance between each detected object's centroid and
  the centre of its ground-truth bounding box, over objects at least 90 % visible (read from the
  simulator here, for scoring only). ``detected_fraction``: objects detected / objects placed.
"""

from __future__ import annotations

import time

import numpy as np
from pigey_protocol.messages.perception import PerceiveRequest
from pigey_protocol.messages.robot_bridge import ObserveRequest

from pigey.task import load_scene, place
from services.perception.core import PerceptionCore
from services.perception.sim_detector import SimDetector
from services.robot_bridge.sim.mujoco_robot import MujocoRobot
from services.robot_bridge.sim.world import build_world

KINDS = ("cup", "bowl", "doll", "block", "banana", "mouse", "tape", "bottle", "knife", "eggplant", "glue", "bunny")


def ten_object_scene(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    kinds = rng.choice(KINDS, size=10, replace=False)
    return {
        "name": f"bench_{seed}",
        "objects": [
            {"id": f"{k}_{i}", "kind": str(k), "region": {"x": [0.28, 0.8], "y": [-0.45, 0.45]}}
            for i, k in enumerate(kinds)
        ],
    }


def run_perception_bench(scenes: int = 5, perceives_per_scene: int = 10) -> dict:
    times, observe_times, errors = [], [], []
    detected = placed = 0
    for seed in range(scenes):
        placements = place(load_scene(ten_object_scene(seed)), seed)
        robot = MujocoRobot(build_world(placements), placements)
        robot.step_physics(250)  # let everything come to rest

        def observe(request: ObserveRequest, robot=robot):
            return robot.observe(request.cameras, request.depth, request.segmentation)

        core = PerceptionCore(SimDetector(), observe)
        core.perceive(PerceiveRequest())  # warm the renderers
        for _ in range(perceives_per_scene):
            t0 = time.perf_counter()
            reply = core.perceive(PerceiveRequest())
            times.append((time.perf_counter() - t0) * 1e3)
            observe_times.append(reply.timing_ms["observe_ms"])
        by_label = {v: k for k, v in robot.labels.items()}
        placed += len(placements)
        detected += len(reply.detections)
        for d in reply.detections:
            if d.visible_fraction < 0.9 or d.label not in by_label:
                continue
            lo, hi = robot.object_aabb(by_label[d.label])
            errors.append(float(np.linalg.norm(np.array(d.centroid_m) - (lo + hi) / 2)) * 100)
    return {
        "perceive_median_ms": round(float(np.median(times)), 2),
        "perceive_p90_ms": round(float(np.percentile(times, 90)), 2),
        "observe_median_ms": round(float(np.median(observe_times)), 2),
        "centroid_error_cm_mean": round(float(np.mean(errors)), 3) if errors else None,
        "centroid_error_cm_max": round(float(np.max(errors)), 3) if errors else None,
        "objects_scored": len(errors),
        "detected_fraction": round(detected / max(placed, 1), 3),
        "scenes": scenes,
        "perceives": len(times),
        "objects_per_scene": 10,
    }
