"""From a `SceneLayout` to MJCF text.

The same composition serves two purposes: with `free_small=True` small objects get free
joints (the settling stage drops them); without, every body is static and the result is the
scene file. Render speed is designed in here: no MSAA, modest tessellation of curved
primitives, no shadows, one geom per visible part.

The text is written directly, in the form `dm_control.mjcf` 1.0.52 gave it for scene
generator 0.2.0 (its schema's attribute order, numbers as `%.6g`, two-space indentation):
a scene is a flat list of bodies and geoms that needs none of PyMJCF's attaching or
namespacing, and building PyMJCF's elements (an object per schema attribute of every geom)
was a tenth of a room's generating and caching time. The committed scenes regenerate byte
for byte (tests/test_scenegen.py), which holds this form to the one they were written in.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cirn_mj.scenegen.meshes import mesh_assets
from cirn_mj.scenegen.shell import DOOR_HEIGHT, WALL_HEIGHT, WALL_THICKNESS
from cirn_mj.scenegen.spec import SceneLayout
from cirn_mj.world.scene import SHELL_PREFIX

OBJECT_GROUP = 1  # object geoms; the shell is group 0
NUMBER_FORMAT = "%.6g"  # dm_control's precision 6

# Each element's attributes in the MJCF schema's order (dm_control's, which orders them on
# output whatever order they are set in); only those the scenes use.
_ATTRIBUTE_ORDER = {
    "mujoco": ("model",),
    "visual": (),
    "asset": (),
    "worldbody": (),
    "compiler": ("angle",),
    "option": ("timestep",),
    "global": ("offwidth", "offheight"),
    "quality": ("offsamples", "numslices", "numstacks", "numquads"),
    "headlight": ("ambient", "diffuse", "specular"),
    "map": ("znear",),
    "texture": ("name", "type", "builtin", "rgb1", "rgb2", "width", "height"),
    "material": ("name", "texture", "texrepeat", "texuniform", "rgba"),
    "mesh": ("name", "file"),
    "light": ("name", "directional", "castshadow", "pos", "dir", "attenuation", "diffuse",
              "specular"),
    "body": ("name", "pos", "quat"),
    "freejoint": ("name",),
    "geom": ("name", "type", "contype", "conaffinity", "condim", "group", "size", "material", "friction", "pos", "euler",
             "mesh", "rgba"),
}
_ESCAPES = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;"})


def _text(value) -> str:
    """An attribute's text: booleans as true/false, integers as themselves, a float or a
    sequence of floats as `%.6g` numbers separated by spaces."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return NUMBER_FORMAT % value
    if isinstance(value, str):
        return value.translate(_ESCAPES)
    return " ".join([NUMBER_FORMAT % float(v) for v in value])


@dataclass
class Element:
    """One MJCF element: its tag, attributes (any order) and children (in order)."""

    tag: str
    attributes: dict
    children: list[Element] = field(default_factory=list)

    def add(self, tag: str, **attributes) -> Element:
        child = Element(tag, attributes)
        self.children.append(child)
        return child

    def find_all(self, tag: str) -> list[Element]:
        """Every element under this one (depth first) with `tag`."""
        found = []
        for child in self.children:
            if child.tag == tag:
                found.append(child)
            found.extend(child.find_all(tag))
        return found

    def lines(self, depth: int = 0) -> list[str]:
        order = _ATTRIBUTE_ORDER[self.tag]
        unknown = set(self.attributes) - set(order)
        if unknown:  # a new attribute needs its place in the schema's order first
            raise ValueError(f"<{self.tag}> attributes {sorted(unknown)} have no place in "
                             f"_ATTRIBUTE_ORDER")
        text = "".join(f' {name}="{_text(self.attributes[name])}"' for name in order
                       if name in self.attributes)
        indent = "  " * depth
        if not self.children:
            return [f"{indent}<{self.tag}{text}/>"]
        inner = [line for child in self.children for line in child.lines(depth + 1)]
        return [f"{indent}<{self.tag}{text}>", *inner, f"{indent}</{self.tag}>"]


SMALL_FRICTION = (1.0, 0.02, 0.005)  # sliding, torsional, rolling


def _f(values) -> list[float]:
    """Rounded floats: small files, and the same bytes on every machine."""
    return [round(float(v), 5) + 0.0 for v in values]


def _convex(walls, i: int) -> bool:
    """Whether the corner at the start of wall i is convex (the walls turn left there)."""
    a, b = walls[i - 1].direction, walls[i].direction
    return a[0] * b[1] - a[1] * b[0] > 0


def _wall_box(worldbody: Element, name: str, wall, u0: float, u1: float, z0: float, z1: float, rgba_material: str,
              depth: float = WALL_THICKNESS, offset: float = 0.0) -> None:
    """A box behind the wall's inner face from u0 to u1 along it and z0 to z1 up."""
    cx, cy = wall.point((u0 + u1) / 2, offset - depth / 2)
    worldbody.add("geom", name=name, type="box", material=rgba_material,
                  size=_f(((u1 - u0) / 2, depth / 2, (z1 - z0) / 2)),
                  pos=_f((cx, cy, (z0 + z1) / 2)), euler=_f((0.0, 0.0, wall.yaw)))


