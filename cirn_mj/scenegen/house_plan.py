"""The plan of a house: its room-spec tree, outline, rooms, doorways, front door and windows.

As in ProcTHOR, a house starts from a room-spec tree drawn with weights: a public group (the
living room and the kitchen, sometimes open-plan) and a private group of bedroom units (a
bedroom, some with an en-suite bathroom) and common bathrooms. The spec says which rooms
connect: kitchen and living room, each bedroom and common bathroom to a public room, each
en-suite to its bedroom.

The plan is two rows on the 0.25 m grid. The public rooms stand side by side in the front
row; the private units stand side by side in the back row, each over a public room it can
open to, with at most one more unit at the end of the front row. The back row is as wide as
the front or narrower, so the outline is a rectangle or an L; the whole plan is then turned
and mirrored by one of the eight symmetries of the square. Room sizes are drawn per room
(at least the smallest canonical room of the type, inside its walls); a spec that cannot
fit (too many units for the front row to carry, too large a floor) is a `HouseFitError`.

Coordinates are the house's: x, y in metres, the outline's corner at (0, 0). A room's
`cell` is its rectangle up to the outline (the outer walls' inner faces) and the centre
lines of its interior walls; its `interior` is what lies inside its walls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.core.geometry import GRID
from cirn_mj.render.sim import AGENT_RADIUS
from cirn_mj.scenegen.planner import PlacementError
from cirn_mj.scenegen.shell import DOOR_HEIGHT, DOOR_WIDTH, ROOM_SIZES, WALL_HEIGHT, WINDOW_Z
from cirn_mj.scenegen.spec import Opening

Rect = tuple[float, float, float, float]  # x0, y0, x1, y1

MAX_ROOMS = 8
MAX_AREA = 95.0  # m² of outline: keeps a house's navigation cache near 10k states
INTERIOR_WALL = 0.08  # thick: grid points beside a wall keep 1 cm from the agent's radius
DOORWAY_WIDTHS = tuple(round(0.95 + 0.05 * k, 2) for k in range(6))  # 0.95 .. 1.2 m
DOOR_CLEARANCE = 0.05  # m left on each side of the agent on a grid line through a doorway
DOOR_MARGIN = 0.35  # m from a doorway to the end of its wall segment (corners, junctions)
MIN_SHARED = 1.75  # m of shared wall a doorway needs
FRONT_DOOR_P = ("living_room",)

# Drawn sizes of each room's cell (metres, inclusive, on the grid).
ROW_DEPTH = {"front": (4.0, 4.75), "back": (3.25, 4.0)}
ROOM_WIDTH = {"living_room": (4.5, 5.75), "kitchen": (3.5, 4.5), "bedroom": (3.5, 4.25),
              "ensuite": (2.25, 2.75), "bathroom": (2.25, 3.0)}
MAX_LIVING_WIDTH = 7.0  # the living room is stretched up to this to carry the back row


class HouseFitError(PlacementError, CirnError):
    """A house spec that cannot be laid out (a redraw for a drawn spec, bad input for a given
    one)."""


@dataclass(frozen=True)
class HouseSpec:
    """The room-spec tree: bedrooms (each True where it has an en-suite), common bathrooms,
    and whether kitchen and living room share one open space."""

    bedrooms: tuple[bool, ...]
    bathrooms: int
    open_plan: bool = False

    def rooms(self) -> list[tuple[str, str]]:
        """(name, room type) of every room, in the house's order."""
        out = [("living_room", "living_room"), ("kitchen", "kitchen")]
        for k, ensuite in enumerate(self.bedrooms):
            out.append((f"bedroom_{k}", "bedroom"))
            if ensuite:
                out.append((f"ensuite_{k}", "bathroom"))
        out += [(f"bathroom_{k}", "bathroom") for k in range(self.bathrooms)]
        return out

    def check(self) -> HouseSpec:
        n = len(self.rooms())
        if not 1 <= len(self.bedrooms) <= 3 or not 1 <= self.bathrooms <= 2:
            raise CirnError(f"a house has 1-3 bedrooms and 1-2 common bathrooms, not "
                            f"{len(self.bedrooms)} and {self.bathrooms}")
        if n > MAX_ROOMS:
            raise HouseFitError(f"a house spec of {n} rooms cannot fit: a house holds at most "
                                f"{MAX_ROOMS}")
        return self

    def as_dict(self) -> dict:
        return {"bedrooms": len(self.bedrooms), "ensuites": [k for k, e in enumerate(self.bedrooms) if e],
                "bathrooms": self.bathrooms, "open_plan": self.open_plan}


