"""Scene sets: which rooms exist, declared in small TOML files beside the suites.

A scene set (`tasks/scene_sets/<name>.toml`) gives, per room type and split (train, val,
test), a `count` of rooms and the `first_seed` of their consecutive generator seeds, plus
the generator version it was declared for and a short `tag` that its room names carry:
`<room_type>_<tag>_<split>_<index>` (e.g. `kitchen_t400_test_0042`). A room is a pure
function of its seed, so a set's file decides every byte of its rooms. No seed is shared
between two sets, so no room appears under two names.

A set of houses (`cirn_mj.scenegen.house`) declares them as `[rooms.house]`: its rooms are
houses, named `house_<tag>_<split>_<index>`, and its `generator_version` is the house
generator's. A set holds rooms or houses, not both (one generator version each).

`canonical` is the set of the 140 committed scenes in `scenes_xml/` (its names carry no tag:
`kitchen_test_03`). Every other set is generated into the data folder
(`$CIRN_MJ_CACHE/scene_sets/<name>/`, see `cirn_mj.scenegen.set_generation`) by `cirn-mj
generate --set NAME` or by the first command that names its rooms (`cirn_mj.scenegen.prepare`);
a bare room name resolves there (`room_location`) once it is, so every command that takes scene
names takes set rooms.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.core.paths import cache_dir, scenes_dir, suites_dir
from cirn_mj.spec.taxonomy import ROOM_TYPES

SPLITS = ("train", "val", "test")
CANONICAL = "canonical"
# The scene kind of a multi-room house (`cirn_mj.world.scene.HOUSE`; that module imports
# this one, so the name is spelled here too). A set's "room type" may be it.
HOUSE = "house"
SCENE_KINDS = (*ROOM_TYPES, HOUSE)
_KEYS = {"name", "title", "tag", "generator_version", "rooms"}
_OPTIONAL = {"test_episodes_per_room"}
_TAG = re.compile(r"[a-z0-9]+")


def scene_sets_dir() -> Path:
    """The scene set files, `<name>.toml`."""
    return suites_dir() / "scene_sets"


@dataclass(frozen=True)
class Room:
    """One room of a set: its name, room type (`HOUSE` for a house), split and generator
    seed."""

    name: str
    room_type: str
    split: str
    seed: int
    scene_set: str = field(default=CANONICAL, compare=False)


@dataclass(frozen=True)
class SeedRange:
    """`count` rooms of one room type and split, seeds `first_seed` ... `first_seed + count - 1`."""

    room_type: str
    split: str
    count: int
    first_seed: int

    @property
    def last_seed(self) -> int:
        return self.first_seed + self.count - 1

    def overlaps(self, other: SeedRange) -> bool:
        return self.first_seed <= other.last_seed and other.first_seed <= self.last_seed


@dataclass(frozen=True)
class SceneSet:
    """A validated scene set file (see the module docstring)."""

    name: str
    title: str
    tag: str
    generator_version: str
    ranges: tuple[SeedRange, ...]
    # Episodes per room type and group when a suite is evaluated on this set's test rooms
    # (None: the suite's own number).
    test_episodes_per_room: int | None = None
    path: Path | None = field(default=None, repr=False)

    @property
    def is_canonical(self) -> bool:
        return self.name == CANONICAL

    @property
    def is_houses(self) -> bool:
        """Whether the set's rooms are houses (a set holds rooms or houses, never both)."""
        return any(r.room_type == HOUSE for r in self.ranges)

    @property
    def folder(self) -> Path:
        """Where the rooms' files lie: `scenes_xml/` for canonical, else the data folder."""
        if self.is_canonical:
            return scenes_dir()
        return cache_dir() / "scene_sets" / self.name

    def room_name(self, room_type: str, split: str, index: int) -> str:
        if self.is_canonical:
            return f"{room_type}_{split}_{index:02d}"
        width = max(2, len(str(max(r.count for r in self.ranges) - 1)))
        return f"{room_type}_{self.tag}_{split}_{index:0{width}d}"

    def rooms(self, split: str | None = None, room_type: str | None = None) -> list[Room]:
        """The set's rooms (by room type, then split, then index), optionally of one split
        and room type."""
        if split is not None and split not in SPLITS:
            raise unknown("scene split", split, SPLITS)
        out = []
        for r in self.ranges:
            if (split is None or r.split == split) and (room_type is None or r.room_type == room_type):
                out.extend(Room(self.room_name(r.room_type, r.split, i), r.room_type, r.split,
                                r.first_seed + i, self.name) for i in range(r.count))
        return out

    def count(self, split: str | None = None, room_type: str | None = None) -> int:
        return sum(r.count for r in self.ranges if (split is None or r.split == split)
                   and (room_type is None or r.room_type == room_type))

    def names(self, split: str | None = None, room_types=None) -> list[str]:
        """Room names of a split for the given room types (default: all)."""
        rooms = self.rooms(split)
        return [r.name for r in rooms if room_types is None or r.room_type in room_types]

    def room(self, name: str) -> Room | None:
        """The room of this set called `name`, or None."""
        return _rooms_by_name(self).get(name)


