"""Bathroom fixtures and objects."""

from __future__ import annotations

import math

from cirn_mj.scenegen.models.parts import (BRIGHTS, STEEL, WHITE, box, cyl, ellipsoid, mesh, model,
                                           pick)
from cirn_mj.scenegen.models.registry import register
from cirn_mj.scenegen.spec import Surface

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