def parse_house_spec(text: str) -> HouseSpec:
    """A spec from `bedrooms=N,ensuites=M,bathrooms=K,open_plan=0|1` (any subset; the first M
    bedrooms get the en-suites; defaults 1, 0, 1, 0)."""
    values = {"bedrooms": 1, "ensuites": 0, "bathrooms": 1, "open_plan": 0}
    for part in filter(None, (p.strip() for p in text.split(","))):
        key, _, value = part.partition("=")
        if key not in values or not value.strip().isdigit():
            raise CirnError(f"house spec part {part!r} is not one of "
                            f"{', '.join(k + '=N' for k in values)}")
        values[key] = int(value)
    if values["ensuites"] > values["bedrooms"]:
        raise CirnError(f"a house spec with {values['bedrooms']} bedrooms cannot have "
                        f"{values['ensuites']} en-suites")
    bedrooms = tuple(k < values["ensuites"] for k in range(values["bedrooms"]))
    return HouseSpec(bedrooms, values["bathrooms"], bool(values["open_plan"])).check()


def sample_spec(rng: np.random.Generator) -> HouseSpec:
    """ProcTHOR-like weights: two bedrooms most often, en-suites now and then, one common
    bathroom mostly, open-plan kitchens in three houses of ten."""
    n_bed = int(rng.choice([1, 2, 3], p=[0.35, 0.4, 0.25]))
    ensuites = [bool(rng.random() < 0.35) for _ in range(n_bed)]
    n_bath = int(rng.choice([1, 2], p=[0.7, 0.3]))
    open_plan = bool(rng.random() < 0.3)
    while 2 + n_bed + sum(ensuites) + n_bath > MAX_ROOMS:  # drop en-suites from the last
        ensuites[max(k for k, e in enumerate(ensuites) if e)] = False
    return HouseSpec(tuple(ensuites), n_bath, open_plan).check()


@dataclass(frozen=True)
class HouseRoom:
    name: str
    room_type: str
    cell: Rect
    interior: Rect


@dataclass(frozen=True)
class Doorway:
    """A passage between two rooms on their shared wall: `lo..hi` along the wall, which runs
    along x (`axis` "x", at y = `line`) or along y (`axis` "y", at x = `line`). An open-plan
    passage spans the whole shared segment and has no wall at all."""

    rooms: tuple[str, str]
    axis: str
    line: float
    lo: float
    hi: float
    open_plan: bool = False

    @property
    def width(self) -> float:
        return round(self.hi - self.lo, 4)

    @property
    def centre(self) -> tuple[float, float]:
        mid = (self.lo + self.hi) / 2
        return (mid, self.line) if self.axis == "x" else (self.line, mid)


@dataclass(frozen=True)
class WallSpan:
    """A span on one side of a room's cell (0 bottom, 1 right, 2 top, 3 left), `lo..hi` in
    house coordinates along that side: a window or the front door."""

    room: str
    kind: str
    side: int
    lo: float
    hi: float


@dataclass(frozen=True)
class HousePlan:
    spec: HouseSpec
    rooms: tuple[HouseRoom, ...]
    doorways: tuple[Doorway, ...]
    walls: tuple[tuple[str, str, str, float, float, float], ...]  # (a, b, axis, line, lo, hi)
    outline: tuple[tuple[float, float], ...]
    spans: tuple[WallSpan, ...]  # the front door and the windows

    def room(self, name: str) -> HouseRoom:
        return next(r for r in self.rooms if r.name == name)

    @property
    def area(self) -> float:
        return sum((r.cell[2] - r.cell[0]) * (r.cell[3] - r.cell[1]) for r in self.rooms)


def _grid(rng: np.random.Generator, lo: float, hi: float) -> float:
    return lo + GRID * int(rng.integers(int(round((hi - lo) / GRID)) + 1))


