"""Things on walls: paintings, mirrors, windows, switches, towel holders."""

from __future__ import annotations

import math

from cirn_mj.scenegen.models.parts import (BRIGHTS, FABRICS, STEEL, WHITE, WOODS, box, cyl,
                                           ellipsoid, model, pick)
from cirn_mj.scenegen.models.registry import register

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
