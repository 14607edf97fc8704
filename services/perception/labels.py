"""Labels the reasoner can use verbatim: unique per perceive, stable while the scene is unchanged.

A detection's label is the detector's phrase when no other detection shares it. Duplicates are
told apart, in this order, by the colour perception measured (``green bowl`` / ``blue bowl``), by
size among them (``small bowl`` / ``large bowl``), and last by position seen from the robot
(``left bowl`` / ``right bowl``, or ``bowl 1`` … from left to right). Stability: each object
carries a track (the detector's instance key, or the nearest previous object with the same
phrase); while the same tracks make up a phrase group, they keep the labels they had.
"""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from .attributes import canonical_colour, size_word

TRACK_MATCH_M = 0.08  # keyless objects: nearest previous object with the same phrase within this


@dataclasses.dataclass
class LabelInput:
    phrase: str
    colour: str | None
    extents_m: tuple[float, float, float]
    centroid_m: np.ndarray
    instance_key: str | None


class Labeller:
    """Assigns labels perceive after perceive; :meth:`reset` forgets the tracks (a new episode)."""

    def __init__(self) -> None:
        self._tracks: dict[str, tuple[str, np.ndarray]] = {}  # track id -> (phrase, last centroid)
        self._labels: dict[str, str] = {}  # track id -> label it was given
        self._fresh = itertools.count()

    def reset(self) -> None:
        self._tracks.clear()
        self._labels.clear()

    def assign(self, objects: list[LabelInput]) -> list[str]:
        tracks = self._track(objects)
        labels = [""] * len(objects)
        groups: dict[str, list[int]] = {}
        for i, obj in enumerate(objects):
            groups.setdefault(obj.phrase, []).append(i)
        for phrase, members in groups.items():
            previous = [self._labels.get(tracks[i]) for i in members]
            if all(previous) and len(set(previous)) == len(members) and self._same_group(phrase, members, tracks):
                chosen = previous
            else:
                chosen = disambiguate([objects[i] for i in members])
            for i, label in zip(members, chosen, strict=True):
                labels[i] = label
        labels = _unique(labels)
        self._labels = {tracks[i]: labels[i] for i in range(len(objects))} | {
            t: lbl for t, lbl in self._labels.items() if t not in tracks
        }
        for i, obj in enumerate(objects):
            self._tracks[tracks[i]] = (obj.phrase, obj.centroid_m)
        return labels

    def _same_group(self, phrase: str, members: list[int], tracks: list[str]) -> bool:
        before = {t for t, (p, _) in self._tracks.items() if p == phrase and t in self._labels}
        return before == {tracks[i] for i in members}

    def _track(self, objects: list[LabelInput]) -> list[str]:
        out: list[str] = []
        taken: set[str] = set()
        for obj in objects:
            if obj.instance_key is not None:
                out.append(obj.instance_key)
                taken.add(obj.instance_key)
                continue
            best, best_d = None, TRACK_MATCH_M
            for tid, (phrase, centroid) in self._tracks.items():
                d = float(np.linalg.norm(centroid - obj.centroid_m))
                if phrase == obj.phrase and tid not in taken and d < best_d:
                    best, best_d = tid, d
            tid = best or f"track:{next(self._fresh)}"
            taken.add(tid)
            out.append(tid)
        return out


def disambiguate(objects: list[LabelInput]) -> list[str]:
    """Distinct labels for objects that share one phrase (see the module docstring)."""
    if len(objects) == 1:
        return [objects[0].phrase]
    phrase = objects[0].phrase
    has_colour = any(canonical_colour(w) for w in phrase.split())
    labels = [phrase] * len(objects)
    if not has_colour:
        labels = [f"{o.colour} {phrase}" if o.colour else phrase for o in objects]
    for label in set(labels):
        idx = [i for i, lbl in enumerate(labels) if lbl == label]
        if len(idx) < 2:
            continue
        peers = [objects[i].extents_m for i in idx]
        sized = {i: size_word(objects[i].extents_m, peers) for i in idx}
        if len(set(sized.values())) == len(idx):
            for i in idx:
                labels[i] = f"{sized[i]} {labels[i]}"
            continue
        by_left = sorted(idx, key=lambda i: -float(objects[i].centroid_m[1]))  # +y is the robot's left
        if len(idx) == 2:
            labels[by_left[0]], labels[by_left[1]] = f"left {label}", f"right {label}"
        else:
            for n, i in enumerate(by_left, start=1):
                labels[i] = f"{label} {n}"
    return labels


def _unique(labels: list[str]) -> list[str]:
    """Last resort when reused labels collide with fresh ones: number the repeats."""
    seen: dict[str, int] = {}
    out = []
    for label in labels:
        n = seen.get(label, 0)
        seen[label] = n + 1
        out.append(label if n == 0 else f"{label} {n + 1}")
    return out
