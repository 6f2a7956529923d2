"""`frontier`: a classical modular agent that sees pixels (depth and the pose sensor), learns nothing.

It reads `depth` at `image_size` = 64 (enough for 5 cm cells at room range, and cheaper to
render and map than 128) and `pose`. On the zs-18-4 val episodes (1000, the only ones it
was tuned on), online under grid motion: SR 99.9% / SPL 72.0 (L >= 5: 99.8 / 67.9), mean
10.5 actions, where `approach` scores 84.7 / 64.2 (73.6 / 51.2) on the same episodes
(`run_episodes(agent, specs_for(suite.episodes("val"), "val", suite.seed), mode="online",
max_steps=suite.eval_steps)` and `eval.metrics.compute_metrics`; 2-core dev VM,
2026-12-24). Its own cost is about 1.0 ms a step there (mapping and planning, rendering
aside; 1.1 ms with 128-pixel depth). `cirn-mj eval --suite zs-18-4 --agent frontier --mode
online --workers 2`: test classes 99.1 / 69.2, train classes 99.8 / 73.0 (approach: 84.8 /
62.5 and 89.0 / 67.6); SR 99-100% on the other five suites' test classes too.

The algorithm, per step and per episode (each slot of a batch keeps its own):

1. **Map.** A 2-D occupancy grid of `CELL` (5 cm) cells in the episode-start frame (x along
   the start heading, y to its left), `MAP_CELLS` on a side around the start. Every depth
   pixel is back-projected with the pinhole model (square image, 90-degree field of view, so
   f = (N/2)/tan 45 = N/2 pixels), pitched by the horizon the agent tracks from its own looks
   (0 or 30 degrees down), turned by the pose's heading and moved to the camera (1.5 m above
   the floor at the pose's x, y). Points between `OBSTACLE_LOW` and `OBSTACLE_HIGH` above the
   floor are obstacles (the agent's cylinder spans 0.05..1.55 m), points lower are floor and
   mark their cell free. Free space between the camera and what it sees is marked along
   rays: per 1.5-degree bearing bin the nearest obstacle point bounds it (the floor right in
   front of the camera is out of view at horizon 0, but nothing standing there would be: it
   would be the nearest thing its column sees). An obstacle cell stays one (the depth and,
   on the grid, the pose are exact), except under the agent itself, which stood there.
   A MoveAhead after which the pose is unchanged was blocked: that lattice edge is cut and
   an obstacle cell is put just past the agent's radius ahead.
2. **Plan on the action lattice.** Under grid motion the agent stands on the 0.25 m grid of
   the room; in the start frame that lattice is axis-aligned, or turned 45 degrees when the
   start heading is diagonal (told by the first move's length: 0.25 m along the room's axes,
   0.354 m across them). Nodes are lattice points whose cell is clear of obstacles grown by
   `INFLATE` (the agent's radius, a little less for the cells' rounding); an edge (one
   MoveAhead, axis or diagonal, both one action) is kept when three points along it are
   clear too. Breadth-first search from the agent (scipy.sparse.csgraph) gives action
   counts to every node; the first step of the path to the cheapest goal becomes a turn
   toward its direction (the shorter way round) or a MoveAhead.
3. **Explore (Yamauchi 1997).** Frontier cells are known-free cells beside unknown ones,
   grouped 8-connected; groups under `MIN_FRONTIER` cells are noise. Lattice nodes within
   one step of a frontier cell are goals; the agent heads for the nearest by path length
   (plus a small turn penalty). Standing on one, it turns toward the bearing sector (of 8)
   holding the most frontier cells near it. A frontier cell that stays one through
   `LOOK_LIMIT` views that had it in the field of view and close (occluded, or under
   furniture) is dropped. A chosen goal is kept until another is `GOAL_HYSTERESIS` actions
   cheaper (views shift frontiers a little; choosing afresh each step swings the agent).
   With no frontier left and the target not seen, the agent walks to the reachable node
   farthest from every pose it has stood at, so the step budget keeps buying new views.
4. **Go to the target.** Detections are read only for the target's class: its box and
   distance, as `approach` reads them. The nearest instance's box is projected with the
   depth (the nearest third of the depth pixels inside it) to a 3-D point in the start
   frame, averaged over its sightings (a sighting over `SAME_TARGET` away is another
   instance: it starts anew). Goals are the lattice nodes within horizontal reach of that
   point (1.5 m less a margin, less its height below the camera; the ring grows by
   `REACH_GROWTH` when no node in it is reachable, for wide targets); the agent paths
   there around the obstacles it has mapped (unknown cells allowed), then turns to face the
   point and looks down when it is more than `LOOK_DOWN_BELOW` degrees below the horizon.
   Done exactly when `rules.within_reach` holds for a detection of the target class, as
   `approach` does; a goal node where the target is in view but out of reach, or cannot be
   brought into view, is dropped. With no path on the map it aims at the point and walks,
   side-stepping a blocked move as `approach` does.

`act` (one episode, after `reset`) and `act_batch` (many slots; `first` marks the new
episodes) run the same per-slot code, so they act identically; nothing is random.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from cirn_mj.agents.heuristics import target_in_reach
from cirn_mj.render.sim import AGENT_RADIUS, CAMERA_HEIGHT, IMAGE_SIZE
from cirn_mj.spec.rules import (DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT,
                                SUCCESS_DISTANCE)

CELL = 0.05  # metres per map cell
MAP_CELLS = 336  # cells on a side: +-8.4 m around the start covers any room's diagonal (< 7.7 m)
HALF = MAP_CELLS // 2
STEP = 0.25  # metres between lattice nodes (the navigation grid)
OBSTACLE_LOW = 0.08  # metres above the floor: lower points are floor
OBSTACLE_HIGH = 1.6  # higher points are above the agent (its top is at 1.55 m)
INFLATE = 0.17  # metres obstacles grow by for the lattice's clearance test
MIN_FRONTIER = 4  # cells: smaller frontier groups are gaps between rays, not openings
LOOK_LIMIT = 3  # views that saw a frontier cell without resolving it, before it is dropped
LOOK_RANGE = 3.0  # metres: a frontier cell closer than this and in view counts as looked at
BEARING_BINS = 120  # free-space rays per image: 1.5-degree bins over +-90 degrees
REACH_MARGIN = 0.15  # metres kept inside the success distance when choosing target goals
REACH_GROWTH = (0.0, 0.4, 0.8)  # metres added to the target ring when no node in it is reachable
LOOK_DOWN_BELOW = 38.0  # degrees below the horizon beyond which the target needs LookDown
LOOK_UP_ABOVE = -10.0  # degrees (negative: above) beyond which LookDown's view misses it
TURN_PENALTY = 0.3  # actions per 45-degree turn added when ranking goals of equal path length
GOAL_HYSTERESIS = 1.0  # actions: a new goal must be this much cheaper than the kept one
SAME_TARGET = 0.6  # metres: sightings of the target this close are of one instance
MIN_NEW_VIEW = 0.5  # metres: the no-frontier fallback's goal is at least this far from any pose

# Lattice directions 0..7 (counter-clockwise, 45 degrees apart) as steps in lattice indices.
DIRS = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1]])


# --- camera geometry ---------------------------------------------------------------------

_RAYS: dict = {}


def camera_rays(n: int, horizon_deg: float) -> dict:
    """Per pixel of an n x n depth image at `horizon_deg` (down), per metre of depth: the
    forward (`ahead`), leftward (`left`) and upward (`up`) offsets from the camera in the
    agent's level frame; the bearing bin and the horizontal range factor (kept)."""
    key = (n, float(horizon_deg))
    if key not in _RAYS:
        f = (n / 2) / math.tan(math.radians(45.0))
        c = (np.arange(n) + 0.5 - n / 2) / f  # pixel centres, in units of depth
        xn, yn = np.meshgrid(c, c)  # right, down (rows top first)
        p = math.radians(horizon_deg)
        ahead = math.cos(p) - yn * math.sin(p)
        up = -math.sin(p) - yn * math.cos(p)
        left = -xn
        bearing = np.arctan2(left, ahead)
        bins = np.clip(((bearing + math.pi / 2) / math.pi * BEARING_BINS).astype(np.int64),
                       0, BEARING_BINS - 1)
        _RAYS[key] = {"ahead": ahead.ravel(), "left": left.ravel(), "up": up.ravel(),
                      "bin": bins.ravel(), "range": np.hypot(ahead, left).ravel()}
    return _RAYS[key]


