"""The look of every object class: a registry from class name to a builder of `ObjectModel`.

Builders take the scene's random generator (sizes and colours vary within what is typical
for the class) and return geoms in the object's frame (origin at the bottom centre, back at
-y). They use few geoms per object, since the number of geoms sets the render cost, but
enough that a person knows the object: a mug has a handle, a laptop a screen and keyboard,
a lamp a shade, a painting a frame.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache

import numpy as np

from cirn_mj.core.errors import unknown
from cirn_mj.scenegen.meshes import MESHES
from cirn_mj.scenegen.spec import Geom, ObjectModel, Surface

Builder = Callable[..., ObjectModel]
REGISTRY: dict[str, Builder] = {}

# Palettes (linear RGB in 0..1).
WOODS = ((0.55, 0.38, 0.22), (0.66, 0.5, 0.33), (0.42, 0.28, 0.17), (0.78, 0.66, 0.5))
STONES = ((0.86, 0.85, 0.81), (0.3, 0.3, 0.33), (0.62, 0.57, 0.52), (0.93, 0.93, 0.93))
FABRICS = ((0.33, 0.4, 0.58), (0.62, 0.3, 0.26), (0.44, 0.52, 0.4), (0.72, 0.66, 0.55),
           (0.32, 0.32, 0.35), (0.55, 0.45, 0.6))
BRIGHTS = ((0.85, 0.2, 0.2), (0.2, 0.55, 0.85), (0.95, 0.75, 0.2), (0.3, 0.7, 0.35),
           (0.9, 0.5, 0.15), (0.6, 0.3, 0.7))
WHITE = (0.93, 0.93, 0.91)
STEEL = (0.68, 0.7, 0.73)
BLACK = (0.07, 0.07, 0.08)
DARK = (0.18, 0.18, 0.2)


def register(*classes: str):
    def wrap(builder: Builder) -> Builder:
        for cls in classes:
            REGISTRY[cls] = builder
        return builder
    return wrap


def build_model(cls: str, rng: np.random.Generator, **hints) -> ObjectModel:
    """The model of one instance of `cls` (hints such as `width` are used where they apply)."""
    try:
        builder = REGISTRY[cls]
    except KeyError:
        raise unknown("object class with a model", cls, sorted(REGISTRY)) from None
    return builder(cls, rng, **hints)


# --- geometry helpers -------------------------------------------------------------------

def _rgba(rgb, alpha: float = 1.0):
    return (round(rgb[0], 3), round(rgb[1], 3), round(rgb[2], 3), alpha)


def pick(rng: np.random.Generator, palette, jitter: float = 0.04):
    """A colour from `palette`, varied a little."""
    base = np.asarray(palette[int(rng.integers(len(palette)))])
    return tuple(np.clip(base + rng.uniform(-jitter, jitter, 3), 0.0, 1.0))


def box(hx, hy, hz, x=0.0, y=0.0, z=None, rgb=WHITE, euler=(0.0, 0.0, 0.0), alpha=1.0) -> Geom:
    """A box of half-sizes (hx, hy, hz); by default standing on z = 0."""
    return Geom("box", (hx, hy, hz), (x, y, hz if z is None else z), euler, _rgba(rgb, alpha))


def cyl(r, hh, x=0.0, y=0.0, z=None, rgb=WHITE, euler=(0.0, 0.0, 0.0)) -> Geom:
    return Geom("cylinder", (r, hh), (x, y, hh if z is None else z), euler, _rgba(rgb))


def sphere(r, x=0.0, y=0.0, z=None, rgb=WHITE) -> Geom:
    return Geom("sphere", (r,), (x, y, r if z is None else z), (0.0, 0.0, 0.0), _rgba(rgb))


def ellipsoid(rx, ry, rz, x=0.0, y=0.0, z=None, rgb=WHITE, euler=(0.0, 0.0, 0.0)) -> Geom:
    return Geom("ellipsoid", (rx, ry, rz), (x, y, rz if z is None else z), euler, _rgba(rgb))


def capsule(r, hh, x=0.0, y=0.0, z=0.0, rgb=WHITE, euler=(0.0, 0.0, 0.0)) -> Geom:
    return Geom("capsule", (r, hh), (x, y, z), euler, _rgba(rgb))


def mesh(name, x=0.0, y=0.0, z=0.0, rgb=WHITE, euler=(0.0, 0.0, 0.0)) -> Geom:
    return Geom("mesh", (), (x, y, z), euler, _rgba(rgb), mesh=name)


def _rotation(euler) -> np.ndarray:
    """MJCF's default euler sequence "xyz" (intrinsic, about the moving axes)."""
    a, b, c = euler
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    return rx @ ry @ rz


@lru_cache(maxsize=None)
def _mesh_bounds(name: str) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = MESHES[name]().bounds
    return np.asarray(lo), np.asarray(hi)


def geom_corners(geom: Geom) -> np.ndarray:
    """The 8 corners of a geom's local bounding box, in its object's frame."""
    s = geom.size
    if geom.type == "mesh":
        lo, hi = _mesh_bounds(geom.mesh)
    else:
        if geom.type in ("box", "ellipsoid"):
            half = s
        elif geom.type == "sphere":
            half = (s[0],) * 3
        elif geom.type == "cylinder":
            half = (s[0], s[0], s[1])
        else:  # capsule
            half = (s[0], s[0], s[1] + s[0])
        hi = np.asarray(half, dtype=float)
        lo = -hi
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    return corners @ _rotation(geom.euler).T + np.asarray(geom.pos)


def model(cls: str, geoms, surfaces=()) -> ObjectModel:
    """An `ObjectModel` whose bounds are computed from its geoms."""
    corners = np.concatenate([geom_corners(g) for g in geoms])
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    bounds = tuple(round(float(v), 5) for v in (*lo, *hi))
    return ObjectModel(cls, tuple(geoms), bounds, tuple(surfaces))


def top_surface(hx, hy, z, margin=0.03) -> Surface:
    return Surface(-hx + margin, hx - margin, -hy + margin, hy - margin, z)


# --- kitchen fixtures -------------------------------------------------------------------