def _kind(name: str) -> str:
    """The size class of a room name (en-suites are drawn smaller than common bathrooms)."""
    return name.rsplit("_", 1)[0] if name[-1].isdigit() else name


def _units(spec: HouseSpec, rng: np.random.Generator) -> list[list[str]]:
    """The private group as units, in a drawn order: a bedroom with its en-suite on either
    side, or a common bathroom."""
    units = []
    for k, ensuite in enumerate(spec.bedrooms):
        unit = [f"bedroom_{k}"] + ([f"ensuite_{k}"] if ensuite else [])
        units.append(unit[::-1] if ensuite and rng.random() < 0.5 else unit)
    units += [[f"bathroom_{j}"] for j in range(spec.bathrooms)]
    return [units[int(i)] for i in rng.permutation(len(units))]


def _arrange(spec: HouseSpec, rng: np.random.Generator) -> dict[str, Rect]:
    """One draw of the two-row plan (module docstring), before it is turned: room -> cell."""
    front, back_depth = _grid(rng, *ROW_DEPTH["front"]), _grid(rng, *ROW_DEPTH["back"])
    width = {name: _grid(rng, *ROOM_WIDTH[_kind(name)]) for name, _ in spec.rooms()}
    public = ["living_room", "kitchen"][:: 1 if rng.random() < 0.5 else -1]
    units = _units(spec, rng)

    def span(unit):
        return sum(width[n] for n in unit)

    front_width = width["living_room"] + width["kitchen"]
    capacity = front_width + MAX_LIVING_WIDTH - width["living_room"]
    # The back row carries every unit it can; one unit may stand at the front row's end.
    for extra in [None, *range(len(units))]:
        back = [u for i, u in enumerate(units) if i != extra]
        if sum(map(span, back)) <= capacity + 1e-9:
            break
    else:
        raise HouseFitError(f"a house spec of {len(spec.rooms())} rooms cannot fit: its private "
                            "rooms need more wall than the living room and kitchen can offer")
    back_width = sum(map(span, back))
    if back_width > front_width:
        width["living_room"] += back_width - front_width
    elif front_width - back_width < 1.0 - 1e-9 or rng.random() < 0.4:
        # A rectangle: the back row widened to the front's, a step at a time, room by room.
        names = [n for u in back for n in u]
        for k in range(int(round((front_width - back_width) / GRID))):
            width[names[k % len(names)]] += GRID
    cells: dict[str, Rect] = {}
    x = 0.0
    ends = sorted(units[extra], key=lambda n: n.startswith("ensuite")) if extra is not None else []
    for name in public + ends:  # the end unit's bedroom beside the public room, then its en-suite
        cells[name] = (x, 0.0, x + width[name], front)
        x += width[name]
    x = 0.0
    for name in (n for u in back for n in u):
        cells[name] = (x, front, x + width[name], front + back_depth)
        x += width[name]
    return cells


def _orient(cells: dict[str, Rect], turn: int, mirror: bool) -> dict[str, Rect]:
    """The plan turned by `turn` quarter turns (after mirroring x), its corner moved to (0, 0)."""
    def point(x, y):
        x = -x if mirror else x
        for _ in range(turn):
            x, y = -y, x
        return x, y

    moved = {}
    for name, (x0, y0, x1, y1) in cells.items():
        (ax, ay), (bx, by) = point(x0, y0), point(x1, y1)
        moved[name] = (min(ax, bx), min(ay, by), max(ax, bx), max(ay, by))
    dx = min(r[0] for r in moved.values())
    dy = min(r[1] for r in moved.values())
    return {n: tuple(round(v - d, 4) + 0.0 for v, d in zip(r, (dx, dy, dx, dy)))
            for n, r in moved.items()}


