"""``scripted_libero`` backend: the scripted policy for LIBERO, in LIBERO's own action space.

A policy for the robot_bridge ``libero`` backend (cameras ``agentview`` and ``wrist``, the Panda
under robosuite's OSC_POSE controller at 20 Hz) that understands short concrete subgoals: "pick
up the cream cheese", "put the bowl on the plate", "place it in the basket", "pick the black bowl
between the plate and the ramekin and place it on the plate".

It reads only the observation (never simulator state): the prompt, the TCP pose and finger
aperture (``pigey/tcp_pose``, ``pigey/gripper_aperture_m``), and every camera's depth,
segmentation, segment labels and camera parameters. Words of the prompt are matched to segment
labels (:mod:`.scripted_language`); several objects with the named label are told apart by the
other labels the object phrase names ("between the plate and the ramekin", "next to the cookie
box", "on the stove": the candidate nearest those objects); objects are localised from depth +
segmentation (:mod:`.scripted_perception`). The grasp and place geometry is the analytic grasp
controller's (``services.tamp.analytic``): top-down grasps ``GRASP_DEPTH_M`` below the top, rim
grasps for wide low hollow objects (bowls, plates), release ``DROP_CLEARANCE_M`` above the
target's top (a container's rim).

Each query returns a chunk of ``CHUNK`` LIBERO actions (action space ``libero``: position deltas
``a[:3]`` in [-1, 1] of ``OSC_STEP_M`` per step, axis-angle deltas ``a[3:6]`` of ``OSC_STEP_RAD``,
gripper ``a[6]`` -1 open ... +1 closed) from a proportional servo of the TCP towards the current
phase's target (approach above, descend, close, lift, carry, lower, open, retreat), run forward on
a predicted TCP; the orientation is held at the one observed when the prompt came. Closed loop:
phase changes are decided on the *observed* TCP at each query (at the target, or stalled: resting
on the surface below); a gripper phase ends when the aperture has settled; after the lift, fingers
that met mean an empty grasp (look again and retry, twice). The reply carries ``pigey/done`` once
the last phase is over. Prompts it does not understand (or objects not in view) hold still; it
never raises for an instruction. No kinematic model of the arm: no pinocchio, no FR3.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Literal

import numpy as np
from pigey_protocol.messages.vla_server import PolicyMetadata

from ..policy import (
    DONE_KEY,
    EXTERIOR_KEY,
    PROMPT_KEY,
    WRIST_KEY,
    ObservationNeeds,
    Policy,
    rotation_vector,
    tcp_and_aperture,
)
from .scripted_language import Intent, mentioned, parse, words
from .scripted_perception import MIN_POINTS, segment_labels, segment_points

CHUNK = 10
CONTROL_HZ = 20.0
CAMERAS = ("agentview", "wrist")
OSC_STEP_M = 0.05  # a position action of 1.0: the OSC goal moves 5 cm per step
OSC_STEP_RAD = 0.5  # a rotation action of 1.0: 0.5 rad per step
GAIN = 1.0  # the OSC goal is put this fraction of the remaining (predicted) error ahead (1: at the target)
TRACKING = 0.25  # predicted fraction of a commanded delta the TCP covers in one step (measured, OSC_POSE)
ROTATION_GAIN = 0.3
FAST_M, CARRY_M, SLOW_M = 0.05, 0.04, 0.03  # largest commanded delta per step, m (x TRACKING: the speed)
# The analytic grasp controller's geometry (services.tamp.analytic), base frame, m.
APPROACH_ABOVE_M = 0.08
LIFT_M = 0.15
CARRY_ABOVE_M = 0.12
DROP_CLEARANCE_M = 0.02
GRASP_DEPTH_M = 0.035
RIM_INSET_M = 0.012
GRIPPER_OPENING_M = 0.075
HOLLOW_MAX_HEIGHT_M = 0.08
TOLERANCE_M = 0.008
STALL_QUERIES, STALL_M = 3, 0.002  # under 2 mm closer in 3 queries: stopped
STALL_NEAR_M = 0.05  # stopped this close to the target: arrived (the OSC holds short under a load, or at its reach)
MAX_QUERIES_PER_PHASE = 40
APERTURE_SETTLED_M = 0.0005  # change between two queries that counts as settled
EMPTY_APERTURE_M = 0.004  # fingers this close after closing: nothing between them
OPEN_APERTURE_M = 0.07  # fingers wider than this: the gripper is open
MAX_GRASP_TRIES = 3
HELD_NEAR_M = 0.06  # a held object's points lie within this of the TCP (xy)


@dataclasses.dataclass(frozen=True)
class Box:
    """An object's axis-aligned extent seen in the observation (base frame, m)."""

    centre: np.ndarray  # (3,) middle of the box
    extents: np.ndarray  # (3,) full sizes
    points: int

    @property
    def top(self) -> float:
        return float(self.centre[2] + self.extents[2] / 2)

    @property
    def bottom(self) -> float:
        return float(self.centre[2] - self.extents[2] / 2)


