"""Making scenes ready to use: the one on-demand step, called by the entry points.

A bare room name of a generated scene set (`kitchen_t400_test_0042`) resolves to a file in
the data folder whether or not the room exists yet; looking it up never writes anything
(`cirn_mj.world.scene`). The commands and APIs that take scene names (`cirn-mj ...`,
`evaluate`, `train`, `ObjectNavEnv`, `VectorObjectNavEnv`) call `prepare_scenes` first: it
generates the set rooms that are not on disk yet, with their caches, through
`generate_set` (in parallel, under the set's lock, so that two processes preparing the same
set wait for each other instead of doing the work twice), then builds whatever caches are
still missing. Its cost is one file check per name when everything is there.
"""

from __future__ import annotations

from pathlib import Path

from cirn_mj.world.scene_sets import CANONICAL, Room, find_room, load_scene_set


def missing_set_rooms(names) -> dict[str, list[Room]]:
    """The rooms among `names` of non-canonical scene sets whose files are not on disk yet,
    by set (in the order first named; each room once)."""
    by_set: dict[str, list[Room]] = {}
    seen: set[str] = set()
    for name in names:
        room = find_room(name)
        if room is None or room.scene_set == CANONICAL or name in seen:
            continue
        seen.add(name)
        folder = load_scene_set(room.scene_set).folder
        if not ((folder / f"{name}.xml").is_file() and (folder / f"{name}.json").is_file()):
            by_set.setdefault(room.scene_set, []).append(room)
    return by_set


def prepare_scenes(names, directory: Path | None = None, caches: bool = True,
                   workers: int | None = None, progress: bool = True) -> list[tuple[str, float, int]]:
    """Generate the missing set rooms among `names`, each with its navigation cache in
    `directory` (default `cache_dir()`: generating a room renders what its cache needs, so the
    cache costs little more), then, if `caches`, build every other missing or stale cache of
    `names` in parallel. Returns `build_caches`'s (name, seconds, states) per name, or [].
    Without `caches` it is one file check per name when the rooms exist (the envs, which load
    caches one at a time, call it so)."""
    from cirn_mj.nav.navcache import build_caches
    from cirn_mj.scenegen.set_generation import generate_set

    names = list(names)
    for set_name, rooms in missing_set_rooms(names).items():
        generate_set(set_name, rooms, workers=workers, build_cache=True, progress=progress,
                     cache_directory=directory)
    if not caches:
        return []
    return build_caches(names, directory, workers=workers, progress=progress)


__all__ = ["missing_set_rooms", "prepare_scenes"]
