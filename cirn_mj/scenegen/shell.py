"""The first stages of a scene: footprint, walls with a door and windows, and style.

Room sizes are those typical of each room type (bathrooms small, living rooms large), in
multiples of 0.25 m so that the navigation grid meets the walls at the same offset in every
scene. The room's interior starts at (0, 0).
"""

from __future__ import annotations

import numpy as np

from cirn_mj.core.geometry import GRID
from cirn_mj.scenegen.spec import Footprint, Opening, Style, WallEdge

WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.5
DOOR_WIDTH = 0.9
DOOR_HEIGHT = 2.05
WINDOW_Z = (0.95, 2.0)

# (width range, depth range) in metres, and the chance of an L-shaped room.
ROOM_SIZES: dict[str, tuple[tuple[float, float], tuple[float, float], float]] = {
    "kitchen": ((3.25, 4.5), (3.0, 4.0), 0.3),
    "living_room": ((4.25, 5.75), (3.75, 5.0), 0.35),
    "bedroom": ((3.25, 4.5), (3.0, 4.0), 0.25),
    "bathroom": ((2.25, 3.0), (2.0, 2.75), 0.0),
}


def _grid_uniform(rng: np.random.Generator, lo: float, hi: float) -> float:
    steps = int(round((hi - lo) / GRID))
    return lo + GRID * int(rng.integers(steps + 1))


def footprint_stage(room_type: str, rng: np.random.Generator) -> Footprint:
    """A rectangle, or an L: the rectangle with one corner cut away."""
    (w0, w1), (d0, d1), p_l = ROOM_SIZES[room_type]
    w, d = _grid_uniform(rng, w0, w1), _grid_uniform(rng, d0, d1)
    if rng.random() >= p_l:
        return Footprint(((0.0, 0.0), (w, 0.0), (w, d), (0.0, d)))
    cw = _grid_uniform(rng, 1.0, max(1.0, round(w * 0.4 / GRID) * GRID))
    cd = _grid_uniform(rng, 1.0, max(1.0, round(d * 0.4 / GRID) * GRID))
    # The top-right corner is cut away; walls stay counter-clockwise.
    return Footprint(((0.0, 0.0), (w, 0.0), (w, d - cd), (w - cw, d - cd), (w - cw, d), (0.0, d)))


def walls_stage(footprint: Footprint, room_type: str, rng: np.random.Generator
                ) -> tuple[tuple[WallEdge, ...], tuple[Opening, ...]]:
    """One wall per footprint edge, a door on one of them and one or two windows."""
    pts = footprint.polygon
    walls = tuple(WallEdge(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts)))
    openings: list[Opening] = []
    door_edges = [i for i, w in enumerate(walls) if w.length >= DOOR_WIDTH + 0.8]
    door_edge = int(rng.choice(door_edges))
    length = walls[door_edge].length
    u0 = float(rng.uniform(0.3, length - DOOR_WIDTH - 0.3))
    u0 = round(u0, 2)
    openings.append(Opening("door", door_edge, u0, u0 + DOOR_WIDTH, 0.0, DOOR_HEIGHT))
    n_windows = 1 if room_type == "bathroom" else int(rng.integers(1, 3))
    window_edges = [i for i, w in enumerate(walls) if i != door_edge and w.length >= 1.6]
    rng.shuffle(window_edges)
    for edge in window_edges[:n_windows]:
        length = walls[edge].length
        width = round(float(rng.uniform(0.7, min(1.4, length - 0.8))), 2)
        a = round(float(rng.uniform(0.4, length - width - 0.4)), 2)
        openings.append(Opening("window", edge, a, a + width, *WINDOW_Z))
    return walls, tuple(openings)


FLOORS = (((0.55, 0.42, 0.3), (0.5, 0.38, 0.27)), ((0.8, 0.8, 0.78), (0.7, 0.7, 0.68)),
          ((0.42, 0.3, 0.22), (0.38, 0.27, 0.2)), ((0.9, 0.88, 0.84), (0.35, 0.35, 0.37)),
          ((0.62, 0.55, 0.45), (0.57, 0.5, 0.41)))
WALL_COLOURS = ((0.92, 0.9, 0.85), (0.85, 0.88, 0.9), (0.9, 0.85, 0.78), (0.8, 0.85, 0.8),
                (0.95, 0.95, 0.95), (0.88, 0.82, 0.84))


def style_stage(room_type: str, rng: np.random.Generator) -> Style:
    """Floor and wall colours; bathrooms and kitchens get tiles (a checker floor)."""
    floor = FLOORS[int(rng.integers(len(FLOORS)))]
    wall = WALL_COLOURS[int(rng.integers(len(WALL_COLOURS)))]
    checker = room_type in ("kitchen", "bathroom") and bool(rng.random() < 0.7)
    door = ((0.55, 0.38, 0.22), (0.9, 0.9, 0.88), (0.4, 0.28, 0.18))[int(rng.integers(3))]
    return Style(floor[0], floor[1], checker, wall, door)
