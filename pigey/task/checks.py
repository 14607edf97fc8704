"""Relational and geometric checks of a parsed scene: references, cycles, covers, stacks, the
table's edges and overlaps. Each failure is a :class:`~.schema.SceneError` naming the file, the YAML
path of the object (``scene.objects[2].pose``) and what to change.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from .geometry import bounds, cover_inside, effective_radius, xy_extent
from .predicates import COVER_KINDS
from .schema import OVERLAP_TOLERANCE_M, UNDER_CLEARANCE_M, ObjectSpec, SceneError, SceneSpec, did_you_mean

if TYPE_CHECKING:
    from .loader import Loader


class SceneChecker:
    """Relational and geometric checks of a parsed scene."""

    def __init__(self, loader: Loader, scene: SceneSpec, prefix: str):
        self.loader, self.scene, self.p = loader, scene, prefix
        self.index = {o.id: i for i, o in enumerate(scene.objects)}
        self.by_id = {o.id: o for o in scene.objects}

    def err(self, obj: ObjectSpec, sub: str, message: str) -> SceneError:
        return self.loader.err(f"{self.p}objects[{self.index[obj.id]}]{sub}", message)

    def run(self) -> None:
        ids = list(self.by_id)
        for obj in self.scene.objects:
            for key in ("on", "under"):
                target = getattr(obj, key)
                if target is not None and target not in self.by_id:
                    hint = did_you_mean(target, ids)
                    raise self.err(obj, f".pose.{key}", f"unknown object id {target!r}{hint}; ids: {', '.join(ids)}")
        self.check_cycles()
        self.check_covers()
        self.check_stacks()
        self.check_table()
        self.check_overlaps()

    def parent(self, obj: ObjectSpec) -> str | None:
        return obj.on or obj.under

    def check_cycles(self) -> None:
        for obj in self.scene.objects:
            chain = [obj.id]
            cur = self.parent(obj)
            while cur is not None:
                if cur in chain:
                    loop = " -> ".join([*chain[chain.index(cur) :], cur])
                    raise self.err(
                        obj, ".pose", f"'on'/'under' form a cycle: {loop}; one of them must rest on the table"
                    )
                chain.append(cur)
                cur = self.parent(self.by_id[cur])

    def check_covers(self) -> None:
        covered: dict[str, str] = {}
        for obj in self.scene.objects:
            if obj.under is None:
                continue
            cover = self.by_id[obj.under]
            if cover.kind not in COVER_KINDS:
                raise self.err(
                    obj,
                    ".pose.under",
                    f"{cover.id!r} is a {cover.kind}; only the upside-down {', '.join(sorted(COVER_KINDS))} kind can "
                    f"cover an object (use 'on' to put it on or in {cover.id!r})",
                )
            if cover.on is not None:
                raise self.err(obj, ".pose.under", f"cover {cover.id!r} must rest on the table, not on {cover.on!r}")
            if cover.id in covered:
                raise self.err(
                    obj, ".pose.under", f"{cover.id!r} already covers {covered[cover.id]!r}; a cover hides one object"
                )
            covered[cover.id] = obj.id
            inner_x, inner_y, roof = cover_inside(cover.kind, cover.size)
            ex, ey = xy_extent(obj.kind, obj.size, math.radians(obj.pose.yaw_deg))
            fits_xy = ex <= inner_x - UNDER_CLEARANCE_M and ey <= inner_y - UNDER_CLEARANCE_M
            if not fits_xy or obj.height_m > roof - UNDER_CLEARANCE_M:
                raise self.err(
                    obj,
                    ".pose",
                    f"{obj.id!r} ({obj.size} {obj.kind}, half extents {ex:.3f} x {ey:.3f} m, "
                    f"height {obj.height_m:.3f} m "
                    f"at yaw {obj.pose.yaw_deg:g} deg relative to the cover) does not fit under {cover.id!r} "
                    f"(inside {inner_x:.3f} x {inner_y:.3f} m, {roof:.3f} m high, {UNDER_CLEARANCE_M} m clearance); "
                    "try yaw_deg: 45 or a smaller size",
                )
        for obj in self.scene.objects:
            if obj.on is not None and obj.on in covered.values():
                raise self.err(obj, ".pose.on", f"{obj.on!r} is under a cover; nothing can be stacked on it")

    def fixed_xy(self, obj: ObjectSpec) -> tuple[float, float] | None:
        """The object's x, y if known before sampling (None: it depends on a region)."""
        if obj.region is not None:
            return None
        if obj.under is not None:
            return self.fixed_xy(self.by_id[obj.under])
        if obj.pose.x is not None:
            return obj.pose.x, obj.pose.y
        return self.fixed_xy(self.by_id[obj.on])

    def check_stacks(self) -> None:
        for obj in self.scene.objects:
            if obj.on is None or obj.pose.x is None:
                continue
            support = self.by_id[obj.on]
            base = self.fixed_xy(support)
            if base is None:
                raise self.err(
                    obj,
                    ".pose",
                    f"remove x and y: {support.id!r} is placed by a region, so {obj.id!r} is centred on it",
                )
            yaw = math.radians(support.pose.yaw_deg)
            dx, dy = obj.pose.x - base[0], obj.pose.y - base[1]
            lx, ly = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
            lo, hi = bounds(support.kind, support.size)
            if not (lo[0] <= lx <= hi[0] and lo[1] <= ly <= hi[1]):
                raise self.err(
                    obj,
                    ".pose",
                    f"({obj.pose.x}, {obj.pose.y}) is not over {support.id!r} at ({base[0]}, {base[1]}); "
                    f"omit x and y to centre it on {support.id!r}",
                )
        groups: dict[str, list[ObjectSpec]] = {}
        for obj in self.scene.objects:
            if obj.on is not None:
                groups.setdefault(obj.on, []).append(obj)
        for support, items in groups.items():
            positions = [(o, self.fixed_xy(o)) for o in items]
            self.pairwise_overlaps([(o, xy) for o, xy in positions if xy is not None], f"on {support!r}")
            if sum(1 for _, xy in positions if xy is None) > 1:
                o = [o for o, xy in positions if xy is None][1]
                raise self.err(
                    o,
                    ".pose",
                    f"several objects centred on {support!r} would overlap; "
                    "give the support a fixed pose and each object x, y",
                )

    def radius(self, obj: ObjectSpec) -> float:
        """Footprint radius; a cover's includes the object it hides."""
        return effective_radius(self.scene, obj)

    def resting(self) -> list[ObjectSpec]:
        """Objects on the table that take floor space (covered objects are inside their cover)."""
        return [o for o in self.scene.objects if o.on is None and o.under is None]

    def check_table(self) -> None:
        table = self.scene.table
        (x0, x1), (y0, y1) = table.x_range, table.y_range
        for obj in self.resting():
            r = self.radius(obj)
            if obj.region is None:
                if not table.contains_circle(obj.pose.x, obj.pose.y, r):
                    raise self.err(
                        obj,
                        ".pose",
                        f"{obj.id!r} at ({obj.pose.x}, {obj.pose.y}) with footprint radius {r:.3f} m is off the table "
                        f"(x {x0:.2f}..{x1:.2f}, y {y0:.2f}..{y1:.2f}); keep x in [{x0 + r:.3f}, {x1 - r:.3f}] and "
                        f"y in [{y0 + r:.3f}, {y1 - r:.3f}]",
                    )
                continue
            rx, ry = obj.region.x, obj.region.y
            if max(rx[0], x0 + r) > min(rx[1], x1 - r) or max(ry[0], y0 + r) > min(ry[1], y1 - r):
                raise self.err(
                    obj,
                    ".region",
                    f"no point of region x {list(rx)}, y {list(ry)} keeps {obj.id!r} (footprint radius {r:.3f} m) on "
                    f"the table; the centre must stay in x [{x0 + r:.3f}, {x1 - r:.3f}], "
                    f"y [{y0 + r:.3f}, {y1 - r:.3f}]",
                )

    def check_overlaps(self) -> None:
        fixed = [(o, (o.pose.x, o.pose.y)) for o in self.resting() if o.region is None]
        self.pairwise_overlaps(fixed, "on the table")

    def pairwise_overlaps(self, items: list[tuple[ObjectSpec, tuple[float, float]]], where: str) -> None:
        for i, (a, pa) in enumerate(items):
            for b, pb in items[:i]:
                overlap = self.radius(a) + self.radius(b) - math.dist(pa, pb)
                if overlap > OVERLAP_TOLERANCE_M:
                    raise self.err(
                        a,
                        ".pose",
                        f"{a.id!r} overlaps {b.id!r} {where} by {overlap * 1000:.0f} mm (footprint circles "
                        f"{self.radius(a):.3f} m and {self.radius(b):.3f} m, centres {math.dist(pa, pb):.3f} m apart); "
                        f"move them at least {overlap - OVERLAP_TOLERANCE_M + 0.001:.3f} m further apart",
                    )