def shared_wall(a: Rect, b: Rect) -> tuple[str, float, float, float] | None:
    """(axis, line, lo, hi) of the wall two cells share, or None where they only touch at a
    corner or not at all. Axis "x": the wall runs along x at y = line."""
    if abs(a[2] - b[0]) < 1e-9 or abs(b[2] - a[0]) < 1e-9:
        axis, line, k = "y", (a[2] if abs(a[2] - b[0]) < 1e-9 else a[0]), 1
    elif abs(a[3] - b[1]) < 1e-9 or abs(b[3] - a[1]) < 1e-9:
        axis, line, k = "x", (a[3] if abs(a[3] - b[1]) < 1e-9 else a[1]), 0
    else:
        return None
    lo, hi = max(a[k], b[k]), min(a[k + 2], b[k + 2])
    return (axis, line, lo, hi) if hi - lo > 1e-9 else None


def passable(lo: float, hi: float) -> bool:
    """Whether a doorway from lo to hi lets the agent through on the grid: some grid line
    across it leaves `DOOR_CLEARANCE` either side of the agent, and no grid line comes
    within 2 cm of just touching a jamb (MuJoCo would decide that by rounding)."""
    columns = np.arange(math.ceil(lo / GRID), math.floor(hi / GRID) + 1) * GRID
    clear = np.minimum(columns - lo, hi - columns) - AGENT_RADIUS
    return bool(len(clear)) and clear.max() >= DOOR_CLEARANCE - 1e-9 \
        and bool(np.all(np.abs(clear) >= 0.02))


def _doorway(a: str, b: str, wall, rng: np.random.Generator) -> Doorway:
    axis, line, lo, hi = wall
    options = []
    for w in DOORWAY_WIDTHS:
        for k in range(int(math.floor((hi - lo - 2 * DOOR_MARGIN - w) / 0.05 + 1e-9)) + 1):
            start = round(lo + DOOR_MARGIN + 0.05 * k, 4)
            if passable(start, start + w):
                options.append((start, round(start + w, 4)))
    if not options:
        raise PlacementError(f"no passable doorway fits the {hi - lo:.2f} m wall of {a} and {b}")
    start, end = options[int(rng.integers(len(options)))]
    return Doorway((a, b), axis, line, start, end)


def _connections(spec: HouseSpec, cells: dict[str, Rect]) -> list[tuple[str, str]]:
    """The pairs of rooms the spec connects, each private room to the public room it shares
    the most wall with (the living room wherever it shares enough for a doorway)."""
    pairs = [("living_room", "kitchen")]
    for name, _ in spec.rooms()[2:]:
        if name.startswith("ensuite"):
            pairs.append((f"bedroom_{name.split('_')[1]}", name))
            continue
        shared = {p: (shared_wall(cells[p], cells[name]) or ("", 0, 0, 0))
                  for p in ("living_room", "kitchen")}
        length = {p: w[3] - w[2] for p, w in shared.items()}
        best = "living_room" if length["living_room"] >= MIN_SHARED else max(length, key=length.get)
        if length[best] < MIN_SHARED:
            raise PlacementError(f"{name} shares no {MIN_SHARED} m of wall with a public room")
        pairs.append((best, name))
    return pairs


def outline_of(cells) -> tuple[tuple[float, float], ...]:
    """The counter-clockwise outline of a union of grid rectangles, from its lowest-left
    corner, collinear corners merged: the boundary edges of the occupied grid squares, the
    inside on their left, chained."""
    nx = int(round(max(c[2] for c in cells) / GRID))
    ny = int(round(max(c[3] for c in cells) / GRID))
    full = np.zeros((nx + 2, ny + 2), dtype=bool)
    for x0, y0, x1, y1 in cells:
        full[int(round(x0 / GRID)) + 1:int(round(x1 / GRID)) + 1,
             int(round(y0 / GRID)) + 1:int(round(y1 / GRID)) + 1] = True
    step: dict[tuple[int, int], tuple[int, int]] = {}
    for i, j in zip(*np.nonzero(full)):
        x, y = int(i) - 1, int(j) - 1  # the square's lower-left corner in grid units
        if not full[i, j - 1]:
            step[(x, y)] = (x + 1, y)
        if not full[i + 1, j]:
            step[(x + 1, y)] = (x + 1, y + 1)
        if not full[i, j + 1]:
            step[(x + 1, y + 1)] = (x, y + 1)
        if not full[i - 1, j]:
            step[(x, y + 1)] = (x, y)
    start = min(step, key=lambda p: (p[1], p[0]))
    chain, point = [start], step[start]
    while point != start:
        chain.append(point)
        point = step[point]
    corners = [p for k, p in enumerate(chain)
               if (p[0] - chain[k - 1][0], p[1] - chain[k - 1][1])
               != (chain[(k + 1) % len(chain)][0] - p[0], chain[(k + 1) % len(chain)][1] - p[1])]
    return tuple((x * GRID, y * GRID) for x, y in corners)


