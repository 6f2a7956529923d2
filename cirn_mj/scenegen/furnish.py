"""Room recipes: which fixtures, wall items and small objects a room type gets, and where.

Each recipe is one readable function from the planner and a random generator to a furnished
room. Required pieces (every target class of the room type, and what holds them) raise
`PlacementError` when they do not fit, and the pipeline draws again; optional pieces are
simply left out.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cirn_mj.scenegen.models import build_model
from cirn_mj.scenegen.planner import PlacementError, RoomPlanner
from cirn_mj.scenegen.spec import Placement
from cirn_mj.spec.taxonomy import SMALL_OBJECTS, TARGETS

Recipe = Callable[[RoomPlanner, np.random.Generator], None]
RECIPES: dict[str, Recipe] = {}

# How many extra small objects (distractors and context) each room type gets.
SMALL_COUNTS = {"kitchen": (9, 15), "living_room": (8, 13), "bedroom": (7, 12), "bathroom": (5, 9)}


def recipe(room_type: str):
    def wrap(fn: Recipe) -> Recipe:
        RECIPES[room_type] = fn
        return fn
    return wrap


def _need(placed: Placement | None, what: str) -> Placement:
    if placed is None:
        raise PlacementError(f"no room for {what}")
    return placed


def _chance(rng: np.random.Generator, p: float) -> bool:
    return bool(rng.random() < p)


def _in_front(p: Placement, distance: float) -> tuple[float, float]:
    """The point `distance` metres in front of placement p's origin."""
    yaw = p.yaw
    return (p.pos[0] - math.sin(yaw) * distance, p.pos[1] + math.cos(yaw) * distance)


def _windows(planner: RoomPlanner, rng: np.random.Generator, blinds: bool) -> None:
    for o in planner.layout.openings:
        if o.kind != "window":
            continue
        width, height = o.u1 - o.u0, o.z1 - o.z0
        wall = planner.layout.walls[o.edge]
        u = (o.u0 + o.u1) / 2
        x, y = wall.point(u, 0.0)
        window = build_model("Window", rng, width=width, height=height)
        planner.record(window, (x, y, o.z0), wall.yaw, "wall", "wall")
        if blinds:
            model = build_model("Blinds", rng, width=width, height=height)
            planner.record(model, (x, y, o.z0 + 0.4 * height), wall.yaw, "wall", "wall")


def _light_switch(planner: RoomPlanner, rng: np.random.Generator) -> None:
    door = next(o for o in planner.layout.openings if o.kind == "door")
    for u in (door.u1 + 0.2, door.u0 - 0.2):
        if planner.on_wall(build_model("LightSwitch", rng), door.edge, u, 1.1) is not None:
            return


def _small_objects(planner: RoomPlanner, rng: np.random.Generator, required: dict) -> None:
    """Targets first (on the supports that suit them), then distractors on any surface,
    each class at most once until every class has had a turn."""
    for cls, owners in required.items():
        model = build_model(cls, rng)
        placed = planner.on_surface(model, rng, owners)
        if placed is None and owners is not None:  # rather on any surface than not at all
            placed = planner.on_surface(model, rng)
        _need(placed, cls)
    lo, hi = SMALL_COUNTS[planner.room_type]
    pool = [c for c in SMALL_OBJECTS[planner.room_type] if c not in required]
    order = list(rng.permutation(pool))
    n = int(rng.integers(lo, hi + 1))
    for i in range(n):
        cls = str(order[i % len(order)])
        hints = {"small": True} if cls == "HousePlant" else {}
        planner.on_surface(build_model(cls, rng, **hints), rng)
    # A second target instance now and then, so agents cannot count on a single one.
    for cls in required:
        if _chance(rng, 0.5):
            planner.on_surface(build_model(cls, rng), rng)


def _chairs_around(planner: RoomPlanner, table: Placement, rng: np.random.Generator, n: int) -> None:
    b = table.model.bounds
    sides = [(0.0, b[1], 0.0), (0.0, b[4], math.pi), (b[0], 0.0, -math.pi / 2), (b[3], 0.0, math.pi / 2)]
    for i in rng.permutation(4)[:n]:
        lx, ly, yaw = sides[int(i)]
        chair = build_model("Chair", rng)
        # The chair faces the table (its front, +y, towards it), its seat just touching.
        depth = -chair.bounds[1] + 0.02
        ux, uy = (0.0 if lx == 0 else math.copysign(1, lx)), (0.0 if ly == 0 else math.copysign(1, ly))
        c, s = math.cos(table.yaw), math.sin(table.yaw)
        px, py = lx + ux * depth, ly + uy * depth
        pos = (table.pos[0] + px * c - py * s, table.pos[1] + px * s + py * c)
        planner.place_fixture(chair, pos, table.yaw + yaw, margin=0.0, ignore={table.name})


