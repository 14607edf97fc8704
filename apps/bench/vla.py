"""``pigey bench vla``: openpi websocket overhead, rollout speed, and the scripted policy's put success.

* ``infer_median_ms``: round trip of one DROID observation (two 224x224x3 uint8 images, joints,
  gripper, prompt; the same packed bytes every time) through our openpi websocket server with the
  scripted policy, measured by a raw websocket client; ``echo_median_ms``: the same bytes through
  a websocket server that only echoes them, in the same run; ``overhead_ratio`` = infer / echo
  (decode + policy + encode, over the transport alone).
* ``rollout_realtime_factor``: simulated seconds per wall second of the put rollouts below (the
  vla_server core driving robot_bridge over zenoh on a private loopback router; images rendered,
  depth and segmentation at every policy query).
* ``scripted_put_success_rate``: ``put the X in/on the Y`` rollouts (``max_steps`` 300, H = 8)
  over seeded random scenes: X a graspable library object, Y a plate (on), bowl or basket (in)
  that X fits in; success is the simulator's ``on``/``in`` predicate after the rollout.
"""

from __future__ import annotations

import statistics
import threading
import time
from typing import Any

import numpy as np
import yaml
from pigey_protocol.messages import robot_bridge as rb
from pigey_protocol.messages.vla_server import RolloutRequest
from pigey_protocol.services import robot_bridge
from pigey_protocol.testing import local_router, served_service
from websockets.sync.client import connect
from websockets.sync.server import serve

from pigey.task import load_scene, place
from pigey.task.objects import OBJECT_KINDS
from services.robot_bridge.core import SimulatedBridgeCore
from services.robot_bridge.sim.mujoco_robot import MujocoRobot
from services.robot_bridge.sim.world import build_world
from services.vla_server import wire
from services.vla_server.backends.scripted import ScriptedPolicy
from services.vla_server.core import VlaServerCore
from services.vla_server.websocket_server import PolicyWebsocketServer

TARGETS = {"plate": "on", "bowl": "in", "basket": "in"}
FIT = 0.8  # an object goes in a container when its long side is under FIT x the container's short side


def _candidates() -> list[tuple[str, str]]:
    """(object kind, target kind) pairs where the object physically fits the target."""
    pairs = []
    for name, kind in sorted(OBJECT_KINDS.items()):
        if not kind.graspable or name == "container" or name in TARGETS:
            continue
        extent = 2 * kind.half_extents()
        for target, relation in TARGETS.items():
            t = OBJECT_KINDS[target]
            t_extent = 2 * t.half_extents()
            if relation == "in" and (
                kind.container or max(extent[:2]) > FIT * min(t_extent[:2]) or extent[2] > 2 * t_extent[2]
            ):
                continue
            pairs.append((name, target))
    return pairs


def _scene(seed: int, pairs: list[tuple[str, str]]) -> tuple[dict, str, str]:
    """A two-object scene (YAML mapping), its prompt and its success predicate."""
    rng = np.random.default_rng(seed)
    obj, target = pairs[int(rng.integers(len(pairs)))]
    colour_o = str(rng.choice(OBJECT_KINDS[obj].colours))
    colour_t = str(rng.choice([c for c in OBJECT_KINDS[target].colours if c != colour_o]))
    r_o, r_t = OBJECT_KINDS[obj].footprint_radius_m(), OBJECT_KINDS[target].footprint_radius_m()
    side = 1.0 if rng.random() < 0.5 else -1.0
    while True:
        po = np.array([rng.uniform(0.32, 0.6), side * rng.uniform(0.0, 0.25)])
        pt = np.array([rng.uniform(0.4, 0.62), -side * rng.uniform(0.12, 0.32)])
        if np.linalg.norm(po - pt) > r_o + r_t + 0.04:
            break
    scene = {
        "name": f"put_{seed}",
        "objects": [
            {"id": "x", "kind": obj, "colour": colour_o, "label": f"{colour_o} {obj}",
             "pose": {"x": float(po[0]), "y": float(po[1]), "yaw_deg": float(rng.uniform(-180, 180))}},
            {"id": "y", "kind": target, "colour": colour_t, "label": f"{colour_t} {target}",
             "pose": {"x": float(pt[0]), "y": float(pt[1]), "yaw_deg": float(rng.uniform(-90, 90))}},
        ],
    }  # fmt: skip
    if rng.random() < 0.5:  # segment ids follow the object order: let the target be segment 0 half the time
        scene["objects"].reverse()
    relation = TARGETS[target]
    return scene, f"put the {colour_o} {obj} {relation} the {colour_t} {target}", f"{relation}(x, y)"


