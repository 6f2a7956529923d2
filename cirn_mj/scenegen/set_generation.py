"""Generating and caching a scene set's rooms: on the local cores or as Ray tasks, resumable.

Each room is one job: generate it from its seed, then build its navigation cache. A job gets
everything it needs in its arguments and returns the files as bytes (`RoomFiles`), so Ray
tasks on other machines need no shared disk; this process writes every file (atomically),
then appends the room's line to the set's record, `rooms.jsonl`: name, seed and the sha256 of
its MJCF and manifest. A killed run has written no half file and lost only the rooms in
flight; the same command continues where it stopped.

A room on disk counts as present when its two files hash to what the record says; a room
that does not (edited, truncated, or written by a killed run after its record line was
lost) is generated again, with a warning when the record had vouched for it. Rooms are a pure
function of their seed, so both backends, and any number of workers, write the same bytes.

One process at a time generates a set: `generate_set` holds the set's lock file
(`<set>.lock` beside its folder, `cirn_mj.core.locks`) while it writes, so a second command
on the same set waits, then generates only what is still missing, and the clean-up of a
killed run's temporary files never removes a live writer's.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.locks import file_lock
from cirn_mj.core.paths import cache_dir
from cirn_mj.world.scene_sets import HOUSE, Room, SceneSet, load_scene_set

RECORD = "rooms.jsonl"


@dataclass(frozen=True)
class RoomFiles:
    """What one job hands back: a room's files, its cache file's key and bytes (or None) and
    the seconds the two steps took."""

    room: Room
    xml: bytes
    manifest: bytes
    cache_key: str | None
    cache: bytes | None
    generate_s: float
    cache_s: float


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def make_room(job) -> RoomFiles:
    """One job (module level, for spawned workers and Ray): `(room, files, build_cache, size)`,
    `files` the room's verified (xml, manifest) bytes when only its cache is missing."""
    from cirn_mj.nav.navcache import build_scene_cache, cache_bytes
    from cirn_mj.render.sim import IMAGE_SIZE
    from cirn_mj.scenegen.meshes import write_meshes
    from cirn_mj.scenegen.pipeline import generate_checked, manifest_bytes
    from cirn_mj.world.scene import load_scene

    room, files, build_cache, size = job
    start = time.perf_counter()
    views = None
    if files is None and room.room_type == HOUSE:
        from cirn_mj.scenegen.house import generate_house_checked

        scene, views = generate_house_checked(room.seed, split=room.split, name=room.name)
        xml, manifest = scene.xml.encode(), manifest_bytes(scene.manifest)
    elif files is None:
        scene, views = generate_checked(room.room_type, room.seed, split=room.split, name=room.name)
        xml, manifest = scene.xml.encode(), manifest_bytes(scene.manifest)
    else:
        xml, manifest = files
    generated = time.perf_counter()
    key = data = None
    try:
        if build_cache and views is not None and size == IMAGE_SIZE:
            # the graph and renderer of generation's findability check (same scene bytes)
            cache = views.cache()
            key, data = cache.key, cache_bytes(cache)
        elif build_cache:
            with tempfile.TemporaryDirectory(prefix="cirn-mj-room-") as tmp:
                folder = Path(tmp)
                write_meshes(folder / "meshes")
                (folder / f"{room.name}.xml").write_bytes(xml)
                (folder / f"{room.name}.json").write_bytes(manifest)
                cache = build_scene_cache(load_scene(folder / f"{room.name}.xml"), size)
                key, data = cache.key, cache_bytes(cache)
    finally:
        if views is not None:
            views.close()
    return RoomFiles(room, xml, manifest, key, data, generated - start,
                     time.perf_counter() - generated)


def read_record(folder: Path) -> dict[str, dict]:
    """The set's record: room name -> its line (the last line wins; a torn last line from a
    killed run is ignored)."""
    path = folder / RECORD
    if not path.is_file():
        return {}
    rows = {}
    for line in path.read_text().splitlines():
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(row, dict) and "name" in row:
            rows[row["name"]] = row
    return rows


def room_status(room: Room, folder: Path, record: dict, size: int,
                directory: Path | None = None) -> tuple[str, tuple | None]:
    """("ok" | "cache" | "generate", verified files or None) for one room: present with its
    cache (in `directory`, default `cache_dir()`), present without it, or to be generated."""
    from cirn_mj.nav.navcache import cache_file_name, key_of

    xml_path, json_path = folder / f"{room.name}.xml", folder / f"{room.name}.json"
    row = record.get(room.name)
    if not (xml_path.is_file() and json_path.is_file()):
        return "generate", None
    xml, manifest = xml_path.read_bytes(), json_path.read_bytes()
    if row is None or row.get("xml_sha256") != sha256(xml) or row.get("json_sha256") != sha256(manifest):
        if row is not None:
            warnings.warn(f"room {room.name!r} in {folder} does not match the sha256 its record "
                          "holds (edited or corrupt); generating it again", stacklevel=3)
        return "generate", None
    if not ((directory or cache_dir()) / cache_file_name(room.name, key_of(xml, manifest, size))).is_file():
        return "cache", (xml, manifest)
    return "ok", (xml, manifest)


