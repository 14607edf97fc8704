"""``LiberoRobot``: a LIBERO-PRO task (robosuite 1.4, Panda + Panda gripper) behind the :class:`Robot` interface.

Runs only in ``.venv-libero`` (MuJoCo 3; ``scripts/setup.sh --libero``). Everything it reports is in
the robot base frame (``robot0_base``; metres, radians, seconds), like the other backends.

Control, all without rendering (images are drawn only when observed, so control runs faster than
real time):

* ``step_action`` in ``cartesian_velocity`` is LIBERO's own action, through robosuite's OSC_POSE
  controller at 20 Hz: ``action[:3]`` in [-1, 1] moves the goal up to 5 cm per step (so 1.0 means
  1 m/s, :attr:`RobotLimits.cartesian_step_m_s`), ``action[3:6]`` up to 0.5 rad per step, and the
  gripper position 0 (open) ... 1 (closed) becomes LIBERO's -1 ... +1. A LIBERO policy's 7-D action
  ``a`` is ``[*a[:6], 0, (a[6] + 1) / 2]`` here.
* joint trajectories, joint-velocity steps, holds and named poses run a computed-torque joint
  controller (mass matrix x PD + gravity and Coriolis) on the arm's torque actuators, the gripper
  holding its last command.

The instance sensor (``observe(segmentation=True)``) names each LIBERO object and fixture the way a
person would (``labels.yaml``: ``akita_black_bowl_2`` -> ``black bowl``), one segment per instance.
"""

from __future__ import annotations

import pathlib
import re
import threading
from typing import Any

import numpy as np
import yaml
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, Observation, Pose, RobotState, Segment

from ..robot import ActionSpace, MotionOutcome, NamedPose, Robot, RobotLimits, StopCheck
from .scenes import LiberoTask, load_task

CAMERAS = {"agentview": "agentview", "wrist": "robot0_eye_in_hand"}  # our name -> LIBERO's camera
WRIST_CAMERA = "wrist"
CONTROL_HZ = 20.0
RENDER_MODES = ("fast", "faithful")
PANDA_VELOCITY_MAX = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
WORKSPACE_MIN = (0.1, -0.6, -0.06)  # TCP box in the base frame: the table (or floor) in front of the arm
WORKSPACE_MAX = (0.95, 0.6, 0.8)
OSC_STEP_M = 0.05  # robosuite OSC_POSE output_max: an action of 1.0 moves the goal 5 cm per 20 Hz step
SETTLE_STEPS = 10  # openpi's LIBERO client: wait 10 steps for the objects to settle after a reset
KP, KD = 400.0, 40.0  # computed-torque gains (1/s^2, 1/s)
GRIPPER_SETTLE_MAX_STEPS = 20
GRASP_MIN_APERTURE_M = 0.004
LINK_BODIES = ("robot0_link4", "robot0_link6", "robot0_link7", "robot0_right_hand")  # the guard's LINK_FRAMES
LABELS = yaml.safe_load((pathlib.Path(__file__).with_name("labels.yaml")).read_text(encoding="utf-8"))


def label_for(name: str) -> str:
    """``"akita_black_bowl_2"`` -> ``"black bowl"``; unlisted: ``"alphabet_soup_1"`` -> ``"alphabet soup"``."""
    category = re.sub(r"_\d+$", "", name)
    return LABELS.get(category, category.replace("_", " "))


