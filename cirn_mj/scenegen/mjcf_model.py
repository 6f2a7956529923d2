"""Rooms as `dm_control.mjcf` models: the reference for the MJCF form, and composition from parts.

`compose.compose` builds a room as the project's own `Element` tree and `compose.to_xml`
writes its text directly (a tenth of PyMJCF's cost). dm_control stays the reference for that
form: `as_mjcf` turns the tree into a real `dm_control.mjcf.RootElement` and `mjcf_xml`
serialises it as dm_control 1.0.52 wrote the committed scenes (with the fixups the composition
applied then), so a test can hold the two byte-identical on any room.

Models made of parts go through dm_control's `mjcf` as well: `attach_rooms` attaches room
models into one house through attachment frames, each room's names kept apart under its own
namespace (`<room>/<name>`), as the multi-room houses need.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from xml.etree import ElementTree

import mujoco
import numpy as np
from dm_control import mjcf

from cirn_mj.core.errors import CirnError
from cirn_mj.scenegen.compose import NUMBER_FORMAT, Element, with_meshdir
from cirn_mj.scenegen.meshes import mesh_assets

# dm_control's `precision`: it writes numbers with `np.savetxt(fmt="%.6g")`, joined by spaces,
# which is compose.NUMBER_FORMAT's text (the byte-identity test holds the two together).
XML_PRECISION = 6
assert NUMBER_FORMAT == f"%.{XML_PRECISION}g"


def as_mjcf(root: Element) -> mjcf.RootElement:
    """`root` (a `compose.compose` tree) as a `dm_control.mjcf` model: every element and
    attribute carried over generically, mesh `file`s as `mjcf.Asset`s of the project's meshes
    (`meshes.mesh_assets`), so the model needs no files on disk."""
    if root.tag != "mujoco":
        raise CirnError(f"an MJCF model's root is <mujoco>, not <{root.tag}>")
    model = mjcf.RootElement(**_attributes(root))
    assets = mesh_assets()
    for child in root.children:
        _carry(model, child, assets)
    return model


def _carry(parent, element: Element, assets: dict[str, bytes]) -> None:
    """Add `element` and its subtree under the mjcf element `parent`. Elements the schema
    allows once (compiler, option, visual and its children) already exist in a fresh
    `RootElement`: their attributes are set; all others are added."""
    attributes = _attributes(element)
    if element.tag == "mesh" and "file" in attributes:
        name = attributes["file"]
        if name not in assets:
            raise CirnError(f"mesh file {name!r} is not one of the project's meshes")
        stem, extension = name.rsplit(".", 1)
        attributes["file"] = mjcf.Asset(assets[name], f".{extension}", prefix=stem)
    spec = parent.spec.children.get(element.tag)
    if spec is None:
        raise CirnError(f"<{element.tag}> is not allowed under <{parent.tag}> in MJCF; allowed: "
                        f"{', '.join(parent.spec.children)}")
    existing = None if spec.repeated else parent.get_children(element.tag)
    if existing is not None:
        existing.set_attributes(**attributes)
        child = existing
    else:
        child = parent.add(element.tag, **attributes)
    for grandchild in element.children:
        _carry(child, grandchild, assets)


def _attributes(element: Element) -> dict:
    """The element's attributes as dm_control takes them (sequences as lists)."""
    return {k: list(v) if isinstance(v, tuple) else v for k, v in element.attributes.items()}


def mjcf_xml(model: mjcf.RootElement, meshdir: str | None = "meshes") -> str:
    """dm_control's serialisation of `model` in the form of the committed scenes (and of
    `compose.to_xml`): plain asset file names (`filename_with_hash=False`), numbers at
    precision 6, no empty default class, mesh files under `meshdir` (None: none named)."""
    xml = model.to_xml_string(filename_with_hash=False, precision=XML_PRECISION)
    # dm_control writes the root's default class as `class="/"` and an empty
    # `<default><default class="/"/></default>` block even where nothing is defaulted. (An
    # attached model's classes, `<room>/`, are kept: its elements name them.)
    xml = re.sub(r'\s*<default class="/"/>', "", xml)
    xml = re.sub(r"\s*<default>\s*</default>", "", xml)
    xml = xml.replace(' class="/"', "")
    return with_meshdir(xml, meshdir) if meshdir else xml


