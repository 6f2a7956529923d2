"""The parts object models are made of: palettes, geoms in an object's frame (`box`, `cyl`,
`sphere`, `ellipsoid`, `capsule`, `mesh`), their bounding corners and `model`, which makes an
`ObjectModel` whose bounds its geoms decide."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from cirn_mj.scenegen.meshes import MESHES
from cirn_mj.scenegen.spec import Geom, ObjectModel, Surface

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
