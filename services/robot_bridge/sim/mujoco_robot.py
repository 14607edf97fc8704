"""``MujocoRobot``: the simulated FR3 + 2F-85 behind the :class:`Robot` interface.

Control: the arm's position servos get ``q_des + 0.1 * qdot_des`` (velocity feed-forward; the
FR3 model's servos have kv = kp / 10), the gripper actuator 0 (open) ... 255 (closed). Time runs
as fast as the CPU allows (physics in 2 ms steps); ``elapsed_s`` values are simulated seconds.

``is_grasped`` reads the finger sensor the way the real gripper would be read: commanded
closed, the pad gap wider than 3 mm, and both pads touching the same object (REFERENCES.md).

Calls come from one thread at a time (the service's worker), except :meth:`request_stop`. An
EGL context is current on one thread only, so each render releases it again afterwards; that
way a robot built on one thread can render on another (and be closed from any thread).
"""

from __future__ import annotations

import math
import threading
from typing import Any

import numpy as np
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Observation, Pose, RobotState, Segment
from pigey_protocol.messages.robot_bridge import ObjectState, SimStateReply

from pigey.settings import use_headless_gl
from pigey.task import Perturbation, Placement
from pigey.task.objects import object_kind
from pigey.task.predicates import GRIPPER_ID, TABLE_ID

from ..robot import HOME_Q, ActionSpace, MotionOutcome, NamedPose, Robot, RobotLimits, StopCheck, downscale_rgb
from .episode import SimEpisode
from .geom_bounds import geom_world_aabb
from .world import (
    CAMERAS,
    GRIPPER_CTRL_CLOSED,
    HAND,
    OBJECT_PREFIX,
    OCCLUDER,
    PARKED_Z,
    WRIST_CAMERA,
    World,
    build_world,
    mujoco,
)

FEED_FORWARD_S = 0.1
PAD_OFFSET_M = 0.0132  # pad-body separation minus this = 85.1 mm fully open, 1.7 mm closed on nothing
CARTESIAN_LINEAR_MAX_M_S = 0.2
CARTESIAN_ANGULAR_MAX_RAD_S = 0.6
MONITOR_EVERY_STEPS = 10  # the episode checks events and perturbation triggers every 20 ms
PARK_Z = -5.0
GRASP_MIN_GAP_M = 0.003
GRIPPER_SETTLE_MAX_S = 0.8
FR3_VELOCITY_MAX = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])
WORKSPACE_MIN = (0.15, -0.6, -0.005)
WORKSPACE_MAX = (0.9, 0.6, 0.75)
CONTROL_HZ = 15.0
POLL_EVERY_STEPS = 25  # a motion checks its stop condition at least every 25 physics steps (50 ms)
# Named poses (radians). "capture" looks down at the middle of the table from above; "look_away"
# turns the base as far as the FR3 allows (2.74 rad; it cannot turn a full pi) so the wrist
# camera faces away from the table.
CAPTURE_Q = np.array([0.0, -0.35, 0.0, -2.2, 0.0, 1.95, 0.0])
LOOK_AWAY_Q = np.array([2.7, -0.3, 0.0, -2.2, 0.0, 1.95, 0.0])