def back_project(depth: np.ndarray, pose, horizon_deg: float, rows=None):
    """Start-frame x, y and height above the floor of depth pixels (all, or the flat indices
    `rows`), and whether each had a hit; with the bearing bins and horizontal ranges."""
    rays = camera_rays(depth.shape[0], horizon_deg)
    z = depth.ravel().astype(np.float64)
    pick = (lambda a: a) if rows is None else (lambda a: a[rows])
    z = pick(z)
    a, left = z * pick(rays["ahead"]), z * pick(rays["left"])
    cos_h, sin_h = math.cos(pose[2]), math.sin(pose[2])
    x = pose[0] + a * cos_h - left * sin_h
    y = pose[1] + a * sin_h + left * cos_h
    height = CAMERA_HEIGHT + z * pick(rays["up"])
    return x, y, height, z > 0, pick(rays["bin"]), z * pick(rays["range"])


def to_cells(x, y) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Map cell indices of start-frame points, and which fall inside the map."""
    ix = np.rint(np.asarray(x) / CELL).astype(np.int64) + HALF
    iy = np.rint(np.asarray(y) / CELL).astype(np.int64) + HALF
    inside = (ix >= 0) & (ix < MAP_CELLS) & (iy >= 0) & (iy < MAP_CELLS)
    return ix, iy, inside


def _disk(radius_cells: float) -> np.ndarray:
    r = int(math.ceil(radius_cells))
    yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
    return (xx * xx + yy * yy <= radius_cells * radius_cells).astype(np.uint8)


_BIN_ANGLES = (np.arange(BEARING_BINS) + 0.5) / BEARING_BINS * math.pi - math.pi / 2
_INFLATE_KERNEL = _disk(INFLATE / CELL)
_AGENT_KERNEL = _disk(0.15 / CELL)


class OccupancyMap:
    """Obstacle and free cells in the start frame (see the module docstring, step 1)."""

    def __init__(self):
        self.occupied = np.zeros((MAP_CELLS, MAP_CELLS), dtype=bool)
        self.free = np.zeros((MAP_CELLS, MAP_CELLS), dtype=bool)
        self.looked = np.zeros((MAP_CELLS, MAP_CELLS), dtype=np.uint8)  # views of a frontier cell
        self.lo = np.array([HALF, HALF])  # bounding box of the known cells (inclusive)
        self.hi = np.array([HALF, HALF])

    def integrate(self, depth: np.ndarray, pose, horizon_deg: float) -> None:
        """Add one view: obstacles, floor, and the free space along the rays."""
        x, y, height, hit, bins, reach = back_project(depth, pose, horizon_deg)
        obstacle = hit & (height > OBSTACLE_LOW) & (height < OBSTACLE_HIGH)
        floor = hit & (height <= OBSTACLE_LOW)
        # Per bearing bin, free space reaches the nearest obstacle, or the farthest floor seen.
        limit = np.full(BEARING_BINS, np.inf)
        np.minimum.at(limit, bins[obstacle], reach[obstacle])
        farthest = np.zeros(BEARING_BINS)
        np.maximum.at(farthest, bins[floor], reach[floor])
        limit = np.maximum(np.where(np.isinf(limit), farthest, limit) - CELL, 0.0)
        self._fill_free(pose, limit)
        self._mark(self.free, x[floor], y[floor])
        self._mark(self.occupied, x[obstacle], y[obstacle])
        self.clear_under(pose)

    def _fill_free(self, pose, limit: np.ndarray) -> None:
        """What the camera saw past is star-shaped around it: one polygon through each
        bearing bin's free reach, filled into the free cells (cv2 draws in (column, row)
        order, and 1/4-cell fixed point)."""
        angles = _BIN_ANGLES + pose[2]
        x = np.concatenate([[pose[0]], pose[0] + limit * np.cos(angles)])
        y = np.concatenate([[pose[1]], pose[1] + limit * np.sin(angles)])
        rows, cols = x / CELL + HALF, y / CELL + HALF
        polygon = np.rint(np.stack([cols, rows], axis=1) * 4).astype(np.int32)
        cv2.fillPoly(self.free.view(np.uint8), [polygon], 1, lineType=cv2.LINE_8, shift=2)
        self._mark(self.free, x[1:][limit > 0], y[1:][limit > 0])  # grows the known box

    def _mark(self, grid: np.ndarray, x, y) -> None:
        ix, iy, inside = to_cells(x, y)
        ix, iy = ix[inside], iy[inside]
        if len(ix):
            grid[ix, iy] = True
            self.lo = np.minimum(self.lo, [ix.min(), iy.min()])
            self.hi = np.maximum(self.hi, [ix.max(), iy.max()])

    def clear_under(self, pose) -> None:
        """The agent's own footprint is free: it stands there."""
        ix, iy, _ = to_cells(pose[0], pose[1])
        r = _AGENT_KERNEL.shape[0] // 2
        if not (r <= ix < MAP_CELLS - r and r <= iy < MAP_CELLS - r):
            return  # off the map (only drifting odometry could take it there)
        window = (slice(ix - r, ix + r + 1), slice(iy - r, iy + r + 1))
        self.occupied[window] &= ~_AGENT_KERNEL.astype(bool)
        self.free[window] |= _AGENT_KERNEL.astype(bool)

    def mark_obstacle(self, x: float, y: float) -> None:
        """An obstacle where no depth showed one (a blocked move's)."""
        self._mark(self.occupied, np.array([x]), np.array([y]))

    def window(self, margin: int = 6) -> tuple[slice, slice]:
        """The part of the map worth computing on: the known cells and a margin."""
        lo = np.maximum(self.lo - margin, 0)
        hi = np.minimum(self.hi + margin + 1, MAP_CELLS)
        return slice(int(lo[0]), int(hi[0])), slice(int(lo[1]), int(hi[1]))

    def layers(self) -> dict:
        """Over `window()`: obstacles grown by the agent's clearance, free and unknown cells."""
        win = self.window()
        occupied, free = self.occupied[win], self.free[win]
        grown = cv2.dilate(occupied.view(np.uint8), _INFLATE_KERNEL).astype(bool)
        return {"window": win, "origin": (win[0].start, win[1].start), "occupied": occupied,
                "grown": grown, "free": free & ~occupied, "unknown": ~(free | occupied)}

    def frontiers(self, layers: dict) -> np.ndarray:
        """Frontier cells over the window: known free beside unknown, in groups big enough,
        and not yet looked at too often without being resolved."""
        unknown = layers["unknown"].view(np.uint8)
        beside = cv2.dilate(unknown, np.ones((3, 3), np.uint8)).astype(bool)
        frontier = layers["free"] & beside & (self.looked[layers["window"]] < LOOK_LIMIT)
        count, labels, stats, _ = cv2.connectedComponentsWithStats(frontier.view(np.uint8),
                                                                    connectivity=8)
        small = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] < MIN_FRONTIER)
        if count > 1 and len(small):
            frontier &= ~np.isin(labels, small)
        return frontier

    def count_looks(self, frontier: np.ndarray, origin, pose) -> None:
        """Frontier cells in this view's field and close count one more look."""
        fx, fy = np.nonzero(frontier)
        if not len(fx):
            return
        dx = (fx + origin[0] - HALF) * CELL - pose[0]
        dy = (fy + origin[1] - HALF) * CELL - pose[1]
        bearing = np.angle(np.exp(1j * (np.arctan2(dy, dx) - pose[2])))
        near = np.hypot(dx, dy)
        seen = (np.abs(bearing) < math.radians(40)) & (near < LOOK_RANGE) & (near > 0.3)
        cells = (fx[seen] + origin[0], fy[seen] + origin[1])
        self.looked[cells] = np.minimum(self.looked[cells], 254) + 1