def _sim_bridge() -> SimulatedBridgeCore:
    placements = place(load_scene("tabletop"), 0)
    robot = MujocoRobot(build_world(placements), placements)

    def load(request: rb.ResetRequest) -> tuple[str, int]:
        scene = load_scene(yaml.safe_load(request.scene_yaml or ""))
        new = place(scene, request.seed)
        robot.replace_world(build_world(new), new, (), request.seed)
        return scene.name, len(new)

    return SimulatedBridgeCore(robot, scene_loader=load)


def _median_round_trip_ms(url: str, payload: bytes, iterations: int, *, skip_first_frame: bool) -> float:
    times = []
    with connect(url, compression=None, max_size=None) as ws:
        if skip_first_frame:
            ws.recv()  # the metadata frame
        for i in range(iterations + 5):
            t0 = time.perf_counter()
            ws.send(payload)
            ws.recv()
            if i >= 5:  # warm-up
                times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def _websocket_figures(policy: ScriptedPolicy, iterations: int) -> dict[str, float]:
    rng = np.random.default_rng(0)
    obs = {
        "observation/exterior_image_1_left": rng.integers(0, 256, (224, 224, 3), dtype=np.uint8),
        "observation/wrist_image_left": rng.integers(0, 256, (224, 224, 3), dtype=np.uint8),
        "observation/joint_position": np.array([0.0, -0.63, 0.0, -2.51, 0.0, 1.88, 0.0]),
        "observation/gripper_position": np.array([0.0]),
        "prompt": "put the red block in the blue bowl",
    }
    payload = wire.packb(obs)

    def echo(connection) -> None:
        for message in connection:
            connection.send(message)

    with PolicyWebsocketServer(policy, "127.0.0.1", 0) as server:
        infer_ms = _median_round_trip_ms(f"ws://127.0.0.1:{server.port}", payload, iterations, skip_first_frame=True)
    echo_server = serve(echo, "127.0.0.1", 0, compression=None, max_size=None)
    thread = threading.Thread(target=echo_server.serve_forever, daemon=True)
    thread.start()
    try:
        port = echo_server.socket.getsockname()[1]
        echo_ms = _median_round_trip_ms(f"ws://127.0.0.1:{port}", payload, iterations, skip_first_frame=False)
    finally:
        echo_server.shutdown()
        thread.join(timeout=5)
    return {"infer_median_ms": infer_ms, "echo_median_ms": echo_ms, "payload_bytes": len(payload)}


def run_vla_bench(iterations: int = 200, trials: int = 40, max_steps: int = 300, seed0: int = 0) -> dict[str, Any]:
    policy = ScriptedPolicy()
    ws = _websocket_figures(policy, iterations)
    pairs = _candidates()
    results = []
    simulated_s = wall_s = 0.0
    with local_router() as endpoint:
        bridge = _sim_bridge()
        with served_service(robot_bridge.SPEC, bridge, "zenoh", router_endpoint=endpoint) as robot:
            core = VlaServerCore(policy, robot, realtime=False)
            for trial in range(trials):
                scene, prompt, predicate = _scene(seed0 + trial, pairs)
                robot.call(robot_bridge.RESET, rb.ResetRequest(scene_yaml=yaml.safe_dump(scene), seed=seed0 + trial))
                t0 = time.perf_counter()
                reply = core.rollout(RolloutRequest(subgoal=prompt, max_steps=max_steps))
                wall_s += time.perf_counter() - t0
                simulated_s += reply.steps / policy.metadata.control_hz
                holds = robot.call(robot_bridge.SIM_EVALUATE, rb.EvaluateRequest(predicate=predicate)).holds
                results.append(
                    {"seed": seed0 + trial, "prompt": prompt, "success": holds, "steps": reply.steps,
                     "failure": None if reply.failure is None else str(reply.failure)}
                )  # fmt: skip
        bridge.robot.close()
    successes = sum(r["success"] for r in results)
    return {
        "infer_median_ms": round(ws["infer_median_ms"], 3),
        "echo_median_ms": round(ws["echo_median_ms"], 3),
        "overhead_ratio": round(ws["infer_median_ms"] / ws["echo_median_ms"], 2),
        "rollout_realtime_factor": round(simulated_s / wall_s, 2) if wall_s else None,
        "scripted_put_success_rate": round(successes / len(results), 3) if results else None,
        "setup": {
            "websocket_iterations": iterations,
            "payload_bytes": ws["payload_bytes"],
            "trials": trials,
            "max_steps": max_steps,
            "open_loop_horizon": 8,
            "pairs": [f"{o}->{t}" for o, t in pairs],
            "failures": [r for r in results if not r["success"]],
        },
    }