def digest_path(scene_set: SceneSet) -> Path:
    """`<set>.sha256` beside the set's file: the committed hashes of its rooms, when the set's
    rooms are part of published numbers (test-400), so that rooms generated anywhere are
    checked against the ones the numbers were measured on."""
    from cirn_mj.world.scene_sets import scene_sets_dir

    return scene_set.path.with_suffix(".sha256") if scene_set.path else scene_sets_dir() / f"{scene_set.name}.sha256"


def read_digest(scene_set: SceneSet) -> dict[str, tuple[str, str]]:
    """Room name -> (xml sha256, manifest sha256) from the committed digest (empty if none)."""
    path = digest_path(scene_set)
    if not path.is_file():
        return {}
    rows = (line.split() for line in path.read_text().splitlines() if line and not line.startswith("#"))
    return {name: (xml, manifest) for name, xml, manifest in rows}


def write_digest(scene_set: SceneSet) -> Path:
    """Write the digest of a fully generated set from its record."""
    record = read_record(scene_set.folder)
    missing = [r.name for r in scene_set.rooms() if r.name not in record]
    if missing:
        raise CirnError(f"scene set {scene_set.name!r} is not fully generated ({len(missing)} rooms "
                        f"missing, e.g. {missing[0]!r}); run `cirn-mj generate --set {scene_set.name}`")
    lines = [f"# sha256 of every room of scene set {scene_set.name}: name, MJCF, manifest"]
    lines += [f"{r.name} {record[r.name]['xml_sha256']} {record[r.name]['json_sha256']}"
              for r in scene_set.rooms()]
    return atomic_write(digest_path(scene_set), ("\n".join(lines) + "\n").encode())


def check_generator(scene_set: SceneSet) -> None:
    """The set was declared for this cirn-mj's generator (the house generator's version for
    a set of houses), else its rooms would differ from the set's."""
    from cirn_mj.scenegen.house import HOUSE_VERSION
    from cirn_mj.scenegen.pipeline import GENERATOR_VERSION

    ours, what = (HOUSE_VERSION, "house generator") if scene_set.is_houses else \
        (GENERATOR_VERSION, "generator")
    if scene_set.generator_version != ours:
        raise CirnError(f"scene set {scene_set.name!r} was declared for {what} version "
                        f"{scene_set.generator_version}, but this cirn-mj's {what} is "
                        f"{ours}; its rooms would differ from the set's")


def lock_path(scene_set: SceneSet) -> Path:
    """The set's lock file, beside (not in) its folder, so that no clean-up inside the folder
    can ever touch it."""
    return scene_set.folder.parent / f"{scene_set.name}.lock"


def generate_set(scene_set: SceneSet | str, rooms: list[Room] | None = None, backend: str = "local",
                 workers: int | None = None, address: str | None = None, build_cache: bool = True,
                 progress: bool = True, cache_directory: Path | None = None) -> dict:
    """Generate (and cache, into `cache_directory`, default `cache_dir()`) the missing rooms of
    a set, or of `rooms` from it; returns counts and timings. Canonical rooms are committed and
    are only cached here. One process at a time generates a set: a second one waits for the
    set's lock (saying so), then finds the rooms the first made and generates only the rest."""
    from cirn_mj.nav.navcache import build_caches

    scene_set = load_scene_set(scene_set) if isinstance(scene_set, str) else scene_set
    rooms = scene_set.rooms() if rooms is None else rooms
    directory = Path(cache_directory) if cache_directory else cache_dir()
    if scene_set.is_canonical:  # committed files: nothing to generate, only caches to build
        start = time.perf_counter()
        if build_cache:
            build_caches([r.name for r in rooms], directory, workers=workers, progress=progress)
        return {"set": scene_set.name, "rooms": len(rooms), "generated": 0,
                "seconds": round(time.perf_counter() - start, 2)}
    check_generator(scene_set)
    lock = lock_path(scene_set)
    with file_lock(lock, waiting=f"another process is generating scene set {scene_set.name!r} "
                                 f"(it holds {lock}); waiting for it to finish"):
        return _generate_locked(scene_set, rooms, directory, build_cache,
                                dict(backend=backend, workers=workers, address=address,
                                     progress=progress))


