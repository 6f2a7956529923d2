"""Living-room furniture and objects."""

from __future__ import annotations

from cirn_mj.scenegen.models.parts import (DARK, FABRICS, STEEL, WHITE, WOODS, box, cyl, ellipsoid,
                                           mesh, model, pick, sphere, top_surface)
from cirn_mj.scenegen.models.registry import register
from cirn_mj.scenegen.spec import Surface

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
