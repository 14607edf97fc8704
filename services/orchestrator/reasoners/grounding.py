"""Grounding a parsed goal's noun phrases (:class:`.goal.Selector`) on detections, and spatial
relations from geometry.

Everything here reads detections (label, centroid, extents, colour) only: the kind from the label
(knowledge.yaml), colour from the label's colour word or perception's measured colour, size from
the extents, containment and adjacency from centroids and extents (metres, robot base frame).
"""

from __future__ import annotations

import math
import re
from typing import Any

from . import lexicon
from .goal import LOCATORS, Exactly, Extreme, Rel
from .knowledge import STRONG
from .knowledge import load as load_knowledge
from .lexicon import singular

ARTICLES = {"the", "a", "an", "some", "that", "this", "my", "your"}
_LEXICON = lexicon.load()
COLOURS = _LEXICON.canonical_colours
SIZES = frozenset(_LEXICON.sizes)


def words(text: str) -> list[str]:
    return [w for w in re.findall(r"[a-z]+", text.lower()) if w not in ARTICLES]


def head_noun(label: str) -> str:
    """The label's last word in the singular, side words and indices left out ("bowl 2" -> bowl)."""
    ws = [w for w in words(label) if not w.isdigit() and w not in {"left", "right"}]
    return singular(ws[-1]) if ws else ""


def yaw_of(d: dict[str, Any]) -> float:
    q = d.get("orientation_wxyz")
    return 2 * math.atan2(q[3], q[0]) if q else 0.0


def inside_footprint(obj: dict[str, Any], container: dict[str, Any], margin_m: float = 0.01) -> bool:
    """``obj``'s centroid lies over ``container``'s footprint (plus a margin): its oriented box, or the
    ellipse inscribed in that box when the container's kind is round (knowledge.yaml ``footprint``)."""
    cx, cy, _ = container["centroid_m"]
    ex, ey, _ = container["extents_m"]
    if "orientation_wxyz" not in container:
        # extents are along the box's own axes and the yaw is not given: use the disc that fits inside the
        # box whatever its yaw (never calls a point outside a rotated basket inside it)
        return math.hypot(obj["centroid_m"][0] - cx, obj["centroid_m"][1] - cy) <= min(ex, ey) / 2 + margin_m
    yaw = yaw_of(container)
    dx, dy = obj["centroid_m"][0] - cx, obj["centroid_m"][1] - cy
    lx, ly = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
    ax, ay = ex / 2 + margin_m, ey / 2 + margin_m
    if is_round(container):
        return (lx / ax) ** 2 + (ly / ay) ** 2 <= 1.0
    return abs(lx) <= ax and abs(ly) <= ay


def is_round(d: dict[str, Any]) -> bool:
    """Object knowledge says this kind's outline seen from above is round (a bowl, a plate, a cup)."""
    k = kind_of(d)
    return bool(k and k.footprint == "round")


def placed_in_or_on(obj: dict[str, Any], target: dict[str, Any]) -> bool:
    """``obj`` rests in or on ``target``: over its footprint and not below its base."""
    target_bottom = target["centroid_m"][2] - target["extents_m"][2] / 2
    obj_bottom = obj["centroid_m"][2] - obj["extents_m"][2] / 2
    return inside_footprint(obj, target) and obj_bottom >= target_bottom - 0.005


# -- selection by a parsed noun phrase (instruction.Selector) ---------------------------------------
#
# Everything below reads detections only: kind from the label (knowledge.yaml), colour from the
# label's colour word or perception's measured colour, size from the extents, containment and
# adjacency from centroids and extents.

WALL_M = 0.005  # container walls: the inner footprint is the outer one less two walls
FIT_SLACK_M = 0.005
RIM_MARGIN_M = 0.01  # an object "in" a container has its bottom at least this far below the rim
HELD_Z_M = 0.15  # a detection this high above the table is in the air (held), not resting anywhere


def kind_of(d: dict[str, Any]):
    return load_knowledge().kind_of(d["label"])


def kind_name(d: dict[str, Any]) -> str:
    k = kind_of(d)
    return k.name if k else head_noun(d["label"])


