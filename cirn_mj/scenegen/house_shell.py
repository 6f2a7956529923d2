"""A house's own part of its MJCF: floor, ceiling, lights, outer walls with the closed front
door, interior walls with open doorways, and a floor of each room's colour.

It is written as the project's `compose.Element` tree with the rooms' own shell code for the
outer walls (the outline as one room with one door), so that it reads like a room's shell;
`house.py` turns it into a `dm_control.mjcf` model and attaches the furnished rooms into it.
Every name starts with `SHELL_PREFIX`, which physics (`shell_floor`) and the viewer look for.
"""

from __future__ import annotations

import numpy as np

from cirn_mj.scenegen.compose import Element, _f, _shell, _wall_box, scene_root
from cirn_mj.scenegen.house_plan import INTERIOR_WALL, HousePlan, WallSpan, _side
from cirn_mj.scenegen.shell import DOOR_HEIGHT, WALL_HEIGHT
from cirn_mj.scenegen.spec import Footprint, Opening, SceneLayout, Style, WallEdge
from cirn_mj.world.scene import SHELL_PREFIX

TILE_HALF_HEIGHT = 0.0005  # a room's floor: a sheet just above the house floor, not collided


def _outline_walls(outline) -> tuple[WallEdge, ...]:
    return tuple(WallEdge(outline[i], outline[(i + 1) % len(outline)]) for i in range(len(outline)))


def _on_outline(walls, span: WallSpan, cell) -> Opening:
    """The front door's span as an opening of the outline wall that holds it."""
    axis, line, _, _ = _side(cell, span.side)
    a = (span.lo, line) if axis == "x" else (line, span.lo)
    b = (span.hi, line) if axis == "x" else (line, span.hi)
    for i, wall in enumerate(walls):
        dx, dy = wall.direction
        ua = (a[0] - wall.start[0]) * dx + (a[1] - wall.start[1]) * dy
        ub = (b[0] - wall.start[0]) * dx + (b[1] - wall.start[1]) * dy
        off = abs((a[0] - wall.start[0]) * dy - (a[1] - wall.start[1]) * dx)
        if off < 1e-6 and -1e-6 <= min(ua, ub) and max(ua, ub) <= wall.length + 1e-6:
            return Opening("door", i, round(min(ua, ub), 4), round(max(ua, ub), 4), 0.0, DOOR_HEIGHT)
    raise AssertionError(f"the front door {span} lies on no outer wall")  # the plan puts it on one


def _floor_material(asset: Element, name: str, style: Style) -> str:
    material = f"floor_{name}"
    if style.floor_checker:
        asset.add("texture", name=material, type="2d", builtin="checker", width=64, height=64,
                  rgb1=_f(style.floor_rgb1), rgb2=_f(style.floor_rgb2))
        asset.add("material", name=material, texture=material, texuniform=True, texrepeat=(2.0, 2.0))
    else:
        asset.add("material", name=material, rgba=_f((*style.floor_rgb1, 1.0)))
    return material


def _interior_walls(worldbody: Element, plan: HousePlan) -> None:
    """A wall on the centre line of each shared side, run on by half its thickness at both
    ends to close the junctions; an open doorway cut through it up to the lintel."""
    h = INTERIOR_WALL / 2
    for k, (a, b, axis, line, lo, hi) in enumerate(plan.walls):
        start, end = ((lo - h, line), (hi + h, line)) if axis == "x" else ((line, lo - h), (line, hi + h))
        wall = WallEdge(start, end)
        cuts = sorted((d.lo - lo + h, d.hi - lo + h) for d in plan.doorways
                      if set(d.rooms) == {a, b} and not d.open_plan)
        u = 0.0
        for j, (c0, c1) in enumerate(cuts):
            _wall_box(worldbody, f"{SHELL_PREFIX}iwall{k}_{j}", wall, u, c0, 0.0, WALL_HEIGHT, "wall",
                      depth=INTERIOR_WALL, offset=h)
            _wall_box(worldbody, f"{SHELL_PREFIX}ilintel{k}_{j}", wall, c0, c1, DOOR_HEIGHT,
                      WALL_HEIGHT, "wall", depth=INTERIOR_WALL, offset=h)
            u = c1
        _wall_box(worldbody, f"{SHELL_PREFIX}iwall{k}_{len(cuts)}", wall, u, wall.length, 0.0,
                  WALL_HEIGHT, "wall", depth=INTERIOR_WALL, offset=h)


def house_shell(plan: HousePlan, styles: dict[str, Style], name: str) -> Element:
    """The house's own part (module docstring); walls and doors in the living room's style."""
    root, asset, worldbody = scene_root(name)
    for room in plan.rooms:  # one light a room: MuJoCo's renderer lights at most eight
        x0, y0, x1, y1 = room.cell
        worldbody.add("light", name=f"{SHELL_PREFIX}light_{room.name}", directional=False,
                      castshadow=False, diffuse=(0.45, 0.45, 0.42), specular=(0.05, 0.05, 0.05),
                      pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT - 0.1)),
                      dir=(0.0, 0.0, -1.0), attenuation=(1.0, 0.0, 0.0))
    walls = _outline_walls(plan.outline)
    door = next(s for s in plan.spans if s.kind == "door")
    outline = SceneLayout("house", 0, "", Footprint(plan.outline), walls,
                          (_on_outline(walls, door, plan.room(door.room).cell),),
                          styles["living_room"])
    _shell(asset, worldbody, outline)
    for room in plan.rooms:
        x0, y0, x1, y1 = room.cell
        worldbody.add("geom", name=f"{SHELL_PREFIX}floor_{room.name}", type="box",
                      contype=0, conaffinity=0, material=_floor_material(asset, room.name, styles[room.name]),
                      size=_f(((x1 - x0) / 2, (y1 - y0) / 2, TILE_HALF_HEIGHT)),
                      pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, TILE_HALF_HEIGHT)))
    _interior_walls(worldbody, plan)
    return root


def cell_polygon(cell) -> list[list[float]]:
    """A cell as a counter-clockwise polygon (the manifest's form)."""
    x0, y0, x1, y1 = (float(v) for v in np.round(cell, 4))
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
