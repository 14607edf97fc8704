"""Grounding phrases of an instruction on detections, and spatial relations from geometry.

Everything here reads detections (label, centroid, extents, colour) only. Phrases match labels by
their head noun (with plural and synonym variants) and by any colour or size words they carry.
"""

from __future__ import annotations

import math
import re
from typing import Any

ARTICLES = {"the", "a", "an", "some", "that", "this", "my", "your"}
NOUN_SYNONYMS: dict[str, set[str]] = {
    "cup": {"mug", "beaker"},
    "bowl": {"dish", "basin"},
    "plate": {"platter", "saucer"},
    "doll": {"figurine", "figure"},
    "block": {"cube", "brick"},
    "basket": {"bin", "hamper"},
    "container": {"box", "tub", "cover"},
    "bottle": {"flask", "jar"},
    "knife": {"blade"},
    "scissors": {"shears"},
    "eggplant": {"aubergine"},
    "bunny": {"rabbit"},
    "tape": {"roll"},
    "bleach": {"cleaner", "detergent"},
}
COLOURS = {"red", "orange", "yellow", "green", "blue", "purple", "pink", "white", "grey", "gray", "black", "brown"}
SIZES = {"small", "medium", "large", "big", "little", "tiny"}


def words(text: str) -> list[str]:
    return [w for w in re.findall(r"[a-z]+", text.lower()) if w not in ARTICLES]


def singular(word: str) -> str:
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if word.endswith("s") and not word.endswith(("ss", "scissors")) and len(word) > 3:
        return word[:-1]
    return word


def _canonical(noun: str) -> str:
    noun = singular(noun)
    for head, synonyms in NOUN_SYNONYMS.items():
        if noun == head or noun in synonyms:
            return head
    return noun


def head_noun(label: str) -> str:
    ws = [w for w in words(label) if not w.isdigit() and w not in {"left", "right"}]
    return _canonical(ws[-1]) if ws else ""


def match_score(phrase: str, detection: dict[str, Any]) -> float:
    """How well ``phrase`` names ``detection``: 0 when its head noun differs or an attribute contradicts."""
    ws = words(phrase)
    if not ws:
        return 0.0
    label_words = set(words(detection["label"]))
    if _canonical(ws[-1]) != head_noun(detection["label"]):
        return 0.0
    score = 1.0
    for w in ws[:-1]:
        colour = "grey" if w == "gray" else w
        if colour in COLOURS:
            if colour in label_words or colour == detection.get("colour"):
                score += 1.0
            else:
                return 0.0
        elif w in label_words:
            score += 1.0
        elif w in SIZES:
            score += 0.0 if any(s in label_words for s in SIZES) else 0.25  # unchecked here
    return score


def resolve(phrase: str, detections: list[dict[str, Any]]) -> dict[str, Any] | None:
    """The detection ``phrase`` names best, or None. An exact label always wins."""
    for d in detections:
        if d["label"] == phrase.strip().lower():
            return d
    scored = [(match_score(phrase, d), i) for i, d in enumerate(detections)]
    best = max(scored, default=(0.0, -1))
    return detections[best[1]] if best[0] > 0 else None


def yaw_of(d: dict[str, Any]) -> float:
    q = d.get("orientation_wxyz")
    return 2 * math.atan2(q[3], q[0]) if q else 0.0


def inside_footprint(obj: dict[str, Any], container: dict[str, Any], margin_m: float = 0.01) -> bool:
    """``obj``'s centroid lies over ``container``'s footprint (its box, plus a margin)."""
    cx, cy, _ = container["centroid_m"]
    ex, ey, _ = container["extents_m"]
    yaw = yaw_of(container)
    dx, dy = obj["centroid_m"][0] - cx, obj["centroid_m"][1] - cy
    lx, ly = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
    return abs(lx) <= ex / 2 + margin_m and abs(ly) <= ey / 2 + margin_m


def placed_in_or_on(obj: dict[str, Any], target: dict[str, Any]) -> bool:
    """``obj`` rests in or on ``target``: over its footprint and not below its base."""
    target_bottom = target["centroid_m"][2] - target["extents_m"][2] / 2
    obj_bottom = obj["centroid_m"][2] - obj["extents_m"][2] / 2
    return inside_footprint(obj, target) and obj_bottom >= target_bottom - 0.005
