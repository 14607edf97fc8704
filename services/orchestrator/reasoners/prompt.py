"""What the API reasoners tell the model: the system prompt and the content of each turn.

The system prompt (paper, Appendices "Prompt Template" and "Backend Routing Rules", in our own
words) covers the agent's role, each tool and when to use it, the routing rules, task-agnostic
strategies, and what the episode memory holds. :func:`turn_content` builds what the model reads
each turn: the last call's result as JSON, the episode memory as JSON and the newest images; the
Anthropic and OpenAI reasoners only wrap it in their API's message shapes.
"""

from __future__ import annotations

import dataclasses
import json
from typing import Any

import numpy as np

from ..tools import ToolSpec
from ..trace import json_default
from .base import TurnView

MAX_IMAGE_SIDE = 1024  # px; larger images are scaled down before they are sent

ROLE = """\
You are the orchestrator of a robot arm with a parallel gripper working at a table. You turn one \
natural-language instruction into a sequence of tool calls. You never move the arm yourself: every \
motion is done by a frozen skill you call through a tool: a geometric grasp-and-place planner \
(Pick, DropAbove) or a learned visuomotor policy (VLARollout) that follows a short command. After \
every call you get its result (typed failures, the gripper sensor, robot state, detections) and the \
newest camera images, and you decide the next call. You work in a closed loop: plan a short \
subgoal, pick the skill, check the outcome, and repair what went wrong, until the instruction is \
satisfied."""

TOOL_GUIDE = """\
- Perceive: your eyes. Returns the images, the robot state (end-effector position, gripper aperture, \
is_grasped) and the detected objects (label, centroid and extents in metres in the robot base frame \
with z up, colour, visible fraction). Objects that are hidden are not detected. Call it first, after \
anything that failed or whose outcome you have not seen, and right before Done.
- Pick(label): grasp one detected rigid object with the planner. It only counts as a success when the \
gripper sensor confirms the grasp (is_grasped); check the wrist image too, to see that the intended \
object is in the jaws and gone from the table.
- DropAbove(target_label[, dx_m, dy_m]) or DropAbove(abs_x, abs_y, abs_z): place the held object above a \
detected object (plus an offset in metres), or at an absolute point in the robot base frame (abs_z: where the \
object's bottom should be; for putting things back where they were, or onto a free spot of the table). \
Only while holding something.
- VLARollout(subgoal): hand a short, concrete command to the visuomotor policy, in the plain words it \
was trained on: "pick up the red cup", "put the cup in the basket", "fold the towel", "open the \
drawer". One action per command; no hedges, reasons or long descriptions; never the whole abstract \
instruction. It does not report success: Perceive afterwards and judge from the detections and images.
- Release: open the gripper unconditionally (drop a wrongly grasped object, or let go after a rollout).
- GoHome: move the arm to its home pose without changing the scene (to clear the view or reset).
- VerifyCandidate(label, query): ask about one detected object ("is it empty?", "is it the small green \
bowl?"); answers yes, no or unsure with a reason. Use it when a detection is ambiguous.
- LookAway(wait_s): turn the wrist camera away from the table and hold; for tasks where you must not \
watch a scene change (someone rearranges or demonstrates). While turned away, Perceive shows only the \
wrist view.
- LookBack(verify_only, wait_s): verify_only=true waits wait_s seconds and returns the exterior image while \
the wrist stays turned away; poll it until the change is over (the view is no longer covered and nobody \
is acting). verify_only=false moves the arm back to the capture pose; then Perceive.
- Done: the instruction is satisfied. Only right after a Perceive whose detections and images show it."""

ROUTING_RULES = """\
1. Perceive before acting. Abstract or multi-object instructions ("tidy up", "the unsafe items") need the \
detected labels before anything else: map the instruction's meaning onto those concrete objects.
2. Labels are exact. Every Pick, DropAbove and VerifyCandidate label must be copied exactly from the \
latest Perceive (memory.latest_labels). Labels are regenerated on each Perceive and may drift \
("mug" may become "white mug"): always use the newest list, never a name from the instruction or an \
older turn.
3. Rigid objects resting on the table: Pick, then verify the grasp with is_grasped and the wrist image \
before placing. Only place what you have verified you hold; Pick is refused while something is held.
4. Retry once, then escalate. A failed or unverified Pick: Perceive again and retry Pick at the object's \
current pose. A second failure of the same target: use VLARollout ("pick up the X" or "put the X in the Y"). \
The orchestrator enforces this: after two failed Picks of a target, Pick of it is refused.
5. Straight to VLARollout: deformable, cable-, cloth- or rope-like objects; objects inside a container, \
in a rimmed holder or stacked on another object; and non-grasp actions (open, close, push, wipe, fold, \
pour). The grasp planner is unreliable for these.
6. Placement: a held object goes where it belongs with DropAbove on the destination's label (or an \
absolute point). Then Perceive to check it landed.
7. Fallback works both ways: if a VLARollout made no progress (Perceive shows nothing changed), try a \
Pick on the freshly perceived scene, and if the planner keeps failing, try the policy.
8. After any failure the next call must be Perceive (the orchestrator refuses anything else).
9. Stop condition: call Done only after a Perceive that shows the goal holds. For clearing or sorting \
tasks, stop as soon as every object the instruction covers has been moved; leave doubtful or \
out-of-scope objects alone."""

