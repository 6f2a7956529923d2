"""The navigation graph: grid states, MoveAhead edges decided by MuJoCo collisions,
visibility of every instance from every state, and shortest paths to the nearest goal.

States are `(cell, heading, horizon)`: cells are free points of a 0.25 m grid (x and y
multiples of 0.25), headings 8 steps of 45 degrees counter-clockwise from +x, horizons
0 and 30 degrees down. State index = `cell * 16 + heading * 2 + horizon`.

A cell is free when the agent's collision cylinder standing there touches no scene geom,
as MuJoCo's own collision detection says; a MoveAhead edge also checks the swept path
(the cylinder at points at most `SWEEP_STEP` apart along the move). The graph keeps the
cells connected by moves to the largest group of free cells: the agent never starts
where it could not walk to the rest of the room.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from cirn_mj.core.errors import unknown
from cirn_mj.core.geometry import GRID, points_in_polygon
from cirn_mj.render.sim import AGENT_GEOM, AGENT_JOINTS, compile_with_agent
from cirn_mj.spec.rules import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT
from cirn_mj.world.scene import Scene

HEADINGS = 8
HORIZONS = (0.0, 30.0)
STATES_PER_CELL = HEADINGS * len(HORIZONS)
SWEEP_STEP = 0.05  # metres between collision checks along a move

UNREACHABLE = -1

# Where episodes may start (always at horizon 0, with the target reachable). "paper": any
# such state, as the released code drew starts (no visibility check), so an episode may
# begin with the target in view (L = 1, a Done succeeds at once). "not-visible": only
# states from which the target is not yet visible (L >= 2).
START_RULES = ("paper", "not-visible")
DEFAULT_START_RULE = "paper"


def check_start_rule(rule: str) -> str:
    if rule not in START_RULES:
        raise unknown("start rule", rule, START_RULES)
    return rule


def heading_step(heading: int) -> tuple[int, int]:
    """Grid offset of one MoveAhead at `heading` (0..7): at 45 degrees both axes change."""
    angle = math.radians(45.0 * heading)
    return int(round(math.cos(angle))), int(round(math.sin(angle)))


class CollisionChecker:
    """Whether the agent's cylinder at (x, y) touches any scene geom, by MuJoCo."""

    def __init__(self, scene: Scene, model: mujoco.MjModel | None = None):
        self.model = model if model is not None else compile_with_agent(scene)
        self.data = mujoco.MjData(self.model)
        self._qx = self.model.jnt_qposadr[self.model.joint(AGENT_JOINTS[0]).id]
        self._qy = self.model.jnt_qposadr[self.model.joint(AGENT_JOINTS[1]).id]
        self._geom = self.model.geom(AGENT_GEOM).id
        self._qpos = self.data.qpos  # a view of the data's buffer, made once (not per check)
        self._cache: dict[tuple[int, int], bool] = {}

    def collides(self, x: float, y: float) -> bool:
        """`touches`, remembered at millimetre keys: the graph's sweep points repeat."""
        key = (round(x * 1000), round(y * 1000))
        hit = self._cache.get(key)
        if hit is None:
            hit = self._cache[key] = self.touches(x, y)
        return hit

    def touches(self, x: float, y: float) -> bool:
        """Whether the cylinder at exactly (x, y) overlaps a scene geom (continuous poses)."""
        d = self.data
        self._qpos[self._qx], self._qpos[self._qy] = x, y
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_collision(self.model, d)
        if d.ncon == 0:  # most sweep points: nothing to look through
            return False
        contacts = d.contact[: d.ncon]
        touching = ((contacts.geom1 == self._geom) | (contacts.geom2 == self._geom)) \
            & (contacts.dist < 0)
        return bool(np.any(touching))

    def path_free(self, a: tuple[float, float], b: tuple[float, float]) -> bool:
        """Whether the cylinder touches nothing at points at most `SWEEP_STEP` apart from
        `a` to `b` (both included, from `a` on; the first touch ends the sweep)."""
        n = max(1, math.ceil(math.dist(a, b) / SWEEP_STEP))
        ax, ay, dx, dy = a[0], a[1], b[0] - a[0], b[1] - a[1]
        for t in range(n + 1):
            if self.collides(ax + dx * t / n, ay + dy * t / n):
                return False
        return True