def _pending_jobs(rooms: list[Room], folder: Path, record: dict, directory: Path,
                  build_cache: bool) -> tuple[list[tuple], int]:
    """(the jobs of the rooms to make or cache, how many rooms need nothing). Rooms to be
    generated lose their record line here: a new one is written when they are."""
    from cirn_mj.render.sim import IMAGE_SIZE

    jobs, done = [], 0
    for room in rooms:
        status, files = room_status(room, folder, record, IMAGE_SIZE, directory)
        if status == "generate":
            record.pop(room.name, None)
        if status == "ok" or (status == "cache" and not build_cache):
            done += 1
        else:
            jobs.append((room, files, build_cache, IMAGE_SIZE))
    return jobs, done


def _generate_locked(scene_set: SceneSet, rooms: list[Room], directory: Path, build_cache: bool,
                     run: dict) -> dict:
    """`generate_set`'s work, with the set's lock held."""
    from cirn_mj.core.parallel import run_jobs
    from cirn_mj.scenegen.meshes import write_meshes

    folder = scene_set.folder
    folder.mkdir(parents=True, exist_ok=True)
    # Temporary files of a run killed mid-write. Only the lock's holder writes here, so none
    # of these belongs to a live process.
    for leftover in folder.glob(".*.*"):
        leftover.unlink(missing_ok=True)
    write_meshes(folder / "meshes")
    record = read_record(folder)
    jobs, done = _pending_jobs(rooms, folder, record, directory, build_cache)
    start = time.perf_counter()
    generate_s = cache_s = 0.0
    generated = 0
    expected = read_digest(scene_set)
    with open(folder / RECORD, "a") as sink:
        for result in run_jobs(make_room, jobs, f"generating {scene_set.name}", unit="room",
                               total=len(rooms), initial=done,
                               **{**run, "progress": run["progress"] and bool(jobs)}):
            _store_room(scene_set, result, expected, record, sink, directory)
            generate_s += result.generate_s
            cache_s += result.cache_s
            generated += 1
    return {"set": scene_set.name, "rooms": len(rooms), "generated": generated,
            "seconds": round(time.perf_counter() - start, 2),
            "generate_s_per_room": round(generate_s / generated, 3) if generated else None,
            "cache_s_per_room": round(cache_s / generated, 3) if generated and build_cache else None}


def _store_room(scene_set: SceneSet, result: RoomFiles, expected: dict, record: dict, sink,
                directory: Path) -> None:
    """Write one made room (its files, its cache, then its record line), after checking it
    against the set's committed digest."""
    from cirn_mj.nav.navcache import store_cache

    name = result.room.name
    if name in expected and expected[name] != (sha256(result.xml), sha256(result.manifest)):
        from cirn_mj.core.provenance import PINNED, mujoco_version

        raise CirnError(f"room {name!r} generated here differs from the one recorded in "
                        f"{digest_path(scene_set).name}, on which scene set "
                        f"{scene_set.name!r}'s numbers were measured; install the pinned "
                        f"MuJoCo {PINNED['mujoco']} (installed: {mujoco_version()})")
    atomic_write(scene_set.folder / f"{name}.json", result.manifest)
    atomic_write(scene_set.folder / f"{name}.xml", result.xml)
    if result.cache is not None:
        store_cache(name, result.cache_key, result.cache, directory)
    if name not in record:  # (a room that only lacked its cache is recorded already)
        row = {"name": name, "seed": result.room.seed, "xml_sha256": sha256(result.xml),
               "json_sha256": sha256(result.manifest)}
        sink.write(json.dumps(row) + "\n")
        sink.flush()
        os.fsync(sink.fileno())  # the record never vouches for a room not on disk


def set_status(scene_set: SceneSet) -> dict:
    """What of a set is on disk: rooms recorded and present (by file existence and record,
    without hashing every file), and caches built."""
    if scene_set.is_canonical:
        names = [r.name for r in scene_set.rooms()]
        present = sum((scene_set.folder / f"{n}.xml").is_file() for n in names)
    else:
        record = read_record(scene_set.folder) if scene_set.folder.is_dir() else {}
        names = [r.name for r in scene_set.rooms()]
        present = sum(n in record and (scene_set.folder / f"{n}.xml").is_file() for n in names)
    cached_names = {p.name.rsplit("-", 1)[0] for p in cache_dir().glob("*.npz")} if cache_dir().is_dir() else set()
    return {"rooms": len(names), "present": present, "cached": sum(n in cached_names for n in names)}