STRATEGIES = """\
- Ground words on detections. Categories, attributes and world knowledge ("fruit", "something \
vegetarian", "the sharp one", "the red one") are decided by you from labels, colours, sizes and the \
images; use VerifyCandidate when unsure. Superlatives ("the smallest", "the one closest to the plate"): \
order the candidates by that measure (extents, distances between centroids) and take the first that \
also meets the other conditions, falling back to the next when it does not.
- One or all: decide whether the instruction means one matching object ("put a fruit in the bowl") or \
every matching object ("put the fruit in the bowl"), and count: "two cups" means exactly two.
- Conditions ("if the bowl is empty, ...", "only if there is a red block"): check the condition on the \
latest Perceive (and VerifyCandidate) before acting, and act on the branch it selects. Negations \
("everything except the cup") exclude objects explicitly.
- Order: do multi-step instructions in the order given ("first ..., then ..."), and stack from the \
bottom up. Keep track in memory of what is done; never redo a step already placed.
- Spatial relations: left/right/front/behind/near are judged from the centroids in the robot base frame \
and the images; to place "next to" or "left of" something, use DropAbove with dx_m/dy_m offsets or an \
absolute point on free table.
- Hidden targets: if no label matches the target, it is probably hidden under or behind something. Decide \
what most likely covers it (a box, a cloth, a larger object in front), set that down on free table, \
Perceive again, and act on the object that appears.
- Clear the destination: if the destination holds objects that do not belong in the goal state, or blocks \
the placement, move those to free table first.
- Wrong object: if the wrist image or the detections show you grasped the wrong thing, put it back on the \
table where it was (DropAbove at its position in memory.initial_poses, never on the destination), or \
Release it, then Perceive and retry the intended object.
- Memory and restore tasks ("remember the scene; after it is changed, put everything back"): Perceive to \
record the poses (memory.initial_poses keeps each object's first sighting), LookAway, poll \
LookBack(verify_only=true) until the change is finished, LookBack(verify_only=false), Perceive, then \
move each displaced object back with DropAbove(abs_x, abs_y, abs_z): x and y from its recorded centroid, \
abs_z the height its bottom had (recorded centroid z minus half its height; never below the table).
- Imitation tasks ("watch, then do what I did"): memory.observed_moves is an append-only, ordered log of \
objects seen to move and whether the robot moved them; once the demonstration is over, replay the moves \
that were not made by the robot, in order.
- Timing: every call counts against a fixed budget of tool calls (step and max_steps are given each \
turn), and too many failures in a row end the episode. Prefer the direct path; do not Perceive twice in \
a row without a reason."""

MEMORY_GUIDE = """\
Each turn you also get the episode memory as JSON, kept by the orchestrator from tool results only: \
currently_holding (label of the object in the gripper, sensor-confirmed) and is_grasped; latest_labels \
(the labels you may use now); objects_seen (each object's last centroid, extents, colour, visible \
fraction and the step it was seen); initial_poses (each object's first sighting, for restoring); \
objects_placed (what you placed where); pick_failures (failed Picks per target); observed_moves (the \
append-only log of moves, with "by": "robot" or "not the robot"); actions_taken (the recent calls and their \
outcomes); consecutive_failures."""

DISCIPLINE = """\
Each reply: think briefly (one or two sentences: what you see, what the next subgoal is and why), then \
make exactly one tool call. Only the first tool call of a reply is executed. A reply without a tool call \
is wasted. If a call is refused (rule_violated), read the message and do what it says."""


def system_prompt(tools: tuple[ToolSpec, ...] | None = None) -> str:
    """The system prompt; ``tools`` (default: every tool) only selects which tool notes appear."""
    guide = TOOL_GUIDE
    if tools is not None:
        names = {t.name for t in tools}
        guide = "\n".join(
            line for line in TOOL_GUIDE.split("\n") if line.split("(")[0].split(":")[0].lstrip("- ") in names
        )
    return "\n\n".join(
        [
            ROLE,
            "## Tools\n" + guide,
            "## Routing rules\n" + ROUTING_RULES,
            "## Strategies\n" + STRATEGIES,
            "## Memory\n" + MEMORY_GUIDE,
            "## Discipline\n" + DISCIPLINE,
        ]
    )