# --- the action lattice ------------------------------------------------------------------

def heading_index(heading: float) -> int:
    """The pose's heading as a multiple of 45 degrees (0..7, counter-clockwise)."""
    return int(round(heading / (math.pi / 4))) % 8


def turn_toward(k_now: int, k_want: int) -> int:
    """The turn that brings heading index `k_now` to `k_want` the shorter way (left on a tie)."""
    diff = (k_want - k_now) % 8
    return ROTATE_LEFT if diff <= 4 else ROTATE_RIGHT


class Lattice:
    """The nodes and moves of the 0.25 m grid over a map window (module docstring, step 2).
    `parity` 1 turns the lattice by 45 degrees in the start frame (a diagonal start)."""

    def __init__(self, layers: dict, parity: int, blocked, pose, known_only: bool):
        phi = parity * math.pi / 4
        self.parity = parity
        self.basis = STEP * np.array([[math.cos(phi), math.sin(phi)], [-math.sin(phi), math.cos(phi)]])
        self.layers = layers
        win = layers["window"]
        corners = np.array([[(a - HALF) * CELL, (b - HALF) * CELL]
                            for a in (win[0].start, win[0].stop) for b in (win[1].start, win[1].stop)])
        ij = corners @ np.linalg.inv(self.basis)
        self.lo = np.floor(ij.min(axis=0)).astype(int)
        hi = np.ceil(ij.max(axis=0)).astype(int)
        shape = tuple(hi - self.lo + 1)
        self.shape = shape
        ii, jj = np.meshgrid(np.arange(shape[0]) + self.lo[0], np.arange(shape[1]) + self.lo[1],
                             indexing="ij")
        self.xy = np.stack([ii, jj], axis=-1) @ self.basis  # node positions, start frame
        # Node positions in the window's cell units, for lookups by rounding.
        self.cells = self.xy / CELL + HALF - np.array(layers["origin"])
        at = np.rint(self.cells).astype(np.int64)
        inside = ((at >= 0) & (at < np.array(layers["grown"].shape))).all(axis=-1)
        self.valid = inside & ~self._sample(self.cells, layers["grown"])
        if known_only:
            self.valid &= self._sample(self.cells, layers["free"])
        self.agent = self.node_of(pose[0], pose[1])
        self.valid[self.agent] = True  # it stands there
        self.edges = self._edges(blocked)

    @staticmethod
    def _sample(cells: np.ndarray, grid: np.ndarray) -> np.ndarray:
        """`grid` at points given in window cell units (clipped to the window: callers
        look only at points inside it, or mask the others out)."""
        ix = np.clip(np.rint(cells[..., 0]).astype(np.int64), 0, grid.shape[0] - 1)
        iy = np.clip(np.rint(cells[..., 1]).astype(np.int64), 0, grid.shape[1] - 1)
        return grid[ix, iy]

    def node_of(self, x: float, y: float) -> tuple[int, int]:
        i, j = np.rint(np.array([x, y]) @ np.linalg.inv(self.basis)).astype(int) - self.lo
        return (int(np.clip(i, 0, self.shape[0] - 1)), int(np.clip(j, 0, self.shape[1] - 1)))

    def direction(self, k: int) -> int:
        """The lattice direction a relative heading index `k` moves along."""
        return (k - self.parity) % 8

    def _edges(self, blocked) -> np.ndarray:
        """(8, *shape) bool: the move from a node along each direction is clear. A move and
        its reverse sweep the same points, so four directions are sampled."""
        h, w = self.shape
        grown = self.layers["grown"]
        ok = np.zeros((8, h, w), dtype=bool)
        for d, (di, dj) in enumerate(DIRS[:4]):
            src = (slice(max(0, -di), h - max(0, di)), slice(max(0, -dj), w - max(0, dj)))
            dst = (slice(max(0, di), h - max(0, -di)), slice(max(0, dj), w - max(0, -dj)))
            clear = self.valid[src] & self.valid[dst]
            step = (DIRS[d] @ self.basis) / CELL
            for t in (0.25, 0.5, 0.75):  # both ends are valid nodes: these lie in the window
                clear &= ~self._sample(self.cells[src] + t * step, grown)
            ok[d][src] = clear
            ok[d + 4][dst] = clear
        for x, y, k in blocked:  # moves found blocked: cut both ways
            i, j = self.node_of(x, y)
            d = self.direction(k)
            ok[d, i, j] = False
            ni, nj = i + DIRS[d][0], j + DIRS[d][1]
            if 0 <= ni < h and 0 <= nj < w:
                ok[(d + 4) % 8, ni, nj] = False
        return ok

    def search(self):
        """Breadth-first from the agent (unweighted: an axis move and a diagonal one are one
        action each): moves to every node (inf: unreachable) and each node's predecessor."""
        h, w = self.shape
        n = h * w
        # The graph in CSR form straight from the edge table, node by node (no COO sort).
        present = self.edges.reshape(8, n).T  # (node, direction)
        targets = np.arange(n)[:, None] + (DIRS[:, 0] * w + DIRS[:, 1])[None, :]
        indptr = np.concatenate([[0], np.cumsum(present.sum(axis=1))])
        indices = targets[present]
        graph = csr_matrix((np.ones(len(indices)), indices, indptr), shape=(n, n))
        start = self.agent[0] * w + self.agent[1]
        dist, pred = dijkstra(graph, indices=start, unweighted=True, return_predecessors=True)
        return dist.reshape(h, w), pred

    def first_direction(self, pred: np.ndarray, goal: tuple[int, int]) -> int | None:
        """The lattice direction of the first move on the path to `goal` (None: at it)."""
        w = self.shape[1]
        node, start = goal[0] * w + goal[1], self.agent[0] * w + self.agent[1]
        if node == start:
            return None
        while pred[node] != start:
            node = pred[node]
        di, dj = node // w - self.agent[0], node % w - self.agent[1]
        return int(np.flatnonzero((DIRS[:, 0] == di) & (DIRS[:, 1] == dj))[0])