@register("CounterTop")
def counter_top(cls, rng, width=None, **_):
    w = width or float(rng.choice([0.8, 1.0, 1.2, 1.4]))
    hx, hy, h = w / 2, 0.3, 0.9
    wood, stone = pick(rng, WOODS), pick(rng, STONES)
    geoms = [box(hx - 0.01, hy - 0.03, 0.42, y=-0.03, z=0.46, rgb=wood),
             box(hx - 0.01, hy - 0.04, 0.04, y=-0.05, z=0.04, rgb=DARK),  # toe kick
             box(hx, hy, 0.02, z=h - 0.02, rgb=stone),
             box(hx - 0.06, 0.01, 0.008, y=hy - 0.02, z=0.8, rgb=STEEL)]  # drawer handle
    return model(cls, geoms, [top_surface(hx, hy, h)])


@register("Sink")
def sink(cls, rng, room_type="kitchen", **_):
    if room_type == "bathroom":
        w, hy, h = float(rng.choice([0.6, 0.7, 0.8])), 0.25, 0.85
    else:
        w, hy, h = 0.9, 0.3, 0.9
    hx = w / 2
    basin_hx = min(0.22, hx - 0.12)
    geoms = [box(hx - 0.01, hy - 0.03, h / 2 - 0.03, y=-0.03, z=h / 2 - 0.01, rgb=pick(rng, WOODS)),
             box(hx, hy, 0.02, z=h - 0.02, rgb=pick(rng, STONES)),
             box(basin_hx, 0.16, 0.004, y=0.02, z=h + 0.001, rgb=(0.55, 0.57, 0.6)),  # basin
             cyl(0.015, 0.1, y=-hy + 0.07, z=h + 0.1, rgb=STEEL),  # faucet column
             box(0.012, 0.06, 0.012, y=-hy + 0.12, z=h + 0.19, rgb=STEEL)]  # spout
    side = hx - basin_hx - 0.04
    surfaces = [Surface(-hx + 0.03, -basin_hx - 0.02, -hy + 0.03, hy - 0.03, h)] if side > 0.08 else []
    if side > 0.08:
        surfaces.append(Surface(basin_hx + 0.02, hx - 0.03, -hy + 0.03, hy - 0.03, h))
    return model(cls, geoms, surfaces)


@register("StoveBurner")
def stove(cls, rng, **_):
    hx, hy, h = 0.38, 0.3, 0.9
    body = pick(rng, (WHITE, STEEL, DARK), 0.02)
    geoms = [box(hx, hy, h / 2 - 0.01, z=h / 2 - 0.01, rgb=body),
             box(hx - 0.06, 0.005, 0.18, y=hy + 0.004, z=0.45, rgb=BLACK)]  # oven window
    for x in (-0.18, 0.18):
        for y in (-0.12, 0.12):
            geoms.append(cyl(0.085, 0.006, x=x, y=y, z=h - 0.014, rgb=BLACK))
    return model(cls, geoms, [Surface(-hx + 0.05, hx - 0.05, -hy + 0.05, hy - 0.05, h - 0.008)])


@register("Fridge")
def fridge(cls, rng, **_):
    hx, hy, h = 0.36, 0.34, float(rng.uniform(1.7, 1.9))
    body = pick(rng, (WHITE, STEEL, (0.85, 0.85, 0.82)), 0.02)
    geoms = [box(hx, hy, h / 2, rgb=body),
             box(hx - 0.01, 0.004, 0.006, y=hy + 0.002, z=h * 0.62, rgb=DARK),  # door gap
             box(0.012, 0.02, 0.22, x=hx - 0.07, y=hy + 0.02, z=h * 0.8, rgb=STEEL),
             box(0.012, 0.02, 0.16, x=hx - 0.07, y=hy + 0.02, z=h * 0.45, rgb=STEEL)]
    return model(cls, geoms)


@register("Cabinet")
def wall_cabinet(cls, rng, width=None, **_):
    """An upper cabinet; its frame origin is at its bottom, it hangs on a wall."""
    w = width or float(rng.choice([0.6, 0.8, 1.0]))
    hx, hy, hh = w / 2, 0.17, 0.33
    geoms = [box(hx, hy, hh, rgb=pick(rng, WOODS)),
             box(0.004, 0.004, hh - 0.02, y=hy + 0.002, z=hh, rgb=DARK),  # between the doors
             box(0.01, 0.015, 0.06, x=-0.05, y=hy + 0.012, z=0.12, rgb=STEEL),
             box(0.01, 0.015, 0.06, x=0.05, y=hy + 0.012, z=0.12, rgb=STEEL)]
    return model(cls, geoms)


@register("Microwave")
def microwave(cls, rng, **_):
    hx, hy, hh = 0.25, 0.18, 0.15
    body = pick(rng, (WHITE, STEEL, DARK), 0.02)
    geoms = [box(hx, hy, hh, rgb=body),
             box(0.15, 0.004, 0.1, x=-0.05, y=hy + 0.002, z=hh, rgb=BLACK),
             box(0.04, 0.004, 0.1, x=0.19, y=hy + 0.002, z=hh, rgb=(0.4, 0.42, 0.45))]
    return model(cls, geoms)


@register("DiningTable", "CoffeeTable", "Desk", "SideTable")
def table(cls, rng, **_):
    w, d, h = {"DiningTable": (rng.uniform(1.1, 1.5), rng.uniform(0.75, 0.9), 0.75),
               "CoffeeTable": (rng.uniform(0.9, 1.2), rng.uniform(0.5, 0.65), 0.42),
               "Desk": (rng.uniform(1.0, 1.3), 0.6, 0.75),
               "SideTable": (rng.uniform(0.45, 0.55), 0.45, rng.uniform(0.55, 0.65))}[cls]
    hx, hy, t = round(float(w) / 2, 3), round(float(d) / 2, 3), 0.025
    h = round(float(h), 3)
    wood = pick(rng, WOODS)
    geoms = [box(hx, hy, t, z=h - t, rgb=wood)]
    if cls in ("Desk", "SideTable"):  # panel sides, a drawer front
        geoms += [box(0.015, hy - 0.02, (h - 2 * t) / 2, x=-hx + 0.03, rgb=wood),
                  box(0.015, hy - 0.02, (h - 2 * t) / 2, x=hx - 0.03, rgb=wood),
                  box(hx - 0.05, 0.01, 0.06, y=hy - 0.03, z=h - 2 * t - 0.06, rgb=pick(rng, WOODS))]
    else:
        leg = 0.025
        for sx in (-1, 1):
            for sy in (-1, 1):
                geoms.append(box(leg, leg, (h - 2 * t) / 2, x=sx * (hx - 0.06), y=sy * (hy - 0.06),
                                 rgb=wood))
    return model(cls, geoms, [top_surface(hx, hy, h)])