@recipe("kitchen")
def kitchen(planner: RoomPlanner, rng: np.random.Generator) -> None:
    walls = planner.layout.walls
    start = int(np.argmax([w.length for w in walls]))
    modules = ["Sink", "StoveBurner", "CounterTop", "CounterTop"] + ["CounterTop"] * int(rng.integers(0, 3))
    modules = [str(m) for m in rng.permutation(modules)]
    modules.insert(0 if _chance(rng, 0.5) else len(modules), "Fridge")
    edge, u = start, 0.0
    placed: list[Placement] = []
    for cls in modules:
        model = build_model(cls, rng, room_type="kitchen")
        for _ in range(len(walls)):
            p = planner.scan_wall(model, edge, u)
            if p is not None:
                placed.append(p)
                u = planner.wall_of[p.name][1] + model.bounds[3]
                break
            edge, u = (edge + 1) % len(walls), 0.0
    have = [p.cls for p in placed]
    for cls in ("Fridge", "Sink", "StoveBurner"):
        if cls not in have:
            raise PlacementError(f"no room for the kitchen's {cls}")
    if have.count("CounterTop") < 2:
        raise PlacementError("no room for two counters")
    for p in placed:  # upper cabinets over the worktops
        if p.cls in ("CounterTop", "Sink") and _chance(rng, 0.7):
            edge_u = planner.wall_of[p.name]
            width = p.model.bounds[3] - p.model.bounds[0]
            planner.on_wall(build_model("Cabinet", rng, width=width), edge_u[0], edge_u[1], 1.45)
    if _chance(rng, 0.65):
        table = planner.in_the_open(build_model("DiningTable", rng), rng, margin=0.9)
        if table is not None:
            _chairs_around(planner, table, rng, int(rng.integers(2, 5)))
    if _chance(rng, 0.7):
        planner.anywhere_on_walls(build_model("GarbageCan", rng), rng)
    if _chance(rng, 0.5):
        planner.on_wall_anywhere(build_model("Shelf", rng), rng, (1.3, 1.6))
    _windows(planner, rng, blinds=False)
    _light_switch(planner, rng)
    worktops = {"CounterTop", "Sink"}
    _small_objects(planner, rng, {"Toaster": worktops, "CoffeeMachine": worktops, "Microwave": worktops,
                                  "Bread": None, "Mug": None, "Apple": None, "Spatula": None})


@recipe("living_room")
def living_room(planner: RoomPlanner, rng: np.random.Generator) -> None:
    sofa = _need(planner.anywhere_on_walls(build_model("Sofa", rng), rng), "a sofa")
    table = build_model("CoffeeTable", rng)
    gap = sofa.model.bounds[4] + 0.45 - table.bounds[1]  # 45 cm between sofa and table
    coffee = planner.place_fixture(table, _in_front(sofa, gap), sofa.yaw)
    if coffee is None:
        coffee = planner.in_the_open(table, rng, margin=0.5)
    # The TV stand goes on the wall facing the sofa where it fits, else on any wall.
    facing = [i for i, w in enumerate(planner.layout.walls)
              if abs(math.cos(w.yaw - sofa.yaw) + 1) < 1e-6]
    stand_model = build_model("TVStand", rng)
    stand = (planner.anywhere_on_walls(stand_model, rng, edges=facing) if facing else None) \
        or _need(planner.anywhere_on_walls(stand_model, rng), "a TV stand")
    arm = build_model("ArmChair", rng)
    armchair = None
    if coffee is not None:  # beside the coffee table, turned towards it
        for side in rng.permutation(2):
            sign = 1 if side else -1
            b = coffee.model.bounds
            off = (b[3] if sign > 0 else -b[0]) + 0.25 - arm.bounds[1]
            c, s = math.cos(coffee.yaw), math.sin(coffee.yaw)
            pos = (coffee.pos[0] + sign * off * c, coffee.pos[1] + sign * off * s)
            armchair = planner.place_fixture(arm, pos, coffee.yaw + sign * math.pi / 2, margin=0.3)
            if armchair:
                break
    armchair = armchair or planner.anywhere_on_walls(arm, rng) or planner.in_the_open(arm, rng)
    _need(armchair, "an armchair")
    for cls, p in (("ShelvingUnit", 0.7), ("SideTable", 0.7), ("FloorLamp", 0.6), ("HousePlant", 0.7),
                   ("GarbageCan", 0.4), ("Desk", 0.25)):
        if _chance(rng, p):
            planner.anywhere_on_walls(build_model(cls, rng), rng)
    if _chance(rng, 0.3):
        planner.in_the_open(build_model("Ottoman", rng), rng)
    _need(planner.on_wall_anywhere(build_model("Painting", rng), rng, (1.2, 1.55)), "a painting")
    for _ in range(int(rng.integers(0, 3))):
        planner.on_wall_anywhere(build_model("Painting", rng), rng, (1.2, 1.55))
    if _chance(rng, 0.4):
        planner.on_wall_anywhere(build_model("Shelf", rng), rng, (1.2, 1.6))
    _windows(planner, rng, blinds=False)
    _light_switch(planner, rng)
    _need(planner.on_surface(build_model("Television", rng), rng, {stand.name}), "a television")
    _small_objects(planner, rng, {"Laptop": None, "RemoteControl": None, "Vase": None})


