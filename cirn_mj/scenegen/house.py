"""Houses: multi-room scenes of kind `house`, each a pure function of its seed.

    spec -> plan -> style -> rooms (furnish, settle; each alone) -> MJCF -> validate

The spec tree and the plan (outline, rooms, doorways, windows) come from `house_plan`. Each
room is then furnished by its room type's own recipe on its own walls, with its doorways as
openings (the planner keeps their approach clear), and settled by physics alone, as a room
is; a room that fails is drawn again by itself (`ROOM_ATTEMPTS`). The MJCF is composed with
`dm_control.mjcf`: the house's shell (`house_shell`) is the base, each room's contents are
attached into it at their room's corner under the room's namespace (`kitchen/Mug_0`).

Validation runs on the written house, with the real navigation graph (MuJoCo's collision
checks, `navcache.SceneViews`): every room keeps at least `MIN_REACHABLE` of its floor in the
graph (the graph is its largest connected group of cells, so every room is then reachable
from every other), every doorway is passed by a graph cell, and every target class of the
house's room types is findable. A house that fails is drawn again from its plan on
(`MAX_ATTEMPTS`); every stage draws from `SeedSequence([seed, attempt])`'s children, a
room's furnishing from `SeedSequence([seed, attempt, 1 + room index, room attempt])`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.core.geometry import GRID
from cirn_mj.scenegen.compose import Element, add_placements, with_meshdir
from cirn_mj.scenegen.furnish import furnish_stage
from cirn_mj.scenegen.house_plan import (HousePlan, HouseRoom, HouseSpec, plan_house,
                                         room_openings, sample_spec)
from cirn_mj.scenegen.house_shell import cell_polygon, house_shell
from cirn_mj.scenegen.mjcf_model import (RoomPlacement, as_mjcf, attach_rooms, frames_xml,
                                         mjcf_assets)
from cirn_mj.scenegen.pipeline import (MANIFEST_FORMAT, MIN_REACHABLE, instance_aabbs,
                                       settle_checked, write_scene)
from cirn_mj.scenegen.planner import PlacementError, RoomPlanner
from cirn_mj.scenegen.shell import style_stage
from cirn_mj.scenegen.spec import Footprint, SceneLayout, WallEdge
from cirn_mj.spec.taxonomy import CLASS_ID, targets_of
from cirn_mj.world.scene import HOUSE

HOUSE_VERSION = "0.1.0"
# Attempts are drawn in order and the first that passes is the house, so raising this only
# gives a house to seeds that had none (no house's bytes change): at 8, about one seed in
# 80 failed them all (house seed 407011 of the `houses` set), about half of all attempts
# failing furnishing or validation.
MAX_ATTEMPTS = 24
ROOM_ATTEMPTS = 20
STAGES = ("spec", "plan", "style")


@dataclass(frozen=True)
class GeneratedHouse:
    """A generated house (as `pipeline.GeneratedScene`: `write_scene` writes it)."""

    name: str
    plan: HousePlan
    rooms: dict  # room name -> its settled SceneLayout, in the room's own frame
    xml: str
    manifest: dict


def _stage_rngs(seed: int, attempt: int) -> dict[str, np.random.Generator]:
    children = np.random.SeedSequence([seed, attempt]).spawn(len(STAGES))
    return {name: np.random.default_rng(child) for name, child in zip(STAGES, children)}


def room_layout(plan: HousePlan, room: HouseRoom, style, seed: int, split: str) -> SceneLayout:
    """A room of the plan as a room scene's layout: its interior from (0, 0), walls
    counter-clockwise from the bottom, its doorways, front door and windows as openings."""
    x0, y0, x1, y1 = room.interior
    w, d = round(x1 - x0, 4), round(y1 - y0, 4)
    polygon = ((0.0, 0.0), (w, 0.0), (w, d), (0.0, d))
    walls = tuple(WallEdge(polygon[i], polygon[(i + 1) % 4]) for i in range(4))
    return SceneLayout(room.room_type, seed, split, Footprint(polygon), walls,
                       room_openings(plan, room), style)


def furnish_room(layout: SceneLayout, name: str, seed: int, attempt: int, index: int) -> SceneLayout:
    """The room furnished and settled (`pipeline.settle_checked`), drawn again by itself
    until it passes; `PlacementError` after `ROOM_ATTEMPTS` draws."""
    reason = ""
    for k in range(ROOM_ATTEMPTS):
        rng = np.random.default_rng(np.random.SeedSequence([seed, attempt, 1 + index, k]))
        try:
            furnished = layout.with_placements(furnish_stage(RoomPlanner(layout, layout.room_type), rng))
            return settle_checked(furnished, layout.room_type)
        except PlacementError as error:
            reason = str(error)
    raise PlacementError(f"{name} could not be furnished in {ROOM_ATTEMPTS} draws (last: {reason})")


def _room_part(name: str, layout: SceneLayout):
    """A room's contents (meshes and bodies, no shell) as a `dm_control.mjcf` model."""
    root = Element("mujoco", {"model": name})
    root.add("compiler", angle="radian")
    asset, worldbody = root.add("asset"), root.add("worldbody")
    add_placements(asset, worldbody, layout.placements)
    return as_mjcf(root)


