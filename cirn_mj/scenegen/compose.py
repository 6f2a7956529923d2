"""From a `SceneLayout` to MJCF, composed with `dm_control.mjcf`.

The same composition serves two purposes: with `free_small=True` small objects get free
joints (the settling stage drops them); without, every body is static and the result is the
scene file. Render speed is designed in here: no MSAA, modest tessellation of curved
primitives, no shadows, one geom per visible part.

Importing this module replaces dm_control's number formatting (`Array` and `Float`
attributes' `to_xml_string`, which go through `np.savetxt`) with the same text made
directly: serialising a room formats thousands of arrays, and the test suite holds the
two to the same text.
"""

from __future__ import annotations

import re

import numpy as np
from dm_control import mjcf
from dm_control.mjcf import attribute as mjcf_attribute

from cirn_mj.scenegen.meshes import mesh_assets
from cirn_mj.scenegen.shell import DOOR_HEIGHT, WALL_HEIGHT, WALL_THICKNESS
from cirn_mj.scenegen.spec import SceneLayout

OBJECT_GROUP = 1  # object geoms; the shell is group 0
SHELL_PREFIX = "shell_"
XML_PRECISION = 6


def _array_text(self, prefix_root=None, *, precision=XML_PRECISION, zero_threshold=0, **kwargs):
    """dm_control's `Array.to_xml_string`, without `np.savetxt`: that writes each number as
    `fmt % (v,)` followed by a space, which is what this joins, for a tenth of the cost.
    Serialising a room's MJCF formats some two thousand arrays, so it was most of the
    time `to_xml` took (tests/test_scenegen.py holds the two to the same text)."""
    if self._value is None:
        return None
    value = self._value
    if zero_threshold:
        value = np.copy(value)
        value[np.abs(value) < zero_threshold] = 0
    fmt = f"%.{precision:d}g"
    return " ".join([fmt % v for v in value.tolist()])


def _float_text(self, prefix_root=None, *, precision=XML_PRECISION, zero_threshold=0, **kwargs):
    """dm_control's `Float.to_xml_string` in the same way (`np.savetxt` of `[value]`)."""
    if self._value is None:
        return None
    value = 0.0 if abs(self._value) < zero_threshold else self._value
    return f"%.{precision:d}g" % np.float64(value)


# The dm-control version the project pins (pyproject.toml) formats numbers as above; its own
# methods are kept for the test that holds the two together (and survive a reload).
DM_CONTROL_TEXT = getattr(mjcf_attribute, "_cirn_savetxt_text", None) or {
    "array": mjcf_attribute.Array.to_xml_string, "float": mjcf_attribute.Float.to_xml_string}
mjcf_attribute._cirn_savetxt_text = DM_CONTROL_TEXT
mjcf_attribute.Array.to_xml_string = _array_text
mjcf_attribute.Float.to_xml_string = _float_text

SMALL_FRICTION = (1.0, 0.02, 0.005)  # sliding, torsional, rolling


def _f(values) -> list[float]:
    """Rounded floats: small files, and the same bytes on every machine."""
    return [round(float(v), 5) + 0.0 for v in values]


def _convex(walls, i: int) -> bool:
    """Whether the corner at the start of wall i is convex (the walls turn left there)."""
    a, b = walls[i - 1].direction, walls[i].direction
    return a[0] * b[1] - a[1] * b[0] > 0


def _wall_box(root, name: str, wall, u0: float, u1: float, z0: float, z1: float, rgba_material: str,
              depth: float = WALL_THICKNESS, offset: float = 0.0) -> None:
    """A box behind the wall's inner face from u0 to u1 along it and z0 to z1 up."""
    cx, cy = wall.point((u0 + u1) / 2, offset - depth / 2)
    root.worldbody.add("geom", name=name, type="box", material=rgba_material,
                       size=_f(((u1 - u0) / 2, depth / 2, (z1 - z0) / 2)),
                       pos=_f((cx, cy, (z0 + z1) / 2)), euler=_f((0.0, 0.0, wall.yaw)))