@recipe("bedroom")
def bedroom(planner: RoomPlanner, rng: np.random.Generator) -> None:
    bed = _need(planner.anywhere_on_walls(build_model("Bed", rng), rng), "a bed")
    edge, u = planner.wall_of[bed.name]
    for sign in rng.permutation([-1, 1]):  # nightstands either side of the headboard
        stand = build_model("SideTable", rng)
        du = (bed.model.bounds[3] + 0.04 - stand.bounds[0]) if sign > 0 else \
             (bed.model.bounds[0] - 0.04 - stand.bounds[3])
        planner.against_wall(stand, edge, u + du)
    desk = _need(planner.anywhere_on_walls(build_model("Desk", rng), rng), "a desk")
    chair = build_model("Chair", rng)
    planner.place_fixture(chair, _in_front(desk, desk.model.bounds[4] + chair.bounds[4] - 0.1),
                          desk.yaw + math.pi, margin=0.0, ignore={desk.name})
    for cls, p in (("Dresser", 0.8), ("LaundryHamper", 0.5), ("GarbageCan", 0.4), ("FloorLamp", 0.3)):
        if _chance(rng, p):
            planner.anywhere_on_walls(build_model(cls, rng), rng)
    if _chance(rng, 0.6):
        planner.on_wall_anywhere(build_model("Shelf", rng), rng, (1.1, 1.5))
    if _chance(rng, 0.4):
        planner.on_wall_anywhere(build_model("Mirror", rng), rng, (1.0, 1.3))
    if _chance(rng, 0.5):
        planner.on_wall_anywhere(build_model("Painting", rng), rng, (1.2, 1.5))
    if not any(o.kind == "window" for o in planner.layout.openings):
        raise PlacementError("a bedroom needs a window for its blinds")
    _windows(planner, rng, blinds=True)
    _light_switch(planner, rng)
    tops = {"SideTable", "Desk", "Dresser"}
    for k in range(int(rng.integers(1, 3))):  # one pillow, sometimes two
        pillow = build_model("Pillow", rng)
        placed = planner.on_surface(pillow, rng, {bed.name}, yaw=bed.yaw + float(rng.normal(0, 0.1)))
        if k == 0:
            _need(placed, "a pillow")
    _small_objects(planner, rng, {"DeskLamp": {"Desk", "SideTable"}, "AlarmClock": tops, "CD": None})


@recipe("bathroom")
def bathroom(planner: RoomPlanner, rng: np.random.Generator) -> None:
    walls = planner.layout.walls
    big = "Bathtub" if _chance(rng, 0.6) else "ShowerGlass"
    for cls in (big, "ShowerGlass" if big == "Bathtub" else "Bathtub"):
        model = build_model(cls, rng)
        if any(planner.scan_wall(model, e, 0.0) for e in rng.permutation(len(walls))):
            break
    toilet = _need(planner.anywhere_on_walls(build_model("Toilet", rng), rng), "a toilet")
    sink = _need(planner.anywhere_on_walls(build_model("Sink", rng, room_type="bathroom"), rng), "a sink")
    edge, u = planner.wall_of[sink.name]
    mirror = build_model("Mirror", rng, width=min(0.8, sink.model.bounds[3] - sink.model.bounds[0]))
    if planner.on_wall(mirror, edge, u, 1.25) is None:
        _need(planner.on_wall_anywhere(mirror, rng, (1.2, 1.4)), "a mirror")
    holder = _need(planner.on_wall_anywhere(build_model("TowelHolder", rng), rng, (1.0, 1.3)),
                   "a towel holder")
    planner.hang_on(build_model("Towel", rng), holder, 0.03)
    t_edge, t_u = planner.wall_of[toilet.name]
    hanger_model = build_model("ToiletPaperHanger", rng)
    hanger = None
    for du in (0.45, -0.45, 0.6, -0.6):
        hanger = planner.on_wall(hanger_model, t_edge, t_u + du, 0.7)
        if hanger:
            break
    hanger = hanger or _need(planner.on_wall_anywhere(hanger_model, rng, (0.65, 0.8)), "a paper hanger")
    planner.hang_on(build_model("ToiletPaper", rng), hanger, 0.0)
    if _chance(rng, 0.5):
        h = planner.on_wall_anywhere(build_model("HandTowelHolder", rng), rng, (1.0, 1.2))
        if h:
            planner.hang_on(build_model("HandTowel", rng), h, 0.03)
    if _chance(rng, 0.6):
        planner.on_wall_anywhere(build_model("Shelf", rng, width=0.6), rng, (1.1, 1.4))
    if _chance(rng, 0.6):
        planner.anywhere_on_walls(build_model("GarbageCan", rng), rng)
    _windows(planner, rng, blinds=False)
    _light_switch(planner, rng)
    _small_objects(planner, rng, {"SoapBar": {"Sink", "Bathtub"}, "SprayBottle": None})


def furnish_stage(planner: RoomPlanner, rng: np.random.Generator) -> tuple[Placement, ...]:
    RECIPES[planner.room_type](planner, rng)
    missing = [c for c in TARGETS[planner.room_type] if c not in planner.classes()]
    if missing:
        raise PlacementError(f"targets not placed: {missing}")
    return tuple(planner.placements)
