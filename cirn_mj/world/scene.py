"""Loading a generated scene: its MJCF, its manifest, and the instances the manifest lists.

A scene is `DIR/<name>.xml` (MJCF whose `<compiler meshdir=...>` is relative to `DIR`) plus
`DIR/<name>.json`, the manifest written by the scene generator beside it. Every object
instance is one body of `worldbody` named `<Class>_<index>`; everything else (floor, walls,
ceiling, door) is the room's shell and is never an instance.

`load_scene` reads and checks both files (the MJCF is parsed, not compiled, so that loading
is cheap); `Scene.compile` builds the `mujoco.MjModel`, optionally after editing the parsed
`mujoco.MjSpec` (this is how `cirn_mj.render.sim` adds the agent without touching the file).
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.core.geometry import point_in_polygon
from cirn_mj.core.paths import scenes_dir
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY, check_room_type, targets_of
from cirn_mj.world.scene_sets import room_location

MANIFEST_FORMAT = 1
# The scene kind of a multi-room house (`cirn_mj.scenegen.house`); rooms have a room type.
# A house's manifest also lists its rooms and doorways, and each instance's room.
HOUSE = "house"
# The shell's geoms (floor, ceiling, walls, lintels, doors) are named with this prefix, in the
# world body; the generator writes them so, and physics and the viewer find them by it.
SHELL_PREFIX = "shell_"

_SCENE_KEYS = ("format", "name", "room_type", "seed", "split", "footprint", "bounds", "instances")
_INSTANCE_KEYS = ("body", "class", "class_id", "kind", "support", "aabb")


# Where bare scene names are looked up: `$CIRN_MJ_SCENES`, else the canonical scenes
# (`cirn_mj/scenes_xml/` in a wheel install, the checkout's `scenes_xml/` otherwise; see
# `cirn_mj.core.paths`, the one place that finds the shipped data).
SCENES_DIR: Path = scenes_dir()  # as it was at import time


def available_scenes(directory: Path | None = None) -> list[str]:
    """Names of the scenes in `directory` (default `scenes_dir()`): xml files with a manifest."""
    directory = scenes_dir() if directory is None else Path(directory)
    if not directory.is_dir():
        return []
    return sorted(p.stem for p in directory.glob("*.xml") if p.with_suffix(".json").is_file())


def resolve_scene(name_or_path: str | os.PathLike) -> Path:
    """The MJCF path of a scene given as an existing path (xml or json) or a bare name."""
    path = Path(name_or_path)
    if path.suffix == ".json":  # the manifest names the same scene
        path = path.with_suffix(".xml")
    if path.is_file():
        return path
    looks_like_path = path.suffix == ".xml" or len(path.parts) > 1
    if not looks_like_path:
        candidate = scenes_dir() / f"{path.name}.xml"
        if candidate.is_file():
            return candidate
        in_set = room_location(path.name)  # a room of a generated scene set?
        if in_set is not None:
            if not in_set.is_file():  # a lookup never generates: the entry points prepare
                set_name = in_set.parent.name  # (a set's folder is named after it)
                raise CirnError(f"scene {path.name!r} is a room of scene set {set_name!r} that is "
                                f"not generated yet; run `cirn-mj generate --set {set_name}` (or "
                                "`cirn_mj.scenegen.prepare.prepare_scenes`)")
            return in_set
    names = available_scenes()
    shown = ", ".join(names[:8]) + (" …" if len(names) > 8 else "") if names else "none"
    where = "" if looks_like_path else f" in {scenes_dir()}"
    raise CirnError(f"scene {str(name_or_path)!r} not found{where}; available scenes: {shown}")


@dataclass(frozen=True)
class Instance:
    """One object instance: its body in the model, its class, and its world-frame AABB."""

    body: str
    cls: str
    class_id: int
    kind: str  # "fixture" | "wall" | "small" (what the generator placed it as)
    support: str  # "floor", "wall" or the body name of the instance it rests on
    aabb: np.ndarray = field(repr=False)  # (6,) float: x0, y0, z0, x1, y1, z1

    room: str | None = None  # in a house: the name of the room it is in

    @property
    def lo(self) -> np.ndarray:
        return self.aabb[:3]

    @property
    def hi(self) -> np.ndarray:
        return self.aabb[3:]


@dataclass(frozen=True)
class SceneRoom:
    """One room of a house: its name, room type, and floor polygon (up to its walls' centre
    lines and the outer walls' inner faces, so that a house's rooms tile its footprint)."""

    name: str
    room_type: str
    polygon: np.ndarray = field(repr=False)  # (k, 2), counter-clockwise

    def contains(self, x: float, y: float) -> bool:
        return point_in_polygon(x, y, self.polygon)


@dataclass(frozen=True)
class Doorway:
    """A passage between two rooms of a house: its centre, width, and the rooms it joins."""

    rooms: tuple[str, str]
    position: tuple[float, float]
    width: float
    open_plan: bool = False


@dataclass(frozen=True)
class Scene:
    """A loaded scene: what the manifest says, and the path of the MJCF to compile."""

    name: str
    xml_path: Path
    room_type: str
    seed: int
    split: str
    footprint: np.ndarray  # (k, 2) polygon corners, counter-clockwise
    bounds: tuple[float, float, float, float]  # x0, y0, x1, y1 of the footprint
    instances: tuple[Instance, ...]
    manifest: dict = field(repr=False)
    rooms: tuple[SceneRoom, ...] = ()  # a house's rooms; () for a room scene
    doorways: tuple[Doorway, ...] = ()

    @property
    def is_house(self) -> bool:
        return self.room_type == HOUSE

    @property
    def targets(self) -> tuple[str, ...]:
        """The target classes an episode here may ask for: its room type's, or in a house
        those of its rooms' types."""
        return targets_of([r.room_type for r in self.rooms] if self.is_house else [self.room_type])

    def room_at(self, x: float, y: float) -> str | None:
        """The name of the house room whose polygon holds (x, y) (None outside them all, and
        in a room scene)."""
        return next((r.name for r in self.rooms if r.contains(x, y)), None)

    @property
    def class_ids(self) -> np.ndarray:
        """(n,) class id of each instance, in instance order."""
        return np.array([i.class_id for i in self.instances], dtype=np.int32)

    @property
    def aabbs(self) -> np.ndarray:
        """(n, 6) AABB of each instance, in instance order."""
        return np.array([i.aabb for i in self.instances], dtype=np.float64).reshape(-1, 6)

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) lies inside the footprint polygon (see `point_in_polygon`)."""
        return point_in_polygon(x, y, self.footprint)

    def spec(self) -> mujoco.MjSpec:
        """A fresh, editable parse of the scene's MJCF (mesh paths relative to its file)."""
        return _parse_mjcf(self.xml_path)

    def compile(self, extra: Callable[[mujoco.MjSpec], object] | None = None) -> mujoco.MjModel:
        """The compiled model; `extra(spec)` may edit the parsed MJCF first (add the agent)."""
        spec = self.spec()
        if extra is not None:
            extra(spec)
        try:
            model = spec.compile()
        except ValueError as error:
            raise CirnError(f"cannot compile MJCF {str(self.xml_path)!r}: "
                            f"{_mujoco_message(error)}") from error
        for inst in self.instances:  # the file may have changed since load_scene
            if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, inst.body) < 0:
                raise _missing_body(self, inst.body)
        return model