# --- one episode's policy ----------------------------------------------------------------

def target_point(depth: np.ndarray, box, pose, horizon_deg: float):
    """Start-frame (x, y, height) of a detection's box (pixels of the detection view),
    from the nearest third of the depth pixels inside it (the box holds background too);
    None when no pixel in it has depth."""
    n = depth.shape[0]
    s = n / IMAGE_SIZE
    x1, y1, x2, y2 = (float(v) for v in box)
    u0, v0 = min(int(x1 * s), n - 1), min(int(y1 * s), n - 1)
    u1, v1 = max(u0 + 1, min(int(math.ceil(x2 * s)), n)), max(v0 + 1, min(int(math.ceil(y2 * s)), n))
    rows = (np.arange(v0, v1)[:, None] * n + np.arange(u0, u1)[None, :]).ravel()
    x, y, height, hit, _, _ = back_project(depth, pose, horizon_deg, rows)
    if not hit.any():
        return None
    z = depth.ravel()[rows][hit]
    near = z <= np.quantile(z, 1 / 3)
    return (float(x[hit][near].mean()), float(y[hit][near].mean()), float(height[hit][near].mean()))


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class _Explorer:
    """One episode of `frontier`: its map and what it remembers between steps."""

    def __init__(self):
        self.map = OccupancyMap()
        self.horizon = 0.0  # episodes start level; the agent tracks its own looks
        self.parity: int | None = None  # 1: the start heading is diagonal to the room
        self.blocked: list[tuple[float, float, int]] = []  # (x, y, heading index) of blocked moves
        self.visited: list[tuple[float, float]] = []
        self.target: tuple[float, float, float] | None = None  # last seen target point
        self.failed: set[tuple[int, int]] = set()  # target goal nodes that did not give success
        self.last_action: int | None = None
        self.last_pose: np.ndarray | None = None
        self.goal_xy: tuple[float, float] | None = None  # the goal node chosen last
        self.goal: tuple[int, int] | None = None
        self.far_goal: tuple[float, float] | None = None  # the no-frontier fallback's goal
        self.sidestep: list[int] = []  # moves left of a side-step around an obstacle
        self.in_view = False  # the target class is detected in this view
        self.sightings = np.zeros(4)  # sum of x, y, height, and count of the target's points

    def act(self, obs: dict, row: int) -> int:
        pose = np.asarray(obs["pose"][row], dtype=np.float64)
        self._note_move(pose)
        self.map.integrate(np.asarray(obs["depth"][row]), pose, self.horizon)
        n = int(obs["count"][row])
        is_target = np.asarray(obs["class_id"][row, :n]) == int(obs["target"][row])
        self.in_view = bool(is_target.any())
        if self.in_view:
            distance = np.asarray(obs["distance"][row, :n])
            nearest = np.flatnonzero(is_target)[np.argmin(distance[is_target])]
            point = target_point(np.asarray(obs["depth"][row]), obs["boxes"][row, nearest], pose,
                                 self.horizon)
            if point is not None:
                self._fuse(point)
        in_reach = target_in_reach(obs["class_id"][row:row + 1], obs["distance"][row:row + 1],
                                    obs["count"][row:row + 1], obs["target"][row:row + 1])[0]
        action = DONE if in_reach else self._choose(pose)
        if action == LOOK_DOWN:
            self.horizon = 30.0
        elif action == LOOK_UP:
            self.horizon = 0.0
        self.last_action, self.last_pose = action, pose
        return action

    def _fuse(self, point) -> None:
        """The target point as the mean of its sightings (each view's box gives a slightly
        different one); a sighting far from them is another instance, nearer: start anew."""
        if self.target is not None and math.dist(point[:2], self.target[:2]) > SAME_TARGET:
            self.sightings[:] = 0
        self.sightings += (*point, 1.0)
        self.target = tuple(float(v) for v in self.sightings[:3] / self.sightings[3])

    def _note_move(self, pose: np.ndarray) -> None:
        """After a MoveAhead: blocked (the pose did not change), or the first move's length
        tells whether the start heading is along the room's axes."""
        self.visited.append((float(pose[0]), float(pose[1])))
        if self.last_action != MOVE_AHEAD:
            return
        last = self.last_pose
        k = heading_index(last[2])
        moved = math.hypot(pose[0] - last[0], pose[1] - last[1])
        if moved < 0.01:
            self.blocked.append((float(last[0]), float(last[1]), k))
            ahead = AGENT_RADIUS + CELL
            self.map.mark_obstacle(last[0] + ahead * math.cos(last[2]),
                                   last[1] + ahead * math.sin(last[2]))
        elif self.parity is None:
            self.parity = k % 2 if moved < 0.3 else (k + 1) % 2

    def _choose(self, pose: np.ndarray) -> int:
        layers = self.map.layers()
        k = heading_index(pose[2])
        if self.target is not None:
            action = self._go_to_target(layers, pose, k)
            if action is not None:
                return action
        if self.horizon > 0:  # exploring looks level: it sees farther
            return LOOK_UP
        return self._explore(layers, pose, k)

    def _lattice(self, layers, pose, known_only: bool) -> Lattice:
        return Lattice(layers, self.parity or 0, self.blocked, pose, known_only)

    def _best_goal(self, lat: Lattice, dist: np.ndarray, goals: np.ndarray, pose, k: int):
        """The goal node of fewest moves, plus a small penalty per turn toward it."""
        reachable = goals & np.isfinite(dist)
        if not reachable.any():
            return None
        gi, gj = np.nonzero(reachable)
        dx = lat.xy[gi, gj, 0] - pose[0]
        dy = lat.xy[gi, gj, 1] - pose[1]
        sector = np.rint(np.arctan2(dy, dx) / (math.pi / 4)).astype(int) % 8
        diff = (sector - k) % 8
        cost = dist[gi, gj] + TURN_PENALTY * np.minimum(diff, 8 - diff) * (dist[gi, gj] > 0)
        best = int(np.argmin(cost))
        if self.goal_xy is not None:
            self.goal = lat.node_of(*self.goal_xy)
            # Keep the goal chosen before unless another is clearly cheaper: views move
            # frontiers and target points a little, and choosing afresh each step swings.
            kept = np.flatnonzero((gi == self.goal[0]) & (gj == self.goal[1]))
            if len(kept) and cost[kept[0]] <= cost[best] + GOAL_HYSTERESIS:
                best = int(kept[0])
        self.goal_xy = tuple(lat.xy[gi[best], gj[best]])
        return int(gi[best]), int(gj[best])

    def _step_to(self, lat: Lattice, pred, goal, k: int) -> int | None:
        """MoveAhead or a turn along the path to `goal`; None when the agent is at it."""
        direction = lat.first_direction(pred, goal)
        if direction is None:
            return None
        want = (direction + lat.parity) % 8
        return MOVE_AHEAD if want == k else turn_toward(k, want)

    def _go_to_target(self, layers, pose, k: int) -> int | None:
        """Path to a node within reach of the remembered target point, then face it (module
        docstring, step 4); None when no such node is reachable on the map."""
        tx, ty, tz = self.target
        lat = self._lattice(layers, pose, known_only=False)
        dist, pred = lat.search()
        reach = math.sqrt(max(0.0, (SUCCESS_DISTANCE - REACH_MARGIN) ** 2 - (CAMERA_HEIGHT - tz) ** 2))
        away = np.hypot(lat.xy[..., 0] - tx, lat.xy[..., 1] - ty)
        open_nodes = lat.valid & ~self._failed_mask(lat)
        # The point is the middle of the target's near side; a wide target (blinds over a
        # bed) is in reach from farther than it, so the ring grows when nothing nearer is.
        for extra in REACH_GROWTH:
            goals = open_nodes & (away <= reach + extra)
            if (goals & np.isfinite(dist)).any():
                break
        while True:
            goal = self._best_goal(lat, dist, goals, pose, k)
            if goal is None:
                return self._aim(pose, k)
            action = self._step_to(lat, pred, goal, k)
            if action is not None:
                return action
            action = self._face(pose, k)
            if action is not None:
                return action
            # At the node, facing the point, and no success: try the next one.
            x, y = lat.xy[goal]
            self.failed.add((int(round(x * 100)), int(round(y * 100))))
            goals[goal] = False

    def _failed_mask(self, lat: Lattice) -> np.ndarray:
        mask = np.zeros(lat.shape, dtype=bool)
        for x, y in self.failed:
            mask[lat.node_of(x / 100, y / 100)] = True
        return mask

    def _face(self, pose, k: int) -> int | None:
        """At a goal node: a turn or a look that brings the target point into view; None
        when that cannot help (it is in view and out of reach, or the turn would undo the
        last one: the point sits on the edge between two headings)."""
        if self.in_view:  # in view and not in reach (else Done): the distance will not change here
            return None
        tx, ty, tz = self.target
        bearing = _wrap(math.atan2(ty - pose[1], tx - pose[0]) - pose[2])
        if abs(bearing) > math.pi / 8:
            turn = ROTATE_LEFT if bearing > 0 else ROTATE_RIGHT
            undo = {ROTATE_LEFT: ROTATE_RIGHT, ROTATE_RIGHT: ROTATE_LEFT}[turn]
            return None if self.last_action == undo else turn
        below = math.degrees(math.atan2(CAMERA_HEIGHT - tz, math.hypot(tx - pose[0], ty - pose[1])))
        if self.horizon == 0 and below > LOOK_DOWN_BELOW:
            return LOOK_DOWN
        if self.horizon > 0 and below < LOOK_UP_ABOVE:
            return LOOK_UP
        return None

    def _aim(self, pose, k: int) -> int:
        """No path on the map: turn toward the target point and walk at it."""
        if self.sidestep and not (self.last_action == MOVE_AHEAD and self._was_blocked(pose, k)):
            return self.sidestep.pop(0)
        self.sidestep = []
        tx, ty, _ = self.target
        bearing = _wrap(math.atan2(ty - pose[1], tx - pose[0]) - pose[2])
        if abs(bearing) > math.pi / 8:
            return ROTATE_LEFT if bearing > 0 else ROTATE_RIGHT
        if self._was_blocked(pose, k):  # straight at it is blocked: side-step as approach does
            self.sidestep = [MOVE_AHEAD, MOVE_AHEAD]
            return ROTATE_RIGHT
        return MOVE_AHEAD

    def _was_blocked(self, pose, k: int) -> bool:
        return any(abs(x - pose[0]) < 0.05 and abs(y - pose[1]) < 0.05 and kb == k
                   for x, y, kb in self.blocked)

    def _explore(self, layers, pose, k: int) -> int:
        """Toward the nearest frontier; standing at one, turn toward it (step 3)."""
        frontier = self.map.frontiers(layers)
        self.map.count_looks(frontier, layers["origin"], pose)
        lat = self._lattice(layers, pose, known_only=True)
        dist, pred = lat.search()
        goals = self._frontier_goals(lat, frontier, layers["origin"])
        goal = self._best_goal(lat, dist, goals, pose, k)
        if goal == lat.agent:
            turn = self._look_around(frontier, layers["origin"], pose)
            if turn is not None:
                return turn
            goals &= dist > 1  # what is left near here is not to be seen from here
            goal = self._best_goal(lat, dist, goals, pose, k)
        if goal is None:
            goal = self._farthest_from_visited(lat, dist)
        if goal is None or goal == lat.agent:
            return ROTATE_LEFT
        return self._step_to(lat, pred, goal, k)

    def _frontier_goals(self, lat: Lattice, frontier: np.ndarray, origin) -> np.ndarray:
        """Lattice nodes within one move of a frontier cell."""
        fx, fy = np.nonzero(frontier)
        mask = np.zeros(lat.shape, dtype=bool)
        if len(fx):
            xy = np.stack([(fx + origin[0] - HALF) * CELL, (fy + origin[1] - HALF) * CELL], axis=1)
            ij = np.rint(xy @ np.linalg.inv(lat.basis)).astype(int) - lat.lo
            inside = (ij[:, 0] >= 0) & (ij[:, 0] < lat.shape[0]) & (ij[:, 1] >= 0) & (ij[:, 1] < lat.shape[1])
            mask[ij[inside, 0], ij[inside, 1]] = True
            mask = cv2.dilate(mask.view(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
        return mask & lat.valid

    def _look_around(self, frontier: np.ndarray, origin, pose) -> int | None:
        """The turn toward the 45-degree sector (outside the current view) holding the most
        frontier cells within 2 m; None when none holds a group's worth."""
        fx, fy = np.nonzero(frontier)
        dx = (fx + origin[0] - HALF) * CELL - pose[0]
        dy = (fy + origin[1] - HALF) * CELL - pose[1]
        close = np.hypot(dx, dy) < 2.0
        bearing = np.arctan2(dy[close], dx[close]) - pose[2]
        sector = np.rint(bearing / (math.pi / 4)).astype(int) % 8
        counts = np.bincount(sector, minlength=8)
        counts[0] = 0
        # A turn begun goes on while its side holds frontier: choosing afresh each view
        # would swing back toward the edge of the view just left.
        side = {ROTATE_LEFT: counts[1:5].sum(), ROTATE_RIGHT: counts[4:].sum()}
        if side.get(self.last_action, 0) >= MIN_FRONTIER:
            return self.last_action
        best = int(np.argmax(counts))
        if counts[best] < MIN_FRONTIER:
            return None
        return ROTATE_LEFT if best <= 4 else ROTATE_RIGHT

    def _farthest_from_visited(self, lat: Lattice, dist: np.ndarray):
        """No frontier left, and the target not found: the reachable node farthest from
        every pose the agent has stood at (new viewpoints for small or hidden targets),
        kept until reached."""
        from scipy.ndimage import distance_transform_edt

        been = np.ones(lat.shape, dtype=bool)
        for x, y in self.visited:
            been[lat.node_of(x, y)] = False
        away = np.where(lat.valid & np.isfinite(dist), distance_transform_edt(been), 0.0)
        if self.far_goal is not None:
            node = lat.node_of(*self.far_goal)
            if away[node] > 0:
                return node
        best = np.unravel_index(int(np.argmax(away)), away.shape)
        if away[best] * STEP < MIN_NEW_VIEW:
            return None
        self.far_goal = tuple(lat.xy[best])
        return int(best[0]), int(best[1])


class FrontierAgent:
    """`frontier`: map from depth and pose, explore the nearest frontier, walk to the target
    once seen, Done within reach (see the module docstring)."""

    observations = ("depth", "pose")
    image_size = 64

    def __init__(self):
        self._slots: list[_Explorer] = [_Explorer()]

    def reset(self, task) -> None:
        self._slots = [_Explorer()]

    def act(self, observation: dict) -> int:
        batch = {k: np.asarray(observation[k])[None] for k in _KEYS}
        return self._slots[0].act(batch, 0)

    def act_batch(self, observations: dict, first: np.ndarray) -> np.ndarray:
        first = np.asarray(first, dtype=bool)
        if len(self._slots) != len(first):
            self._slots = [_Explorer() for _ in first]
        for i in np.flatnonzero(first):
            self._slots[i] = _Explorer()
        obs = {k: np.asarray(observations[k]) for k in _KEYS}
        # A slot whose last action was Done has no episode (Done always ends one) until
        # `first` says so: its row repeats a stale view, not worth mapping.
        return np.array([DONE if slot.last_action == DONE else slot.act(obs, i)
                         for i, slot in enumerate(self._slots)], dtype=np.int64)


_KEYS = ("count", "target", "class_id", "boxes", "distance", "depth", "pose")

__all__ = ["FrontierAgent", "Lattice", "OccupancyMap", "back_project", "target_point"]
