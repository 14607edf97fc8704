"""VerifyCandidate by attribute checks on what perception measured.

A query such as "is it the small green bowl?" is split into the checks perception can answer:
colour words against the measured colour, size words against same-category peers, category
nouns against the detection's phrase, and "empty" / "has something in it" against the other
detections inside its footprint. Any failed check answers ``no``; all passed answers ``yes``;
nothing checkable answers ``unsure`` (an image-text model can plug in here later).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pigey_protocol.messages.common import Observation
from pigey_protocol.messages.perception import Detection

from .attributes import canonical_colour, canonical_size, size_word, strip_attribute_words, words

Answer = Literal["yes", "no", "unsure"]
EMPTY_WORDS = {"empty", "vacant", "clear"}
FULL_WORDS = {"full", "contains", "containing", "holding", "holds", "filled", "occupied"}
CROP_MARGIN = 0.15


def category(detection: Detection) -> str:
    """The category noun of a detection: its label without colour/size/position words or numbers."""
    kept = [w for w in strip_attribute_words(detection.label).split() if w not in {"left", "right"} and not w.isdigit()]
    return " ".join(kept)


def contents(container: Detection, others: list[Detection]) -> list[Detection]:
    """Detections whose centroid lies inside ``container``'s box footprint and above its base."""
    cx, cy, cz = container.centroid_m
    ex, ey, ez = container.extents_m
    w, _, _, z = container.orientation_wxyz
    yaw = 2 * np.arctan2(z, w)
    c, s = np.cos(yaw), np.sin(yaw)
    inside = []
    for d in others:
        if d.label == container.label:
            continue
        dx, dy = d.centroid_m[0] - cx, d.centroid_m[1] - cy
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        if abs(lx) <= ex / 2 and abs(ly) <= ey / 2 and d.centroid_m[2] >= cz - ez / 2:
            inside.append(d)
    return inside


def verify(detection: Detection, query: str, detections: list[Detection]) -> tuple[Answer, str]:
    checks: list[tuple[bool, str]] = []
    tokens = words(query)
    colours = {c for c in (canonical_colour(w) for w in tokens) if c}
    if colours:
        ok = detection.colour in colours
        checks.append((ok, f"colour: measured {detection.colour or 'unknown'}, asked {'/'.join(sorted(colours))}"))
    sizes = {s for s in (canonical_size(w) for w in tokens) if s}
    mine = category(detection)
    peers = [d for d in detections if category(d) == mine]
    if sizes and len(peers) >= 2:
        measured = size_word(detection.extents_m, [p.extents_m for p in peers])
        checks.append(
            (measured in sizes, f"size: {measured} among {len(peers)} {mine}s, asked {'/'.join(sorted(sizes))}")
        )
    nouns = {category(d) for d in detections} | {mine}
    asked_nouns = {n for n in nouns if _mentions(tokens, n)}
    if asked_nouns:
        ok = mine in asked_nouns
        checks.append((ok, f"category: it is a {mine}, asked {'/'.join(sorted(asked_nouns))}"))
    inside = contents(detection, detections)
    if EMPTY_WORDS & set(tokens):
        names = ", ".join(d.label for d in inside)
        checks.append((not inside, "contents: empty" if not inside else f"contents: holds {names}"))
    elif FULL_WORDS & set(tokens):
        names = ", ".join(d.label for d in inside)
        checks.append((bool(inside), f"contents: holds {names}" if inside else "contents: empty"))
    if not checks:
        return "unsure", f"nothing in {query!r} that attribute checks can answer (colour, size, category, contents)"
    reason = "; ".join(text for _, text in checks)
    return ("yes" if all(ok for ok, _ in checks) else "no"), reason


def _mentions(tokens: list[str], noun: str) -> bool:
    parts = noun.split()
    if not parts:
        return False
    n = len(parts)
    for i in range(len(tokens) - n + 1):
        window = tokens[i : i + n]
        if window[:-1] == parts[:-1] and window[-1].rstrip("s") == parts[-1].rstrip("s"):
            return True
    return False


def crop(observation: Observation, detection: Detection) -> np.ndarray | None:
    """The object's image from the camera that sees it largest, with a margin; None if unseen."""
    best = None
    for camera, box in detection.bboxes.items():
        if camera not in observation.cameras:
            continue
        area = (box.x1 - box.x0) * (box.y1 - box.y0)
        if best is None or area > best[0]:
            best = (area, camera, box)
    if best is None:
        return None
    _, camera, box = best
    rgb = observation.cameras[camera].rgb
    h, w = rgb.shape[:2]
    mx, my = int((box.x1 - box.x0) * CROP_MARGIN) + 2, int((box.y1 - box.y0) * CROP_MARGIN) + 2
    return np.ascontiguousarray(
        rgb[max(0, box.y0 - my) : min(h, box.y1 + my), max(0, box.x0 - mx) : min(w, box.x1 + mx)]
    )