def compose_house(plan: HousePlan, rooms: dict[str, SceneLayout], styles, name: str):
    """The house as one `dm_control.mjcf` model: its shell, each room attached at its corner."""
    shell = as_mjcf(house_shell(plan, styles, name))
    parts = [(_room_part(r.name, rooms[r.name]), RoomPlacement(r.interior[0], r.interior[1]))
             for r in plan.rooms]
    return attach_rooms(parts, name, base=shell)


def _manifest(plan, rooms, name, seed, split, attempt, aabbs) -> dict:
    def body(room, text):  # a support is "floor", "wall" or an instance of the same room
        return text if text in ("floor", "wall") else f"{room}/{text}"

    x0s, y0s = zip(*plan.outline)
    return {
        "format": MANIFEST_FORMAT, "generator_version": HOUSE_VERSION, "name": name,
        "room_type": HOUSE, "seed": seed, "split": split, "attempt": attempt,
        "footprint": [list(p) for p in plan.outline],
        "bounds": [min(x0s), min(y0s), max(x0s), max(y0s)],
        "house": plan.spec.as_dict(),
        "rooms": [{"name": r.name, "type": r.room_type, "polygon": cell_polygon(r.cell),
                   "interior": list(r.interior)} for r in plan.rooms],
        "doorways": [{"rooms": list(d.rooms), "position": [round(v, 4) for v in d.centre],
                      "width": d.width, "axis": d.axis, "open_plan": d.open_plan}
                     for d in plan.doorways],
        "instances": [{"body": f"{r}/{p.name}", "class": p.cls, "class_id": CLASS_ID[p.cls],
                       "kind": p.kind, "support": body(r, p.support), "aabb": aabbs[f"{r}/{p.name}"],
                       "room": r}
                      for r, layout in rooms.items() for p in layout.placements],
    }


def house_targets(plan: HousePlan) -> tuple[str, ...]:
    """The target classes of a house: those of its room types, in the taxonomy's order."""
    return targets_of(r.room_type for r in plan.rooms)


def room_reach(plan: HousePlan, cells: np.ndarray) -> dict[str, float]:
    """Per room, the share of its floor (inside its walls) that the graph's cells cover, each
    cell standing for one grid square, as `pipeline.reachable_fraction` counts a room's."""
    points = np.asarray(cells, dtype=np.float64).reshape(-1, 2) * GRID
    reach = {}
    for room in plan.rooms:
        x0, y0, x1, y1 = room.interior
        inside = ((points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1))
        reach[room.name] = round(float(inside.sum() * GRID * GRID / ((x1 - x0) * (y1 - y0))), 4)
    return reach


def blocked_doorways(plan: HousePlan, cells: np.ndarray) -> list[str]:
    """The doorways no graph cell stands in (the agent could not pass them)."""
    points = np.asarray(cells, dtype=np.float64).reshape(-1, 2) * GRID
    blocked = []
    for d in plan.doorways:
        along, across = (points[:, 0], points[:, 1]) if d.axis == "x" else (points[:, 1], points[:, 0])
        if not np.any((np.abs(across - d.line) < 1e-6) & (along > d.lo) & (along < d.hi)):
            blocked.append(f"{d.rooms[0]}-{d.rooms[1]}")
    return blocked