def mjcf_assets(model: mjcf.RootElement) -> dict[str, bytes]:
    """The mesh files `mjcf_xml(model)` names (plain names, as `compose.mesh_files` gives
    them), with their contents: what an in-memory compile of that text needs."""
    files: dict[str, bytes] = {}
    for mesh in model.find_all("mesh"):
        asset = mesh.file
        if asset is None:
            continue
        name = f"{asset.prefix}{asset.extension}"
        if files.setdefault(name, asset.contents) != asset.contents:
            raise CirnError(f"two meshes named {name!r} have different contents; a model's "
                            "mesh files must be distinct by name")
    return files


def compile_mjcf(model: mjcf.RootElement) -> mujoco.MjModel:
    """The compiled `model`, from the text `mjcf_xml` writes (numbers at the scenes' precision)
    and its mesh files in memory."""
    return mujoco.MjModel.from_xml_string(mjcf_xml(model, meshdir=None), mjcf_assets(model))


@dataclass(frozen=True)
class RoomPlacement:
    """Where a room goes in a house: its frame's offset (metres) and yaw (radians, about z)."""

    x: float
    y: float
    yaw: float = 0.0

    @classmethod
    def of(cls, placement) -> RoomPlacement:
        """A `RoomPlacement`, or one from `(x, y)` or `(x, y, yaw)`."""
        if isinstance(placement, RoomPlacement):
            return placement
        try:
            values = [float(v) for v in placement]
        except (TypeError, ValueError):
            values = []
        if len(values) not in (2, 3) or not np.isfinite(values).all():
            raise CirnError(f"room placement {placement!r} must be (x, y) or (x, y, yaw radians), "
                            "finite numbers")
        return cls(*values)

    def quat(self) -> list[float]:
        return [float(np.cos(self.yaw / 2)), 0.0, 0.0, float(np.sin(self.yaw / 2))]


def attach_rooms(parts: Sequence[tuple[mjcf.RootElement, object]], name: str,
                 base: mjcf.RootElement | None = None) -> mjcf.RootElement:
    """One model `name` of the rooms in `parts` (pairs of a room model, as `as_mjcf` gives it,
    and its `RoomPlacement` or `(x, y[, yaw])`), each attached through its own frame with
    `mjcf`'s `attach`: a room's names become `<room model name>/<name>` and its bodies and
    static geoms sit at its placement. The rooms' compiler, option and visual settings are
    merged by dm_control (they must agree). Rooms are attached static: a free joint cannot
    sit under an attachment frame, so small objects are settled room by room first.
    `base`: the model to attach into (a house's shell, whose own names stay as they are),
    renamed `name`; by default an empty one."""
    if not parts:
        raise CirnError("a house needs at least one room to attach")
    names = [room.model for room, _ in parts]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise CirnError(f"room model names must be distinct (they are the namespaces), but "
                        f"{', '.join(map(repr, repeated))} is given more than once")
    house = mjcf.RootElement(model=name) if base is None else base
    house.model = name
    for room, placement in parts:
        where = RoomPlacement.of(placement)
        if room.find_all("joint"):  # free joints included
            raise CirnError(f"room {room.model!r} has joints; attach rooms composed static "
                            "(compose(..., free_small=False))")
        frame = house.worldbody.attach(room)
        frame.pos = [where.x, where.y, 0.0]
        if where.yaw:
            frame.quat = where.quat()
    return house


def frames_xml(model: mjcf.RootElement, meshdir: str | None = "meshes") -> str:
    """`mjcf_xml(model, meshdir)` with each attachment frame written as a MuJoCo `<frame>`
    instead of the `<body>` dm_control writes. A `<frame>` places what it holds and is no
    body, so an attached room's instances stay bodies of the world, as the manifest, the
    renderer's instance lookup (`body_rootid`) and the scene loader take instances; the
    compiled model is otherwise the same (the frames' bodies held no geoms or mass)."""
    root = ElementTree.fromstring(mjcf_xml(model, meshdir))
    worldbody = root.find("worldbody")
    for child in [] if worldbody is None else list(worldbody):
        if child.tag == "body" and child.get("name", "").endswith("/"):
            child.tag = "frame"
    ElementTree.indent(root, "  ")
    return ElementTree.tostring(root, encoding="unicode") + "\n"