@register("Chair")
def chair(cls, rng, **_):
    wood = pick(rng, WOODS)
    hx = hy = 0.22
    seat = 0.46
    geoms = [box(hx, hy, 0.025, z=seat, rgb=wood),
             box(hx, 0.02, 0.22, y=-hy + 0.02, z=seat + 0.24, rgb=wood)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            geoms.append(box(0.02, 0.02, (seat - 0.025) / 2, x=sx * (hx - 0.03), y=sy * (hy - 0.03),
                             rgb=wood))
    return model(cls, geoms)


@register("GarbageCan", "LaundryHamper")
def bin_(cls, rng, **_):
    r, hh = (0.15, 0.17) if cls == "GarbageCan" else (0.22, 0.3)
    colour = pick(rng, (STEEL, DARK, WHITE, (0.3, 0.45, 0.6))) if cls == "GarbageCan" \
        else pick(rng, ((0.75, 0.65, 0.45), (0.9, 0.9, 0.88), (0.5, 0.55, 0.6)))
    geoms = [cyl(r, hh, rgb=colour), cyl(r + 0.01, 0.012, z=2 * hh, rgb=DARK)]
    return model(cls, geoms)


@register("Shelf")
def shelf(cls, rng, width=None, **_):
    """A wall shelf: a plank on two brackets; its frame origin is at the plank's bottom."""
    w = width or float(rng.choice([0.6, 0.8, 1.0]))
    hx, hy = w / 2, 0.12
    wood = pick(rng, WOODS)
    geoms = [box(hx, hy, 0.015, rgb=wood),
             box(0.01, hy - 0.02, 0.05, x=-hx + 0.08, z=-0.05, rgb=DARK),
             box(0.01, hy - 0.02, 0.05, x=hx - 0.08, z=-0.05, rgb=DARK)]
    return model(cls, geoms, [top_surface(hx, hy, 0.03, margin=0.02)])


# --- living room ------------------------------------------------------------------------

@register("Sofa", "ArmChair")
def sofa(cls, rng, **_):
    w = float(rng.uniform(1.8, 2.2)) if cls == "Sofa" else float(rng.uniform(0.8, 0.95))
    hx, hy = w / 2, 0.43
    fabric = pick(rng, FABRICS)
    darker = tuple(c * 0.82 for c in fabric)
    arm = 0.1
    geoms = [box(hx, hy, 0.2, rgb=darker),
             box(hx - arm, hy - 0.1, 0.06, y=0.08, z=0.46, rgb=fabric),  # seat cushion
             box(hx, 0.09, 0.2, y=-hy + 0.09, z=0.6, rgb=darker),  # back
             box(arm / 2, hy, 0.12, x=-hx + arm / 2, z=0.52, rgb=darker),
             box(arm / 2, hy, 0.12, x=hx - arm / 2, z=0.52, rgb=darker)]
    return model(cls, geoms, [Surface(-hx + arm + 0.05, hx - arm - 0.05, -hy + 0.25, hy - 0.1, 0.52)])


@register("TVStand", "Dresser")
def cabinet_unit(cls, rng, **_):
    if cls == "TVStand":
        hx, hy, h = float(rng.uniform(0.6, 0.8)), 0.22, 0.5
    else:
        hx, hy, h = float(rng.uniform(0.5, 0.65)), 0.25, float(rng.uniform(0.8, 0.95))
    wood = pick(rng, WOODS)
    front = pick(rng, WOODS)
    geoms = [box(hx, hy, h / 2, rgb=wood)]
    rows = 2 if cls == "TVStand" else 3
    for i in range(rows):  # drawer fronts with a gap between
        zc = h * (i + 0.5) / rows
        geoms.append(box(hx - 0.03, 0.006, h / rows / 2 - 0.02, y=hy + 0.003, z=zc, rgb=front))
    return model(cls, geoms, [top_surface(hx, hy, h)])


@register("ShelvingUnit")
def shelving_unit(cls, rng, **_):
    hx, hy, h = float(rng.uniform(0.4, 0.5)), 0.18, 1.8
    wood = pick(rng, WOODS)
    levels = (0.04, 0.5, 0.95, 1.4, 1.78)
    geoms = [box(0.015, hy, h / 2, x=-hx + 0.015, rgb=wood), box(0.015, hy, h / 2, x=hx - 0.015, rgb=wood),
             box(hx, 0.01, h / 2, y=-hy + 0.01, rgb=tuple(c * 0.8 for c in wood))]
    geoms += [box(hx - 0.03, hy - 0.01, 0.015, y=0.01, z=z, rgb=wood) for z in levels]
    surfaces = [Surface(-hx + 0.05, hx - 0.05, -hy + 0.04, hy - 0.03, z + 0.015, clearance=0.38)
                for z in levels[:-1]]
    return model(cls, geoms, surfaces)


@register("FloorLamp")
def floor_lamp(cls, rng, **_):
    geoms = [cyl(0.14, 0.015, rgb=DARK), cyl(0.012, 0.7, z=0.72, rgb=STEEL),
             mesh("lampshade", z=1.38, rgb=pick(rng, ((0.95, 0.9, 0.78), (0.9, 0.85, 0.8), WHITE)))]
    return model(cls, geoms)


@register("HousePlant")
def house_plant(cls, rng, small=False, **_):
    s = 0.45 if small else 1.0
    green = pick(rng, ((0.2, 0.5, 0.2), (0.3, 0.55, 0.25), (0.15, 0.42, 0.25)))
    pot_rgb = pick(rng, ((0.7, 0.4, 0.25), WHITE, DARK))
    if small:
        geoms = [cyl(0.06, 0.05, rgb=pot_rgb), sphere(0.09, z=0.17, rgb=green)]
    else:
        geoms = [mesh("plant_pot", rgb=pot_rgb),
                 ellipsoid(0.22 * s, 0.22 * s, 0.3 * s, z=0.55 * s, rgb=green),
                 ellipsoid(0.16 * s, 0.16 * s, 0.22 * s, x=0.06, y=0.04, z=0.85 * s, rgb=green)]
    return model(cls, geoms)


@register("Ottoman")
def ottoman(cls, rng, **_):
    fabric = pick(rng, FABRICS)
    geoms = [box(0.3, 0.3, 0.18, rgb=tuple(c * 0.85 for c in fabric)),
             box(0.29, 0.29, 0.04, z=0.4, rgb=fabric)]
    return model(cls, geoms, [top_surface(0.29, 0.29, 0.44, 0.06)])


@register("Television")
def television(cls, rng, **_):
    w = float(rng.uniform(0.8, 1.1))
    hx, hh = w / 2, w * 0.29
    geoms = [box(0.15, 0.1, 0.01, rgb=DARK),  # foot
             box(0.03, 0.02, 0.06, y=-0.02, z=0.08, rgb=DARK),  # neck
             box(hx, 0.025, hh, y=-0.02, z=0.14 + hh, rgb=DARK),  # frame
             box(hx - 0.02, 0.004, hh - 0.02, y=0.007, z=0.14 + hh, rgb=(0.05, 0.08, 0.14))]
    return model(cls, geoms)


# --- wall items ---------------------------------------------------------------------------
# Their frame origin is at the bottom of the item, their back (-y) against the wall.

@register("Painting")
def painting(cls, rng, **_):
    hx, hh = float(rng.uniform(0.3, 0.5)), float(rng.uniform(0.22, 0.35))
    frame = pick(rng, WOODS + ((0.1, 0.1, 0.1), (0.8, 0.7, 0.4)))
    geoms = [box(hx, 0.015, hh, y=0.015, rgb=frame),
             box(hx - 0.05, 0.003, hh - 0.05, y=0.032, z=hh, rgb=pick(rng, FABRICS, 0.1)),
             box((hx - 0.05) * 0.45, 0.003, (hh - 0.05) * 0.4, x=-(hx - 0.05) * 0.3, y=0.036,
                 z=hh * 1.2, rgb=pick(rng, BRIGHTS)),
             ellipsoid((hx - 0.05) * 0.3, 0.003, (hh - 0.05) * 0.35, x=(hx - 0.05) * 0.35, y=0.036,
                       z=hh * 0.8, rgb=pick(rng, BRIGHTS))]
    return model(cls, geoms)


@register("Mirror")
def mirror(cls, rng, width=None, **_):
    hx = (width or 0.6) / 2
    hh = float(rng.uniform(0.3, 0.4))
    geoms = [box(hx, 0.012, hh, y=0.012, rgb=pick(rng, (STEEL, WHITE, WOODS[0]))),
             box(hx - 0.03, 0.003, hh - 0.03, y=0.026, z=hh, rgb=(0.72, 0.8, 0.86))]
    return model(cls, geoms)


@register("Window")
def window(cls, rng, width=1.0, height=1.1, **_):
    hx, hh = width / 2, height / 2
    geoms = [box(hx, 0.02, hh, y=0.0, rgb=WHITE),
             box(hx - 0.05, 0.004, hh - 0.05, y=0.021, z=hh, rgb=(0.62, 0.78, 0.92)),
             box(0.015, 0.006, hh - 0.05, y=0.026, z=hh, rgb=WHITE),  # mullion
             box(hx + 0.04, 0.06, 0.02, y=0.04, z=0.0, rgb=WHITE)]  # sill
    return model(cls, geoms)


@register("Blinds")
def blinds(cls, rng, width=1.0, height=1.1, **_):
    hx = width / 2 - 0.03
    colour = pick(rng, (WHITE, (0.85, 0.8, 0.7), (0.6, 0.6, 0.62)), 0.02)
    slats = 6
    drop = height * 0.6
    geoms = [box(hx + 0.02, 0.03, 0.025, y=0.07, z=drop, rgb=colour)]  # head rail
    for i in range(slats):
        z = drop - 0.04 - i * (drop - 0.05) / slats
        geoms.append(box(hx, 0.022, 0.012, y=0.07, z=z, rgb=colour, euler=(0.35, 0.0, 0.0)))
    return model(cls, geoms)


@register("LightSwitch")
def light_switch(cls, rng, **_):
    return model(cls, [box(0.04, 0.006, 0.06, y=0.006, rgb=WHITE),
                       box(0.012, 0.006, 0.02, y=0.016, z=0.06, rgb=(0.8, 0.8, 0.78))])


@register("TowelHolder", "HandTowelHolder")
def towel_holder(cls, rng, **_):
    hx = 0.3 if cls == "TowelHolder" else 0.12
    return model(cls, [box(0.012, 0.04, 0.02, x=-hx, y=0.04, rgb=STEEL),
                       box(0.012, 0.04, 0.02, x=hx, y=0.04, rgb=STEEL),
                       cyl(0.01, hx, y=0.075, z=0.02, rgb=STEEL, euler=(0.0, math.pi / 2, 0.0))])


@register("Towel", "HandTowel")
def towel(cls, rng, **_):
    """Hangs over a holder's bar: its frame origin is at the top fold, 0.075 m off the wall."""
    hx, hh = (0.26, 0.32) if cls == "Towel" else (0.1, 0.16)
    colour = pick(rng, FABRICS + (WHITE,), 0.06)
    return model(cls, [box(hx, 0.008, hh, y=0.06, z=-hh + 0.03, rgb=colour),
                       box(hx, 0.008, hh * 0.7, y=0.09, z=-hh * 0.7 + 0.03, rgb=colour)])


@register("ToiletPaperHanger")
def toilet_paper_hanger(cls, rng, **_):
    return model(cls, [box(0.02, 0.02, 0.03, x=-0.075, y=0.02, rgb=STEEL),
                       cyl(0.008, 0.07, y=0.065, z=0.0, rgb=STEEL, euler=(0.0, math.pi / 2, 0.0))])


# --- bedroom ------------------------------------------------------------------------------

@register("Bed")
def bed(cls, rng, **_):
    w = float(rng.choice([1.4, 1.6, 1.8]))
    hx, hy = w / 2, 1.03
    wood, sheet = pick(rng, WOODS), pick(rng, ((0.92, 0.92, 0.9), (0.85, 0.88, 0.95)), 0.03)
    cover = pick(rng, FABRICS)
    geoms = [box(hx, hy, 0.15, z=0.17, rgb=wood),  # frame
             box(hx - 0.03, hy - 0.05, 0.1, y=0.02, z=0.42, rgb=sheet),  # mattress
             box(hx - 0.01, hy * 0.62, 0.02, y=hy * 0.36, z=0.53, rgb=cover),  # blanket
             box(hx, 0.04, 0.5, y=-hy + 0.04, z=0.5, rgb=wood)]  # headboard
    head = Surface(-hx + 0.1, hx - 0.1, -hy + 0.1, -hy + 0.62, 0.52)
    return model(cls, geoms, [head])


@register("Pillow")
def pillow(cls, rng, **_):
    colour = pick(rng, FABRICS + (WHITE, WHITE), 0.05)
    return model(cls, [ellipsoid(0.3, 0.2, 0.07, rgb=colour),
                       box(0.24, 0.15, 0.045, z=0.07, rgb=colour)])


@register("DeskLamp")
def desk_lamp(cls, rng, **_):
    metal = pick(rng, (DARK, STEEL, (0.8, 0.7, 0.35)))
    return model(cls, [cyl(0.08, 0.012, rgb=metal),
                       cyl(0.01, 0.15, z=0.17, rgb=metal),
                       mesh("small_lampshade", z=0.26,
                            rgb=pick(rng, ((0.95, 0.9, 0.78), WHITE, (0.3, 0.45, 0.4))))])


@register("AlarmClock")
def alarm_clock(cls, rng, **_):
    body = pick(rng, BRIGHTS + (DARK,))
    return model(cls, [cyl(0.055, 0.025, z=0.065, rgb=body, euler=(math.pi / 2, 0.0, 0.0)),
                       cyl(0.045, 0.002, y=0.026, z=0.065, rgb=WHITE, euler=(math.pi / 2, 0.0, 0.0)),
                       sphere(0.018, x=-0.035, z=0.115, rgb=STEEL),
                       sphere(0.018, x=0.035, z=0.115, rgb=STEEL),
                       box(0.045, 0.015, 0.006, z=0.006, rgb=DARK)])


@register("CD")
def cd(cls, rng, **_):
    return model(cls, [box(0.071, 0.063, 0.005, rgb=pick(rng, BRIGHTS + (DARK,))),
                       cyl(0.058, 0.0008, z=0.0108, rgb=(0.82, 0.84, 0.88)),
                       cyl(0.012, 0.001, z=0.0112, rgb=(0.3, 0.3, 0.32))])


# --- bathroom -----------------------------------------------------------------------------

@register("Toilet")
def toilet(cls, rng, **_):
    white = pick(rng, (WHITE,), 0.02)
    return model(cls, [mesh("toilet_bowl", y=0.08, rgb=white),
                       ellipsoid(0.2, 0.25, 0.018, y=0.08, z=0.41, rgb=white),  # seat
                       box(0.2, 0.1, 0.2, y=-0.25, z=0.5, rgb=white),  # tank
                       box(0.21, 0.11, 0.015, y=-0.25, z=0.715, rgb=white)],
                 [Surface(-0.16, 0.16, -0.31, -0.19, 0.73)])


@register("Bathtub")
def bathtub(cls, rng, **_):
    hx, hy, h = float(rng.uniform(0.75, 0.85)), 0.37, 0.55
    white = pick(rng, (WHITE,), 0.02)
    t = 0.06
    geoms = [box(hx, hy, 0.05, rgb=white),
             box(hx, t / 2, h / 2, y=-hy + t / 2, rgb=white), box(hx, t / 2, h / 2, y=hy - t / 2, rgb=white),
             box(t / 2, hy, h / 2, x=-hx + t / 2, rgb=white), box(t / 2, hy, h / 2, x=hx - t / 2, rgb=white),
             box(hx - t, hy - t, 0.003, z=0.1, rgb=(0.6, 0.72, 0.8))]
    return model(cls, geoms, [Surface(-hx + 0.01, hx - 0.01, -hy + 0.005, -hy + t - 0.005, h)])


@register("ShowerGlass")
def shower(cls, rng, **_):
    hx, hy = 0.45, 0.45
    return model(cls, [box(hx, hy, 0.04, rgb=WHITE),
                       box(0.005, hy, 0.95, x=hx - 0.005, z=1.0, rgb=(0.75, 0.85, 0.9), alpha=0.35),
                       box(hx, 0.005, 0.95, y=hy - 0.005, z=1.0, rgb=(0.75, 0.85, 0.9), alpha=0.35),
                       cyl(0.06, 0.01, y=-hy + 0.12, z=1.9, rgb=STEEL)])


@register("ToiletPaper")
def toilet_paper(cls, rng, **_):
    """Hangs on its hanger: origin at the roll's axis."""
    return model(cls, [cyl(0.055, 0.05, y=0.065, z=0.0, rgb=WHITE, euler=(0.0, math.pi / 2, 0.0)),
                       cyl(0.02, 0.051, y=0.065, z=0.0, rgb=(0.6, 0.5, 0.38),
                           euler=(0.0, math.pi / 2, 0.0))])


@register("SoapBar")
def soap_bar(cls, rng, **_):
    return model(cls, [ellipsoid(0.045, 0.03, 0.016, rgb=pick(rng, ((0.95, 0.85, 0.6), (0.8, 0.9, 0.95),
                                                                    (0.95, 0.7, 0.75), WHITE)))])


@register("SprayBottle")
def spray_bottle(cls, rng, **_):
    body = pick(rng, BRIGHTS + (WHITE,))
    return model(cls, [cyl(0.038, 0.09, rgb=body),
                       cyl(0.015, 0.025, z=0.205, rgb=WHITE),
                       box(0.018, 0.04, 0.02, y=0.015, z=0.245, rgb=pick(rng, BRIGHTS))])


# --- kitchen targets and small objects -----------------------------------------------------

@register("Toaster")
def toaster(cls, rng, **_):
    body = pick(rng, (STEEL, WHITE, (0.75, 0.2, 0.2), DARK))
    return model(cls, [box(0.14, 0.085, 0.095, z=0.1, rgb=body),
                       box(0.1, 0.016, 0.004, y=-0.032, z=0.197, rgb=BLACK),
                       box(0.1, 0.016, 0.004, y=0.032, z=0.197, rgb=BLACK),
                       box(0.012, 0.02, 0.03, x=0.153, z=0.15, rgb=DARK),
                       box(0.12, 0.07, 0.005, z=0.005, rgb=DARK)])


@register("CoffeeMachine")
def coffee_machine(cls, rng, **_):
    body = pick(rng, (DARK, BLACK, STEEL, WHITE))
    return model(cls, [box(0.12, 0.14, 0.015, z=0.015, rgb=body),  # drip tray
                       box(0.12, 0.05, 0.17, y=-0.09, z=0.17, rgb=body),  # tower
                       box(0.12, 0.14, 0.04, z=0.34, rgb=body),  # head
                       cyl(0.06, 0.07, y=0.04, z=0.1, rgb=(0.25, 0.15, 0.1)),  # carafe
                       cyl(0.062, 0.01, y=0.04, z=0.17, rgb=BLACK)])


@register("Mug", "Cup")
def mug(cls, rng, **_):
    body = pick(rng, BRIGHTS + (WHITE, DARK))
    geoms = [cyl(0.04, 0.05, rgb=body), cyl(0.034, 0.001, z=0.1005, rgb=(0.25, 0.14, 0.08))]
    if cls == "Mug":
        geoms.append(mesh("mug_handle", x=0.045, z=0.05, rgb=body))
    else:
        geoms[0] = cyl(0.035, 0.055, rgb=body)
        geoms[1] = cyl(0.03, 0.001, z=0.1105, rgb=(0.8, 0.85, 0.9))
    return model(cls, geoms)


@register("Apple", "Tomato", "Potato", "Egg")
def produce(cls, rng, **_):
    if cls == "Apple":
        colour = pick(rng, ((0.8, 0.1, 0.1), (0.55, 0.75, 0.2), (0.85, 0.3, 0.15)))
        return model(cls, [sphere(0.04, rgb=colour), cyl(0.004, 0.01, z=0.085, rgb=(0.35, 0.22, 0.1)),
                           ellipsoid(0.012, 0.006, 0.003, x=0.01, z=0.088, rgb=(0.2, 0.5, 0.15))])
    if cls == "Tomato":
        return model(cls, [ellipsoid(0.038, 0.038, 0.032, rgb=(0.85, 0.12, 0.08)),
                           cyl(0.01, 0.003, z=0.064, rgb=(0.2, 0.5, 0.15))])
    if cls == "Potato":
        return model(cls, [ellipsoid(0.055, 0.035, 0.03, rgb=(0.68, 0.52, 0.32))])
    return model(cls, [ellipsoid(0.03, 0.022, 0.022, rgb=(0.95, 0.9, 0.8))])  # lying down


@register("Bread")
def bread(cls, rng, **_):
    crust = pick(rng, ((0.72, 0.46, 0.2), (0.6, 0.36, 0.15)))
    return model(cls, [box(0.13, 0.06, 0.04, z=0.04, rgb=crust),
                       ellipsoid(0.13, 0.06, 0.035, z=0.075, rgb=crust),
                       box(0.002, 0.055, 0.05, x=0.131, z=0.055, rgb=(0.95, 0.88, 0.7))])


@register("Spatula", "Ladle")
def spatula(cls, rng, **_):
    handle = pick(rng, (BLACK, (0.55, 0.38, 0.22), (0.8, 0.2, 0.2)))
    head = box(0.04, 0.035, 0.004, x=0.15, z=0.006, rgb=(0.15, 0.15, 0.15) if cls == "Spatula" else STEEL)
    if cls == "Ladle":
        head = cyl(0.04, 0.02, x=0.16, rgb=STEEL)
    return model(cls, [box(0.11, 0.012, 0.007, x=0.0, z=0.008, rgb=handle), head])


@register("Knife", "ButterKnife", "Fork", "Spoon")
def cutlery(cls, rng, **_):
    length = 0.12 if cls == "Knife" else 0.09
    blade = {"Knife": box(0.07, 0.013, 0.002, x=0.1, z=0.003, rgb=STEEL),
             "ButterKnife": box(0.05, 0.009, 0.002, x=0.08, z=0.003, rgb=STEEL),
             "Fork": box(0.03, 0.012, 0.002, x=0.075, z=0.003, rgb=STEEL),
             "Spoon": ellipsoid(0.03, 0.018, 0.004, x=0.08, z=0.004, rgb=STEEL)}[cls]
    handle = box(length / 2, 0.008, 0.006, x=-0.02, z=0.006, rgb=BLACK if cls == "Knife" else STEEL)
    return model(cls, [handle, blade])


@register("Bowl")
def bowl(cls, rng, **_):
    return model(cls, [mesh("bowl", rgb=pick(rng, BRIGHTS + (WHITE, WHITE)))])


@register("Plate")
def plate(cls, rng, **_):
    colour = pick(rng, (WHITE, WHITE, (0.7, 0.8, 0.9)), 0.02)
    return model(cls, [cyl(0.08, 0.005, rgb=colour), cyl(0.12, 0.004, z=0.013, rgb=colour)])


@register("Pot", "Pan")
def pot(cls, rng, **_):
    metal = pick(rng, (STEEL, DARK, (0.6, 0.25, 0.2)))
    if cls == "Pot":
        geoms = [mesh("pot", rgb=metal), box(0.04, 0.012, 0.008, x=0.135, z=0.12, rgb=DARK),
                 box(0.04, 0.012, 0.008, x=-0.135, z=0.12, rgb=DARK)]
    else:
        geoms = [cyl(0.12, 0.022, rgb=metal), cyl(0.108, 0.001, z=0.0445, rgb=DARK),
                 box(0.09, 0.012, 0.008, x=0.2, z=0.035, rgb=BLACK)]
    return model(cls, geoms)


@register("Kettle")
def kettle(cls, rng, **_):
    metal = pick(rng, (STEEL, WHITE, (0.75, 0.2, 0.2), DARK))
    return model(cls, [mesh("kettle", rgb=metal), sphere(0.015, z=0.2, rgb=BLACK),
                       box(0.012, 0.012, 0.05, x=-0.1, z=0.12, rgb=BLACK, euler=(0.0, -0.3, 0.0)),
                       box(0.06, 0.012, 0.01, x=0.05, z=0.22, rgb=BLACK)])


@register("SaltShaker", "PepperShaker")
def shaker(cls, rng, **_):
    body = WHITE if cls == "SaltShaker" else DARK
    return model(cls, [cyl(0.02, 0.035, rgb=(0.85, 0.9, 0.93)),
                       cyl(0.021, 0.012, z=0.08, rgb=STEEL),
                       cyl(0.017, 0.025, z=0.03, rgb=body)])


@register("Bottle", "WineBottle", "SoapBottle")
def bottles(cls, rng, **_):
    if cls == "WineBottle":
        return model(cls, [mesh("wine_bottle", rgb=pick(rng, ((0.1, 0.3, 0.12), (0.3, 0.08, 0.1)))),
                           cyl(0.038, 0.04, z=0.12, rgb=(0.92, 0.88, 0.75))])
    if cls == "Bottle":
        return model(cls, [mesh("bottle", rgb=pick(rng, ((0.5, 0.7, 0.85), (0.3, 0.6, 0.35), WHITE))),
                           cyl(0.013, 0.012, z=0.25, rgb=pick(rng, BRIGHTS))])
    return model(cls, [box(0.04, 0.025, 0.07, rgb=pick(rng, BRIGHTS)), cyl(0.01, 0.02, z=0.16, rgb=WHITE),
                       box(0.025, 0.008, 0.006, y=0.01, z=0.18, rgb=WHITE)])


@register("PaperTowelRoll")
def paper_towel(cls, rng, **_):
    return model(cls, [cyl(0.06, 0.11, rgb=WHITE), cyl(0.02, 0.111, rgb=(0.6, 0.5, 0.38)),
                       cyl(0.08, 0.005, rgb=STEEL)])


@register("DishSponge", "Sponge")
def sponge(cls, rng, **_):
    return model(cls, [box(0.05, 0.035, 0.012, rgb=(0.95, 0.85, 0.25)),
                       box(0.05, 0.035, 0.005, z=0.029, rgb=(0.25, 0.55, 0.3))])


@register("Lettuce")
def lettuce(cls, rng, **_):
    return model(cls, [sphere(0.075, rgb=(0.45, 0.72, 0.3)), ellipsoid(0.085, 0.085, 0.05, z=0.06,
                                                                       rgb=(0.3, 0.6, 0.22))])


# --- generic small objects ------------------------------------------------------------------

@register("Laptop")
def laptop(cls, rng, **_):
    shell = pick(rng, (STEEL, DARK, (0.85, 0.85, 0.87)))
    hx, hy = 0.16, 0.11
    lid = 0.3  # tilt back from vertical, radians
    return model(cls, [box(hx, hy, 0.009, rgb=shell),
                       box(hx - 0.02, hy * 0.45, 0.001, y=0.02, z=0.019, rgb=BLACK),  # keyboard
                       box(0.04, 0.025, 0.001, y=-hy + 0.2, z=0.0185, rgb=DARK),  # touchpad
                       box(hx, 0.005, hy, y=-hy - hy * math.sin(lid), z=0.012 + hy * math.cos(lid),
                           rgb=shell, euler=(-lid, 0.0, 0.0)),
                       box(hx - 0.012, 0.001, hy - 0.012, y=-hy - hy * math.sin(lid) + 0.0055 * math.cos(lid),
                           z=0.012 + hy * math.cos(lid) + 0.0055 * math.sin(lid),
                           rgb=(0.2, 0.35, 0.6), euler=(-lid, 0.0, 0.0))])


@register("RemoteControl")
def remote(cls, rng, **_):
    return model(cls, [box(0.02, 0.085, 0.01, rgb=BLACK),
                       box(0.008, 0.008, 0.002, y=0.06, z=0.021, rgb=(0.8, 0.15, 0.15)),
                       box(0.013, 0.035, 0.002, y=-0.01, z=0.021, rgb=(0.45, 0.45, 0.48))])


@register("Vase")
def vase(cls, rng, **_):
    colour = pick(rng, BRIGHTS + (WHITE, (0.3, 0.5, 0.6)))
    return model(cls, [mesh("vase", rgb=colour), sphere(0.035, z=0.36, rgb=pick(rng, BRIGHTS)),
                       sphere(0.03, x=0.04, z=0.34, rgb=pick(rng, BRIGHTS))])


_SIMPLE_BOXES = {
    # class: (half-size x, y, z ranges, palette)
    "Book": ((0.07, 0.1), (0.1, 0.13), (0.01, 0.025), BRIGHTS + FABRICS),
    "Newspaper": ((0.14, 0.16), (0.2, 0.22), (0.004, 0.006), ((0.88, 0.87, 0.82),)),
    "Box": ((0.1, 0.18), (0.08, 0.14), (0.06, 0.12), ((0.72, 0.56, 0.38), (0.8, 0.65, 0.45))),
    "CreditCard": ((0.043, 0.043), (0.027, 0.027), (0.001, 0.001), BRIGHTS),
    "CellPhone": ((0.036, 0.036), (0.075, 0.075), (0.004, 0.004), (BLACK, DARK, WHITE)),
    "TissueBox": ((0.12, 0.12), (0.065, 0.065), (0.05, 0.06), (WHITE, (0.6, 0.75, 0.85), (0.9, 0.8, 0.85))),
    "Cloth": ((0.12, 0.18), (0.1, 0.15), (0.004, 0.008), FABRICS),
    "Pen": ((0.07, 0.07), (0.005, 0.005), (0.005, 0.005), ((0.1, 0.2, 0.7), BLACK, (0.8, 0.1, 0.1))),
    "Pencil": ((0.085, 0.085), (0.004, 0.004), (0.004, 0.004), ((0.95, 0.8, 0.2),)),
}


@register(*_SIMPLE_BOXES)
def simple_box(cls, rng, **_):
    (x0, x1), (y0, y1), (z0, z1), palette = _SIMPLE_BOXES[cls]
    hx, hy, hz = (round(float(rng.uniform(a, b)), 4) for a, b in ((x0, x1), (y0, y1), (z0, z1)))
    colour = pick(rng, palette)
    geoms = [box(hx, hy, hz, rgb=colour)]
    if cls == "Book":  # pages seen from the side
        geoms.append(box(0.003, hy - 0.005, hz - 0.003, x=hx + 0.0005, z=hz, rgb=(0.95, 0.93, 0.85)))
    elif cls == "TissueBox":
        geoms.append(ellipsoid(0.04, 0.025, 0.025, z=2 * hz, rgb=WHITE))
    elif cls == "CellPhone":
        geoms.append(box(hx - 0.004, hy - 0.008, 0.0005, z=2 * hz + 0.0005, rgb=(0.1, 0.15, 0.25)))
    return model(cls, geoms)


@register("Statue")
def statue(cls, rng, **_):
    stone = pick(rng, ((0.85, 0.83, 0.78), (0.6, 0.45, 0.3), (0.3, 0.3, 0.32)))
    return model(cls, [box(0.05, 0.05, 0.015, rgb=stone), capsule(0.03, 0.06, z=0.1, rgb=stone),
                       sphere(0.035, z=0.2, rgb=stone)])


@register("KeyChain")
def key_chain(cls, rng, **_):
    return model(cls, [cyl(0.015, 0.002, rgb=STEEL), box(0.025, 0.006, 0.002, x=0.035, rgb=(0.8, 0.7, 0.3))])


@register("Candle")
def candle(cls, rng, **_):
    return model(cls, [cyl(0.03, 0.05, rgb=pick(rng, ((0.95, 0.93, 0.85), (0.8, 0.2, 0.2), (0.9, 0.8, 0.5)))),
                       cyl(0.003, 0.008, z=0.108, rgb=BLACK)])


@register("Watch")
def watch(cls, rng, **_):
    return model(cls, [box(0.012, 0.09, 0.003, rgb=pick(rng, (BLACK, (0.45, 0.3, 0.2), STEEL))),
                       cyl(0.02, 0.005, z=0.008, rgb=STEEL), cyl(0.016, 0.0005, z=0.0135, rgb=WHITE)])


@register("WateringCan")
def watering_can(cls, rng, **_):
    colour = pick(rng, ((0.3, 0.6, 0.35), (0.8, 0.3, 0.2), STEEL))
    return model(cls, [cyl(0.08, 0.09, rgb=colour),
                       cyl(0.012, 0.1, x=0.13, z=0.13, rgb=colour, euler=(0.0, 0.9, 0.0)),
                       box(0.05, 0.01, 0.01, z=0.22, rgb=colour)])


@register("TeddyBear")
def teddy(cls, rng, **_):
    fur = pick(rng, ((0.6, 0.42, 0.25), (0.85, 0.75, 0.6), (0.9, 0.9, 0.88)))
    return model(cls, [ellipsoid(0.08, 0.07, 0.09, rgb=fur), sphere(0.06, z=0.22, rgb=fur),
                       sphere(0.022, x=-0.045, z=0.27, rgb=fur), sphere(0.022, x=0.045, z=0.27, rgb=fur)])


@register("BasketBall")
def basketball(cls, rng, **_):
    return model(cls, [sphere(0.12, rgb=(0.85, 0.45, 0.15))])


@register("BaseballBat", "TennisRacket", "Dumbbell")
def sports(cls, rng, **_):
    if cls == "BaseballBat":
        wood = pick(rng, WOODS)
        return model(cls, [capsule(0.03, 0.2, x=0.1, z=0.03, rgb=wood, euler=(0.0, math.pi / 2, 0.0)),
                           capsule(0.015, 0.15, x=-0.22, z=0.03, rgb=wood, euler=(0.0, math.pi / 2, 0.0))])
    if cls == "TennisRacket":
        return model(cls, [ellipsoid(0.13, 0.1, 0.01, x=0.12, rgb=(0.85, 0.85, 0.2)),
                           box(0.12, 0.012, 0.01, x=-0.1, z=0.01, rgb=BLACK)])
    return model(cls, [cyl(0.04, 0.025, x=-0.08, z=0.04, rgb=DARK, euler=(0.0, math.pi / 2, 0.0)),
                       cyl(0.04, 0.025, x=0.08, z=0.04, rgb=DARK, euler=(0.0, math.pi / 2, 0.0)),
                       cyl(0.012, 0.06, z=0.04, rgb=STEEL, euler=(0.0, math.pi / 2, 0.0))])


@register("ScrubBrush", "Plunger")
def bathroom_tools(cls, rng, **_):
    if cls == "Plunger":
        return model(cls, [ellipsoid(0.07, 0.07, 0.05, z=0.0, rgb=(0.75, 0.15, 0.12)),
                           cyl(0.012, 0.22, z=0.26, rgb=(0.55, 0.38, 0.22))])
    return model(cls, [cyl(0.06, 0.06, rgb=WHITE), cyl(0.012, 0.12, z=0.22, rgb=WHITE)])