def _shell(root, layout: SceneLayout) -> None:
    style = layout.style
    x0, y0, x1, y1 = layout.footprint.bounds
    if style.floor_checker:
        root.asset.add("texture", name="floor", type="2d", builtin="checker", width=64, height=64,
                       rgb1=_f(style.floor_rgb1), rgb2=_f(style.floor_rgb2))
        root.asset.add("material", name="floor", texture="floor", texuniform=True,
                       texrepeat=(2.0, 2.0))
    else:
        root.asset.add("material", name="floor", rgba=_f((*style.floor_rgb1, 1.0)))
    root.asset.add("material", name="wall", rgba=_f((*style.wall_rgb, 1.0)))
    root.asset.add("material", name="door", rgba=_f((*style.door_rgb, 1.0)))
    pad = WALL_THICKNESS + 0.05
    size = ((x1 - x0) / 2 + pad, (y1 - y0) / 2 + pad, 0.05)
    root.worldbody.add("geom", name=SHELL_PREFIX + "floor", type="box", material="floor",
                       size=_f(size), pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, -0.05)))
    root.worldbody.add("geom", name=SHELL_PREFIX + "ceiling", type="box", material="wall",
                       size=_f(size), pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT + 0.05)))
    walls = layout.walls
    for i, wall in enumerate(walls):
        # Convex corners are closed by running the wall on through the corner.
        lo = -WALL_THICKNESS if _convex(walls, i) else 0.0
        hi = wall.length + (WALL_THICKNESS if _convex(walls, (i + 1) % len(walls)) else 0.0)
        cuts = sorted((o.u0, o.u1) for o in layout.openings if o.kind == "door" and o.edge == i)
        u = lo
        for k, (a, b) in enumerate(cuts):
            _wall_box(root, f"{SHELL_PREFIX}wall{i}_{k}", wall, u, a, 0.0, WALL_HEIGHT, "wall")
            _wall_box(root, f"{SHELL_PREFIX}lintel{i}_{k}", wall, a, b, DOOR_HEIGHT, WALL_HEIGHT, "wall")
            # A closed door, set 1 cm back into the opening so that its outline shows.
            _wall_box(root, f"{SHELL_PREFIX}door{i}_{k}", wall, a, b, 0.0, DOOR_HEIGHT, "door",
                      depth=0.04, offset=-0.01)
            hx, hy = wall.point(b - 0.12, 0.015)
            root.worldbody.add("geom", name=f"{SHELL_PREFIX}handle{i}_{k}", type="box",
                               rgba=(0.75, 0.75, 0.7, 1.0), size=(0.06, 0.02, 0.012),
                               pos=_f((hx, hy, 1.0)), euler=_f((0.0, 0.0, wall.yaw)))
            u = b
        _wall_box(root, f"{SHELL_PREFIX}wall{i}_{len(cuts)}", wall, u, hi, 0.0, WALL_HEIGHT, "wall")


def compose(layout: SceneLayout, name: str, free_small: bool = False) -> mjcf.RootElement:
    root = mjcf.RootElement(model=name)
    root.compiler.angle = "radian"
    root.option.timestep = 0.002
    root.visual.quality.offsamples = 0
    root.visual.quality.numslices = 12
    root.visual.quality.numstacks = 6
    root.visual.quality.numquads = 1
    root.visual.headlight.ambient = (0.45, 0.45, 0.45)
    root.visual.headlight.diffuse = (0.35, 0.35, 0.35)
    root.visual.headlight.specular = (0.05, 0.05, 0.05)
    root.visual.map.znear = 0.01
    root.visual.get_children("global").offwidth = 640
    root.visual.get_children("global").offheight = 640
    x0, y0, x1, y1 = layout.footprint.bounds
    for k, (fx, fy) in enumerate(((0.3, 0.3), (0.7, 0.7))):
        root.worldbody.add("light", name=f"{SHELL_PREFIX}light{k}", directional=False,
                           castshadow=False, diffuse=(0.45, 0.45, 0.42), specular=(0.05, 0.05, 0.05),
                           pos=_f((x0 + fx * (x1 - x0), y0 + fy * (y1 - y0), WALL_HEIGHT - 0.1)),
                           dir=(0.0, 0.0, -1.0), attenuation=(1.0, 0.0, 0.0))
    _shell(root, layout)
    used_meshes = sorted({g.mesh for p in layout.placements for g in p.model.geoms if g.mesh})
    assets = mesh_assets()
    for m in used_meshes:
        root.asset.add("mesh", name=m, file=mjcf.Asset(assets[f"{m}.obj"], ".obj", prefix=m))
    for p in layout.placements:
        body = root.worldbody.add("body", name=p.name, pos=_f(p.pos), quat=_f(p.quat))
        free = free_small and p.kind == "small"
        if free:
            body.add("freejoint", name=f"{p.name}_free")
        for j, g in enumerate(p.model.geoms):
            attrs = dict(type=g.type, rgba=_f(g.rgba), pos=_f(g.pos), group=OBJECT_GROUP)
            if free:  # rolling friction, so that round things come to rest as they would
                attrs.update(condim=6, friction=SMALL_FRICTION)
            if g.type == "mesh":
                attrs["mesh"] = g.mesh
            else:
                attrs["size"] = _f(g.size)
            if any(g.euler):
                attrs["euler"] = _f(g.euler)
            body.add("geom", name=f"{p.name}_g{j}", **attrs)
    return root


def to_xml(root: mjcf.RootElement, meshdir: str | None = "meshes") -> str:
    """The MJCF text, with mesh files named `<mesh>.obj` under `meshdir`.

    `dm_control.mjcf` writes neither `meshdir` nor plain asset names by itself, and adds
    an empty default class; we fix those here, in one place, so that the files are tidy
    and load with `mujoco.MjModel.from_xml_path`.
    """
    xml = root.to_xml_string(filename_with_hash=False, precision=XML_PRECISION)
    xml = xml.replace(' class="/"', "")
    xml = re.sub(r"\s*<default>\s*<default/>\s*</default>", "", xml)
    xml = re.sub(r"\s*<default>\s*</default>", "", xml)
    return with_meshdir(xml, meshdir) if meshdir else xml


def with_meshdir(xml: str, meshdir: str = "meshes") -> str:
    """The text of `to_xml(root, meshdir=None)` as `to_xml(root, meshdir)` writes it (so that
    a scene is serialised once for both its file and an in-memory compile)."""
    return xml.replace("<compiler ", f'<compiler meshdir="{meshdir}" ', 1)


def mesh_files(root: mjcf.RootElement) -> dict[str, bytes]:
    """The mesh assets the composed scene refers to, by file name (for in-memory compiles)."""
    assets = mesh_assets()
    return {f"{m.name}.obj": assets[f"{m.name}.obj"] for m in root.asset.find_all("mesh")}