@dataclass
class NavGraph:
    """Cells, transitions and visibility of one scene (see the module docstring)."""

    cells: np.ndarray  # (n_cells, 2) int32 grid indices (i, j): x = i * GRID, y = j * GRID
    next_state: np.ndarray  # (n_states, 5) int32: the state after actions 0..4
    visible: np.ndarray  # (n_states, n_instances) bool: the success rule's "visible"
    instance_class: np.ndarray  # (n_instances,) int32 class id of each instance

    @property
    def n_states(self) -> int:
        return len(self.next_state)

    @property
    def n_cells(self) -> int:
        return len(self.cells)

    # --- states <-> poses ---------------------------------------------------------------
    @staticmethod
    def state_of(cell: int, heading: int, horizon: int) -> int:
        return cell * STATES_PER_CELL + heading * len(HORIZONS) + horizon

    @staticmethod
    def split_state(state: int) -> tuple[int, int, int]:
        cell, rest = divmod(int(state), STATES_PER_CELL)
        heading, horizon = divmod(rest, len(HORIZONS))
        return cell, heading, horizon

    def pose_of(self, state: int) -> tuple[float, float, float, float]:
        """(x, y, heading degrees, horizon degrees) of a state."""
        cell, heading, horizon = self.split_state(state)
        i, j = self.cells[cell]
        return float(i * GRID), float(j * GRID), 45.0 * heading, HORIZONS[horizon]

    def cell_at(self, x: float, y: float) -> int | None:
        i, j = x / GRID, y / GRID
        if abs(i - round(i)) > 1e-6 or abs(j - round(j)) > 1e-6:
            return None
        hit = np.flatnonzero((self.cells[:, 0] == round(i)) & (self.cells[:, 1] == round(j)))
        return int(hit[0]) if len(hit) else None

    def state_at(self, x: float, y: float, heading_deg: float, horizon_deg: float) -> int | None:
        """The state of a pose on the grid, or None when the pose is not one."""
        cell = self.cell_at(x, y)
        k = heading_deg / 45.0
        if cell is None or abs(k - round(k)) > 1e-6 or horizon_deg not in HORIZONS:
            return None
        return self.state_of(cell, int(round(k)) % HEADINGS, HORIZONS.index(horizon_deg))

    def nearest_state(self, x: float, y: float, heading_deg: float, horizon_deg: float) -> int:
        """The graph state closest to a continuous pose: the nearest free cell, the nearest
        of the headings and of the horizons (continuous motion reads goal distances here)."""
        metres = self._cell_metres
        d2 = (metres[:, 0] - x) ** 2 + (metres[:, 1] - y) ** 2
        heading = int(round(heading_deg / 45.0)) % HEADINGS
        horizon = int(np.argmin([abs(h - horizon_deg) for h in HORIZONS]))
        return self.state_of(int(np.argmin(d2)), heading, horizon)

    @functools.cached_property
    def _cell_metres(self) -> np.ndarray:
        """(n_cells, 2) each cell's x, y in metres (`nearest_state` reads it every physics
        action; the graph's cells never change)."""
        return self.cells * GRID

    def cell_xy(self, states) -> np.ndarray:
        """(n, 2) metres: the position of each state's cell."""
        return self.cells[np.asarray(states, dtype=np.intp) // STATES_PER_CELL] * GRID

    # --- goals and shortest paths -------------------------------------------------------
    def goal_states(self, class_id: int) -> np.ndarray:
        """(n_states,) bool: where Done would succeed for class `class_id`."""
        instances = self.instance_class == class_id
        return self.visible[:, instances].any(axis=1)

    def distances_to(self, goal: np.ndarray) -> np.ndarray:
        """Fewest actions (without the final Done) from each state to a goal state;
        UNREACHABLE where none can be reached. Breadth-first from the goals backwards."""
        dist = np.full(self.n_states, UNREACHABLE, dtype=np.int32)
        dist[goal] = 0
        frontier = goal.copy()
        level = 0
        while frontier.any():
            level += 1
            reaches = frontier[self.next_state].any(axis=1) & (dist == UNREACHABLE)
            dist[reaches] = level
            frontier = reaches
        return dist

    def metres_to(self, goal: np.ndarray) -> np.ndarray:
        """(n_states,) the geodesic distance in metres from each state's cell to the nearest
        cell with a goal state, walking the graph's moves (0.25 m, diagonals 0.354 m);
        inf where none can be reached. Habitat's SPL reads it for L (`path_metres` for P)."""
        import heapq

        n = self.n_cells
        goal_cell = goal.reshape(n, STATES_PER_CELL).any(axis=1)
        horizon0 = self.next_state[::len(HORIZONS), MOVE_AHEAD].reshape(n, HEADINGS) // STATES_PER_CELL
        step = np.array([GRID * math.hypot(*heading_step(h)) for h in range(HEADINGS)])
        metres = np.full(n, np.inf)
        metres[goal_cell] = 0.0
        heap = [(0.0, int(c)) for c in np.flatnonzero(goal_cell)]
        while heap:  # moves are symmetric (a free sweep is free both ways): search from the goals
            d, cell = heapq.heappop(heap)
            if d > metres[cell]:
                continue
            for h in range(HEADINGS):
                other = int(horizon0[cell, h])
                if other != cell and d + step[h] < metres[other]:
                    metres[other] = d + step[h]
                    heapq.heappush(heap, (metres[other], other))
        return np.repeat(metres, STATES_PER_CELL)

    def path_metres(self, states) -> float:
        """Metres walked along a sequence of states (their cells' positions)."""
        xy = self.cell_xy(states)
        return float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(xy) > 1 else 0.0

    def start_states(self, dist: np.ndarray, rule: str = DEFAULT_START_RULE) -> np.ndarray:
        """Where episodes may start, given goal distances: horizon 0 and the goal reachable;
        with rule "not-visible" also not already in view (see `START_RULES`). The env, the
        sampler and the vector env all draw from this."""
        horizon0 = np.arange(self.n_states) % len(HORIZONS) == 0
        nearest = 0 if check_start_rule(rule) == "paper" else 1
        return np.flatnonzero((dist >= nearest) & horizon0)

    def shortest_path(self, start: int, dist: np.ndarray) -> list[int]:
        """Actions from `start` to the nearest goal, ending with Done; [] if unreachable.
        Ties go to the first action in ACTIONS order, so the path is deterministic."""
        if dist[start] == UNREACHABLE:
            return []
        path, state = [], int(start)
        while dist[state] > 0:
            for action in range(DONE):
                nxt = int(self.next_state[state, action])
                if dist[nxt] == dist[state] - 1:
                    path.append(action)
                    state = nxt
                    break
        return path + [DONE]


def build_transitions(scene: Scene, model: mujoco.MjModel | None = None
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Free cells (largest move-connected group) and the (n_states, 5) transition table.
    `model`: the scene compiled with the agent (`compile_with_agent`), when the caller has it."""
    checker = CollisionChecker(scene, model)
    x0, y0, x1, y1 = scene.bounds
    i, j = np.meshgrid(np.arange(math.ceil(x0 / GRID), math.floor(x1 / GRID) + 1),
                       np.arange(math.ceil(y0 / GRID), math.floor(y1 / GRID) + 1), indexing="ij")
    inside = points_in_polygon(i * GRID, j * GRID, scene.footprint)
    candidates = [(int(a), int(b)) for a, b in zip(i[inside], j[inside])]
    free = [c for c in candidates if not checker.collides(c[0] * GRID, c[1] * GRID)]
    free_set = set(free)
    steps = [heading_step(h) for h in range(HEADINGS)]
    moves: dict[tuple[int, int], list[tuple[int, int] | None]] = {}
    for c in free:
        row = []
        for di, dj in steps:
            n = (c[0] + di, c[1] + dj)
            ok = n in free_set and checker.path_free((c[0] * GRID, c[1] * GRID),
                                                     (n[0] * GRID, n[1] * GRID))
            row.append(n if ok else None)
        moves[c] = row
    # Keep the largest group of cells connected by moves.
    best: list[tuple[int, int]] = []
    seen: set[tuple[int, int]] = set()
    for c in free:
        if c in seen:
            continue
        group, stack = [], [c]
        seen.add(c)
        while stack:
            cur = stack.pop()
            group.append(cur)
            for n in moves[cur]:
                if n is not None and n not in seen:
                    seen.add(n)
                    stack.append(n)
        if len(group) > len(best):
            best = group
    cells = sorted(best)
    index = {c: k for k, c in enumerate(cells)}
    # The table at once, axes (cell, heading, horizon) in `NavGraph.state_of`'s order.
    ahead = np.array([[-1 if t is None else index[t] for t in moves[c]] for c in cells],
                     dtype=np.int64).reshape(len(cells), HEADINGS, 1)
    k = np.arange(len(cells)).reshape(-1, 1, 1)
    h = np.arange(HEADINGS).reshape(1, -1, 1)
    v = np.arange(len(HORIZONS)).reshape(1, 1, -1)
    state = NavGraph.state_of(k, h, v)
    nxt = np.empty((len(cells) * STATES_PER_CELL, DONE), dtype=np.int32)
    columns = {MOVE_AHEAD: np.where(ahead >= 0, NavGraph.state_of(ahead, h, v), state),
               ROTATE_LEFT: NavGraph.state_of(k, (h + 1) % HEADINGS, v),
               ROTATE_RIGHT: NavGraph.state_of(k, (h - 1) % HEADINGS, v),
               LOOK_UP: NavGraph.state_of(k, h, np.maximum(v - 1, 0)),
               LOOK_DOWN: NavGraph.state_of(k, h, np.minimum(v + 1, len(HORIZONS) - 1))}
    for action, column in columns.items():
        nxt[:, action] = np.broadcast_to(column, state.shape).reshape(-1)
    return np.array(cells, dtype=np.int32).reshape(-1, 2), nxt

