"""Episode memory: what the agent knows beyond the newest observation, given to the reasoner every turn.

Everything here comes from tool results (detections, gripper sensor, action outcomes), never from
the simulator. ``observed_moves`` is append-only: each entry says an object was seen somewhere
else than before, and whether the robot moved it (a pick-and-place) or something else did (a
person, a demonstration, a slip) — the material for restore and imitation tasks.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

MOVED_M = 0.03  # an object seen this far from its last position has moved


@dataclasses.dataclass
class SeenObject:
    label: str
    centroid_m: list[float]
    extents_m: list[float]
    colour: str | None
    visible_fraction: float
    last_seen_step: int
    orientation_wxyz: list[float] = dataclasses.field(default_factory=lambda: [1.0, 0.0, 0.0, 0.0])  # box yaw about z

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclasses.dataclass
class EpisodeMemory:
    instruction: str
    holding: str | None = None  # label of the object in the gripper (sensor-confirmed)
    is_grasped: bool = False  # the gripper sensor at the last observation
    objects_seen: dict[str, SeenObject] = dataclasses.field(default_factory=dict)
    latest_labels: list[str] = dataclasses.field(default_factory=list)  # labels of the newest Perceive
    initial_poses: dict[str, list[float]] = dataclasses.field(default_factory=dict)  # first sighting of each object
    actions: list[dict[str, Any]] = dataclasses.field(default_factory=list)  # {step, tool, args, ok, failure}
    placed: list[dict[str, Any]] = dataclasses.field(default_factory=list)  # {object, target, step}
    pick_failures: dict[str, int] = dataclasses.field(default_factory=dict)
    observed_moves: list[dict[str, Any]] = dataclasses.field(default_factory=list)
    consecutive_failures: int = 0
    last_tool: str | None = None
    last_failed: bool = False
    _robot_touched: set[str] = dataclasses.field(default_factory=set, repr=False)

    def record_detections(self, detections: list[dict[str, Any]], step: int) -> None:
        """Update the object memory from one Perceive (``detections`` as Detection JSON)."""
        self.latest_labels = [d["label"] for d in detections]
        for d in detections:
            label, centroid = d["label"], [round(float(v), 4) for v in d["centroid_m"]]
            previous = self.objects_seen.get(label)
            if previous is not None:
                moved = float(np.linalg.norm(np.subtract(centroid, previous.centroid_m)))
                if moved > MOVED_M:
                    by_robot = label in self._robot_touched
                    self.observed_moves.append(
                        {
                            "object": label,
                            "from": previous.centroid_m,
                            "to": centroid,
                            "step": step,
                            "by": "robot" if by_robot else "not the robot",
                        }
                    )
            self.initial_poses.setdefault(label, centroid)
            self.objects_seen[label] = SeenObject(
                label,
                centroid,
                [round(float(v), 4) for v in d["extents_m"]],
                d.get("colour"),
                float(d.get("visible_fraction", 1.0)),
                step,
                [float(v) for v in d.get("orientation_wxyz", (1.0, 0.0, 0.0, 0.0))],
            )
        self._robot_touched.clear()

    def record_action(self, step: int, tool: str, args: dict[str, Any], ok: bool, failure: str | None) -> None:
        self.actions.append({"step": step, "tool": tool, "args": args, "ok": ok, "failure": failure})
        self.last_tool = tool
        self.last_failed = not ok
        self.consecutive_failures = 0 if ok else self.consecutive_failures + 1
        for key in ("label", "target_label"):
            if key in args:
                self._robot_touched.add(args[key])
        if self.holding:
            self._robot_touched.add(self.holding)

    def to_json(self) -> dict[str, Any]:
        return {
            "instruction": self.instruction,
            "currently_holding": self.holding,
            "is_grasped": self.is_grasped,
            "latest_labels": self.latest_labels,
            "objects_seen": {k: v.to_json() for k, v in self.objects_seen.items()},
            "initial_poses": self.initial_poses,
            "objects_placed": self.placed,
            "pick_failures": self.pick_failures,
            "observed_moves": self.observed_moves,
            "actions_taken": self.actions[-30:],
            "consecutive_failures": self.consecutive_failures,
        }
