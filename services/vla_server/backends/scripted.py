"""``scripted`` backend: a simulator policy that understands only short concrete subgoals.

It reads only the observation it is given (never simulator state): the prompt, the joint and
gripper positions, and the pigey extras (depth, segmentation, camera parameters of every camera;
:mod:`services.vla_server.policy`). Words of the prompt are matched to segment labels
(:mod:`.scripted_language`), the named objects are localised from depth + segmentation
(:mod:`.scripted_perception`), and a short sequence of phases (approach, descend, close, lift,
carry, lower, release, retreat) is followed with a resolved-rate controller on the TCP
(``pigey.kinematics`` Jacobian, damped least squares, a null-space pull to the home posture).
Each query returns a DROID chunk (15 rows: 7 joint velocities in [-1, 1] as fractions of the
simulator's joint speed limits, then the gripper position 0 open ... 1 closed) predicted by
running that controller forward from the observed joints.

Closed loop: phase changes are decided on the *observed* state at each query (TCP at the target,
gripper settled between two queries); after a lift it checks the gripper (closed on nothing:
re-localise and try again, twice). The reply carries ``pigey/done`` once the subgoal's last phase
is over. Prompts it does not understand get its best guess from recognised label words, or it
holds still; it never raises for an instruction.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Literal

import numpy as np
from pigey_protocol.messages.vla_server import PolicyMetadata

from pigey.kinematics import ArmKinematics

from ..errors import PolicyInputError
from ..policy import DONE_KEY, GRIPPER_KEY, JOINT_KEY, PROMPT_KEY, ObservationNeeds, Policy
from .scripted_language import Intent, parse
from .scripted_perception import ObjectEstimate, estimate, segment_labels, segment_points

CHUNK = 15
CONTROL_HZ = 15.0
DT = 1.0 / CONTROL_HZ
CAMERAS = ("exterior_1", "exterior_2", "wrist")
# What a joint action of 1.0 means in the simulator (robot_bridge's FR3 velocity limits), rad/s.
JOINT_SPEED_FULL_SCALE = np.array([2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26])
HOME_Q = np.array([0.0, -np.pi / 5, 0.0, -4 * np.pi / 5, 0.0, 3 * np.pi / 5, 0.0])
ACTION_MAX = 0.9
TAU_S = 0.15  # time constant of the TCP servo: speed = error / TAU_S, capped
FAST_M_S, CARRY_M_S, MEDIUM_M_S, SLOW_M_S = 0.3, 0.2, 0.12, 0.06
ANGULAR_RAD_S = 1.2
ACCEL_M_S2 = 1.0  # TCP speed ramps up as sqrt(2 a d) over the first centimetres of a move
RAMP_MIN_M_S = 0.04
NULL_GAIN = 0.5
DAMPING = 1e-3
LIMIT_MARGIN_RAD = 0.13  # inside robot_bridge's 0.1 rad safety margin, with room for the chunk's drift
EMPTY_GRIPPER = 0.96  # gripper position above this after closing: the fingers met (nothing held)
GRIP_SETTLED = 0.01  # change in gripper position between two queries that counts as settled
MAX_QUERIES_PER_PHASE = 60  # a last resort; blocked moves end by the stall test
STALL_MIN_M = 0.0005  # progress below this per query counts as none
MAX_GRASP_TRIES = 3
LIFTED_M = 0.05  # after the lift the object's top must be seen this much higher than before
TALL_M = 0.12
HELD_ABOVE_TABLE_M = 0.02  # an object whose lowest point is seen this high, at the closed fingers, is held
WALL_INSET_M = 0.003
RIM_BELOW_TOP_M = 0.012
PUSH_DISTANCE_M = 0.15
ELONGATED = 1.15  # a footprint this much longer than wide has a long axis worth aligning with

_DOWN = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])


def top_down(yaw: float) -> np.ndarray:
    """TCP rotation pointing down; at yaw 0 the fingers close along the base y axis."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ _DOWN


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Axis * angle (rad) of a rotation matrix."""
    cos = np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0)
    angle = float(np.arccos(cos))
    axis = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]])
    norm = float(np.linalg.norm(axis))
    if angle < 1e-9:
        return np.zeros(3)
    if norm < 1e-9:  # angle ~ pi
        column = (rotation + np.eye(3))[:, int(np.argmax(np.diag(rotation)))]
        return column / np.linalg.norm(column) * angle
    return axis / norm * angle


@dataclasses.dataclass
class Phase:
    """One step of a plan: move the TCP to ``position`` at ``yaw`` (or hold it there while the
    gripper acts, ``kind="grip"``), with the gripper at ``gripper``."""

    name: str
    kind: Literal["move", "grip"]
    position: np.ndarray
    yaw: float
    gripper: float
    speed_m_s: float = FAST_M_S
    tolerance_m: float = 0.01
    check_grasp: bool = False  # after this phase: an empty gripper restarts the grasp
    rotation: np.ndarray | None = None  # a full TCP orientation instead of top-down at ``yaw``
    holding: bool = False  # the object should be in the gripper: fingers that meet mean it was dropped


@dataclasses.dataclass
class _Progress:
    queries: int = 0
    best_error_m: float = np.inf
    stalled: int = 0
    last_gripper: float | None = None
    start: np.ndarray | None = None  # TCP position (m) when the phase began
    expected_step_m: float = 0.0  # how much closer the first step of the last chunk should have come


class ScriptedPolicy(Policy):
    """The embedded sim policy (module docstring). One instance serves one robot at a time."""

    def __init__(self) -> None:
        self.kin = ArmKinematics()
        self._metadata = PolicyMetadata(
            backend="scripted",
            action_dim=8,
            chunk_size=CHUNK,
            control_hz=CONTROL_HZ,
            image_size=(224, 224),
            extra={"action_space": "joint_velocity", "cameras": ",".join(CAMERAS)},
        )
        self.reset()

    @property
    def metadata(self) -> PolicyMetadata:
        return self._metadata

    @property
    def needs(self) -> ObservationNeeds:
        return ObservationNeeds(depth=True, segmentation=True, extra_cameras=CAMERAS)

    def reset(self) -> None:
        self._prompt: str | None = None
        self._intent: Intent | None = None
        self._phases: list[Phase] = []
        self._index = 0
        self._progress = _Progress()
        self._tries = 0
        self._done = False
        self._anchor: Phase | None = None
        self._grasped_top_z: float | None = None

    # -- one query -----------------------------------------------------------------------------

    def infer(self, obs: dict[str, Any]) -> dict[str, Any]:
        q, gripper, prompt = self._read(obs)
        if prompt != self._prompt:
            self.reset()
            self._prompt = prompt
        if not self._phases and not self._done:
            self._plan(obs, q, gripper)
        elif self._index == 0 and self._phases and self._intent is not None:
            self._plan(obs, q, gripper)  # still approaching: refine the plan with the newest view
        self._advance(q, gripper, obs)
        actions = self._chunk(q, gripper)
        return {"actions": actions, DONE_KEY: self._done, "pigey/phase": self._phase_name()}

    def _read(self, obs: dict[str, Any]) -> tuple[np.ndarray, float, str]:
        try:
            q = np.asarray(obs[JOINT_KEY], dtype=np.float64).reshape(7)
            gripper = float(np.asarray(obs[GRIPPER_KEY], dtype=np.float64).reshape(-1)[0])
        except KeyError as exc:
            raise PolicyInputError(f"the observation lacks {exc.args[0]!r}") from None
        except (ValueError, TypeError) as exc:
            raise PolicyInputError(f"joint_position must be (7,) and gripper_position (1,): {exc}") from None
        if not np.all(np.isfinite(q)):
            raise PolicyInputError("joint_position contains NaN or infinite values")
        return q, gripper, str(obs.get(PROMPT_KEY, ""))

    def _phase_name(self) -> str:
        if self._done:
            return "done"
        return self._phases[self._index].name if self._phases else "idle"

    # -- planning ------------------------------------------------------------------------------

    def _plan(self, obs: dict[str, Any], q: np.ndarray, gripper: float) -> None:
        labels = segment_labels(obs)
        # Keep the intent while a plan runs (labels do not change); without one, read the prompt
        # again: the objects it names may have come into view.
        intent = self._intent if self._intent is not None and self._phases else parse(self._prompt or "", labels)
        tcp = self.kin.fk(q)
        yaw_now = float(np.arctan2(tcp.rotation[1, 0], tcp.rotation[0, 0]))
        phases: list[Phase] | None = None
        if intent.action == "open":
            phases = [Phase("open", "grip", tcp.position.copy(), yaw_now, 0.0, rotation=tcp.rotation.copy())]
        elif intent.action in ("pick", "put", "push") and intent.obj is not None:
            obj = estimate(obs, intent.obj, labels.get(intent.obj, ""))
            if obj is not None and intent.action == "push":
                phases = self._push_phases(obj, intent, yaw_now)
            elif obj is not None:
                if self._holds(gripper, obj, tcp.position):  # already in the hand: lift it (and place it)
                    self._grasped_top_z = None
                    hang, offset, yaw = tcp.position[2] - obj.bottom_z, tcp.position[:2] - obj.centre, yaw_now
                    lift = np.array([tcp.position[0], tcp.position[1], max(0.22, tcp.position[2])])
                    phases = [Phase("lift", "move", lift, yaw, 1.0, MEDIUM_M_S, 0.02, holding=True)]
                else:
                    phases = self._grasp_phases(obs, intent.obj, obj, yaw_now)
                    grasp = phases[1].position
                    hang, offset, yaw, lift = grasp[2], grasp[:2] - obj.centre, phases[1].yaw, phases[3].position
                if intent.action == "put":
                    target = (
                        estimate(obs, intent.target, labels.get(intent.target, ""))
                        if intent.target is not None
                        else None
                    )
                    places = (
                        None
                        if target is None
                        else self._place_phases(hang, offset, float(lift[2]), yaw, obj.yaw, target, intent)
                    )
                    phases = None if places is None else phases + places
        self._intent = intent
        refining = bool(self._phases) and self._index == 0
        if phases is None:  # nothing to act on (not understood, or not visible): hold still
            if not refining:  # while refining, an object hidden for a moment keeps the last plan
                self._phases = []
            return
        if refining:
            self._phases = phases  # refined plan, same phase
            return
        self._phases, self._index, self._progress = phases, 0, _Progress()

    def _grasp_phases(self, obs: dict[str, Any], segment: int, obj: ObjectEstimate, yaw_now: float) -> list[Phase]:
        if obj.hollow:  # rim grasp on the far (+x) wall, fingers closing radially
            points = segment_points(obs, segment)
            row = points[np.abs(points[:, 1] - obj.centre[1]) < 0.012]
            rim_x = float(np.percentile(row[:, 0], 99)) if len(row) >= 5 else obj.centre[0] + obj.half_extents[0]
            grasp = np.array([rim_x - WALL_INSET_M, obj.centre[1], obj.top_z - RIM_BELOW_TOP_M])
            yaw = np.pi / 2
        else:
            h = obj.grasp_top_z if obj.grasp_top_z is not None else obj.top_z
            xy = obj.grasp_xy if obj.grasp_xy is not None else obj.centre
            z = h - 0.04 if h > TALL_M else max(0.01, min(h * 0.5, h - 0.02))
            grasp = np.array([xy[0], xy[1], z])
            yaw = obj.yaw  # fingers close across the footprint's short axis
        yaw = _nearest_equivalent(yaw, yaw_now)
        self._grasped_top_z = obj.top_z
        above = grasp + np.array([0.0, 0.0, max(0.10, obj.top_z + 0.06 - grasp[2])])
        lift = grasp.copy()
        lift[2] = max(0.22, grasp[2] + 0.15)
        return [
            Phase("approach", "move", above, yaw, 0.0, FAST_M_S, 0.01),
            Phase("descend", "move", grasp, yaw, 0.0, SLOW_M_S, 0.006),
            Phase("close", "grip", grasp, yaw, 1.0),
            Phase("lift", "move", lift, yaw, 1.0, MEDIUM_M_S, 0.02, check_grasp=True),
        ]

    @staticmethod
    def _holds(gripper: float, obj: ObjectEstimate, tcp: np.ndarray) -> bool:
        """The fingers are closed on something, and the object is seen off the table at the TCP."""
        near = float(np.linalg.norm(obj.centre - tcp[:2])) < max(obj.half_extents) + 0.03
        return 0.05 < gripper < EMPTY_GRIPPER and obj.bottom_z > HELD_ABOVE_TABLE_M and near

    def _place_phases(
        self,
        hang: float,
        offset: np.ndarray,
        lift_z: float,
        yaw: float,
        object_yaw: float,
        target: ObjectEstimate,
        intent: Intent,
    ) -> list[Phase]:
        """Carry, lower, release, retreat. ``hang``: how far the object's bottom is below the TCP (m);
        ``offset``: the TCP's xy relative to the object's middle (m); ``object_yaw``: its long axis.

        Into an elongated container the object is turned so that its long axis follows the container's.
        """
        if intent.relation == "in" and target.hollow and target.half_extents[0] > ELONGATED * target.half_extents[1]:
            turn = float((target.yaw - object_yaw + np.pi / 2) % np.pi - np.pi / 2)
            c, s = np.cos(turn), np.sin(turn)
            offset = np.array([[c, -s], [s, c]]) @ offset
            yaw += turn
        xy = target.centre + offset
        if intent.relation == "in" and target.hollow:  # lower it into the container, then let go
            release_z = hang + max(0.025, 0.5 * target.top_z)
        else:
            release_z = target.top_z + hang + 0.015
        carry_z = max(lift_z, release_z + 0.08)
        return [
            Phase("carry", "move", np.array([xy[0], xy[1], carry_z]), yaw, 1.0, CARRY_M_S, 0.015, holding=True),
            Phase("lower", "move", np.array([xy[0], xy[1], release_z]), yaw, 1.0, SLOW_M_S, 0.008, holding=True),
            Phase("release", "grip", np.array([xy[0], xy[1], release_z]), yaw, 0.0),
            Phase("retreat", "move", np.array([xy[0], xy[1], release_z + 0.12]), yaw, 0.0, MEDIUM_M_S, 0.02),
        ]

    def _push_phases(self, obj: ObjectEstimate, intent: Intent, yaw_now: float) -> list[Phase]:
        direction = {"left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0), "back": (-1.0, 0.0)}[
            intent.direction or "left"
        ]
        d = np.array(direction)
        reach = max(obj.half_extents) + 0.035
        start = obj.centre - d * reach
        z = float(np.clip(obj.top_z * 0.5, 0.015, 0.04))
        end = obj.centre + d * (PUSH_DISTANCE_M - reach + 0.02)
        # Fingers closed, the gripper's flat side facing the push direction.
        yaw = _nearest_equivalent(float(np.arctan2(d[1], d[0])), yaw_now)
        high = max(obj.top_z + 0.08, 0.12)
        return [
            Phase("approach", "move", np.array([start[0], start[1], high]), yaw, 1.0, FAST_M_S, 0.01),
            Phase("descend", "move", np.array([start[0], start[1], z]), yaw, 1.0, SLOW_M_S, 0.006),
            Phase("push", "move", np.array([end[0], end[1], z]), yaw, 1.0, SLOW_M_S, 0.01),
            Phase("retreat", "move", np.array([end[0], end[1], high]), yaw, 1.0, MEDIUM_M_S, 0.02),
        ]

    # -- progress on the observed state --------------------------------------------------------

    def _advance(self, q: np.ndarray, gripper: float, obs: dict[str, Any]) -> None:
        while self._phases and not self._done:
            phase = self._phases[self._index]
            progress = self._progress
            progress.queries += 1
            if phase.holding and gripper > EMPTY_GRIPPER and self._retry(obs, q, gripper):
                return  # dropped on the way: look again and retry
            if phase.kind == "grip":
                settled = progress.last_gripper is not None and abs(gripper - progress.last_gripper) < GRIP_SETTLED
                opened = phase.gripper < 0.5 and gripper < 0.05
                complete = progress.queries >= 2 and (settled or opened)
                progress.last_gripper = gripper
            else:
                tcp = self.kin.fk(q)
                error = float(np.linalg.norm(phase.position - tcp.position))
                # Blocked (by contact, or at a limit): closing in less than half of what one commanded
                # step should have achieved, three queries running (whatever the query interval).
                if error < progress.best_error_m - max(STALL_MIN_M, 0.5 * progress.expected_step_m):
                    progress.best_error_m, progress.stalled = error, 0
                else:
                    progress.stalled += 1
                complete = error < phase.tolerance_m or progress.stalled >= 3 or self._on_next_leg(tcp.position)
            if progress.queries > MAX_QUERIES_PER_PHASE:
                complete = True
            if not complete:
                return
            if phase.check_grasp and self._grasp_failed(gripper, obs) and self._retry(obs, q, gripper):
                return
            self._index += 1
            self._progress = _Progress()
            if self._index >= len(self._phases):
                self._done = True
                self._index = len(self._phases) - 1
                return

    def _on_next_leg(self, position: np.ndarray) -> bool:
        """The TCP has passed this move's target and is on its way to the next move's (a chunk chained them)."""
        if self._index + 1 >= len(self._phases):
            return False
        here, after = self._phases[self._index], self._phases[self._index + 1]
        if after.kind != "move":
            return False
        leg = after.position - here.position
        length = float(np.linalg.norm(leg))
        if length < 1e-6:
            return False
        t = float(np.dot(position - here.position, leg)) / length**2
        off = float(np.linalg.norm(here.position + np.clip(t, 0.0, 1.0) * leg - position))
        return 0.0 < t and off < here.tolerance_m

    def _retry(self, obs: dict[str, Any], q: np.ndarray, gripper: float) -> bool:
        """Start the grasp again from a fresh look, unless the tries are used up (then go on as planned)."""
        self._tries += 1
        if self._tries >= MAX_GRASP_TRIES:
            return False
        self._phases, self._index, self._progress = [], 0, _Progress()
        self._plan(obs, q, gripper)
        return True

    def _grasp_failed(self, gripper: float, obs: dict[str, Any]) -> bool:
        """After the lift: the fingers met (nothing between them), or the object is seen still down."""
        if gripper > EMPTY_GRIPPER:
            return True
        if self._intent is None or self._intent.obj is None or self._grasped_top_z is None:
            return False
        seen = estimate(obs, self._intent.obj)
        return seen is not None and seen.top_z < self._grasped_top_z + LIFTED_M

    # -- the chunk -----------------------------------------------------------------------------

    def _chunk(self, q: np.ndarray, gripper: float) -> np.ndarray:
        actions = np.zeros((CHUNK, 8))
        if not self._phases:  # nothing to do: keep the TCP where it was when the prompt came
            if self._anchor is None:
                tcp = self.kin.fk(q)
                closed = 1.0 if gripper >= 0.5 else 0.0
                self._anchor = Phase("hold", "move", tcp.position.copy(), 0.0, closed, rotation=tcp.rotation.copy())
            q_pred = q.copy()
            for k in range(CHUNK):
                actions[k, :7], q_pred, _ = self._servo(q_pred, self._anchor)
            actions[:, 7] = self._anchor.gripper
            return actions
        index = self._index
        q_pred = q.copy()
        start = self._progress.start if self._progress.start is not None else self.kin.fk(q).position
        self._progress.start = start
        errors: list[float] = []
        for k in range(CHUNK):
            phase = self._phases[index]
            if self._done:
                actions[k, 7] = phase.gripper
                continue
            velocity, q_next, error = self._servo(q_pred, phase, start)
            if index == self._index:
                errors.append(error)
            actions[k, :7] = velocity
            actions[k, 7] = phase.gripper
            q_pred = q_next
            # Chain motion phases in the prediction; gripper phases wait for an observed check.
            if phase.kind == "move" and error < phase.tolerance_m * 0.5 and not phase.check_grasp:
                if index + 1 < len(self._phases) and self._phases[index + 1].kind == "move":
                    start = phase.position
                    index += 1
        self._progress.expected_step_m = max(0.0, errors[0] - errors[1]) if len(errors) >= 2 else 0.0
        return actions

    def _servo(
        self, q: np.ndarray, phase: Phase, start: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray, float]:
        """(action (7,), predicted next joints, position error m) of one control step towards ``phase``.

        The speed is capped by the phase's speed, and near ``start`` (where the move began) by an
        acceleration ramp, so a held object is not jerked out of the fingers.
        """
        tcp = self.kin.fk(q)
        error_p = phase.position - tcp.position
        speed = phase.speed_m_s
        if start is not None:
            ramp = np.sqrt(2.0 * ACCEL_M_S2 * float(np.linalg.norm(tcp.position - start)))
            speed = min(speed, max(RAMP_MIN_M_S, ramp))
        target = phase.rotation if phase.rotation is not None else top_down(phase.yaw)
        error_r = rotation_vector(target @ tcp.rotation.T)
        v = _cap(error_p / TAU_S, speed)
        w = _cap(error_r / TAU_S, ANGULAR_RAD_S)
        jac = self.kin.jacobian(q)
        pinv = jac.T @ np.linalg.inv(jac @ jac.T + DAMPING * np.eye(6))
        qdot = pinv @ np.concatenate([v, w]) + (np.eye(7) - pinv @ jac) @ (NULL_GAIN * (HOME_Q - q))
        q_next = np.clip(q + qdot * DT, self.kin.lower + LIMIT_MARGIN_RAD, self.kin.upper - LIMIT_MARGIN_RAD)
        action = (q_next - q) / (JOINT_SPEED_FULL_SCALE * DT)
        peak = float(np.max(np.abs(action)))
        if peak > ACTION_MAX:
            action *= ACTION_MAX / peak
        return action, q + action * JOINT_SPEED_FULL_SCALE * DT, float(np.linalg.norm(error_p))


def _cap(vector: np.ndarray, limit: float) -> np.ndarray:
    norm = float(np.linalg.norm(vector))
    return vector if norm <= limit else vector * (limit / norm)


def _nearest_equivalent(yaw: float, reference: float) -> float:
    """``yaw`` or ``yaw + pi`` (the same grasp for a two-finger gripper), whichever is nearer ``reference``."""
    candidates = [yaw + k * np.pi for k in range(-2, 3)]
    return float(min(candidates, key=lambda a: abs((a - reference + np.pi) % (2 * np.pi) - np.pi)))