def _shell(asset: Element, worldbody: Element, layout: SceneLayout) -> None:
    style = layout.style
    x0, y0, x1, y1 = layout.footprint.bounds
    if style.floor_checker:
        asset.add("texture", name="floor", type="2d", builtin="checker", width=64, height=64,
                  rgb1=_f(style.floor_rgb1), rgb2=_f(style.floor_rgb2))
        asset.add("material", name="floor", texture="floor", texuniform=True,
                  texrepeat=(2.0, 2.0))
    else:
        asset.add("material", name="floor", rgba=_f((*style.floor_rgb1, 1.0)))
    asset.add("material", name="wall", rgba=_f((*style.wall_rgb, 1.0)))
    asset.add("material", name="door", rgba=_f((*style.door_rgb, 1.0)))
    pad = WALL_THICKNESS + 0.05
    size = ((x1 - x0) / 2 + pad, (y1 - y0) / 2 + pad, 0.05)
    worldbody.add("geom", name=SHELL_PREFIX + "floor", type="box", material="floor",
                  size=_f(size), pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, -0.05)))
    worldbody.add("geom", name=SHELL_PREFIX + "ceiling", type="box", material="wall",
                  size=_f(size), pos=_f(((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT + 0.05)))
    walls = layout.walls
    for i, wall in enumerate(walls):
        # Convex corners are closed by running the wall on through the corner.
        lo = -WALL_THICKNESS if _convex(walls, i) else 0.0
        hi = wall.length + (WALL_THICKNESS if _convex(walls, (i + 1) % len(walls)) else 0.0)
        cuts = sorted((o.u0, o.u1) for o in layout.openings if o.kind == "door" and o.edge == i)
        u = lo
        for k, (a, b) in enumerate(cuts):
            _wall_box(worldbody, f"{SHELL_PREFIX}wall{i}_{k}", wall, u, a, 0.0, WALL_HEIGHT, "wall")
            _wall_box(worldbody, f"{SHELL_PREFIX}lintel{i}_{k}", wall, a, b, DOOR_HEIGHT,
                      WALL_HEIGHT, "wall")
            # A closed door, set 1 cm back into the opening so that its outline shows.
            _wall_box(worldbody, f"{SHELL_PREFIX}door{i}_{k}", wall, a, b, 0.0, DOOR_HEIGHT, "door",
                      depth=0.04, offset=-0.01)
            hx, hy = wall.point(b - 0.12, 0.015)
            worldbody.add("geom", name=f"{SHELL_PREFIX}handle{i}_{k}", type="box",
                          rgba=(0.75, 0.75, 0.7, 1.0), size=(0.06, 0.02, 0.012),
                          pos=_f((hx, hy, 1.0)), euler=_f((0.0, 0.0, wall.yaw)))
            u = b
        _wall_box(worldbody, f"{SHELL_PREFIX}wall{i}_{len(cuts)}", wall, u, hi, 0.0, WALL_HEIGHT,
                  "wall")


def scene_root(name: str) -> tuple[Element, Element, Element]:
    """A model's `<mujoco>` root with the scenes' compiler, option and visual settings, and
    its (empty) `<asset>` and `<worldbody>`: what a room and a house both start from."""
    root = Element("mujoco", {"model": name})
    root.add("compiler", angle="radian")
    root.add("option", timestep=0.002)
    visual = root.add("visual")
    visual.add("global", offwidth=640, offheight=640)
    visual.add("quality", offsamples=0, numslices=12, numstacks=6, numquads=1)
    visual.add("headlight", ambient=(0.45, 0.45, 0.45), diffuse=(0.35, 0.35, 0.35),
               specular=(0.05, 0.05, 0.05))
    visual.add("map", znear=0.01)
    return root, root.add("asset"), root.add("worldbody")


def compose(layout: SceneLayout, name: str, free_small: bool = False) -> Element:
    """The scene's MJCF (`to_xml` writes it): shell, lights, meshes and one body per
    placement, each small object with a free joint when `free_small`."""
    root, asset, worldbody = scene_root(name)
    x0, y0, x1, y1 = layout.footprint.bounds
    for k, (fx, fy) in enumerate(((0.3, 0.3), (0.7, 0.7))):
        worldbody.add("light", name=f"{SHELL_PREFIX}light{k}", directional=False,
                      castshadow=False, diffuse=(0.45, 0.45, 0.42), specular=(0.05, 0.05, 0.05),
                      pos=_f((x0 + fx * (x1 - x0), y0 + fy * (y1 - y0), WALL_HEIGHT - 0.1)),
                      dir=(0.0, 0.0, -1.0), attenuation=(1.0, 0.0, 0.0))
    _shell(asset, worldbody, layout)
    add_placements(asset, worldbody, layout.placements, free_small)
    return root


def add_placements(asset: Element, worldbody: Element, placements, free_small: bool = False
                   ) -> None:
    """The meshes `placements` use (sorted, once each) and one body per placement, each
    small object with a free joint when `free_small`."""
    for m in sorted({g.mesh for p in placements for g in p.model.geoms if g.mesh}):
        asset.add("mesh", name=m, file=f"{m}.obj")
    for p in placements:
        body = worldbody.add("body", name=p.name, pos=_f(p.pos), quat=_f(p.quat))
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


def to_xml(root: Element, meshdir: str | None = "meshes") -> str:
    """The MJCF text, with mesh files named `<mesh>.obj` under `meshdir` (None: no
    `meshdir`, for an in-memory compile that is handed the files by name)."""
    xml = "\n".join(root.lines()) + "\n"
    return with_meshdir(xml, meshdir) if meshdir else xml


def with_meshdir(xml: str, meshdir: str = "meshes") -> str:
    """The text of `to_xml(root, meshdir=None)` as `to_xml(root, meshdir)` writes it (so that
    a scene is serialised once for both its file and an in-memory compile)."""
    return xml.replace("<compiler ", f'<compiler meshdir="{meshdir}" ', 1)


def mesh_files(root: Element) -> dict[str, bytes]:
    """The mesh assets the composed scene refers to, by file name (for in-memory compiles)."""
    assets = mesh_assets()
    return {mesh.attributes["file"]: assets[mesh.attributes["file"]]
            for mesh in root.find_all("mesh")}