def colour_of(d: dict[str, Any]) -> str | None:
    """The label's colour word (the detector's name for it), else perception's measured colour."""
    for w in words(d["label"]):
        c = _LEXICON.colours.get(w)
        if c is not None:
            return c
    return d.get("colour")


def volume(d: dict[str, Any]) -> float:
    ex = d["extents_m"]
    return float(ex[0] * ex[1] * ex[2])


def footprint_area(d: dict[str, Any]) -> float:
    ex = d["extents_m"]
    return float(ex[0] * ex[1])


def bottom_z(d: dict[str, Any]) -> float:
    return float(d["centroid_m"][2] - d["extents_m"][2] / 2)


def xy_distance(a: dict[str, Any], b: dict[str, Any]) -> float:
    return math.hypot(a["centroid_m"][0] - b["centroid_m"][0], a["centroid_m"][1] - b["centroid_m"][1])


def is_receptacle(d: dict[str, Any]) -> bool:
    k = kind_of(d)
    return bool(k and k.receptacle)


def is_graspable(d: dict[str, Any]) -> bool:
    k = kind_of(d)
    return k.graspable if k else True


def is_in(obj: dict[str, Any], container: dict[str, Any]) -> bool:
    """``obj`` rests in/on ``container``: centre over its footprint, bottom not below its base, and smaller."""
    if obj["label"] == container["label"]:
        return False
    return placed_in_or_on(obj, container) and footprint_area(obj) < footprint_area(container) + 1e-9


def contents(container: dict[str, Any], detections: list[dict[str, Any]], ignore=()) -> list[dict[str, Any]]:
    """Detections resting in/on ``container`` (geometry), except the labels in ``ignore``."""
    return [d for d in detections if d["label"] not in ignore and is_in(d, container)]


def fits(obj: dict[str, Any], container: dict[str, Any]) -> bool:
    """``obj``'s footprint fits inside ``container``'s inner footprint (longest side in the longest, etc.)."""
    o = sorted(obj["extents_m"][:2], reverse=True)
    c = sorted(container["extents_m"][:2], reverse=True)
    return all(oi <= ci - 2 * WALL_M + FIT_SLACK_M for oi, ci in zip(o, c, strict=True))