class LiberoRobot(Robot):
    backend_name = "libero"
    simulated = True

    def __init__(self, scene: str, *, width: int = 224, height: int = 224, render: str = "fast") -> None:
        """``render``: ``fast`` (no multisampling, shadows or reflections: CPU rendering) or ``faithful``
        (robosuite's own quality, what LIBERO's demonstrations and a π0.5-LIBERO policy were trained on)."""
        if render not in RENDER_MODES:
            raise ValueError(f"unknown LIBERO render mode {render!r}; use {' or '.join(RENDER_MODES)}")
        self._render_mode = render
        import mujoco  # MuJoCo 3, from .venv-libero

        self._mujoco = mujoco
        self._stop = threading.Event()
        self._size = (width, height)
        self._renderer: Any = None
        self._env: Any = None
        self.task: LiberoTask | None = None
        self.init_index = 0
        self.load(scene, 0)

    # -- world lifecycle -----------------------------------------------------------------------

    def load(self, scene: str, init_index: int) -> LiberoTask:
        """Reset to ``scene``'s official initial state ``init_index``; rebuilds the env for a new task."""
        task = load_task(scene)
        count = len(task.init_states)
        if not 0 <= init_index < count:
            from .scenes import LiberoSceneError

            raise LiberoSceneError(f"{task.name} has initial states 0..{count - 1}, not {init_index}")
        if self.task is None or self.task.bddl_path != task.bddl_path:
            self._build(task)
        self.task, self.init_index = task, init_index
        self._env.set_init_state(task.init_states[init_index])
        self._closed_cmd = False
        for _ in range(SETTLE_STEPS):
            self._env.env.step(np.array([0.0] * 6 + [-1.0]))
        self._home_q = self._arm_q()
        return task

    def _build(self, task: LiberoTask) -> None:
        from libero.libero.envs import OffScreenRenderEnv

        self.close()
        # No robosuite renderer and no camera observables: this class renders on demand itself.
        self._env = OffScreenRenderEnv(
            bddl_file_name=task.bddl_path,
            has_offscreen_renderer=False,
            use_camera_obs=False,
            ignore_done=True,
            horizon=10**9,
            hard_reset=False,  # a reset keeps the compiled model (a hard reset rebuilds it: seconds)
        )
        self._env.reset()
        env = self._env.env
        m = self._model = env.sim.model._model
        self._data = env.sim.data._data
        self._fk_data = self._mujoco.MjData(m)
        self._full_mass = np.zeros((m.nv, m.nv))
        names = [f"robot0_joint{i}" for i in range(1, 8)]
        self._qpos = np.array([m.jnt_qposadr[m.joint(n).id] for n in names])
        self._dofs = np.array([m.jnt_dofadr[m.joint(n).id] for n in names])
        self._arm_act = np.array([m.actuator(f"robot0_torq_j{i}").id for i in range(1, 8)])
        self._torque_range = m.actuator_ctrlrange[self._arm_act].copy()
        self._finger_qpos = np.array(
            [m.jnt_qposadr[m.joint(n).id] for n in ("gripper0_finger_joint1", "gripper0_finger_joint2")]
        )
        self._tcp_site = m.site("gripper0_grip_site").id
        base = m.body("robot0_base").id
        self._mujoco.mj_forward(m, self._data)
        self._base_t = self._data.xpos[base].copy()
        self._base_r = self._data.xmat[base].reshape(3, 3).copy()
        base_quat = np.zeros(4)
        self._mujoco.mju_mat2Quat(base_quat, self._base_r.flatten())
        self._base_in_world = Pose(position=tuple(self._base_t), quaternion_wxyz=tuple(base_quat))
        self._limits = RobotLimits(
            joint_lower_rad=m.jnt_range[[m.joint(n).id for n in names], 0].copy(),
            joint_upper_rad=m.jnt_range[[m.joint(n).id for n in names], 1].copy(),
            joint_velocity_max_rad_s=PANDA_VELOCITY_MAX.copy(),
            workspace_min_m=WORKSPACE_MIN,
            workspace_max_m=WORKSPACE_MAX,
            control_hz=CONTROL_HZ,
            cartesian_step_m_s=OSC_STEP_M * CONTROL_HZ,
        )
        self._index_objects(env)
        self._make_renderer()

    def _index_objects(self, env: Any) -> None:
        """Instances (objects, then fixtures) and which geoms belong to each, through the body tree."""
        m = self._model
        roots: dict[int, int] = {}
        self.object_names: list[str] = []
        for name, obj in [*env.objects_dict.items(), *env.fixtures_dict.items()]:
            roots[m.body(obj.root_body).id] = len(self.object_names)
            self.object_names.append(name)
        body_object = np.full(m.nbody, -1, dtype=np.int32)
        for body in range(m.nbody):
            b = body
            while b > 0 and b not in roots:
                b = m.body_parentid[b]
            body_object[body] = roots.get(b, -1)
        self.geom_object = body_object[m.geom_bodyid]
        fingers = {m.body(n).id for n in ("gripper0_leftfinger", "gripper0_rightfinger")}
        finger_of_body = np.full(m.nbody, -1, dtype=np.int32)
        for body in range(m.nbody):
            b = body
            while b > 0 and b not in fingers:
                b = m.body_parentid[b]
            if b in fingers:
                finger_of_body[body] = 0 if m.body(b).name.endswith("leftfinger") else 1
        self.geom_finger = finger_of_body[m.geom_bodyid]
        self.labels = {name: label_for(name) for name in self.object_names}

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._env is not None:
            self._env.close()
            self._env = None

    # -- frames --------------------------------------------------------------------------------

    def to_base(self, position_world: np.ndarray) -> np.ndarray:
        return self._base_r.T @ (np.asarray(position_world) - self._base_t)

    def _pose(self, position_world: np.ndarray, rotation_world: np.ndarray) -> Pose:
        quat = np.zeros(4)
        self._mujoco.mju_mat2Quat(quat, (self._base_r.T @ rotation_world).flatten())
        return Pose(position=tuple(self.to_base(position_world)), quaternion_wxyz=tuple(quat))

    # -- Robot interface: state ----------------------------------------------------------------

    def limits(self) -> RobotLimits:
        return self._limits

    def _arm_q(self) -> np.ndarray:
        return self._data.qpos[self._qpos].copy()

    def aperture_m(self) -> float:
        q = self._data.qpos[self._finger_qpos]
        return float(max(0.0, q[0] - q[1]))

    def grasped_object(self) -> str | None:
        """The instance both fingers touch while the gripper is commanded closed, else None."""
        if not self._closed_cmd or self.aperture_m() <= GRASP_MIN_APERTURE_M:
            return None
        d = self._data
        touching: tuple[set[int], set[int]] = (set(), set())
        for i in range(d.ncon):
            c = d.contact[i]
            for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
                finger, obj = self.geom_finger[a], self.geom_object[b]
                if finger >= 0 and obj >= 0:
                    touching[finger].add(int(obj))
        both = touching[0] & touching[1]
        return self.object_names[min(both)] if both else None

    def state(self) -> RobotState:
        d = self._data
        tcp = self._pose(d.site_xpos[self._tcp_site], d.site_xmat[self._tcp_site].reshape(3, 3))
        q = self._arm_q()
        named = "home" if np.max(np.abs(q - self._home_q)) < 0.02 else None
        return RobotState(
            joint_positions=q,
            joint_velocities=d.qvel[self._dofs].copy(),
            gripper_aperture_m=self.aperture_m(),
            gripper_closed=self._closed_cmd,
            is_grasped=self.grasped_object() is not None,
            ee_pose=tcp,
            named_pose=named,
            time_s=float(d.time),
            base_in_world=self._base_in_world,
        )

    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        m, d = self._model, self._fk_data
        d.qpos[:] = self._data.qpos
        d.qpos[self._qpos] = q
        self._mujoco.mj_kinematics(m, d)
        return self.to_base(d.site_xpos[self._tcp_site])

    def _fk(self, q: np.ndarray):
        m, d = self._model, self._fk_data
        d.qpos[:] = self._data.qpos
        d.qpos[self._qpos] = q
        self._mujoco.mj_kinematics(m, d)
        return d

    def link_positions(self, q: np.ndarray) -> np.ndarray:
        """(4, 3) base-frame positions of the elbow (link 4), wrist (links 6, 7) and hand at ``q``."""
        d = self._fk(q)
        return np.array([self.to_base(d.xpos[self._model.body(name).id]) for name in LINK_BODIES])

    def tcp_rotation(self, q: np.ndarray) -> np.ndarray:
        """The TCP's rotation matrix (3, 3) in the base frame at ``q``."""
        d = self._fk(q)
        return self._base_r.T @ d.site_xmat[self._tcp_site].reshape(3, 3)

    def named_pose(self, name: NamedPose) -> np.ndarray:
        q = self._home_q.copy()
        if name == "look_away":
            q[0] = self._limits.joint_upper_rad[0] - 0.1
        return q

    # -- cameras -------------------------------------------------------------------------------

    def camera_names(self) -> list[str]:
        return list(CAMERAS)

    def _check_cameras(self, cameras: list[str] | None) -> list[str]:
        if cameras is None:
            return self.camera_names()
        unknown = [c for c in cameras if c not in CAMERAS]
        if unknown:
            raise ValueError(f"unknown camera {unknown[0]!r}; cameras: {', '.join(CAMERAS)}")
        return list(cameras)

    def intrinsics(self, name: str) -> CameraIntrinsics:
        width, height = self._size
        fovy = np.deg2rad(self._model.camera(CAMERAS[name]).fovy[0])
        f = (height / 2) / np.tan(fovy / 2)
        return CameraIntrinsics(width=width, height=height, fx=f, fy=f, cx=width / 2, cy=height / 2)

    def camera_pose(self, name: str) -> Pose:
        """The camera's optical frame (OpenCV: x right, y down, z forward) in the base frame."""
        cam = self._model.camera(CAMERAS[name]).id
        rot = self._data.cam_xmat[cam].reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        return self._pose(self._data.cam_xpos[cam], rot)

    def _make_renderer(self) -> Any:
        """The offscreen renderer, made once per built task.

        Making it (a GL context, the scene's textures uploaded) holds the GIL for a second or more,
        which would starve the bridge's lease-renewal and stop threads: so it is made while a task is
        built (a reset), never in the first observation of a motion (a VLA rollout's, under a lease).
        """
        mujoco = self._mujoco
        if self._renderer is None:
            width, height = self._size
            fast = self._render_mode == "fast"
            if fast:  # no multisampling: on software GL it costs more than the rest of the frame
                self._model.vis.quality.offsamples = 0
            self._renderer = mujoco.Renderer(self._model, height=height, width=width)
            if fast:
                for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION):
                    self._renderer.scene.flags[flag] = False
        return self._renderer

    def _rgb(self, name: str) -> np.ndarray:
        r = self._make_renderer()
        r.update_scene(self._data, camera=CAMERAS[name])
        return r.render()

    def _depth_and_instances(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Depth (metres) and instance ids (into :attr:`object_names`, -1 = none) from ONE flat pass.

        mujoco.Renderer draws its depth and its segmentation each in a flat (segment-colour) pass of
        its own; one pass gives both buffers, so an observation costs two renders per camera, not three.
        The conversions are mujoco.Renderer's (reverse-Z depth; segment colour -> geom)."""
        mujoco, m = self._mujoco, self._model
        r = self._make_renderer()
        r.update_scene(self._data, camera=CAMERAS[name])
        scene, context, rect = r._scene, r._mjr_context, r._rect  # mujoco 3.17's classic Renderer
        saved = scene.flags.copy()
        scene.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = True
        scene.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = True
        if r._gl_context:
            r._gl_context.make_current()
        height, width = rect.height, rect.width
        colour = np.empty((height, width, 3), dtype=np.uint8)
        raw = np.empty((height, width), dtype=np.float32)
        try:
            mujoco.mjr_render(rect, scene, context)
            mujoco.mjr_readPixels(colour, raw, rect, context)
        finally:
            np.copyto(scene.flags, saved)
        extent = m.stat.extent
        near, far = np.float32(m.vis.map.znear * extent), np.float32(m.vis.map.zfar * extent)
        c = np.float32(-0.5) * (-(far + near) / (far - near)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * far * near) / (far - near))
        depth = (d / (raw.astype(np.float64) + c)).astype(np.float32)
        segment = (
            colour[..., 0].astype(np.int64)
            + (colour[..., 1].astype(np.int64) << 8)
            + (colour[..., 2].astype(np.int64) << 16)
        )
        instance_of_segment = np.full(scene.ngeom + 1, -1, dtype=np.int32)
        geom_type = int(mujoco.mjtObj.mjOBJ_GEOM)
        for g in scene.geoms[: scene.ngeom]:
            if g.segid != -1 and g.objtype == geom_type and 0 <= g.objid < len(self.geom_object):
                instance_of_segment[g.segid + 1] = self.geom_object[g.objid]
        instances = instance_of_segment[np.clip(segment, 0, scene.ngeom)]
        return np.flipud(depth).copy(), np.flipud(instances).copy()

    def segmentation(self, name: str) -> np.ndarray:
        """(H, W) int32 instance index (into :attr:`object_names`) per pixel, -1 elsewhere."""
        return self._depth_and_instances(name)[1]

    def observe(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        return self.capture(cameras, depth, segmentation)

    def capture(self, cameras: list[str] | None, depth: bool, segmentation: bool = False) -> Observation:
        names = self._check_cameras(cameras)
        self._mujoco.mj_forward(self._model, self._data)
        now = float(self._data.time)
        frames = {}
        for name in names:
            flat = self._depth_and_instances(name) if depth or segmentation else (None, None)
            frames[name] = CameraFrame(
                rgb=self._rgb(name),
                depth=flat[0] if depth else None,
                intrinsics=self.intrinsics(name),
                camera_to_base=self.camera_pose(name),
                time_s=now,
                segmentation=flat[1] if segmentation else None,
            )
        segments = [Segment(segment_id=i, label=self.labels[n]) for i, n in enumerate(self.object_names)]
        return Observation(cameras=frames, robot=self.state(), segments=segments if segmentation else [])

    def camera_info(self) -> tuple[dict[str, CameraIntrinsics], dict[str, Pose]]:
        self._mujoco.mj_forward(self._model, self._data)
        fixed = {n: self.camera_pose(n) for n in CAMERAS if n != WRIST_CAMERA}
        return {n: self.intrinsics(n) for n in CAMERAS}, fixed

    # -- Robot interface: motion ---------------------------------------------------------------

    def _torque_step(self, q_des: np.ndarray, qd_des: np.ndarray) -> None:
        """One physics step of the computed-torque controller toward (q_des, qd_des)."""
        m, d = self._model, self._data
        self._mujoco.mj_fullM(m, d, self._full_mass)
        mass = self._full_mass[np.ix_(self._dofs, self._dofs)]
        error = q_des - d.qpos[self._qpos]
        rate_error = qd_des - d.qvel[self._dofs]
        tau = mass @ (KP * error + KD * rate_error) + d.qfrc_bias[self._dofs]
        d.ctrl[self._arm_act] = np.clip(tau, self._torque_range[:, 0], self._torque_range[:, 1])
        self._mujoco.mj_step(m, d)

    def _substeps(self) -> int:
        return int(round(1.0 / (CONTROL_HZ * self._model.opt.timestep)))

    def execute_trajectory(
        self, times_s: np.ndarray, positions_rad: np.ndarray, should_stop: StopCheck
    ) -> MotionOutcome:
        self._stop.clear()
        dt = self._model.opt.timestep
        start = float(self._data.time)
        times = np.asarray(times_s, dtype=np.float64) - float(times_s[0])
        q = np.asarray(positions_rad, dtype=np.float64)
        velocities = np.gradient(q, times, axis=0) if len(times) > 1 else np.zeros_like(q)
        duration = float(times[-1])
        for i in range(int(np.ceil(duration / dt)) + 1):
            if self._stop.is_set() or (i % 25 == 0 and should_stop()):
                self._hold_steps(1)
                return MotionOutcome(False, "stopped", float(self._data.time) - start)
            t = min(i * dt, duration)
            target = np.array([np.interp(t, times, q[:, j]) for j in range(7)])
            rate = np.array([np.interp(t, times, velocities[:, j]) for j in range(7)])
            self._torque_step(target, rate)
        self._hold_steps(int(0.15 / dt), q[-1])
        return MotionOutcome(True, None, float(self._data.time) - start)

    def _hold_steps(self, steps: int, q: np.ndarray | None = None) -> None:
        target = self._arm_q() if q is None else q
        for _ in range(steps):
            self._torque_step(target, np.zeros(7))

    def hold(self, seconds: float, should_stop: StopCheck) -> MotionOutcome:
        self._stop.clear()
        start, target = float(self._data.time), self._arm_q()
        for i in range(int(round(seconds / self._model.opt.timestep))):
            if self._stop.is_set() or (i % 25 == 0 and should_stop()):
                return MotionOutcome(False, "stopped", float(self._data.time) - start)
            self._torque_step(target, np.zeros(7))
        return MotionOutcome(True, None, float(self._data.time) - start)

    def step_action(self, action: np.ndarray, action_space: ActionSpace) -> np.ndarray:
        applied = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        applied[7] = np.clip(applied[7], 0.0, 1.0)
        self._closed_cmd = bool(applied[7] > 0.5)
        if action_space == "cartesian_velocity":
            linear = self._base_r @ applied[:3]  # robosuite's OSC takes world-frame deltas
            angular = self._base_r @ applied[3:6]
            self._env.env.step(np.concatenate([linear, angular, [2.0 * applied[7] - 1.0]]))
        else:
            self._set_gripper_ctrl(applied[7])
            dt = 1.0 / CONTROL_HZ
            q = self._arm_q()
            qdot = applied[:7] * self._limits.joint_velocity_max_rad_s
            target = np.clip(q + qdot * dt, self._limits.joint_lower_rad, self._limits.joint_upper_rad)
            for k in range(self._substeps()):
                self._torque_step(q + (target - q) * (k + 1) / self._substeps(), qdot)
        return applied

    def _set_gripper_ctrl(self, position: float) -> None:
        """Move robosuite's gripper command one step toward ``position`` (its own rate limit)."""
        robot = self._env.env.robots[0]
        robot.grip_action(gripper=robot.gripper, gripper_action=[2.0 * position - 1.0])

    def set_gripper(self, position: float, wait: bool) -> None:
        self._closed_cmd = position > 0.5
        command = np.array([0.0] * 6 + [2.0 * position - 1.0])
        previous = None
        for _ in range(GRIPPER_SETTLE_MAX_STEPS if wait else 1):
            self._env.env.step(command)
            now = self._data.qpos[self._finger_qpos].copy()
            if previous is not None and np.max(np.abs(now - previous)) < 2e-4:
                break
            previous = now

    def request_stop(self) -> None:
        self._stop.set()

    # -- the benchmark -------------------------------------------------------------------------

    def success(self) -> bool:
        """LIBERO's own success check (the task's BDDL goal) on the current state. Harness only."""
        return bool(self._env.check_success())