class MujocoRobot(Robot):
    backend_name = "mujoco"
    simulated = True

    def __init__(
        self,
        world: World,
        placements: list[Placement] = (),
        *,
        perturbations: tuple[Perturbation, ...] = (),
        seed: int = 0,
        width: int | None = None,
        height: int | None = None,
    ) -> None:
        self._stop = threading.Event()
        self.placements = {p.id: p for p in placements}
        self.episode = SimEpisode(list(placements), perturbations, seed)
        self._renderers: dict[tuple[int, int], Any] = {}
        # Draw the arm and gripper as the convex hulls of their collision meshes (group 3), the very
        # shapes the physics collides with, instead of the detailed visual meshes (group 2): a
        # render costs ~3.5 ms instead of ~23 ms on software GL. Sites are hidden.
        self._scene_option = mujoco.MjvOption()
        self._scene_option.sitegroup[:] = 0
        self._scene_option.geomgroup[2] = 0
        self._scene_option.geomgroup[3] = 1
        self._scene_option.flags[mujoco.mjtVisFlag.mjVIS_CONVEXHULL] = 1
        self._closed_cmd = False
        self._size_override = (width, height)
        self._install(world)

    # -- world lifecycle -----------------------------------------------------------------------

    def _install(self, world: World) -> None:
        self._close_renderers()
        self.world = world
        m, d = world.model, world.data
        self._fk_data = mujoco.MjData(m)
        self._limits = RobotLimits(
            joint_lower_rad=m.jnt_range[[m.joint(f"joint{i}").id for i in range(1, 8)], 0].copy(),
            joint_upper_rad=m.jnt_range[[m.joint(f"joint{i}").id for i in range(1, 8)], 1].copy(),
            joint_velocity_max_rad_s=FR3_VELOCITY_MAX.copy(),
            workspace_min_m=WORKSPACE_MIN,
            workspace_max_m=WORKSPACE_MAX,
            control_hz=CONTROL_HZ,
            cartesian_step_m_s=CARTESIAN_LINEAR_MAX_M_S,
        )
        d.qpos[world.arm_qpos] = HOME_Q
        d.ctrl[world.arm_actuators] = HOME_Q
        d.ctrl[world.gripper_actuator] = 0.0
        self._closed_cmd = False
        self._steps = 0
        self._parked: set[str] = set()
        self._contype = m.geom_contype.copy()
        self._conaffinity = m.geom_conaffinity.copy()
        mujoco.mj_forward(m, d)
        self._step_for(0.3)  # let objects settle on the table
        self.episode.start(self)

    def replace_world(
        self, world: World, placements: list[Placement], perturbations: tuple[Perturbation, ...] = (), seed: int = 0
    ) -> None:
        """Swap in a newly built world (scene reset) with its episode's perturbations."""
        self.placements = {p.id: p for p in placements}
        self.episode = SimEpisode(list(placements), perturbations, seed)
        self._install(world)

    @property
    def labels(self) -> dict[str, str]:
        return {oid: getattr(p, "label", oid) for oid, p in self.placements.items()}

    def ground_truth(self) -> SimStateReply:
        """Object poses and the grasped object, straight from the simulator (harness and sim perception only)."""
        w, d = self.world, self.world.data
        objects = []
        for oid in w.object_ids:
            if oid in self.episode.removed:
                continue
            p = self.placements[oid]
            body = w.object_bodies[oid]
            kind = object_kind(p.kind)
            objects.append(
                ObjectState(
                    object_id=oid,
                    kind=p.kind,
                    label=getattr(p, "label", oid),
                    pose=Pose(position=tuple(d.xpos[body]), quaternion_wxyz=tuple(d.xquat[body])),
                    extents_m=tuple(2 * kind.half_extents(p.size)),
                    colour=p.colour,
                    size=p.size,
                )
            )
        return SimStateReply(
            time_s=float(d.time),
            objects=objects,
            grasped_object=self.grasped_object(),
            events=list(self.episode.events),
        )

    def _close_renderers(self) -> None:
        for renderer in self._renderers.values():
            renderer.close()
            release_gl_context()
        self._renderers.clear()

    def close(self) -> None:
        self._close_renderers()

    # -- physics helpers -----------------------------------------------------------------------

    def _arm_q(self) -> np.ndarray:
        return self.world.data.qpos[self.world.arm_qpos].copy()

    def _physics_step(self) -> None:
        mujoco.mj_step(self.world.model, self.world.data)
        self._steps += 1
        if self._steps % MONITOR_EVERY_STEPS == 0:
            self.episode.monitor(self)

    def _step_for(self, seconds: float) -> None:
        m = self.world.model
        for _ in range(max(1, int(round(seconds / m.opt.timestep)))):
            self._physics_step()

    def step_physics(self, n: int = 1) -> None:
        """Advance the simulation ``n`` steps holding the current commands (for perturbations, tests)."""
        for _ in range(n):
            self._physics_step()

    # -- Robot interface -----------------------------------------------------------------------

    def limits(self) -> RobotLimits:
        return self._limits

    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        m, d = self.world.model, self._fk_data
        d.qpos[self.world.arm_qpos] = q
        mujoco.mj_kinematics(m, d)
        return d.site_xpos[self.world.tcp_site].copy()

    def named_pose(self, name: NamedPose) -> np.ndarray:
        return {"home": HOME_Q, "capture": CAPTURE_Q, "look_away": LOOK_AWAY_Q}[name].copy()

    def pad_gap_m(self) -> float:
        """Distance between the two finger pads' contact surfaces."""
        w, d = self.world, self.world.data
        axis = d.xmat[w.gripper_body].reshape(3, 3)[:, 1]  # finger travel axis (gripper base y)
        separation = abs(float(np.dot(d.xpos[w.left_pad_body] - d.xpos[w.right_pad_body], axis)))
        return max(0.0, separation - PAD_OFFSET_M)

    def grasped_object(self) -> str | None:
        """The object both pads touch while closed with a gap over 3 mm, else None."""
        if not self._closed_cmd or self.pad_gap_m() <= GRASP_MIN_GAP_M:
            return None
        w, d = self.world, self.world.data
        left: set[int] = set()
        right: set[int] = set()
        for i in range(d.ncon):
            c = d.contact[i]
            for pad_geom, other in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                obj = w.geom_object[other]
                if obj < 0:
                    continue
                if pad_geom in w.left_pad_geoms:
                    left.add(int(obj))
                elif pad_geom in w.right_pad_geoms:
                    right.add(int(obj))
        both = left & right
        return w.object_ids[min(both)] if both else None

    def state(self) -> RobotState:
        w, d = self.world, self.world.data
        rot = d.site_xmat[w.tcp_site].reshape(3, 3)
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, rot.flatten())
        return RobotState(
            joint_positions=self._arm_q(),
            joint_velocities=d.qvel[w.arm_dofs].copy(),
            gripper_aperture_m=self.pad_gap_m(),
            gripper_closed=self._closed_cmd,
            is_grasped=self.grasped_object() is not None,
            ee_pose=Pose(position=tuple(d.site_xpos[w.tcp_site]), quaternion_wxyz=tuple(quat)),
            named_pose=next((n for n in ("home", "capture", "look_away") if self.at_named_pose(n)), None),
            time_s=float(d.time),
        )

    def _renderer(self, width: int, height: int):
        key = (width, height)
        if key not in self._renderers:
            renderer = mujoco.Renderer(self.world.model, height=height, width=width)
            for flag in (
                mujoco.mjtRndFlag.mjRND_SHADOW,
                mujoco.mjtRndFlag.mjRND_REFLECTION,
                mujoco.mjtRndFlag.mjRND_SKYBOX,
            ):
                renderer.scene.flags[flag] = False
            self._renderers[key] = renderer
        return self._renderers[key]

    def _camera_size(self, name: str) -> tuple[int, int]:
        spec = next(c for c in CAMERAS if c.name == name)
        w, h = self._size_override
        return (w or spec.width, h or spec.height)

    def camera_names(self) -> list[str]:
        return [c.name for c in CAMERAS]

    def _check_cameras(self, cameras: list[str] | None) -> list[str]:
        names = self.camera_names()
        if cameras is None:
            return names
        unknown = [c for c in cameras if c not in names]
        if unknown:
            raise ValueError(f"unknown camera {unknown[0]!r}; cameras: {', '.join(names)}")
        return list(cameras)

    def intrinsics(self, name: str) -> CameraIntrinsics:
        width, height = self._camera_size(name)
        fovy = np.deg2rad(self.world.model.camera(name).fovy[0])
        f = (height / 2) / np.tan(fovy / 2)
        return CameraIntrinsics(width=width, height=height, fx=f, fy=f, cx=width / 2, cy=height / 2)

    def camera_pose(self, name: str) -> Pose:
        """The camera's optical frame (OpenCV: x right, y down, z forward) in the base frame."""
        d, cam = self.world.data, self.world.model.camera(name).id
        rot = d.cam_xmat[cam].reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, rot.flatten())
        return Pose(position=tuple(d.cam_xpos[cam]), quaternion_wxyz=tuple(quat))

    def render(self, name: str, *, depth: bool = False, segmentation: bool = False) -> np.ndarray:
        width, height = self._camera_size(name)
        renderer = self._renderer(width, height)
        option = self._scene_option
        if depth:
            renderer.enable_depth_rendering()
        elif segmentation:
            renderer.enable_segmentation_rendering()
        try:
            renderer.update_scene(self.world.data, camera=name, scene_option=option)
            return renderer.render()
        finally:
            renderer.disable_depth_rendering()
            renderer.disable_segmentation_rendering()
            release_gl_context()

    def observe(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        """An agent's observation: the episode's observation-driven events (a demonstration's next
        move) happen first, then the cameras are read."""
        names = self._check_cameras(cameras)
        self.episode.on_observe(self)
        return self.capture(names, depth, segmentation)

    def record_frame(self, cameras: list[str] | None, downscale: int) -> tuple[RobotState, dict[str, np.ndarray]]:
        """Renders for a recorded step, mid-motion: no episode events, no ``mj_forward`` (the
        kinematics of the last physics step, as :meth:`state` reads them). Rendered at the cameras'
        own size and averaged down: the observations' renderer exists already, and creating another
        (a GL context, ~0.5 s holding the GIL) mid-motion would starve the lease and stop answers."""
        names = self._check_cameras(cameras)
        return self.state(), {name: downscale_rgb(self.render(name), downscale) for name in names}

    def capture(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        """The cameras and robot state now, without advancing the episode (e.g. the reset's own frame)."""
        names = self._check_cameras(cameras)
        mujoco.mj_forward(self.world.model, self.world.data)
        frames = {}
        now = float(self.world.data.time)
        for name in names:
            depth_image = self.render(name, depth=True).astype(np.float32) if depth else None
            frames[name] = CameraFrame(
                rgb=self.render(name),
                depth=depth_image,
                intrinsics=self.intrinsics(name),
                camera_to_base=self.camera_pose(name),
                time_s=now,
                segmentation=self.segmentation(name) if segmentation else None,
            )
        segments = [
            Segment(segment_id=i, label=self.labels.get(oid, oid)) for i, oid in enumerate(self.world.object_ids)
        ]
        return Observation(cameras=frames, robot=self.state(), segments=segments if segmentation else [])

    def camera_info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        mujoco.mj_forward(self.world.model, self.world.data)
        names = self.camera_names()
        fixed = {n: self.camera_pose(n) for n in names if n != WRIST_CAMERA}
        return {n: self.intrinsics(n) for n in names}, fixed

    def segmentation(self, name: str) -> np.ndarray:
        """(H, W) int32 object index per pixel (into ``world.object_ids``), -1 elsewhere. Simulator only."""
        seg = self.render(name, segmentation=True)
        geom_ids = seg[..., 0]
        is_geom = seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM)
        out = np.full(geom_ids.shape, -1, dtype=np.int32)
        valid = is_geom & (geom_ids >= 0)
        out[valid] = self.world.geom_object[geom_ids[valid]]
        return out

    def execute_trajectory(
        self, times_s: np.ndarray, positions_rad: np.ndarray, should_stop: StopCheck
    ) -> MotionOutcome:
        self._stop.clear()
        m, d = self.world.model, self.world.data
        start = d.time
        times = np.asarray(times_s, dtype=np.float64) - float(times_s[0])
        q = np.asarray(positions_rad, dtype=np.float64)
        velocities = np.gradient(q, times, axis=0) if len(times) > 1 else np.zeros_like(q)
        duration = float(times[-1])
        steps = int(np.ceil(duration / m.opt.timestep))
        ctrl = _trajectory_controls(times, q, velocities, np.minimum(np.arange(steps + 1) * m.opt.timestep, duration))
        for i in range(steps + 1):
            if self._stop.is_set() or (_poll_due(i, m.opt.timestep) and should_stop()):
                self._hold()
                return MotionOutcome(False, "stopped", float(d.time - start))
            d.ctrl[self.world.arm_actuators] = ctrl[i]
            self._physics_step()
        d.ctrl[self.world.arm_actuators] = q[-1]
        self._step_for(0.15)  # settle on the final waypoint
        return MotionOutcome(True, None, float(d.time - start))

    def _hold(self) -> None:
        self.world.data.ctrl[self.world.arm_actuators] = self._arm_q()

    def step_action(self, action: np.ndarray, action_space: ActionSpace) -> np.ndarray:
        applied = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        applied[7] = np.clip(applied[7], 0.0, 1.0)
        dt = 1.0 / CONTROL_HZ
        q = self._arm_q()
        if action_space == "joint_velocity":
            qdot = applied[:7] * self._limits.joint_velocity_max_rad_s
        else:
            qdot = self._cartesian_to_joint_velocity(applied[:6])
        target = np.clip(q + qdot * dt, self._limits.joint_lower_rad, self._limits.joint_upper_rad)
        self._command_gripper(applied[7])
        m, d = self.world.model, self.world.data
        d.ctrl[self.world.arm_actuators] = target + FEED_FORWARD_S * qdot
        for _ in range(int(round(dt / m.opt.timestep))):
            self._physics_step()
        return applied

    def _cartesian_to_joint_velocity(self, twist: np.ndarray) -> np.ndarray:
        """DROID-style cartesian velocity (linear m/s scaled by 1, angular rad/s) via damped least squares."""
        m, d, w = self.world.model, self.world.data, self.world
        jacp = np.zeros((3, m.nv))
        jacr = np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jacp, jacr, w.tcp_site)
        jac = np.vstack([jacp[:, w.arm_dofs], jacr[:, w.arm_dofs]])
        scaled = np.concatenate([twist[:3] * CARTESIAN_LINEAR_MAX_M_S, twist[3:6] * CARTESIAN_ANGULAR_MAX_RAD_S])
        damping = 1e-3
        return jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), scaled)

    def _command_gripper(self, position: float) -> None:
        closed = position >= 0.5
        self._closed_cmd = closed
        self.world.data.ctrl[self.world.gripper_actuator] = float(position) * GRIPPER_CTRL_CLOSED

    def set_gripper(self, position: float, wait: bool) -> None:
        self._command_gripper(position)
        if not wait:
            return
        m = self.world.model
        steps_max = int(GRIPPER_SETTLE_MAX_S / m.opt.timestep)
        last = self.pad_gap_m()
        for i in range(steps_max):
            self._physics_step()
            if i % 25 == 24:
                gap = self.pad_gap_m()
                if abs(gap - last) < 2e-4 and i > 100:
                    break
                last = gap

    def request_stop(self) -> None:
        self._stop.set()

    def hold(self, seconds: float, should_stop: StopCheck) -> MotionOutcome:
        self._stop.clear()
        self._hold()
        m, d, start = self.world.model, self.world.data, self.world.data.time
        for i in range(int(round(seconds / m.opt.timestep))):
            if self._stop.is_set() or (_poll_due(i, m.opt.timestep) and should_stop()):
                return MotionOutcome(False, "stopped", float(d.time - start))
            self._physics_step()
        return MotionOutcome(True, None, float(d.time - start))

    # -- object state (simulator only: perturbations, snapshots, tests) -------------------------

    @property
    def gripper_closed(self) -> bool:
        return self._closed_cmd

    def at_named_pose(self, name: NamedPose, tolerance_rad: float = 0.02) -> bool:
        return bool(np.max(np.abs(self._arm_q() - self.named_pose(name))) < tolerance_rad)

    def tcp_now(self) -> np.ndarray:
        return self.world.data.site_xpos[self.world.tcp_site].copy()

    def object_pose(self, oid: str) -> tuple[float, float, float, float]:
        """(x, y, z, yaw) of an object's frame, metres and radians."""
        adr = self.world.object_qpos[oid]
        x, y, z, qw, qx, qy, qz = self.world.data.qpos[adr : adr + 7]
        return float(x), float(y), float(z), math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))

    def object_aabb(self, oid: str) -> tuple[np.ndarray, np.ndarray]:
        """World-aligned bounding box (min, max) of an object's geoms, metres (tight for primitives)."""
        m, d, body = self.world.model, self.world.data, self.world.object_bodies[oid]
        first, count = m.body_geomadr[body], m.body_geomnum[body]
        bounds = [geom_world_aabb(m, d, g) for g in range(first, first + count)]
        return np.min([lo for lo, _ in bounds], axis=0), np.max([hi for _, hi in bounds], axis=0)

    def geom_owner(self, geom: int) -> str | None:
        """Who a geom belongs to, in predicate terms: an object id, "table", "gripper" or None."""
        w = self.world
        index = w.geom_object[geom]
        if index >= 0:
            return w.object_ids[index]
        if geom == w.table_geom:
            return TABLE_ID
        if geom in w.gripper_geoms:
            return GRIPPER_ID
        return None

    def gripper_contacts(self) -> set[str]:
        """Objects the gripper touches now."""
        w, d = self.world, self.world.data
        touched = set()
        for i in range(d.ncon):
            c = d.contact[i]
            for mine, other in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                if mine in w.gripper_geoms and w.geom_object[other] >= 0:
                    touched.add(w.object_ids[w.geom_object[other]])
        return touched

    def _set_collisions(self, oid: str, enabled: bool) -> None:
        m, body = self.world.model, self.world.object_bodies[oid]
        geoms = slice(m.body_geomadr[body], m.body_geomadr[body] + m.body_geomnum[body])
        m.geom_contype[geoms] = self._contype[geoms] if enabled else 0
        m.geom_conaffinity[geoms] = self._conaffinity[geoms] if enabled else 0
        m.body_gravcomp[body] = 0.0 if enabled else 1.0

    def teleport(self, oid: str, x: float, y: float, z: float, yaw: float) -> None:
        """Put an object at a pose at rest (it rejoins the scene if it was parked)."""
        if oid in self._parked:
            self._parked.discard(oid)
            self._set_collisions(oid, True)
        adr, dof = self.world.object_qpos[oid], self._object_dof(oid)
        self.world.data.qpos[adr : adr + 7] = (x, y, z + 0.001, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        self.world.data.qvel[dof : dof + 6] = 0.0
        mujoco.mj_forward(self.world.model, self.world.data)

    def park(self, oid: str) -> None:
        """Take an object out of the scene: far below the floor, floating, colliding with nothing."""
        index = self.world.object_ids.index(oid)
        self.teleport(oid, -3.0 - 0.3 * index, 0.0, PARK_Z, 0.0)
        self._parked.add(oid)
        self._set_collisions(oid, False)

    def object_speed(self, oid: str) -> float:
        """Linear speed of an object, m/s."""
        dof = self._object_dof(oid)
        return float(np.linalg.norm(self.world.data.qvel[dof : dof + 3]))

    def is_parked(self, oid: str) -> bool:
        return oid in self._parked

    def _object_dof(self, oid: str) -> int:
        joint = self.world.model.joint(f"{OBJECT_PREFIX}{oid}_free")
        return int(joint.dofadr[0])

    def place_prop(self, name: str, pos: tuple[float, float, float] | None) -> None:
        """Show a visual prop ("occluder" or "hand") at ``pos``, or hide it (None)."""
        w = self.world
        mocap = {OCCLUDER: w.occluder_mocap, HAND: w.hand_mocap}[name]
        w.data.mocap_pos[mocap] = pos if pos is not None else (0.0, 0.0, PARKED_Z)
        mujoco.mj_forward(w.model, w.data)

    def settle_objects(self, seconds: float = 0.3) -> None:
        """Let moved objects come to rest, the arm holding still."""
        self._hold()
        self._step_for(seconds)


def _trajectory_controls(
    times_s: np.ndarray, positions_rad: np.ndarray, velocities_rad_s: np.ndarray, at_s: np.ndarray
) -> np.ndarray:
    """(len(at_s), 7) arm position commands (rad) at the times ``at_s`` (s, from the trajectory's start): the
    linearly interpolated position plus :data:`FEED_FORWARD_S` times the interpolated velocity. One ``np.interp``
    per joint over every physics step at once, the same values as one call per joint and step (~14 calls a step)."""
    target = np.stack([np.interp(at_s, times_s, positions_rad[:, j]) for j in range(7)], axis=1)
    qdot = np.stack([np.interp(at_s, times_s, velocities_rad_s[:, j]) for j in range(7)], axis=1)
    return target + FEED_FORWARD_S * qdot


def _poll_due(i: int, timestep: float) -> bool:
    """Whether a motion checks ``should_stop`` before its physics step ``i``: every
    :data:`POLL_EVERY_STEPS` steps, and on the first step of each control period (1 / CONTROL_HZ s),
    so that a recording at the control rate (the bridge samples from the stop check) lands on its ticks."""
    if i % POLL_EVERY_STEPS == 0:
        return True
    per_tick = 1.0 / (CONTROL_HZ * timestep)
    return math.floor(i / per_tick + 1e-9) != math.floor((i - 1) / per_tick + 1e-9)


def release_gl_context() -> None:
    """Detach the current EGL context from this thread so another thread may use it."""
    if use_headless_gl() != "egl":
        return
    # Optional: only the EGL backend has a context to release (osmesa/glfw have no such module).
    from mujoco import egl
    from OpenGL import EGL

    if egl.EGL_DISPLAY is not None:
        EGL.eglMakeCurrent(egl.EGL_DISPLAY, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)


def make_robot(placements: list[Any], **kwargs: Any) -> MujocoRobot:
    return MujocoRobot(build_world(placements), placements, **kwargs)