def odd_one_out(candidates: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The candidates that differ from the rest: the only one of its kind, else of its colour, else of its size."""
    if len(candidates) < 3:
        return []
    for key in (kind_name, colour_of):
        groups: dict[Any, list[dict[str, Any]]] = {}
        for d in candidates:
            groups.setdefault(key(d), []).append(d)
        singles = [g[0] for g in groups.values() if len(g) == 1]
        if len(singles) == 1 and len(groups) >= 2:
            return singles
    vols = sorted(candidates, key=volume)
    if volume(vols[-1]) > 2.5 * volume(vols[-2]):
        return [vols[-1]]
    if volume(vols[1]) > 2.5 * volume(vols[0]):
        return [vols[0]]
    return []


REACH_MIN_M = 0.38
REACH_MAX_M = 0.7


def free_spot(
    detections: list[dict[str, Any]],
    obj: dict[str, Any] | None,
    *,
    avoid: list[dict[str, Any]] = (),
    x_range=(0.3, 0.65),
    y_range=(-0.38, 0.38),
    step=0.02,
) -> tuple[float, float]:
    """A table point far from every detection (and from ``avoid`` more so), reachable, for setting ``obj`` down.

    Reachable: between REACH_MIN_M and REACH_MAX_M from the base axis (metres, robot base frame); nearer,
    the elbow folds against its limit once the bridge's safety margin is taken off it."""
    radius = 0.5 * math.hypot(*obj["extents_m"][:2]) if obj else 0.05
    others = [d for d in detections if obj is None or d["label"] != obj["label"]]
    best, best_score = (sum(x_range) / 2, sum(y_range) / 2), -math.inf
    x = x_range[0]
    while x <= x_range[1] + 1e-9:
        y = y_range[0]
        while y <= y_range[1] + 1e-9:
            clear = min(
                (
                    math.hypot(x - d["centroid_m"][0], y - d["centroid_m"][1])
                    - 0.5 * math.hypot(*d["extents_m"][:2])
                    - radius
                    for d in others
                ),
                default=1.0,
            )
            score = min(clear, 0.12) + 0.2 * min(
                (math.hypot(x - d["centroid_m"][0], y - d["centroid_m"][1]) for d in avoid), default=0.0
            )
            score -= 0.05 * math.hypot(x - 0.45, y)  # prefer the middle of the workspace
            if not REACH_MIN_M <= math.hypot(x, y) <= REACH_MAX_M:
                score = -math.inf
            if clear > 0.01 and score > best_score:
                best, best_score = (round(x, 3), round(y, 3)), score
            y += step
        x += step
    return best


def _matches_kind(sel, d: dict[str, Any]) -> bool:
    if sel.kinds is None:
        return True
    name = kind_name(d)
    return name in sel.kinds


def _matches_size_word(size: str, d: dict[str, Any], group: list[dict[str, Any]]) -> bool:
    label_words = set(words(d["label"]))
    aliases = {"small": {"small", "little", "tiny"}, "large": {"large", "big"}, "medium": {"medium"}}[size]
    if any(s in SIZES for g in group for s in words(g["label"])):
        return bool(label_words & aliases) or (size == "medium" and not (label_words & SIZES))
    if len(group) < 2:
        return True
    ordered = sorted(group, key=volume)
    pick = {"small": ordered[0], "large": ordered[-1], "medium": ordered[len(ordered) // 2]}[size]
    return d["label"] == pick["label"]


def select(
    sel,
    detections: list[dict[str, Any]],
    *,
    subject: dict[str, Any] | None = None,
    exclude: set[str] = frozenset(),
    ignore_in_counts: set[str] = frozenset(),
) -> list[dict[str, Any]]:
    """The detections the phrase ``sel`` (an instruction.Selector) names, best first.

    ``subject``: the object the clause is about (the moved object: "it fits", "its colour");
    ``exclude``: labels that cannot be chosen (the destination, the held object...);
    ``ignore_in_counts``: labels not counted as contents ("the bowl with the most items").
    """
    if sel.pronoun:
        return [subject] if subject is not None else []
    cands = [d for d in detections if d["label"] not in exclude and _matches_kind(sel, d)]
    if sel.generic and sel.kinds is None:
        cands = [d for d in cands if is_graspable(d)]
    if sel.colours:
        cands = [d for d in cands if colour_of(d) in sel.colours]
    if sel.size:
        group = list(cands)
        cands = [d for d in cands if _matches_size_word(sel.size, d, group)]
    for side in sel.sides:  # "left", "right", ...: a label word (perception's "left bowl"), else geometry
        labelled = [d for d in cands if side in words(d["label"])]
        cands = labelled or by_side(side, cands, plural=not sel.one)
    scores: dict[str, float] = {d["label"]: 1.0 for d in cands}
    if sel.predicates:
        kept = []
        for d in cands:
            k = kind_of(d)
            strength = 1.0
            for p in sel.predicates:
                strength *= k.has(p) if k else 0.0
            if k and "toy" in sel.predicates and k.has("hazard") >= STRONG:
                strength = 0.0
            if strength >= STRONG ** len(sel.predicates) - 1e-9 and strength > 0:
                kept.append(d)
                scores[d["label"]] = strength
        cands = kept
    if sel.any_of:  # "anything sharp or poisonous": a member of any of them, the strongest first
        kept = []
        for d in cands:
            k = kind_of(d)
            strength = max((k.has(p) for p in sel.any_of), default=0.0) if k else 0.0
            if strength >= STRONG:
                kept.append(d)
                scores[d["label"]] = scores.get(d["label"], 1.0) * strength
        cands = kept
    for ex in sel.exclude:
        found = select(ex, detections, subject=subject)  # "except the cup": every cup
        if isinstance(ex.quantity, Exactly):  # "all but two of the blocks": two of them stay
            found = found[: ex.quantity.n]
        named = {d["label"] for d in found}
        cands = [d for d in cands if d["label"] not in named]
    before_relations = cands
    for rel in sel.relations:
        cands = _apply_relation(rel, cands, detections, subject, ignore_in_counts | exclude, scores)
    if not cands and sel.one and before_relations and _only_locators(sel):
        # "the doll in the bowl" when perception sees no doll inside (resting on the rim, say): the doll
        # nearest the bowl, not none (a universal "everything on the plate" stays empty)
        refs = [r for rel in sel.relations for r in select(rel.ref, detections, subject=subject)[:1]]
        cands = sorted(before_relations, key=lambda c: min(xy_distance(c, r) for r in refs)) if refs else []
    if sel.odd_one_out:
        cands = odd_one_out(cands)
    if sel.superlative:
        cands = sorted(cands, key=volume, reverse=sel.superlative is Extreme.MAX)
    elif not sel.sides and not any(r.kind in ORDERING_RELATIONS for r in sel.relations):
        cands = sorted(cands, key=lambda d: -scores.get(d["label"], 1.0))
    return cands


def _only_locators(sel) -> bool:
    return bool(sel.relations) and all(r.kind in LOCATORS for r in sel.relations)


# -- sides, from the robot's point of view (base frame: x forward, +y to the robot's left) -----------

SIDE_AXES = {"left": (0.0, 1.0), "right": (0.0, -1.0), "front": (-1.0, 0.0), "back": (1.0, 0.0)}
SIDE_RELATIONS = {"left_of": "left", "right_of": "right", "in_front_of": "front", "behind": "back"}
ORDERING_RELATIONS = {"next_to", "far_from", "most_items", "fewest_items", *SIDE_RELATIONS}
SIDE_MIN_M = 0.02  # "to the left of": at least this far along the side's axis
SIDE_CONE = 1.0  # ... and no farther across it than this many times along it (a 45-degree half-cone)


def along(side: str, d: dict[str, Any]) -> float:
    """How far ``d`` lies towards ``side`` (metres along its axis in the base frame)."""
    ax, ay = SIDE_AXES[side]
    return ax * d["centroid_m"][0] + ay * d["centroid_m"][1]


def by_side(side: str, cands: list[dict[str, Any]], *, plural: bool = False) -> list[dict[str, Any]]:
    """The candidates ordered from the one farthest towards ``side`` ("left": largest y). Plural ("the
    blocks on the left"): only those on that side of the group's midpoint. ``middle``: the one nearest the
    group's centre first."""
    if len(cands) < 2:
        return list(cands)
    if side == "middle":
        cx = sum(d["centroid_m"][0] for d in cands) / len(cands)
        cy = sum(d["centroid_m"][1] for d in cands) / len(cands)
        return sorted(cands, key=lambda d: math.hypot(d["centroid_m"][0] - cx, d["centroid_m"][1] - cy))
    ordered = sorted(cands, key=lambda d: -along(side, d))
    if not plural:
        return ordered
    mid = (along(side, ordered[0]) + along(side, ordered[-1])) / 2
    return [d for d in ordered if along(side, d) > mid]


def towards(side: str, obj: dict[str, Any], ref: dict[str, Any]) -> bool:
    """``obj`` lies to ``side`` of ``ref``: at least :data:`SIDE_MIN_M` along the side's axis and within
    a 45-degree cone around it (a cup diagonally in front and to the left is not "behind")."""
    ax, ay = SIDE_AXES[side]
    dx, dy = obj["centroid_m"][0] - ref["centroid_m"][0], obj["centroid_m"][1] - ref["centroid_m"][1]
    a = ax * dx + ay * dy
    return a >= SIDE_MIN_M and abs(-ay * dx + ax * dy) <= SIDE_CONE * a


def _references(rel, cands, detections, subject) -> list[dict[str, Any]]:
    """The reference objects of ``rel`` (the moved object when it names none), not among ``cands`` when
    others exist."""
    refs = select(rel.ref, detections, subject=subject) if rel.ref is not None else ([subject] if subject else [])
    return [r for r in refs if all(r["label"] != c["label"] for c in cands)] or refs


def _on_side(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    side = SIDE_RELATIONS[rel.kind]
    refs = _references(rel, cands, detections, subject)
    if not refs:
        return []
    ref = refs[0]
    others = [c for c in cands if c["label"] != ref["label"]]
    inside = [c for c in others if towards(side, c, ref)]
    # none in the cone: whatever lies on that side at all, the most clearly sideways first
    chosen = inside or sorted((c for c in others if along(side, c) > along(side, ref)), key=lambda c: -along(side, c))
    return sorted(chosen, key=lambda c: xy_distance(c, ref)) if inside else chosen


def _by_distance(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    refs = _references(rel, cands, detections, subject)
    if not refs:
        return []
    ref = refs[0]
    ordered = sorted((c for c in cands if c["label"] != ref["label"]), key=lambda c: xy_distance(c, ref))
    return ordered if rel.kind is Rel.NEXT_TO else ordered[::-1]


def betweenness_m(c: dict[str, Any], a: dict[str, Any], b: dict[str, Any]) -> float:
    """How far ``c`` lies from the table segment between ``a`` and ``b`` (m, top view): 0 on the segment."""
    (px, py), (ax, ay), (bx, by) = (d["centroid_m"][:2] for d in (c, a, b))
    dx, dy = bx - ax, by - ay
    t = min(1.0, max(0.0, ((px - ax) * dx + (py - ay) * dy) / max(dx * dx + dy * dy, 1e-9)))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _between(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    refs = _references(rel, cands, detections, subject)
    if len(refs) < 2:
        return []
    a, b = refs[0], refs[1]
    others = [c for c in cands if c["label"] not in (a["label"], b["label"])]
    ordered = sorted(others, key=lambda c: betweenness_m(c, a, b))
    return ordered if rel.kind is Rel.BETWEEN else ordered[::-1]


def _by_contents(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    counted = [d for d in detections if d["label"] not in ignore]
    return sorted(cands, key=lambda c: len(contents(c, counted)), reverse=rel.kind is Rel.MOST_ITEMS)


def _same_colour(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    ref = subject
    if rel.ref is not None:
        refs = select(rel.ref, detections, subject=subject)
        ref = refs[0] if refs else None
    if ref is None:
        return []
    colour = colour_of(ref)
    return [c for c in cands if c["label"] != ref["label"] and colour_of(c) == colour]


def _fitting(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    if subject is None:
        return cands
    return [c for c in cands if c["label"] != subject["label"] and is_receptacle(c) and fits(subject, c)]


def _located(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    """ "the doll in the bowl": in (or, for located_on, on or in) any of the references."""
    refs = select(rel.ref, detections, subject=subject) if rel.ref is not None else []
    held = is_in if rel.kind is Rel.LOCATED_IN else (lambda c, r: rests_on(c, r) or is_in(c, r))
    return [c for c in cands if any(c["label"] != r["label"] and held(c, r) for r in refs)]


def _emptiness(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    want_empty = rel.kind is Rel.EMPTY
    return [c for c in cands if (not contents(c, detections, ignore)) == want_empty]


# one function per relation kind: (relation, candidates, detections, subject, labels not counted, scores)
# -> the candidates that satisfy it, in the order it ranks them
RELATION_FILTERS = {
    Rel.LEFT_OF: _on_side,
    Rel.RIGHT_OF: _on_side,
    Rel.IN_FRONT_OF: _on_side,
    Rel.BEHIND: _on_side,
    Rel.NEXT_TO: _by_distance,
    Rel.FAR_FROM: _by_distance,
    Rel.MOST_ITEMS: _by_contents,
    Rel.FEWEST_ITEMS: _by_contents,
    Rel.MATCHES_COLOUR: _same_colour,
    Rel.FITS: _fitting,
    Rel.LOCATED_IN: _located,
    Rel.LOCATED_ON: _located,
    Rel.EMPTY: _emptiness,
    Rel.OCCUPIED: _emptiness,
    Rel.BETWEEN: _between,
    Rel.NOT_BETWEEN: _between,
}
assert set(RELATION_FILTERS) == set(Rel), "every relation kind needs a filter"


def _apply_relation(rel, cands, detections, subject, ignore, scores) -> list[dict[str, Any]]:
    return RELATION_FILTERS[rel.kind](rel, cands, detections, subject, ignore, scores)


def rests_on(obj: dict[str, Any], surface: dict[str, Any]) -> bool:
    """``obj`` rests on ``surface``: its bottom at the surface's top, its centre over the surface (or, when the
    surface is the smaller of the two, within 3 cm of its centre, as LIBERO's On)."""
    if obj["label"] == surface["label"]:
        return False
    top = surface["centroid_m"][2] + surface["extents_m"][2] / 2
    over = inside_footprint(obj, surface, margin_m=0.0) or (
        footprint_area(surface) < footprint_area(obj) and xy_distance(obj, surface) < 0.03
    )
    return over and top - 0.03 <= bottom_z(obj) <= top + 0.03


def placed(obj: dict[str, Any], dest: dict[str, Any], relation: str) -> bool:
    """The goal relation holds: ``in`` a container, ``on`` a surface (in counts as on for a dish), or beside
    ``dest`` on the table (``beside`` and the side relations: :func:`rests_beside`)."""
    if relation in PLACE_SIDES:
        return rests_beside(obj, dest, PLACE_SIDES[relation])
    if relation == "in":  # and down inside: an object perched on the rim is not in
        rim = dest["centroid_m"][2] + dest["extents_m"][2] / 2
        return is_in(obj, dest) and bottom_z(obj) <= rim - RIM_MARGIN_M
    return rests_on(obj, dest) or is_in(obj, dest)


# -- placing beside a reference ("put the cup to the left of the plate") ----------------------------

PLACE_SIDES = {"beside": None, **SIDE_RELATIONS}  # Place.relation -> side (None: any side)
BESIDE_GAP_M = 0.03  # the gap left between the two footprints when placing
BESIDE_MAX_GAP_M = 0.10  # farther apart than this (footprint to footprint) is no longer beside


def xy_radius(d: dict[str, Any]) -> float:
    """Half the longer side of the footprint: the object's reach from its centre whatever its yaw (metres)."""
    return max(d["extents_m"][0], d["extents_m"][1]) / 2


def rests_beside(obj: dict[str, Any], ref: dict[str, Any], side: str | None) -> bool:
    """``obj`` rests on the table next to ``ref`` (not on or in it, within :data:`BESIDE_MAX_GAP_M` of its
    footprint), on ``side`` of it when one is named."""
    if obj["label"] == ref["label"] or bottom_z(obj) > HELD_Z_M or is_in(obj, ref) or rests_on(obj, ref):
        return False
    gap = xy_distance(obj, ref) - xy_radius(obj) - xy_radius(ref)
    return gap <= BESIDE_MAX_GAP_M and (side is None or towards(side, obj, ref))


def point_beside(
    obj: dict[str, Any],
    ref: dict[str, Any],
    side: str | None,
    detections: list[dict[str, Any]],
    *,
    x_range=(0.3, 0.68),
    y_range=(-0.38, 0.38),
) -> tuple[float, float] | None:
    """A reachable table point for ``obj``'s centre on ``side`` of ``ref`` (any side for None), clear of
    the other detections, as close to ``ref`` as that allows; None when there is none."""
    r_obj = xy_radius(obj)
    base = xy_radius(ref) + r_obj + BESIDE_GAP_M
    others = [d for d in detections if d["label"] not in (obj["label"], ref["label"])]
    sides = [side] if side else list(SIDE_AXES)
    cx, cy = ref["centroid_m"][0], ref["centroid_m"][1]
    best, best_score = None, -math.inf
    for s in sides:
        ax, ay = SIDE_AXES[s]
        for extra in (0.0, 0.02, 0.04, 0.06):
            dist = base + extra
            for lateral in (0.0, 0.03, -0.03, 0.06, -0.06, 0.09, -0.09, 0.12, -0.12):
                if abs(lateral) > 0.8 * dist:  # well inside the side's 45-degree cone
                    continue
                x, y = cx + ax * dist - ay * lateral, cy + ay * dist + ax * lateral
                if not (x_range[0] <= x <= x_range[1] and y_range[0] <= y <= y_range[1]):
                    continue
                if math.hypot(dist, lateral) - xy_radius(ref) - r_obj > BESIDE_MAX_GAP_M - 0.02:
                    continue  # it would land too far off to count as beside
                clear = min((math.hypot(x - d["centroid_m"][0], y - d["centroid_m"][1]) - xy_radius(d) - r_obj
                             for d in others), default=1.0)  # fmt: skip
                if clear <= 0.01:
                    continue
                score = min(clear, 0.06) - 0.5 * extra - 0.3 * abs(lateral)
                if score > best_score:
                    best, best_score = (round(x, 3), round(y, 3)), score
    return best
