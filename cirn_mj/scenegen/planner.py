"""Where things go: the bookkeeping that keeps fixtures, wall items and small objects apart.

A `RoomPlanner` holds what is already placed and answers "does this fit here?" with simple
exact geometry (axis-aligned rectangles on the floor, spans along each wall, boxes in space).
The recipes in `furnish.py` decide *what* to place; this module decides *whether it fits*.
Fixture yaws are multiples of 90 degrees (walls are axis-aligned), so their footprints and
surfaces stay axis-aligned rectangles.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from cirn_mj.scenegen.spec import ObjectModel, Placement, SceneLayout, Surface, yaw_quat

Rect = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax


class PlacementError(RuntimeError):
    """A recipe could not place something it needs; the pipeline retries with a new draw."""


def rotated_bounds(model: ObjectModel, pos, yaw: float) -> np.ndarray:
    """The world AABB (xmin, ymin, zmin, xmax, ymax, zmax) of `model` placed at pos, yaw."""
    b = model.bounds
    corners = np.array([[x, y] for x in (b[0], b[3]) for y in (b[1], b[4])])
    c, s = math.cos(yaw), math.sin(yaw)
    xy = corners @ np.array([[c, s], [-s, c]]) + np.asarray(pos[:2])
    return np.array([*xy.min(axis=0), pos[2] + b[2], *xy.max(axis=0), pos[2] + b[5]])


def _overlap(a: Rect, b: Rect, margin: float = 0.0) -> bool:
    return (a[0] < b[2] + margin and b[0] < a[2] + margin
            and a[1] < b[3] + margin and b[1] < a[3] + margin)


@dataclass
class WorldSurface:
    """A support surface in world coordinates, and the small objects already on it."""

    owner: str
    rect: Rect
    z: float
    clearance: float
    taken: list[Rect]


class RoomPlanner:
    def __init__(self, layout: SceneLayout, room_type: str):
        self.layout = layout
        self.room_type = room_type
        self.placements: list[Placement] = []
        self.floor_rects: dict[str, Rect] = {}  # floor footprint of every fixture
        self.reserved: list[Rect] = []  # kept clear of fixtures (in front of the door)
        self.wall_spans: dict[int, list[tuple[float, float, float, float]]] = {}
        self.surfaces: list[WorldSurface] = []
        self.wall_of: dict[str, tuple[int, float]] = {}  # fixture name -> (wall edge, u)
        self._boxes: dict[str, np.ndarray] = {}  # placement name -> its world AABB, once
        self._counts: Counter[str] = Counter()
        for o in layout.openings:
            self.wall_spans.setdefault(o.edge, []).append((o.u0 - 0.05, o.u1 + 0.05, o.z0, o.z1))
            if o.kind == "door":
                wall = layout.walls[o.edge]
                a, b = wall.point(o.u0 - 0.1, 0.0), wall.point(o.u1 + 0.1, 1.0)
                self.reserved.append((min(a[0], b[0]), min(a[1], b[1]),
                                      max(a[0], b[0]), max(a[1], b[1])))

    # --- naming and records -------------------------------------------------------------
    def _name(self, cls: str) -> str:
        name = f"{cls}_{self._counts[cls]}"
        self._counts[cls] += 1
        return name

    def record(self, model: ObjectModel, pos, yaw: float, kind: str, support: str) -> Placement:
        pos = tuple(round(float(v), 4) for v in pos)
        placement = Placement(self._name(model.cls), model, pos, yaw_quat(yaw), kind, support)
        self.placements.append(placement)
        for s in model.surfaces:
            self.surfaces.append(self._world_surface(placement.name, s, pos, yaw))
        return placement

    @staticmethod
    def _world_surface(owner: str, s: Surface, pos, yaw: float) -> WorldSurface:
        c, sn = math.cos(yaw), math.sin(yaw)
        pts = [(pos[0] + x * c - y * sn, pos[1] + x * sn + y * c)
               for x in (s.xmin, s.xmax) for y in (s.ymin, s.ymax)]
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        return WorldSurface(owner, (min(xs), min(ys), max(xs), max(ys)), pos[2] + s.z,
                            s.clearance, [])

    def classes(self) -> set[str]:
        return {p.cls for p in self.placements}

    # --- floor fixtures -----------------------------------------------------------------
    def _inside_room(self, rect: Rect) -> bool:
        fp = self.layout.footprint
        corners = [(rect[0], rect[1]), (rect[2], rect[1]), (rect[0], rect[3]), (rect[2], rect[3])]
        if not all(fp.contains(x, y) for x, y in corners):
            return False
        # An axis-aligned polygon's reflex corner may poke into a rectangle whose corners
        # are all inside; no vertex strictly inside means the rectangle is inside.
        return not any(rect[0] < x < rect[2] and rect[1] < y < rect[3] for x, y in fp.polygon)

    def floor_free(self, rect: Rect, margin: float = 0.0, ignore=()) -> bool:
        if not self._inside_room(rect):
            return False
        if any(_overlap(rect, r) for r in self.reserved):
            return False
        return not any(_overlap(rect, r, margin) for n, r in self.floor_rects.items() if n not in ignore)

    def place_fixture(self, model: ObjectModel, pos, yaw: float, margin: float = 0.0,
                      ignore=(), edge: int | None = None, u: float | None = None) -> Placement | None:
        """Stand `model` on the floor at pos/yaw if it fits; fixtures against a wall also
        claim their span of that wall, so wall items and windows keep clear of them."""
        aabb = rotated_bounds(model, (*pos[:2], 0.0), yaw)
        rect = (aabb[0], aabb[1], aabb[3], aabb[4])
        if not self.floor_free(rect, margin, ignore):
            return None
        span = None
        if edge is not None:
            span = (u + model.bounds[0], u + model.bounds[3], 0.0, model.height)
            if any(self._span_overlap(span, s) for s in self.wall_spans.get(edge, [])):
                return None
        placement = self.record(model, (pos[0], pos[1], 0.0), yaw, "fixture", "floor")
        self.floor_rects[placement.name] = rect
        if span is not None:
            self.wall_spans.setdefault(edge, []).append(span)
        return placement

    @staticmethod
    def _span_overlap(a, b) -> bool:
        return a[0] < b[1] and b[0] < a[1] and a[2] < b[3] and b[2] < a[3]

    def against_wall(self, model: ObjectModel, edge: int, u: float, gap: float = 0.01
                     ) -> Placement | None:
        """`model` with its back to wall `edge`, its centre `u` metres along it."""
        wall = self.layout.walls[edge]
        if u + model.bounds[0] < 0 or u + model.bounds[3] > wall.length:
            return None
        x, y = wall.point(u, -model.bounds[1] + gap)
        placed = self.place_fixture(model, (x, y), wall.yaw, edge=edge, u=u)
        if placed is not None:
            self.wall_of[placed.name] = (edge, u)
        return placed

    def scan_wall(self, model: ObjectModel, edge: int, u_start: float = 0.0, step: float = 0.05
                  ) -> Placement | None:
        """The first fit along wall `edge` from `u_start` on: how a run of counters is built."""
        wall = self.layout.walls[edge]
        u = u_start - model.bounds[0]
        while u + model.bounds[3] <= wall.length + 1e-9:
            placed = self.against_wall(model, edge, u)
            if placed is not None:
                return placed
            u += step
        return None

    def anywhere_on_walls(self, model: ObjectModel, rng: np.random.Generator, tries: int = 60,
                          edges=None) -> Placement | None:
        edges = list(range(len(self.layout.walls))) if edges is None else list(edges)
        lengths = np.array([self.layout.walls[e].length for e in edges])
        for _ in range(tries):
            edge = edges[int(rng.choice(len(edges), p=lengths / lengths.sum()))]
            length = self.layout.walls[edge].length
            lo, hi = -model.bounds[0], length - model.bounds[3]
            if hi <= lo:
                continue
            placed = self.against_wall(model, edge, float(rng.uniform(lo, hi)))
            if placed is not None:
                return placed
        return None

    def in_the_open(self, model: ObjectModel, rng: np.random.Generator, margin: float = 0.5,
                    tries: int = 80) -> Placement | None:
        """Free-standing, with room to walk around it."""
        x0, y0, x1, y1 = self.layout.footprint.bounds
        for _ in range(tries):
            yaw = math.pi / 2 * int(rng.integers(4))
            pos = (float(rng.uniform(x0 + 0.6, x1 - 0.6)), float(rng.uniform(y0 + 0.6, y1 - 0.6)))
            placed = self.place_fixture(model, pos, yaw, margin=margin)
            if placed is not None:
                return placed
        return None

    # --- wall items -----------------------------------------------------------------------
    def on_wall(self, model: ObjectModel, edge: int, u: float, z: float, kind: str = "wall",
                support: str = "wall") -> Placement | None:
        """Hang `model` (back at local y = 0) on wall `edge` at `u` along it, bottom at `z`."""
        wall = self.layout.walls[edge]
        span = (u + model.bounds[0], u + model.bounds[3], z + model.bounds[2], z + model.bounds[5])
        if span[0] < 0.05 or span[1] > wall.length - 0.05 or span[3] > 2.45:
            return None
        if any(self._span_overlap(span, s) for s in self.wall_spans.get(edge, [])):
            return None
        x, y = wall.point(u, 0.0)
        self.wall_spans.setdefault(edge, []).append(span)
        placed = self.record(model, (x, y, z), wall.yaw, kind, support)
        self.wall_of[placed.name] = (edge, u)
        return placed

    def on_wall_anywhere(self, model: ObjectModel, rng: np.random.Generator, z_range,
                         tries: int = 60, edges=None) -> Placement | None:
        edges = list(range(len(self.layout.walls))) if edges is None else list(edges)
        for _ in range(tries):
            edge = edges[int(rng.integers(len(edges)))]
            length = self.layout.walls[edge].length
            lo, hi = -model.bounds[0] + 0.05, length - model.bounds[3] - 0.05
            if hi <= lo:
                continue
            placed = self.on_wall(model, edge, float(rng.uniform(lo, hi)),
                                  float(rng.uniform(*z_range)))
            if placed is not None:
                return placed
        return None

    def hang_on(self, model: ObjectModel, holder: Placement, dz: float) -> Placement:
        """An item hanging on another (a towel on its holder): same frame, raised by dz."""
        x, y, z = holder.pos
        return self.record(model, (x, y, z + dz), holder.yaw, "wall", holder.name)

    # --- small objects ----------------------------------------------------------------------
    def on_surface(self, model: ObjectModel, rng: np.random.Generator, owners=None,
                   tries: int = 40, yaw: float | None = None) -> Placement | None:
        """Put `model` down (to be dropped by the settling stage) on a free spot of a
        surface owned by one of `owners` (class names or instance names; None = any),
        turned by `yaw` (a random turn when None)."""
        candidates = [s for s in self.surfaces if owners is None
                      or s.owner in owners or s.owner.rsplit("_", 1)[0] in owners]
        candidates = [s for s in candidates if s.clearance >= model.height]
        if not candidates:
            return None
        areas = np.array([(s.rect[2] - s.rect[0]) * (s.rect[3] - s.rect[1]) for s in candidates])
        for _ in range(tries):
            surface = candidates[int(rng.choice(len(candidates), p=areas / areas.sum()))]
            turn = float(rng.uniform(0.0, 2 * math.pi)) if yaw is None else yaw
            r = surface.rect
            aabb0 = rotated_bounds(model, (0.0, 0.0, 0.0), turn)
            lo_x, hi_x = r[0] - aabb0[0], r[2] - aabb0[3]
            lo_y, hi_y = r[1] - aabb0[1], r[3] - aabb0[4]
            if hi_x < lo_x or hi_y < lo_y:
                continue
            x, y = float(rng.uniform(lo_x, hi_x)), float(rng.uniform(lo_y, hi_y))
            z = surface.z - model.bounds[2] + 0.002
            aabb = rotated_bounds(model, (x, y, z), turn)
            rect = (aabb[0], aabb[1], aabb[3], aabb[4])
            if any(_overlap(rect, t, 0.015) for t in surface.taken):
                continue
            if self._hits_other(aabb, surface.owner):
                continue
            surface.taken.append(rect)
            return self.record(model, (x, y, z), turn, "small", surface.owner)
        return None

    def _hits_other(self, aabb: np.ndarray, support: str) -> bool:
        """Would a small object at `aabb` pass through a fixture or wall item other than its
        support? (Small objects on other surfaces are kept apart by `taken`.)"""
        for p in self.placements:
            if p.name == support or p.kind == "small":
                continue
            other = self._boxes.get(p.name)
            if other is None:  # placements never move here: each box is made once
                other = self._boxes[p.name] = rotated_bounds(p.model, p.pos, p.yaw)
            if all(aabb[i] < other[i + 3] and other[i] < aabb[i + 3] for i in range(3)):
                return True
        return False