def _side(cell: Rect, side: int) -> tuple[str, float, float, float]:
    """Side `side` (0 bottom, 1 right, 2 top, 3 left) of a cell as (axis, line, lo, hi)."""
    x0, y0, x1, y1 = cell
    return (("x", y0, x0, x1), ("y", x1, y0, y1), ("x", y1, x0, x1), ("y", x0, y0, y1))[side]


def outer_sides(name: str, cells: dict[str, Rect]) -> list[int]:
    """The sides of a room's cell that lie wholly on the outline (no room beyond any of it)."""
    sides = []
    for side in range(4):
        axis, line, _, _ = _side(cells[name], side)
        if not any(w is not None and w[0] == axis and abs(w[1] - line) < 1e-9
                   for other, c in cells.items() if other != name for w in [shared_wall(cells[name], c)]):
            sides.append(side)
    return sides


def interior_of(name: str, cells: dict[str, Rect], open_to: str | None = None) -> Rect:
    """A room's cell less half an interior wall on each side with a wall on it (an open-plan
    side too: the rooms stay apart by the same gap, so that each is furnished alone)."""
    outer = outer_sides(name, cells)
    h = INTERIOR_WALL / 2
    x0, y0, x1, y1 = cells[name]
    inset = [0.0 if s in outer else h for s in range(4)]
    return (round(x0 + inset[3], 4), round(y0 + inset[0], 4), round(x1 - inset[1], 4),
            round(y1 - inset[2], 4))


def _spans(cells: dict[str, Rect], rooms, rng: np.random.Generator) -> list[WallSpan]:
    """The closed front door (on a living-room side on the outline) and each room's windows
    (one in a bathroom, one or two elsewhere, on sides wholly on the outline)."""
    spans: list[WallSpan] = []
    sides = {n: outer_sides(n, cells) for n, _ in rooms}
    doorable = [s for s in sides["living_room"]
                if _side(cells["living_room"], s)[3] - _side(cells["living_room"], s)[2] >= DOOR_WIDTH + 0.8]
    if not doorable:
        raise PlacementError("the living room has no outer wall for the front door")
    side = doorable[int(rng.integers(len(doorable)))]
    _, _, lo, hi = _side(cells["living_room"], side)
    u0 = round(float(rng.uniform(0.3, hi - lo - DOOR_WIDTH - 0.3)), 2)
    spans.append(WallSpan("living_room", "door", side, lo + u0, lo + u0 + DOOR_WIDTH))
    for name, room_type in rooms:
        n = 1 if room_type == "bathroom" else int(rng.integers(1, 3))
        options = [s for s in sides[name] if _side(cells[name], s)[3] - _side(cells[name], s)[2] >= 1.6]
        rng.shuffle(options)
        for side in options[:n]:
            _, _, lo, hi = _side(cells[name], side)
            width = round(float(rng.uniform(0.7, min(1.4, hi - lo - 0.8))), 2)
            a = lo + round(float(rng.uniform(0.4, hi - lo - width - 0.4)), 2)
            if any(s.room == name and s.side == side and a < s.hi + 0.3 and s.lo - 0.3 < a + width
                   for s in spans):
                continue  # not over the front door
            spans.append(WallSpan(name, "window", side, round(a, 4), round(a + width, 4)))
    return spans


def check_sizes(rooms) -> None:
    """Every room at least the smallest canonical room of its type (shell.ROOM_SIZES' lower
    bounds, either way round), inside its walls."""
    for room in rooms:
        (w0, _), (d0, _), _ = ROOM_SIZES[room.room_type]
        x0, y0, x1, y1 = room.interior
        short, long = sorted((x1 - x0, y1 - y0))
        if short < min(w0, d0) - 1e-9 or long < max(w0, d0) - 1e-9:
            raise HouseFitError(f"{room.name} is {x1 - x0:.2f} x {y1 - y0:.2f} m inside its walls, "
                                f"smaller than the smallest canonical {room.room_type} "
                                f"({w0:g} x {d0:g} m)")