@lru_cache(maxsize=None)
def _rooms_by_name(scene_set: SceneSet) -> dict[str, Room]:
    return {r.name: r for r in scene_set.rooms()}


def parse_scene_set(text: str, source: str) -> SceneSet:
    """A `SceneSet` from a file's text, checked on its own (`source` names it in errors)."""
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise CirnError(f"scene set file {source} is not valid TOML ({error})") from None
    extra = set(raw) - _KEYS - _OPTIONAL
    if extra:
        raise CirnError(f"scene set file {source} has unknown key(s) {sorted(extra)}; allowed: "
                        f"{', '.join(sorted(_KEYS | _OPTIONAL))}")
    per_room = raw.get("test_episodes_per_room")
    if per_room is not None and (isinstance(per_room, bool) or not isinstance(per_room, int)
                                 or per_room < 1):
        raise CirnError(f"scene set file {source}: test_episodes_per_room must be a positive "
                        f"integer, got {per_room!r}")
    missing = _KEYS - set(raw)
    if missing:
        raise CirnError(f"scene set file {source} lacks {', '.join(sorted(missing))}")
    name, tag = raw["name"], raw["tag"]
    if name == CANONICAL:
        if tag != "":
            raise CirnError(f"scene set file {source}: the canonical set's names carry no tag; "
                            f"set tag = \"\", not {tag!r}")
    elif not isinstance(tag, str) or not _TAG.fullmatch(tag):
        raise CirnError(f"scene set file {source}: tag {tag!r} must be lower-case letters and "
                        "digits (it is part of every room name)")
    rooms = raw["rooms"]
    if not isinstance(rooms, dict) or not rooms:
        raise CirnError(f"scene set file {source} lists no rooms; give [rooms.<room_type>] tables")
    ranges = []
    for room_type in rooms:
        if room_type not in SCENE_KINDS:
            raise CirnError(f"scene set file {source} names unknown room type {room_type!r}; "
                            f"allowed: {', '.join(SCENE_KINDS)}")
    if HOUSE in rooms and len(rooms) > 1:
        raise CirnError(f"scene set file {source} declares houses and rooms "
                        f"({', '.join(rooms)}); a set holds one or the other (each has its "
                        "generator version)")
    for room_type in SCENE_KINDS:  # a fixed order: the rooms' order never depends on the file's
        splits = rooms.get(room_type, {})
        for split in splits:
            if split not in SPLITS:
                raise CirnError(f"scene set file {source} names unknown split {split!r} for "
                                f"{room_type}; allowed: {', '.join(SPLITS)}")
        for split in SPLITS:
            if split not in splits:
                continue
            entry = splits[split]
            where = f"{room_type}.{split}"
            if not isinstance(entry, dict) or set(entry) != {"count", "first_seed"}:
                raise CirnError(f"scene set file {source}: {where} must be {{ count = N, "
                                f"first_seed = S }}, got {entry!r}")
            count, first = entry["count"], entry["first_seed"]
            if isinstance(count, bool) or not isinstance(count, int) or count < 1:
                raise CirnError(f"scene set file {source}: {where} count must be a positive "
                                f"integer, got {count!r}")
            if isinstance(first, bool) or not isinstance(first, int) or first < 0:
                raise CirnError(f"scene set file {source}: {where} first_seed must be a "
                                f"non-negative integer, got {first!r}")
            ranges.append(SeedRange(room_type, split, count, first))
    for i, a in enumerate(ranges):
        for b in ranges[i + 1:]:
            if a.overlaps(b):
                raise CirnError(f"scene set file {source}: the seeds of {a.room_type}.{a.split} "
                                f"({a.first_seed}-{a.last_seed}) overlap those of "
                                f"{b.room_type}.{b.split} ({b.first_seed}-{b.last_seed})")
    return SceneSet(name, str(raw["title"]), tag, str(raw["generator_version"]), tuple(ranges),
                    per_room)


