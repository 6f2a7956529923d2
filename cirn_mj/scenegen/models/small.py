"""Small objects of any room: laptops, remotes, vases, boxes, balls, and the like."""

from __future__ import annotations

import math

from cirn_mj.scenegen.models.parts import (BLACK, BRIGHTS, DARK, FABRICS, STEEL, WHITE, WOODS, box,
                                           capsule, cyl, ellipsoid, mesh, model, pick, sphere)
from cirn_mj.scenegen.models.registry import register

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
