"""Collision checking for planning: the FR3 + 2F-85, the table, perceived objects as boxes, a held object.

A private MuJoCo model (built once from the robot's asset files, never the simulator's world)
holds the arm and gripper, a table box, a pool of obstacle boxes on mocap bodies that
:meth:`CollisionChecker.set_obstacles` moves and resizes, and one box fixed to the gripper for
the object being carried. A check sets the arm joints, runs kinematics and the collision
pipeline (~30 µs) and reports whether any contact closer than the configured margins exists
between: arm and arm (non-adjacent links), arm and gripper, robot and environment, carried
object and arm or environment. The fingers are open, or closed to the held object's width
while carrying (the linkage's joint positions by gap are simulated once on the gripper model).

Frames and units: robot base frame, metres; box rotations are (3, 3) matrices.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import functools
from collections.abc import Iterable, Iterator

import numpy as np

from pigey.settings import use_headless_gl

# Same default as the simulator: MuJoCo picks its GL backend when first imported, and a process
# that imports it here first (tests, the benchmark) may render later.
use_headless_gl()

import mujoco  # noqa: E402

from pigey.kinematics import build_robot_mjspec, gripper_xml  # noqa: E402

from .errors import TampError  # noqa: E402

# contype / conaffinity bits: a contact exists when (type1 & aff2) or (type2 & aff1)
ARM_BIT, ENV_BIT, HELD_BIT, GRIPPER_BIT = 1, 2, 4, 8
TCP_SITE = "g_pinch"
PAD_OFFSET_M = 0.0132  # pad-body separation minus this is the gap between the pad surfaces
GRIPPER_BASE = "g_base"
ARM_LINKS = tuple(f"link{i}" for i in range(8))


@dataclasses.dataclass(frozen=True)
class Box:
    """An oriented box obstacle: ``centre`` (3,), ``half_extents`` (3,), ``rotation`` (3, 3)."""

    name: str
    centre: np.ndarray
    half_extents: np.ndarray
    rotation: np.ndarray = dataclasses.field(default_factory=lambda: np.eye(3))


@dataclasses.dataclass(frozen=True)
class TableModel:
    """The support surface: top at ``top_z``, spanning ``x_range`` x ``y_range`` (base frame, metres)."""

    top_z: float = 0.0
    x_range: tuple[float, float] = (-0.3, 1.0)
    y_range: tuple[float, float] = (-0.75, 0.75)
    thickness: float = 0.04


@dataclasses.dataclass(frozen=True)
class Margins:
    """Clearance (metres) below which a distance counts as a collision."""

    objects: float = 0.015
    table: float = 0.01
    held: float = 0.01  # carried object against the environment


class CollisionChecker:
    """Validity of arm configurations against the robot itself and a perceived scene.

    Not thread-safe (one MuJoCo ``MjData``). ``workspace_min``/``workspace_max`` bound the TCP
    (the bridge refuses trajectories leaving its workspace box); None disables that bound.
    """

    def __init__(
        self,
        *,
        table: TableModel | None = None,
        max_obstacles: int = 96,
        workspace_min: tuple[float, float, float] | None = None,
        workspace_max: tuple[float, float, float] | None = None,
    ) -> None:
        self.table = table or TableModel()
        self.max_obstacles = max_obstacles
        self.workspace_min = None if workspace_min is None else np.asarray(workspace_min, dtype=float)
        self.workspace_max = None if workspace_max is None else np.asarray(workspace_max, dtype=float)
        self.model = copy.deepcopy(_compiled_model(self.table, max_obstacles))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._table = m.geom("table").id
        self._obstacle_geoms = np.array([m.geom(f"obstacle{i}").id for i in range(max_obstacles)])
        self._obstacle_mocap = np.array([m.body_mocapid[m.body(f"obstacle{i}").id] for i in range(max_obstacles)])
        self._held = m.geom("held").id
        if hasattr(m, "geom_sameframe"):
            m.geom_sameframe[self._held] = 0
        self._tcp = m.site(TCP_SITE).id
        # TCP frame in the gripper base body frame (the held box is given in the TCP frame)
        self._tcp_in_base_pos = m.site_pos[self._tcp].copy()
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, m.site_quat[self._tcp])
        self._tcp_in_base_rot = rot.reshape(3, 3)
        self._arm_qpos = np.array([m.joint(f"joint{i}").qposadr[0] for i in range(1, 8)])
        self._finger_gaps, finger_names, self._finger_rows = _finger_table()
        self._finger_qpos = np.array([m.joint(f"g_{name}").qposadr[0] for name in finger_names])
        self.set_finger_gap(None)
        self._names: list[str] = []
        self._active = np.zeros(max_obstacles, dtype=bool)
        self._disable(self._held)
        for g in self._obstacle_geoms:
            self._disable(g)
        self.margins = Margins()
        self.set_margins(self.margins)
        self.checks = 0

    # -- scene ---------------------------------------------------------------------------------

    def _disable(self, geom: int) -> None:
        self.model.geom_contype[geom] = 0
        self.model.geom_conaffinity[geom] = 0

    def _enable_obstacle(self, geom: int) -> None:
        self.model.geom_contype[geom] = ENV_BIT
        self.model.geom_conaffinity[geom] = ARM_BIT | GRIPPER_BIT | HELD_BIT

    def set_margins(self, margins: Margins) -> None:
        self.margins = margins
        m = self.model
        m.geom_margin[self._table] = margins.table
        m.geom_margin[self._obstacle_geoms] = margins.objects
        m.geom_margin[self._held] = margins.held  # MuJoCo takes the larger margin of a pair

    @contextlib.contextmanager
    def margins_set(self, margins: Margins) -> Iterator[None]:
        previous = self.margins
        self.set_margins(margins)
        try:
            yield
        finally:
            self.set_margins(previous)

    def set_obstacles(self, boxes: Iterable[Box]) -> None:
        """Replace the perceived obstacles (at most ``max_obstacles`` boxes)."""
        boxes = list(boxes)
        if len(boxes) > self.max_obstacles:
            raise TampError(
                f"{len(boxes)} obstacles exceed the collision model's {self.max_obstacles}; "
                "merge small detections or raise max_obstacles"
            )
        m, d = self.model, self.data
        self._names = [b.name for b in boxes]
        self._active[:] = False
        for i, geom in enumerate(self._obstacle_geoms):
            if i >= len(boxes):
                self._disable(geom)
                d.mocap_pos[self._obstacle_mocap[i]] = (0, 0, -10)
                continue
            box = boxes[i]
            half = np.maximum(np.asarray(box.half_extents, dtype=float), 1e-3)
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, np.asarray(box.rotation, dtype=float).flatten())
            d.mocap_pos[self._obstacle_mocap[i]] = box.centre
            d.mocap_quat[self._obstacle_mocap[i]] = quat
            _set_box_size(m, geom, half)
            self._enable_obstacle(geom)
            self._active[i] = True

    @contextlib.contextmanager
    def ignoring(self, names: Iterable[str]) -> Iterator[None]:
        """Treat the named obstacles as absent inside the block (the object being grasped)."""
        names = set(names)
        hidden = [i for i, n in enumerate(self._names) if n in names and self._active[i]]
        for i in hidden:
            self._disable(self._obstacle_geoms[i])
        try:
            yield
        finally:
            for i in hidden:
                self._enable_obstacle(self._obstacle_geoms[i])

    def set_finger_gap(self, gap_m: float | None) -> None:
        """Pose the fingers closed to a pad gap of ``gap_m`` metres (None: fully open)."""
        gaps, rows = self._finger_gaps, self._finger_rows
        gap = gaps[-1] if gap_m is None else float(np.clip(gap_m, gaps[0], gaps[-1]))
        self.data.qpos[self._finger_qpos] = [np.interp(gap, gaps, rows[:, j]) for j in range(rows.shape[1])]

    def attach(
        self,
        half_extents: np.ndarray,
        centre_in_tcp: np.ndarray,
        rotation_in_tcp: np.ndarray,
        finger_gap_m: float | None = None,
    ) -> None:
        """Carry a box with the gripper; its pose is given in the TCP frame, the fingers closed on it."""
        self.set_finger_gap(finger_gap_m)
        m = self.model
        pos = self._tcp_in_base_pos + self._tcp_in_base_rot @ np.asarray(centre_in_tcp, dtype=float)
        rot = self._tcp_in_base_rot @ np.asarray(rotation_in_tcp, dtype=float)
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, rot.flatten())
        m.geom_pos[self._held] = pos
        m.geom_quat[self._held] = quat
        _set_box_size(m, self._held, np.maximum(np.asarray(half_extents, dtype=float), 1e-3))
        m.geom_contype[self._held] = HELD_BIT
        m.geom_conaffinity[self._held] = ENV_BIT | ARM_BIT

    def detach(self) -> None:
        """Carry nothing; the fingers open."""
        self._disable(self._held)
        self.set_finger_gap(None)

    @property
    def holding(self) -> bool:
        return bool(self.model.geom_contype[self._held])

    # -- queries -------------------------------------------------------------------------------

    def _forward(self, q: np.ndarray) -> None:
        self.data.qpos[self._arm_qpos] = q
        mujoco.mj_kinematics(self.model, self.data)

    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        self._forward(q)
        return self.data.site_xpos[self._tcp].copy()

    def in_workspace(self, point: np.ndarray) -> bool:
        if self.workspace_min is None or self.workspace_max is None:
            return True
        return bool(np.all(point >= self.workspace_min) and np.all(point <= self.workspace_max))

    def is_valid(self, q: np.ndarray) -> bool:
        """True when ``q`` collides with nothing (within the margins) and keeps the TCP in the workspace."""
        self.checks += 1
        self._forward(q)
        if not self.in_workspace(self.data.site_xpos[self._tcp]):
            return False
        mujoco.mj_collision(self.model, self.data)
        return self.data.ncon == 0

    def contacts(self, q: np.ndarray) -> list[tuple[str, str, float]]:
        """The offending pairs at ``q`` as (what, what, distance m), for messages and tests."""
        self._forward(q)
        mujoco.mj_collision(self.model, self.data)
        return [
            (self._describe(c.geom1), self._describe(c.geom2), float(c.dist))
            for c in self.data.contact[: self.data.ncon]
        ]

    def _describe(self, geom: int) -> str:
        if geom == self._table:
            return "table"
        if geom == self._held:
            return "held object"
        hits = np.nonzero(self._obstacle_geoms == geom)[0]
        if len(hits):
            return self._names[int(hits[0])] if hits[0] < len(self._names) else "obstacle"
        return self.model.body(int(self.model.geom_bodyid[geom])).name


@functools.cache
def _compiled_model(table: TableModel, max_obstacles: int) -> mujoco.MjModel:
    """The planning model (robot, table, obstacle pool, held box), compiled once per process (~1 s)."""
    spec = build_robot_mjspec()
    for geom in spec.geoms:
        if geom.contype == 0 and geom.conaffinity == 0:
            continue
        body = geom.parent.name
        if body.startswith("g_"):
            geom.contype, geom.conaffinity = GRIPPER_BIT, ARM_BIT
        else:
            geom.contype, geom.conaffinity = ARM_BIT, ARM_BIT
    t = table
    spec.worldbody.add_geom(
        name="table",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=((t.x_range[1] - t.x_range[0]) / 2, (t.y_range[1] - t.y_range[0]) / 2, t.thickness / 2),
        pos=((t.x_range[0] + t.x_range[1]) / 2, (t.y_range[0] + t.y_range[1]) / 2, t.top_z - t.thickness / 2),
        contype=ENV_BIT,
        conaffinity=ARM_BIT | GRIPPER_BIT | HELD_BIT,
    )
    for i in range(max_obstacles):
        body = spec.worldbody.add_body(name=f"obstacle{i}", mocap=True, pos=(0, 0, -10))
        body.add_geom(
            name=f"obstacle{i}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=(0.01, 0.01, 0.01),
            contype=ENV_BIT,  # compiled with the bits they get when enabled (MuJoCo ORs them per body)
            conaffinity=ARM_BIT | GRIPPER_BIT | HELD_BIT,
        )
    # Off the body frame and turned, so the compiler does not mark it "same frame as the body"
    # (MuJoCo then ignores geom_pos); attach() moves it.
    spec.body(GRIPPER_BASE).add_geom(
        name="held",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=(0.01, 0.01, 0.01),
        pos=(0, 0, 0.2),
        quat=(0.9, 0.1, 0.1, 0.1),
        contype=HELD_BIT,
        conaffinity=ENV_BIT | ARM_BIT,
    )
    return spec.compile()


@functools.cache
def _finger_table() -> tuple[np.ndarray, list[str], np.ndarray]:
    """(gaps (K,) ascending m, finger joint names, joint positions (K, J)) of the 2F-85 closing on nothing.

    Simulated once on the gripper's own model (the linkage has no closed form here): the
    actuator is stepped from open to closed and the pad gap recorded with the joints.
    """
    model = mujoco.MjModel.from_xml_path(str(gripper_xml()))
    data = mujoco.MjData(model)
    left, right, base = model.body("left_pad").id, model.body("right_pad").id, model.body("base").id
    names = [model.joint(i).name for i in range(model.njnt)]
    gaps, rows = [], []
    for ctrl in np.linspace(0.0, float(model.actuator_ctrlrange[0, 1]), 9):
        data.ctrl[0] = ctrl
        for _ in range(400):
            mujoco.mj_step(model, data)
        axis = data.xmat[base].reshape(3, 3)[:, 1]
        gaps.append(abs(float(np.dot(data.xpos[left] - data.xpos[right], axis))) - PAD_OFFSET_M)
        rows.append(data.qpos[[model.joint(n).qposadr[0] for n in names]].copy())
    order = np.argsort(gaps)
    return np.array(gaps)[order], names, np.array(rows)[order]


def _set_box_size(model: mujoco.MjModel, geom: int, half: np.ndarray) -> None:
    model.geom_size[geom] = half
    model.geom_rbound[geom] = float(np.linalg.norm(half))
    model.geom_aabb[geom] = (0.0, 0.0, 0.0, *half)