def text_tool_protocol(tools: tuple[ToolSpec, ...]) -> str:
    """For models served without native tool calling: how to write a tool call in the reply's text."""
    schemas = "\n".join(_dumps({"name": t.name, "arguments": t.input_schema["properties"]}) for t in tools)
    return (
        "## Calling a tool\n"
        "This server has no native tool calling. End every reply with exactly one tool call written as one JSON "
        'object on its own line: {"name": "<tool>", "arguments": {...}}, for example '
        '{"name": "Pick", "arguments": {"label": "red cup"}}. The tools and their arguments:\n' + schemas
    )


def first_turn_text(instruction: str) -> str:
    return f"Instruction: {instruction}\n\nStart the episode with your first tool call."


REMINDER = (
    "Your last reply had no tool call. Reply with exactly one tool call now (Perceive if unsure what to do next)."
)
ONE_TOOL_PER_TURN = "not executed: only one tool call per turn is run (the first one); call it again if still needed"


@dataclasses.dataclass(frozen=True)
class EncodedImage:
    camera: str
    media_type: str  # "image/png"
    data_b64: str
    width: int
    height: int

    @property
    def data_url(self) -> str:
        return f"data:{self.media_type};base64,{self.data_b64}"


@dataclasses.dataclass(frozen=True)
class TurnContent:
    """One turn as the model reads it: result JSON, memory JSON, then the images named in ``text``."""

    result_text: str  # the call, its result JSON and the step counter
    memory_text: str  # the episode memory JSON (older turns' copies are pruned)
    images: tuple[EncodedImage, ...]

    @property
    def text(self) -> str:
        return self.result_text + "\n\n" + self.memory_text


def encode_image(camera: str, rgb: np.ndarray) -> EncodedImage:
    """A (H, W, 3) uint8 RGB image as base64 PNG, scaled down to at most :data:`MAX_IMAGE_SIDE`."""
    import base64  # with cv2: start-up cost, only the API reasoners encode images

    import cv2

    rgb = np.ascontiguousarray(rgb)
    if rgb.dtype != np.uint8:
        rgb = np.clip(rgb, 0, 255).astype(np.uint8)
    h, w = rgb.shape[:2]
    if max(h, w) > MAX_IMAGE_SIDE:
        scale = MAX_IMAGE_SIDE / max(h, w)
        rgb = cv2.resize(rgb, (max(1, round(w * scale)), max(1, round(h * scale))), interpolation=cv2.INTER_AREA)
        h, w = rgb.shape[:2]
    ok, png = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:
        raise ValueError(f"could not encode the {camera} image as PNG")
    return EncodedImage(camera, "image/png", base64.b64encode(png.tobytes()).decode("ascii"), w, h)


def _dumps(value: Any) -> str:
    return json.dumps(value, default=json_default, separators=(",", ":"))


def turn_images(view: TurnView) -> dict[str, np.ndarray]:
    """The images of the newest observation: those the last call returned (all known ones on the first turn)."""
    source = view.last_result.images if view.last_result is not None else view.images
    return {name: rgb for name, rgb in (source or {}).items() if isinstance(rgb, np.ndarray) and rgb.ndim == 3}


def turn_content(view: TurnView, *, images: bool = True) -> TurnContent:
    """What the model reads this turn (shared by every API reasoner)."""
    lines = [f"Step {view.step} of at most {view.max_steps} tool calls."]
    if view.last_call is not None and view.last_result is not None:
        args = _dumps(view.last_call.args) if view.last_call.args else ""
        lines.append(f"Result of {view.last_call.name}({args}):")
        lines.append(_dumps(view.last_result.to_json()))
    else:
        lines.append("No tool has run yet.")
    if view.open_loop:
        lines.append(
            "OPEN LOOP: outcomes are not observed. Plan the whole task now, one call per turn, assuming each "
            "planned call succeeds (Pick holds the object, DropAbove places it); call Done when the plan is complete."
        )
    labels = view.memory.get("latest_labels")
    if labels:
        lines.append(f"Labels from the latest Perceive (use exactly these): {_dumps(labels)}")
    else:
        lines.append("No objects detected yet (Perceive to see the scene).")
    encoded = tuple(encode_image(name, rgb) for name, rgb in sorted(turn_images(view).items())) if images else ()
    if encoded:
        names = ", ".join(f"{i.camera} ({i.width}x{i.height})" for i in encoded)
        lines.append(f"Images that follow (newest observation): {names}")
    elif images:
        lines.append("No new images this turn.")
    memory = "Episode memory:\n" + _dumps(view.memory)
    return TurnContent("\n".join(lines), memory, encoded)


def pruned_memory_text(step: int) -> str:
    return f"(episode memory as of step {step}: superseded by the newest turn)"


def pruned_image_text(camera: str, step: int) -> str:
    return f"(image {camera} from step {step} omitted: only the newest observation's images are kept)"