@dataclasses.dataclass
class Phase:
    """Move the TCP to ``position`` (``kind="move"``) or hold it there while the gripper acts (``grip``)."""

    name: str
    kind: Literal["move", "grip"]
    position: np.ndarray
    closed: bool
    step_m: float = FAST_M
    until_contact: bool = False  # a stall is arrival (the held object rests on the surface below)
    check_grasp: bool = False  # after this phase: fingers that met restart the grasp


@dataclasses.dataclass
class _Progress:
    queries: int = 0
    best_error_m: float = np.inf
    stalled: int = 0
    last_aperture: float | None = None


def locate(obs: dict[str, Any], segment: int) -> Box | None:
    """The segment's box from the exterior camera (every camera when it sees too little), or None."""
    points = segment_points(obs, segment, ["agentview"] if "pigey/agentview/depth" in obs else None)
    if len(points) < MIN_POINTS:
        points = segment_points(obs, segment)
    if len(points) < MIN_POINTS:
        return None
    low, high = np.percentile(points, 2, axis=0), np.percentile(points, 98, axis=0)
    return Box(centre=(low + high) / 2, extents=high - low, points=len(points))


class ScriptedLiberoPolicy(Policy):
    """The scripted LIBERO policy (module docstring). One instance serves one robot at a time."""

    def __init__(self) -> None:
        self._metadata = PolicyMetadata(
            backend="scripted_libero",
            action_dim=7,
            chunk_size=CHUNK,
            control_hz=CONTROL_HZ,
            image_size=(224, 224),
            extra={"action_space": "libero", "cameras": ",".join(CAMERAS)},
        )
        self.reset()

    @property
    def metadata(self) -> PolicyMetadata:
        return self._metadata

    @property
    def needs(self) -> ObservationNeeds:
        return ObservationNeeds(
            images={EXTERIOR_KEY: "agentview", WRIST_KEY: "wrist"}, depth=True, segmentation=True, extra_cameras=CAMERAS
        )

    def reset(self) -> None:
        self._prompt: str | None = None
        self._phases: list[Phase] = []
        self._index = 0
        self._progress = _Progress()
        self._tries = 0
        self._done = False
        self._orientation: np.ndarray | None = None  # the TCP rotation to hold
        self._hold_at: np.ndarray | None = None
        self._grasp: tuple[int, Box, np.ndarray] | None = None  # segment, its box, the grasp point
        self._place: tuple[Box, np.ndarray] | None = None  # target box, its drop point
        self._held_offset = np.zeros(2)  # the held object's centre minus the TCP (xy)
        self._hang_m = 0.05  # the held object's bottom below the TCP

    # -- one query -----------------------------------------------------------------------------

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        tcp, aperture, prompt = self._read(obs)
        if prompt != self._prompt:
            self.reset()
            self._prompt = prompt
            self._orientation = tcp[:3, :3].copy()
        if not self._phases and not self._done:
            self._plan(obs, tcp, aperture)
        self._advance(obs, tcp, aperture)
        actions = self._chunk(tcp, aperture)
        phase = "done" if self._done else (self._phases[self._index].name if self._phases else "idle")
        return {"actions": actions, DONE_KEY: self._done, "pigey/phase": phase}

    def _read(self, obs: dict[str, Any]) -> tuple[np.ndarray, float, str]:
        tcp, aperture = tcp_and_aperture(obs, "the scripted LIBERO policy")
        return tcp, aperture, str(obs.get(PROMPT_KEY, ""))

    # -- planning ------------------------------------------------------------------------------

    def _plan(self, obs: dict[str, Any], tcp: np.ndarray, aperture: float) -> None:
        labels = segment_labels(obs)
        intent = parse(self._prompt or "", labels)
        text = " ".join(words(self._prompt or ""))
        position = tcp[:3, 3]
        held = self._held_segment(obs, position, aperture, labels)
        phases: list[Phase] = []
        if intent.action == "open":
            phases = [Phase("open", "grip", position.copy(), closed=False)]
        elif held is not None and intent.action in ("put", "hold") and self._destination(intent, text, labels, held):
            target = self._destination(intent, text, labels, held)
            box = locate(obs, held)
            if box is not None:
                self._hang_m = float(position[2] - box.bottom)
                self._held_offset = box.centre[:2] - position[:2]
            phases = self._place_phases(obs, target, position)  # type: ignore[arg-type]
        elif intent.action in ("pick", "put") and intent.obj is not None:
            obj = self._disambiguate(obs, intent.obj, text, labels)
            box = locate(obs, obj)
            if box is not None:
                phases = self._grasp_phases(obj, box, position)
                if intent.action == "put" and intent.target is not None:
                    place = self._place_phases(obs, intent.target, None)
                    phases = phases + place if place else []
        if phases:
            self._phases, self._index, self._progress = phases, 0, _Progress()

    def _held_segment(
        self, obs: dict[str, Any], position: np.ndarray, aperture: float, labels: dict[int, str]
    ) -> int | None:
        """The object in the (partly closed) fingers: seen off the ground next to the TCP, or None."""
        if not EMPTY_APERTURE_M < aperture < OPEN_APERTURE_M:
            return None
        best: tuple[float, int] | None = None
        for segment in labels:
            box = locate(obs, segment)
            if box is None:
                continue
            near = float(np.linalg.norm(box.centre[:2] - position[:2]))
            if near < HELD_NEAR_M and box.top > position[2] - 0.02 and (best is None or near < best[0]):
                best = (near, segment)
        return best[1] if best else None

    @staticmethod
    def _destination(intent: Intent, text: str, labels: dict[int, str], held: int) -> int | None:
        if intent.action == "put" and intent.target is not None and intent.target != held:
            return intent.target
        return next((s for s, prep in mentioned(text, labels) if prep is not None and s != held), None)

    def _disambiguate(self, obs: dict[str, Any], segment: int, text: str, labels: dict[int, str]) -> int:
        """Among objects labelled like ``segment``, the one nearest the other objects the phrase names.

        The object phrase is the prompt up to its place verb ("... and place it on the plate" is the
        destination, not a reference).
        """
        same = [s for s, label in labels.items() if label == labels[segment]]
        if len(same) < 2:
            return segment
        phrase = text.split(" and place ")[0].split(" and put ")[0]
        references = [s for s, _ in mentioned(phrase, labels) if labels[s] != labels[segment]]
        boxes = [b for b in (locate(obs, s) for s in references) if b is not None]
        if not boxes:
            return segment
        anchor = np.mean([b.centre[:2] for b in boxes], axis=0)
        candidates = [(s, locate(obs, s)) for s in same]
        seen = [(float(np.linalg.norm(b.centre[:2] - anchor)), s) for s, b in candidates if b is not None]
        return min(seen)[1] if seen else segment

    def _grasp_phases(self, segment: int, box: Box, position: np.ndarray) -> list[Phase]:
        grasp_xy = box.centre[:2].copy()
        width = float(min(box.extents[0], box.extents[1]))
        if width > GRIPPER_OPENING_M and box.extents[2] < HOLLOW_MAX_HEIGHT_M:
            # by the rim nearest y-: the fingers close along the base y axis at LIBERO's home orientation
            grasp_xy[1] -= box.extents[1] / 2 - RIM_INSET_M
            grasp_z = box.top - min(GRASP_DEPTH_M, box.extents[2] / 2) + 0.01
        else:
            grasp_z = max(box.top - GRASP_DEPTH_M, float(box.centre[2]), box.bottom + 0.01)
        grasp = np.array([*grasp_xy, grasp_z])
        self._grasp = (segment, box, grasp)
        self._held_offset = box.centre[:2] - grasp_xy
        self._hang_m = float(grasp_z - box.bottom)
        above = np.array([*grasp_xy, box.top + APPROACH_ABOVE_M])
        return [
            Phase("approach", "move", above, closed=False),
            Phase("descend", "move", grasp, closed=False, step_m=SLOW_M),
            Phase("close", "grip", grasp, closed=True),
            Phase("lift", "move", grasp + [0.0, 0.0, LIFT_M], closed=True, step_m=CARRY_M, check_grasp=True),
        ]

    def _place_phases(self, obs: dict[str, Any], target: int, position: np.ndarray | None) -> list[Phase]:
        """Carry above ``target``, lower, open, retreat; [] when the target is not in view.

        ``position``: where the TCP is now (holding already), or None (after the planned lift).
        """
        box = locate(obs, target)
        if box is None:
            return []
        drop = box.centre[:2] - self._held_offset
        self._place = (box, drop)
        carry_z = box.top + CARRY_ABOVE_M + self._hang_m
        if position is not None:
            carry_z = max(carry_z, float(position[2]))
        elif self._grasp is not None:
            carry_z = max(carry_z, float(self._grasp[2][2] + LIFT_M))
        lowest = box.top + DROP_CLEARANCE_M + self._hang_m
        phases = [
            Phase("carry", "move", np.array([*drop, carry_z]), closed=True, step_m=CARRY_M),
            Phase("lower", "move", np.array([*drop, lowest]), closed=True, step_m=SLOW_M, until_contact=True),
            Phase("release", "grip", np.array([*drop, lowest]), closed=False),
            Phase("retreat", "move", np.array([*drop, carry_z]), closed=False),
        ]
        if position is not None:
            phases.insert(0, Phase("lift", "move", np.array([position[0], position[1], carry_z]), True, CARRY_M))
        return phases

    # -- progress on the observed state --------------------------------------------------------

    def _advance(self, obs: dict[str, Any], tcp: np.ndarray, aperture: float) -> None:
        if not self._phases or self._done:
            return
        phase, progress = self._phases[self._index], self._progress
        progress.queries += 1
        if phase.kind == "grip":
            settled = progress.last_aperture is not None and abs(aperture - progress.last_aperture) < APERTURE_SETTLED_M
            opened = not phase.closed and aperture > OPEN_APERTURE_M
            complete = progress.queries >= 2 and (settled or opened)
            progress.last_aperture = aperture
        else:
            error = float(np.linalg.norm(phase.position - tcp[:3, 3]))
            if error < progress.best_error_m - STALL_M:
                progress.best_error_m, progress.stalled = error, 0
            else:
                progress.stalled += 1
            stopped = progress.stalled >= STALL_QUERIES and (phase.until_contact or error < STALL_NEAR_M)
            complete = error < TOLERANCE_M or stopped
        if progress.queries > MAX_QUERIES_PER_PHASE:
            complete = True  # a last resort: a blocked move must not hold the rollout forever
        if not complete:
            return
        if phase.check_grasp and aperture < EMPTY_APERTURE_M:
            self._tries += 1
            if self._tries < MAX_GRASP_TRIES:  # closed on nothing: look again, grasp again
                self._phases, self._index, self._progress = [], 0, _Progress()
                self._plan(obs, tcp, aperture)
                return
        self._index += 1
        self._progress = _Progress()
        if self._index >= len(self._phases):
            self._done, self._index = True, len(self._phases) - 1

    # -- the chunk -----------------------------------------------------------------------------

    def _chunk(self, tcp: np.ndarray, aperture: float) -> np.ndarray:
        actions = np.zeros((CHUNK, 7))
        position = tcp[:3, 3].copy()
        if self._done or not self._phases:  # hold where the TCP is (at the end, or with nothing to do)
            if self._hold_at is None:
                self._hold_at = position.copy()
            target, closed, step_m = self._hold_at, self._phases[self._index].closed if self._phases else None, FAST_M
            if closed is None:
                closed = aperture < OPEN_APERTURE_M and aperture > EMPTY_APERTURE_M
        else:
            phase = self._phases[self._index]
            target, closed, step_m = phase.position, phase.closed, phase.step_m
        rotation = np.zeros(3)
        if self._orientation is not None:
            error_r = rotation_vector(self._orientation @ tcp[:3, :3].T)
            rotation = np.clip(ROTATION_GAIN * error_r / OSC_STEP_RAD, -0.2, 0.2)
        predicted = position
        for k in range(CHUNK):
            delta = GAIN * (target - predicted)
            norm = float(np.linalg.norm(delta))
            if norm > step_m:
                delta *= step_m / norm
            actions[k, :3] = np.clip(delta / OSC_STEP_M, -1.0, 1.0)
            actions[k, 3:6] = rotation if k == 0 else 0.0
            actions[k, 6] = 1.0 if closed else -1.0
            predicted = predicted + TRACKING * delta
        return actions
