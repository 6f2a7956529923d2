"""Kitchen fixtures, and the kitchen's targets and small objects."""

from __future__ import annotations

from cirn_mj.scenegen.models.parts import (BLACK, BRIGHTS, DARK, STEEL, STONES, WHITE, WOODS, box,
                                           cyl, ellipsoid, mesh, model, pick, sphere, top_surface)
from cirn_mj.scenegen.models.registry import register
from cirn_mj.scenegen.spec import Surface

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
