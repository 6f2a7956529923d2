"""Bedroom furniture and objects."""

from __future__ import annotations

import math

from cirn_mj.scenegen.models.parts import (BRIGHTS, DARK, FABRICS, STEEL, WHITE, WOODS, box, cyl,
                                           ellipsoid, mesh, model, pick, sphere)
from cirn_mj.scenegen.models.registry import register
from cirn_mj.scenegen.spec import Surface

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