def plan_house(spec: HouseSpec, rng: np.random.Generator, tries: int = 40) -> HousePlan:
    """A plan of `spec`: drawn again (from the same generator) until it fits, its doorways
    are passable and its floor is at most `MAX_AREA`; `HouseFitError` after `tries` draws."""
    spec.check()
    reason = ""
    for _ in range(tries):
        try:
            cells = _orient(_arrange(spec, rng), int(rng.integers(4)), bool(rng.random() < 0.5))
            area = sum((c[2] - c[0]) * (c[3] - c[1]) for c in cells.values())
            if area > MAX_AREA + 1e-9:
                raise PlacementError(f"its floor of {area:.1f} m² is over {MAX_AREA:g} m²")
            return _finish(spec, cells, rng)
        except PlacementError as error:
            reason = str(error)
    raise HouseFitError(f"house spec {spec.as_dict()} cannot fit in {tries} draws of its outline "
                        f"(last: {reason})")


def _finish(spec: HouseSpec, cells: dict[str, Rect], rng: np.random.Generator) -> HousePlan:
    """Doorways, interior walls, rooms and their spans, on a drawn arrangement of cells."""
    names = [n for n, _ in spec.rooms()]
    doorways = []
    for a, b in _connections(spec, cells):
        wall = shared_wall(cells[a], cells[b])
        if spec.open_plan and {a, b} == {"living_room", "kitchen"}:
            doorways.append(Doorway((a, b), *wall, open_plan=True))
        else:
            doorways.append(_doorway(a, b, wall, rng))
    open_pairs = {d.rooms for d in doorways if d.open_plan}
    walls = tuple((a, b, *w) for i, a in enumerate(names) for b in names[i + 1:]
                  for w in [shared_wall(cells[a], cells[b])] if w is not None and (a, b) not in open_pairs)
    rooms = tuple(HouseRoom(n, t, cells[n], interior_of(n, cells)) for n, t in spec.rooms())
    check_sizes(rooms)
    spans = _spans(cells, spec.rooms(), rng)
    return HousePlan(spec, rooms, tuple(doorways), walls, outline_of(cells.values()), tuple(spans))


def side_of(cell: Rect, axis: str, line: float) -> int:
    """Which side of `cell` lies on the line (axis "x": y = line; "y": x = line)."""
    if axis == "x":
        return 0 if abs(cell[1] - line) < 1e-9 else 2
    return 3 if abs(cell[0] - line) < 1e-9 else 1


def _local_span(interior: Rect, side: int, lo: float, hi: float) -> tuple[int, float, float]:
    """A span of a side in house coordinates as (edge, u0, u1) of the room's own walls:
    edges counter-clockwise from the bottom, its interior's corner at (0, 0)."""
    x0, y0, x1, y1 = interior
    u = ((lo - x0, hi - x0), (lo - y0, hi - y0), (x1 - hi, x1 - lo), (y1 - hi, y1 - lo))[side]
    length = (x1 - x0, y1 - y0)[side % 2]
    return side, round(max(0.0, u[0]), 4), round(min(length, u[1]), 4)


def room_openings(plan: HousePlan, room: HouseRoom) -> tuple[Opening, ...]:
    """The room's openings on its own walls: doorways first (its light switch goes by the
    first), an open-plan side as a doorway as high as the wall (nothing is hung there),
    the front door, then the windows."""
    out = []
    for d in plan.doorways:
        if room.name in d.rooms:
            side = side_of(room.cell, d.axis, d.line)
            z1 = WALL_HEIGHT if d.open_plan else DOOR_HEIGHT
            out.append(Opening("door", *_local_span(room.interior, side, d.lo, d.hi), 0.0, z1))
    for s in sorted((s for s in plan.spans if s.room == room.name), key=lambda s: s.kind != "door"):
        z = (0.0, DOOR_HEIGHT) if s.kind == "door" else WINDOW_Z
        out.append(Opening(s.kind, *_local_span(room.interior, s.side, s.lo, s.hi), *z))
    return tuple(out)
