"""Meshes for the curved parts that MuJoCo primitives draw badly (a mug handle, a vase).

Every mesh is built by `trimesh` from a few numbers, with low tessellation (a render-speed
budget: triangles are cheap, but not free), and written as OBJ with fixed float formatting
so that regenerating gives the same bytes. Scenes refer to them by name; the files sit in
`meshes/` beside the scene files, shared by all scenes.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from pathlib import Path

import numpy as np
import trimesh

from cirn_mj.core.files import atomic_write

SECTIONS = 14  # around the axis of revolved meshes


def _revolve(profile: list[tuple[float, float]], sections: int = SECTIONS) -> trimesh.Trimesh:
    """A surface of revolution about z from a (radius, z) polyline."""
    return trimesh.creation.revolve(np.asarray(profile, dtype=float), sections=sections)


def _shell(outer: list[tuple[float, float]], thickness: float) -> trimesh.Trimesh:
    """An open vessel: the outer profile, its rim, and the same profile inset by `thickness`."""
    inner = [(max(r - thickness, 0.0), z + (thickness if i == 0 else 0.0))
             for i, (r, z) in enumerate(outer)]
    profile = [(0.0, outer[0][1])] + outer + inner[::-1] + [(0.0, inner[0][1])]
    return _revolve(profile)


def mug_handle() -> trimesh.Trimesh:
    # A ring standing in the x-z plane; half of it is hidden inside the mug's body.
    ring = trimesh.creation.torus(major_radius=0.032, minor_radius=0.007,
                                  major_sections=12, minor_sections=6)
    ring.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    return ring


def toilet_bowl() -> trimesh.Trimesh:
    bowl_mesh = _shell([(0.12, 0.0), (0.17, 0.2), (0.2, 0.4)], 0.015)
    bowl_mesh.apply_scale([1.0, 1.25, 1.0])  # toilets are longer than wide
    return bowl_mesh


# The other meshes are a (radius, z) profile each: an open vessel's outer profile and wall
# thickness (`_shell`; a lampshade is a truncated cone, open at both ends, wider end down), or
# a solid of revolution's outline (`_revolve`).
VESSELS = {
    "bowl": ([(0.035, 0.0), (0.07, 0.025), (0.085, 0.06)], 0.006),
    "lampshade": ([(0.13, 0.0), (0.08, 0.16)], 0.004),
    "small_lampshade": ([(0.085, 0.0), (0.05, 0.1)], 0.003),
    "pot": ([(0.1, 0.0), (0.105, 0.14)], 0.005),
    "plant_pot": ([(0.09, 0.0), (0.13, 0.28)], 0.01),
}
SOLIDS = {
    "vase": [(0.0, 0.0), (0.05, 0.0), (0.075, 0.08), (0.07, 0.16), (0.035, 0.24), (0.03, 0.29),
             (0.045, 0.32), (0.0, 0.32)],
    "bottle": [(0.0, 0.0), (0.035, 0.0), (0.035, 0.16), (0.014, 0.21), (0.012, 0.24), (0.0, 0.24)],
    "wine_bottle": [(0.0, 0.0), (0.037, 0.0), (0.037, 0.2), (0.03, 0.24), (0.013, 0.27),
                    (0.012, 0.32), (0.0, 0.32)],
    "kettle": [(0.0, 0.0), (0.09, 0.0), (0.095, 0.08), (0.07, 0.17), (0.03, 0.19), (0.0, 0.19)],
}


def _builder(name: str) -> Callable[[], trimesh.Trimesh]:
    if name in VESSELS:
        return partial(_shell, *VESSELS[name])
    if name in SOLIDS:
        return partial(_revolve, SOLIDS[name])
    return {"mug_handle": mug_handle, "toilet_bowl": toilet_bowl}[name]


# In the order the scenes' MJCF lists them (part of the committed scenes' bytes).
MESHES: dict[str, Callable[[], trimesh.Trimesh]] = {name: _builder(name) for name in (
    "mug_handle", "bowl", "vase", "lampshade", "small_lampshade", "bottle", "wine_bottle",
    "toilet_bowl", "pot", "kettle", "plant_pot")}


def obj_bytes(mesh: trimesh.Trimesh) -> bytes:
    """OBJ text with vertices rounded to 0.1 mm: stable bytes across platforms."""
    lines = [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in np.round(mesh.vertices, 5)]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces]
    return ("\n".join(lines) + "\n").encode()


def mesh_assets() -> dict[str, bytes]:
    """`{"name.obj": contents}` for every mesh, built once per process."""
    global _ASSETS
    if _ASSETS is None:
        _ASSETS = {f"{name}.obj": obj_bytes(build()) for name, build in MESHES.items()}
    return _ASSETS


_ASSETS: dict[str, bytes] | None = None


def write_meshes(directory: Path) -> None:
    """Write every mesh into `directory` (atomically per file, skipping identical files)."""
    directory.mkdir(parents=True, exist_ok=True)
    for filename, contents in mesh_assets().items():
        path = directory / filename
        if path.exists() and path.read_bytes() == contents:
            continue
        atomic_write(path, contents)
