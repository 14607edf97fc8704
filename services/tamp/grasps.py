"""Grasp synthesis from perceived geometry (a detection's surface points and box), never ground truth.

Three families of parallel-jaw candidates for the Robotiq 2F-85:

* **top-down antipodal**: the approach axis points down; for each yaw and each offset along
  the finger-width axis, the points inside the pad band at the grasp height give the width to
  close on and the centre between the pads; the candidate stands when the width fits the open
  jaws and the descending fingers' zone holds none of the object's points;
* **angled**: the best top-down candidates tilted about their closing axis (for objects at the
  edge of the reach);
* **rim**: for open containers (cup, bowl, basket — from the label or from a hollow point
  cloud), the jaws straddle the wall at the rim, closing along the wall's local normal.

Candidates are ranked by a score: centred on the object, clearance from other objects, width
margin, grasp depth near the preferred one, and reach. Reachability proper (IK, collisions) is
decided by the planner, in this order.

Frames: base frame, metres. A grasp is the TCP pose at closing: ``rotation`` columns are the
TCP axes (x: finger width, y: closing direction, z: approach).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Literal

import numpy as np

from pigey.kinematics import top_down_rotation

from .model import RIM_BAND_M, ObjectModel, wall_normal, wrap_angle

GraspKind = Literal["top_down", "angled", "rim"]

OPEN_HALF_M = 0.0425  # pad inner faces when fully open (85 mm apart)
MAX_WIDTH_M = 0.072  # widest object to close on (room for perception error)
MIN_WIDTH_M = 0.008  # narrower holds (an ear, a thin edge) slip
PAD_HALF_WIDTH_M = 0.011  # pad half size along the finger-width axis
PAD_BELOW_M = 0.0045  # pad's lower end below the TCP when open
PAD_ABOVE_M = 0.03  # pad contact region above the TCP
FINGER_OUTER_M = 0.078  # outermost finger link from the TCP along the closing axis
GRIPPER_HALF_X_M = 0.0375  # gripper body half size along the finger-width axis
PALM_ABOVE_M = 0.052  # the gripper body (palm) begins this far above the TCP
TALL_M = 0.12  # taller objects are held 4 cm below their top, like a person holds a bottle
MIN_GRASP_Z_M = 0.01  # above the table: the fingertips advance ~13 mm as they close
RIM_DEPTH_M = 0.012  # rim grasps hold the wall this far below its top
RIM_INSET_M = 0.003  # from the wall's outer surface to the grasp centre
YAWS = 16
# How far the pad tips reach beyond the TCP along the approach, by the opening they close to
# (measured on the 2F-85 model: the linkage advances the tips as the jaws close).
TIP_BY_WIDTH_M = (
    (0.0018, 0.0177),
    (0.016, 0.0179),
    (0.0244, 0.0175),
    (0.0327, 0.0169),
    (0.0409, 0.016),
    (0.0489, 0.0147),
    (0.0567, 0.0132),
    (0.0643, 0.0114),
    (0.0716, 0.0094),
    (0.0786, 0.0071),
    (0.0852, 0.0045),
)
TIP_CLEARANCE_M = 0.002  # closed tips stay this far above the table
CLEARANCE_BAND_ABOVE_M = 0.08  # neighbours up to this far above the TCP crowd the fingers and palm
FACE_DEPTH_M = 0.005  # points this close to a pad's extreme make up the face it presses on
ANGLED_TILT_RAD = 0.35
# Close to the base the elbow folds against its limit (less the bridge's 0.1 rad safety margin):
# a top-down grasp there is out of reach once the wrist's horizontal distance from the base axis
# falls below about 0.33 m (measured with the FR3 model, TCP heights 0.02-0.12 m). Grasps whose
# wrist would sit nearer than NEAR_WRIST_M rank lower; an angled grasp leaning towards the base
# puts the wrist further out, so it comes first for such objects.
TCP_TO_WRIST_M = 0.263  # from the TCP back along the approach axis to link7's origin (FR3 + 2F-85)
NEAR_WRIST_M = 0.36
FOLD_PENALTY_PER_M = 8.0


@dataclasses.dataclass(frozen=True)
class Grasp:
    """A TCP pose at which closing the jaws holds the object."""

    position: np.ndarray  # (3,) TCP, base frame
    rotation: np.ndarray  # (3, 3) TCP axes as columns
    width_m: float  # expected opening when closed on the object
    kind: GraspKind
    score: float

    @property
    def approach(self) -> np.ndarray:
        """Unit vector the TCP moves along to reach the grasp (its z axis)."""
        return self.rotation[:, 2]


@dataclasses.dataclass(frozen=True)
class GraspSettings:
    table_z: float = 0.0
    max_candidates: int = 24


def synthesize(target: ObjectModel, others: list[ObjectModel], settings: GraspSettings | None = None) -> list[Grasp]:
    """Ranked grasp candidates for ``target`` (best first); empty when none fits the gripper."""
    settings = settings or GraspSettings()
    neighbours = np.concatenate([o.points for o in others]) if others else np.zeros((0, 3))
    candidates: list[Grasp] = []
    hollow = target.looks_hollow()
    if hollow:
        candidates += _rim_grasps(target, neighbours, settings)
    # Across a hollow object only through its centre: an off-centre band is a chord of a thin wall.
    top_down = _top_down_grasps(target, neighbours, settings, centre_only=hollow)
    candidates += top_down
    candidates += _angled(sorted(top_down, key=lambda g: -g.score)[:6])
    candidates = [dataclasses.replace(g, score=g.score - _fold_penalty(g)) for g in candidates]
    candidates.sort(key=lambda g: -g.score)
    return _distinct(candidates, settings.max_candidates)


# -- top-down ---------------------------------------------------------------------------------


def _axes(yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """(finger-width axis p, closing axis c), horizontal unit vectors, for a top-down yaw."""
    p = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    c = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    return p, c


def _preferred_height(top: float, table_z: float) -> float:
    h = top - table_z
    if h > TALL_M:
        return top - 0.04
    return table_z + max(MIN_GRASP_Z_M, min(h * 0.5, h - 0.02))


def _top_down_grasps(
    target: ObjectModel, neighbours: np.ndarray, settings: GraspSettings, *, centre_only: bool = False
) -> list[Grasp]:
    pts = target.points
    centre = target.centre
    rel = pts[:, :2] - centre[:2]
    out = []
    for k in range(YAWS):
        yaw = -math.pi / 2 + math.pi * k / YAWS
        p, c = _axes(yaw)
        pp = rel @ p[:2]
        pc = rel @ c[:2]
        span = max(abs(pp.min()), abs(pp.max()))
        offsets = [o for o in (0.0, -0.012, 0.012, -0.025, 0.025, -0.04, 0.04) if abs(o) <= span - 0.005 or o == 0]
        if centre_only:
            offsets = [0.0]
        for offset in offsets:
            band = np.abs(pp - offset) < PAD_HALF_WIDTH_M + 0.004
            if band.sum() < 4:
                continue
            top = float(pts[band, 2].max())
            preferred = _preferred_height(top, settings.table_z)
            for z in _heights(preferred, top, settings.table_z, _palm_clear_height(pts, pp, pc, offset)):
                grasp = _evaluate_top_down(
                    target, pts, pp, pc, band, offset, z, yaw, preferred, neighbours, settings.table_z
                )
                if grasp is not None:
                    out.append(grasp)
                    break
    return out


def tip_beyond_tcp(width_m: float) -> float:
    """How far (m) the closed pad tips reach beyond the TCP when closed to ``width_m``."""
    widths, tips = zip(*TIP_BY_WIDTH_M, strict=True)
    return float(np.interp(width_m, widths, tips))


def _palm_clear_height(pts: np.ndarray, pp: np.ndarray, pc: np.ndarray, offset: float) -> float:
    """Lowest TCP height at which the palm clears everything between the fingers (ears, a cap)."""
    under_palm = (np.abs(pp - offset) < GRIPPER_HALF_X_M) & (np.abs(pc - (pc.min() + pc.max()) / 2) < OPEN_HALF_M)
    if not under_palm.any():
        return -np.inf
    return float(pts[under_palm, 2].max()) - PALM_ABOVE_M + 0.003


def _heights(preferred: float, top: float, table_z: float, palm_clear: float) -> list[float]:
    """Grasp heights to try: the preferred one, the lowest the palm allows, then near the top."""
    heights = [preferred]
    if palm_clear > preferred + 0.002 and palm_clear < top - 0.01:
        heights.append(palm_clear)
    for below_top in (0.015, 0.025, 0.04):
        z = top - below_top
        if z > preferred + 0.005 and z >= table_z + MIN_GRASP_Z_M:
            heights.append(z)
    return heights


def _evaluate_top_down(
    target: ObjectModel,
    pts: np.ndarray,
    pp: np.ndarray,
    pc: np.ndarray,
    band: np.ndarray,
    offset: float,
    z: float,
    yaw: float,
    preferred: float,
    neighbours: np.ndarray,
    table_z: float,
) -> Grasp | None:
    zs = pts[:, 2]
    slab = band & (zs > z - PAD_BELOW_M - 0.002) & (zs < z + PAD_ABOVE_M)
    if slab.sum() < 3:
        return None
    lo, hi = float(pc[slab].min()), float(pc[slab].max())
    width = hi - lo
    if not MIN_WIDTH_M <= width <= MAX_WIDTH_M:
        return None
    mid = (lo + hi) / 2
    z = max(z, table_z + tip_beyond_tcp(width) + TIP_CLEARANCE_M)
    # The descending fingers sweep |c - mid| in [OPEN_HALF, FINGER_OUTER] at every height above
    # their tips: none of the object's points may be there.
    zone = (
        (np.abs(pp - offset) < PAD_HALF_WIDTH_M + 0.006)
        & (np.abs(pc - mid) > OPEN_HALF_M - 0.005)
        & (np.abs(pc - mid) < FINGER_OUTER_M)
        & (zs > z - PAD_BELOW_M - 0.003)
    )
    if zone.any():
        return None
    palm = (np.abs(pp - offset) < GRIPPER_HALF_X_M) & (np.abs(pc - mid) < OPEN_HALF_M) & (zs > z + PALM_ABOVE_M)
    if palm.any():  # the object reaches up to the palm between the fingers
        return None
    p, c = _axes(yaw)
    position = np.array([target.centre[0], target.centre[1], z]) + offset * p + mid * c
    clearance = _clearance(neighbours, position, p, c, z)
    if clearance < 0.0:
        return None
    off_centre = float(np.linalg.norm(position[:2] - target.centre[:2]))
    # Antipodal faces: near each pad the object must present a face spread across the pad's
    # width (a box side, a cylinder's flank), not a corner met diagonally.
    spreads = []
    for side in (pc[slab] > hi - FACE_DEPTH_M, pc[slab] < lo + FACE_DEPTH_M):
        face = pp[slab][side]
        spreads.append(float(face.max() - face.min()) if len(face) else 0.0)
    band_span = float(pp[slab].max() - pp[slab].min())
    faces = min(spreads) / max(min(band_span, 2 * PAD_HALF_WIDTH_M), 1e-3)
    contact_height = min(float(zs[slab].max()), z + PAD_ABOVE_M) - max(float(zs[slab].min()), z - PAD_BELOW_M)
    score = (
        1.0
        + 0.5 * min(faces, 1.0)
        + 5.0 * min(max(contact_height, 0.0), 0.02)
        - 4.0 * off_centre
        - 2.0 * max(0.0, width - 0.06)
        - 1.0 * width  # across the narrowest section: the most antipodal
        - 1.0 * abs(z - preferred)
        + 2.0 * min(clearance, 0.04)
        - _reach_penalty(position)
    )
    return Grasp(position, top_down_rotation(yaw), width, "top_down", score)


def _clearance(neighbours: np.ndarray, position: np.ndarray, p: np.ndarray, c: np.ndarray, z: float) -> float:
    """Horizontal distance from other objects' points (at finger and palm height) to the gripper's footprint.

    Negative when a neighbour's point lies inside the footprint.
    """
    if len(neighbours) == 0:
        return 0.1
    # Above the gripper body a neighbour matters only to the planner (pre-grasp, transit).
    near = neighbours[(neighbours[:, 2] > z - 0.01) & (neighbours[:, 2] < z + CLEARANCE_BAND_ABOVE_M)]
    if len(near) == 0:
        return 0.1
    rel = near[:, :2] - position[:2]
    dp = np.abs(rel @ p[:2]) - GRIPPER_HALF_X_M
    dc = np.abs(rel @ c[:2]) - FINGER_OUTER_M
    inside = (dp < 0) & (dc < 0)
    if inside.any():
        return -1.0
    return float(np.min(np.hypot(np.maximum(dp, 0), np.maximum(dc, 0))))


def _fold_penalty(grasp: Grasp) -> float:
    """Score lost by a grasp whose wrist would sit within NEAR_WRIST_M of the base axis (elbow folded)."""
    wrist = grasp.position - TCP_TO_WRIST_M * grasp.approach
    return FOLD_PENALTY_PER_M * max(0.0, NEAR_WRIST_M - float(np.hypot(wrist[0], wrist[1])))


def _reach_penalty(position: np.ndarray) -> float:
    reach = float(np.hypot(position[0], position[1]))
    return 0.5 * max(0.0, reach - 0.6) + 0.5 * max(0.0, 0.3 - reach)


# -- angled -----------------------------------------------------------------------------------


def _rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _angled(top_down: list[Grasp]) -> list[Grasp]:
    """Top-down grasps tilted about their closing axis; leaning away from the robot scores better
    (near the base, :func:`_fold_penalty` reverses that)."""
    out = []
    for g in top_down:
        closing = g.rotation[:, 1]
        outward = np.array([g.position[0], g.position[1], 0.0])
        outward /= np.linalg.norm(outward) or 1.0
        for sign in (1.0, -1.0):
            rot = _rotation_about(closing, sign * ANGLED_TILT_RAD) @ g.rotation
            approach = rot[:, 2]
            leans_out = float(np.dot(approach[:2], outward[:2])) > 0
            out.append(Grasp(g.position, rot, g.width_m, "angled", g.score - (0.15 if leans_out else 0.3)))
    return out


# -- rim --------------------------------------------------------------------------------------


def _rim_grasps(target: ObjectModel, neighbours: np.ndarray, settings: GraspSettings) -> list[Grasp]:
    pts = target.points
    top = target.top_z
    rim = pts[pts[:, 2] > top - RIM_BAND_M]
    if len(rim) < 6:
        return []
    centre = target.rim_centre()
    rel = rim[:, :2] - centre
    radius = np.linalg.norm(rel, axis=1)
    bearing = np.arctan2(rel[:, 1], rel[:, 0])
    z = top - RIM_DEPTH_M
    out = []
    for k in range(YAWS):
        phi = -math.pi + 2 * math.pi * k / YAWS
        sector = np.abs(wrap_angle(bearing - phi)) < math.radians(12)
        if sector.sum() < 2:
            continue
        i = int(np.argmax(np.where(sector, radius, -1.0)))
        rim_point = rim[i, :2]
        local = rim[np.linalg.norm(rim[:, :2] - rim_point, axis=1) < 0.025, :2]
        normal = wall_normal(local, rim_point - centre)
        # Only the outer surface of the wall is seen from outside; the wall's middle is inset.
        grasp_xy = rim_point - RIM_INSET_M * normal
        position = np.array([grasp_xy[0], grasp_xy[1], z])
        yaw = math.atan2(-normal[0], normal[1])  # closing axis c = the wall normal
        p, c = _axes(yaw)
        clearance = _clearance(neighbours, position, p, c, z)
        if clearance < 0.0:
            continue
        toward_robot = -float(np.dot(normal, centre / (np.linalg.norm(centre) or 1.0)))  # 1: wall facing the base
        score = 1.1 + 0.1 * toward_robot + 2.0 * min(clearance, 0.04) - _reach_penalty(position)
        out.append(Grasp(position, top_down_rotation(yaw), 0.006, "rim", score))
    return out


# -- ranking helpers --------------------------------------------------------------------------


def _distinct(grasps: list[Grasp], limit: int) -> list[Grasp]:
    """The best ``limit`` grasps without near-duplicates (within 5 mm and 10 degrees of a better one)."""
    kept: list[Grasp] = []
    for g in grasps:
        if len(kept) >= limit:
            break
        duplicate = False
        for other in kept:
            if np.linalg.norm(g.position - other.position) < 0.005 and g.kind == other.kind:
                cos = abs(float(np.dot(g.rotation[:, 1], other.rotation[:, 1])))
                if cos > math.cos(math.radians(10)) and float(np.dot(g.approach, other.approach)) > 0.98:
                    duplicate = True
                    break
        if not duplicate:
            kept.append(g)
    return kept