def _attempt(seed: int, split: str, attempt: int, spec: HouseSpec | None):
    """The plan and the furnished, settled rooms of one attempt (`PlacementError` if a
    stage fails; a given spec that cannot fit is a `HouseFitError` for the caller)."""
    rngs = _stage_rngs(seed, attempt)
    drawn = spec or sample_spec(rngs["spec"])
    plan = plan_house(drawn, rngs["plan"])
    styles = {r.name: style_stage(r.room_type, rngs["style"]) for r in plan.rooms}
    rooms = {r.name: furnish_room(room_layout(plan, r, styles[r.name], seed, split), r.name, seed,
                                  attempt, k)
             for k, r in enumerate(plan.rooms)}
    return plan, styles, rooms


def _validate(plan: HousePlan, views) -> str | None:
    """Why a composed house fails validation (module docstring), or None."""
    reach = room_reach(plan, views.cells)
    cramped = {n: f for n, f in reach.items() if f < MIN_REACHABLE}
    if cramped:
        return f"rooms with less than {MIN_REACHABLE:.0%} of their floor reachable: {cramped}"
    blocked = blocked_doorways(plan, views.cells)
    if blocked:
        return f"doorways the agent cannot pass: {blocked}"
    missing = views.unfindable(house_targets(plan))
    if missing:
        return f"targets not findable from the navigation graph: {missing}"
    return None


def generate_house_checked(seed: int, split: str = "custom", name: str | None = None,
                           spec: HouseSpec | None = None):
    """A house and its open `navcache.SceneViews` (as `pipeline.generate_checked`: the caller
    closes it, and may build the house's cache with it first). `spec`: the room-spec tree to
    lay out instead of a drawn one (bad input if it cannot fit)."""
    from cirn_mj.nav.navcache import key_of  # renders: imported once a house is planned
    from cirn_mj.scenegen.house_plan import HouseFitError
    from cirn_mj.scenegen.pipeline import _views, manifest_bytes

    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise CirnError(f"seed must be a non-negative integer, got {seed!r}")
    seed, name = int(seed), name or f"house_seed{int(seed)}"
    reasons = []
    for attempt in range(MAX_ATTEMPTS):
        try:
            plan, styles, rooms = _attempt(seed, split, attempt, spec)
        except HouseFitError:
            if spec is not None:
                raise
            reasons.append("its drawn spec did not fit")
            continue
        except PlacementError as error:
            reasons.append(str(error))
            continue
        model = compose_house(plan, rooms, styles, name)
        bare = frames_xml(model, meshdir=None)
        assets = mjcf_assets(model)
        names = [f"{r}/{p.name}" for r, layout in rooms.items() for p in layout.placements]
        manifest = _manifest(plan, rooms, name, seed, split, attempt, instance_aabbs(bare, assets, names))
        xml = with_meshdir(bare)  # serialised once, for the file and the in-memory compile
        house = GeneratedHouse(name, plan, rooms, xml, manifest)
        views = _views(house)
        try:
            reason = _validate(plan, views)
        except BaseException:
            views.close()
            raise
        if reason is None:
            reach = room_reach(plan, views.cells)
            for record in manifest["rooms"]:
                record["reachable_fraction"] = reach[record["name"]]
            # The manifest now says more than the one the views were made from: the key of
            # the cache they can build is that of the files as written.
            views.key = key_of(house.xml.encode(), manifest_bytes(manifest), views.size)
            return house, views
        views.close()
        reasons.append(reason)
    raise CirnError(f"house seed {seed} failed all {MAX_ATTEMPTS} attempts; last reason: "
                    f"{reasons[-1] if reasons else 'none'}")


def generate_house(seed: int, split: str = "custom", name: str | None = None,
                   spec: HouseSpec | None = None) -> GeneratedHouse:
    """One house, fully determined by `seed` (and `spec`, when given)."""
    house, views = generate_house_checked(seed, split, name, spec)
    views.close()
    return house


__all__ = ["GeneratedHouse", "generate_house", "generate_house_checked", "write_scene"]