def load_scene(name_or_path: str | os.PathLike) -> Scene:
    """Read a scene's manifest and check it against its MJCF (parsed, not compiled)."""
    xml_path = resolve_scene(name_or_path)
    manifest_path = xml_path.with_suffix(".json")
    if not manifest_path.is_file():
        raise CirnError(f"scene {str(xml_path)!r} has no manifest; expected {str(manifest_path)!r} "
                        "beside it (written by the scene generator)")
    manifest = _read_manifest(manifest_path)
    scene = _scene_from_manifest(manifest, manifest_path, xml_path)
    spec = _parse_mjcf(xml_path)
    top_level = {body.name for body in spec.worldbody.bodies}
    for inst in scene.instances:
        if inst.body not in top_level:
            raise _missing_body(scene, inst.body)
    return scene


# --- helpers -----------------------------------------------------------------------------

def _mujoco_message(error: Exception) -> str:
    """MuJoCo's message on one line (its first line alone can be just "XML parse error 6:")."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    text = " ".join(lines) or type(error).__name__
    return text if len(text) <= 300 else text[:297] + "..."


def _parse_mjcf(xml_path: Path) -> mujoco.MjSpec:
    try:
        return mujoco.MjSpec.from_file(str(xml_path))
    except ValueError as error:
        raise CirnError(f"cannot parse MJCF {str(xml_path)!r}: {_mujoco_message(error)}") from error


def _missing_body(scene: Scene, body: str) -> CirnError:
    return CirnError(f"manifest of scene {scene.name!r} lists body {body!r}, which is not a body "
                     f"of worldbody in {str(scene.xml_path)!r}")


def _read_manifest(path: Path) -> dict:
    try:
        manifest = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise CirnError(f"cannot read scene manifest {str(path)!r}: {error}") from error
    if not isinstance(manifest, dict):
        raise CirnError(f"scene manifest {str(path)!r} is a JSON {type(manifest).__name__}; "
                        "expected an object")
    return manifest


def _require(record: dict, keys, where: str) -> None:
    for key in keys:
        if key not in record:
            raise CirnError(f"{where} has no key {key!r}; required keys: {', '.join(keys)}")


def _floats(value, shape, what: str, where: str) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        array = None
    if array is None or array.ndim != len(shape) or any(
            s is not None and s != n for s, n in zip(shape, array.shape)):
        expected = "x".join("k" if s is None else str(s) for s in shape)
        raise CirnError(f"{where}: {what} {value!r} is not a {expected} array of numbers")
    return array


def _scene_from_manifest(manifest: dict, manifest_path: Path, xml_path: Path) -> Scene:
    where = f"scene manifest {str(manifest_path)!r}"
    _require(manifest, _SCENE_KEYS, where)
    if manifest["format"] != MANIFEST_FORMAT:
        raise CirnError(f"{where} has format {manifest['format']!r}; this cirn-mj reads "
                        f"format {MANIFEST_FORMAT} (regenerate the scene)")
    room_type = manifest["room_type"]
    if room_type != HOUSE:
        check_room_type(room_type)
    footprint = _floats(manifest["footprint"], (None, 2), "footprint", where)
    if len(footprint) < 3:
        raise CirnError(f"{where}: footprint {manifest['footprint']!r} has fewer than 3 corners")
    bounds = _floats(manifest["bounds"], (4,), "bounds", where)
    if not isinstance(manifest["instances"], list):
        raise CirnError(f"{where}: instances is a {type(manifest['instances']).__name__}; "
                        "expected a list")
    instances = []
    for k, record in enumerate(manifest["instances"]):
        iwhere = f"{where}, instance {k}"
        if not isinstance(record, dict):
            raise CirnError(f"{iwhere} is a {type(record).__name__}; expected an object")
        _require(record, _INSTANCE_KEYS, iwhere)
        cls = record["class"]
        if cls not in CLASS_ID:
            raise CirnError(f"{iwhere}: {unknown('object class', cls, VOCABULARY)}")
        if record["class_id"] != CLASS_ID[cls]:
            raise CirnError(f"{iwhere}: class_id {record['class_id']!r} does not match class "
                            f"{cls!r}, whose id in the vocabulary is {CLASS_ID[cls]}")
        aabb = _floats(record["aabb"], (6,), "aabb", iwhere)
        aabb.setflags(write=False)
        room = record.get("room")
        instances.append(Instance(str(record["body"]), cls, int(record["class_id"]),
                                  str(record["kind"]), str(record["support"]), aabb,
                                  None if room is None else str(room)))
    bodies = [i.body for i in instances]
    if len(set(bodies)) != len(bodies):
        dup = next(b for b in bodies if bodies.count(b) > 1)
        raise CirnError(f"{where} lists body {dup!r} more than once")
    footprint.setflags(write=False)
    rooms, doorways = _house_parts(manifest, where) if room_type == HOUSE else ((), ())
    return Scene(name=str(manifest["name"]), xml_path=xml_path, room_type=room_type,
                 seed=int(manifest["seed"]), split=str(manifest["split"]), footprint=footprint,
                 bounds=tuple(float(b) for b in bounds), instances=tuple(instances),
                 manifest=manifest, rooms=rooms, doorways=doorways)


def _house_parts(manifest: dict, where: str) -> tuple[tuple[SceneRoom, ...], tuple[Doorway, ...]]:
    """A house manifest's rooms and doorways, checked: known room types, polygons, doorways
    between rooms it lists, and instances in rooms it lists."""
    _require(manifest, ("rooms", "doorways"), where)
    rooms = []
    for k, record in enumerate(manifest["rooms"]):
        rwhere = f"{where}, room {k}"
        if not isinstance(record, dict):
            raise CirnError(f"{rwhere} is a {type(record).__name__}; expected an object")
        _require(record, ("name", "type", "polygon"), rwhere)
        polygon = _floats(record["polygon"], (None, 2), "polygon", rwhere)
        polygon.setflags(write=False)
        rooms.append(SceneRoom(str(record["name"]), check_room_type(record["type"]), polygon))
    names = {r.name for r in rooms}
    doorways = []
    for k, record in enumerate(manifest["doorways"]):
        dwhere = f"{where}, doorway {k}"
        _require(record, ("rooms", "position", "width"), dwhere)
        joined = tuple(str(r) for r in record["rooms"])
        if len(joined) != 2 or not set(joined) <= names:
            raise CirnError(f"{dwhere} joins {list(joined)}, not two of the house's rooms "
                            f"({', '.join(sorted(names))})")
        x, y = _floats(record["position"], (2,), "position", dwhere)
        doorways.append(Doorway(joined, (float(x), float(y)), float(record["width"]),
                                bool(record.get("open_plan", False))))
    for k, record in enumerate(manifest["instances"]):
        if record.get("room") not in names:
            raise CirnError(f"{where}, instance {k} is in room {record.get('room')!r}, which the "
                            f"house does not list ({', '.join(sorted(names))})")
    return tuple(rooms), tuple(doorways)