def _read(path: Path) -> SceneSet:
    scene_set = parse_scene_set(path.read_text(), repr(str(path)))
    if scene_set.name != path.stem:
        raise CirnError(f"scene set file {str(path)!r} says name = {scene_set.name!r}; a set's "
                        f"name must be its file's name, {path.stem!r}")
    return replace(scene_set, path=path)


def check_disjoint(sets: list[SceneSet]) -> None:
    """No seed and no tag shared between two sets: a room has one name and one set."""
    for i, a in enumerate(sets):
        for b in sets[i + 1:]:
            if a.tag == b.tag:
                raise CirnError(f"scene sets {a.name!r} and {b.name!r} share the tag {a.tag!r}; "
                                "room names must tell the sets apart")
            for ra in a.ranges:
                for rb in b.ranges:
                    if ra.overlaps(rb):
                        raise CirnError(
                            f"the seeds of scene set {a.name!r} ({ra.room_type}.{ra.split}: "
                            f"{ra.first_seed}-{ra.last_seed}) overlap those of {b.name!r} "
                            f"({rb.room_type}.{rb.split}: {rb.first_seed}-{rb.last_seed})")


@lru_cache(maxsize=4)
def _all_sets(directory: Path) -> dict[str, SceneSet]:
    sets = [_read(p) for p in sorted(directory.glob("*.toml"))]
    check_disjoint(sets)
    sets.sort(key=lambda s: (not s.is_canonical, s.count(), s.name))  # canonical, then by size
    return {s.name: s for s in sets}


def scene_sets() -> dict[str, SceneSet]:
    """Every scene set, by name, checked together (disjoint seeds and tags)."""
    return _all_sets(scene_sets_dir())


def load_scene_set(name: str) -> SceneSet:
    """The scene set called `name` (one clear sentence listing the known ones if unknown)."""
    sets = scene_sets()
    if name not in sets:
        raise unknown("scene set", name, sorted(sets))
    return sets[name]


def find_room(name: str) -> Room | None:
    """The room a bare scene name stands for, in whichever set declares it, or None."""
    parts = name.split("_")
    for scene_set in scene_sets().values():
        if scene_set.is_canonical or scene_set.tag in parts:
            room = scene_set.room(name)
            if room is not None:
                return room
    return None


def room_location(name: str) -> Path | None:
    """Where the MJCF of a non-canonical set's room lies (whether or not it exists yet), or
    None when `name` is not such a room."""
    room = find_room(name)
    if room is None or room.scene_set == CANONICAL:
        return None
    return load_scene_set(room.scene_set).folder / f"{name}.xml"
