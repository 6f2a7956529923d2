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
from cirn_mj.world.scene_sets import CANONICAL, Room, SceneSet, find_room, load_scene_set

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
    from cirn_mj.world.scene import load_scene
    from cirn_mj.scenegen.meshes import write_meshes
    from cirn_mj.scenegen.pipeline import generate_checked, manifest_bytes
    from cirn_mj.render.sim import IMAGE_SIZE

    room, files, build_cache, size = job
    start = time.perf_counter()
    views = None
    if files is None:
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


def room_status(room: Room, folder: Path, record: dict, size: int) -> tuple[str, tuple | None]:
    """("ok" | "cache" | "generate", verified files or None) for one room: present with its
    cache, present without it, or to be generated."""
    from cirn_mj.nav.navcache import cache_dir, cache_file_name, key_of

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
    if not (cache_dir() / cache_file_name(room.name, key_of(xml, manifest, size))).is_file():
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
    from cirn_mj.scenegen.pipeline import GENERATOR_VERSION

    if scene_set.generator_version != GENERATOR_VERSION:
        raise CirnError(f"scene set {scene_set.name!r} was declared for generator version "
                        f"{scene_set.generator_version}, but this cirn-mj's generator is "
                        f"{GENERATOR_VERSION}; its rooms would differ from the set's")


def generate_set(scene_set: SceneSet | str, rooms: list[Room] | None = None, backend: str = "local",
                 workers: int | None = None, address: str | None = None, build_cache: bool = True,
                 progress: bool = True) -> dict:
    """Generate (and cache) the missing rooms of a set, or of `rooms` from it; returns counts
    and timings. Canonical rooms are committed and are only cached here."""
    from cirn_mj.nav.navcache import build_caches, cache_dir, store_cache
    from cirn_mj.core.parallel import run_jobs
    from cirn_mj.scenegen.meshes import write_meshes
    from cirn_mj.render.sim import IMAGE_SIZE

    scene_set = load_scene_set(scene_set) if isinstance(scene_set, str) else scene_set
    rooms = scene_set.rooms() if rooms is None else rooms
    if scene_set.is_canonical:  # committed files: nothing to generate, only caches to build
        start = time.perf_counter()
        if build_cache:
            build_caches([r.name for r in rooms], workers=workers, progress=progress)
        return {"set": scene_set.name, "rooms": len(rooms), "generated": 0,
                "seconds": round(time.perf_counter() - start, 2)}
    check_generator(scene_set)
    folder = scene_set.folder
    folder.mkdir(parents=True, exist_ok=True)
    for leftover in folder.glob(".*.*"):  # temporary files of a run killed mid-write
        leftover.unlink(missing_ok=True)
    write_meshes(folder / "meshes")
    record = read_record(folder)
    jobs, done = [], 0
    for room in rooms:
        status, files = room_status(room, folder, record, IMAGE_SIZE)
        if status == "generate":
            record.pop(room.name, None)  # its new line will be written
        if status == "ok" or (status == "cache" and not build_cache):
            done += 1
        else:
            jobs.append((room, files, build_cache, IMAGE_SIZE))
    start = time.perf_counter()
    generate_s = cache_s = 0.0
    generated = 0
    expected = read_digest(scene_set)
    with open(folder / RECORD, "a") as sink:
        for result in run_jobs(make_room, jobs, f"generating {scene_set.name}", unit="room",
                               backend=backend, workers=workers, address=address,
                               progress=progress and bool(jobs), total=len(rooms), initial=done):
            name = result.room.name
            if name in expected and expected[name] != (sha256(result.xml), sha256(result.manifest)):
                from cirn_mj.core.provenance import PINNED, mujoco_version

                raise CirnError(f"room {name!r} generated here differs from the one recorded in "
                                f"{digest_path(scene_set).name}, on which scene set "
                                f"{scene_set.name!r}'s numbers were measured; install the pinned "
                                f"MuJoCo {PINNED['mujoco']} (installed: {mujoco_version()})")
            atomic_write(folder / f"{name}.json", result.manifest)
            atomic_write(folder / f"{name}.xml", result.xml)
            if result.cache is not None:
                store_cache(name, result.cache_key, result.cache, cache_dir())
            if name not in record:  # (a room that only lacked its cache is recorded already)
                row = {"name": name, "seed": result.room.seed, "xml_sha256": sha256(result.xml),
                       "json_sha256": sha256(result.manifest)}
                sink.write(json.dumps(row) + "\n")
                sink.flush()
                os.fsync(sink.fileno())  # the record never vouches for a room not on disk
            generate_s += result.generate_s
            cache_s += result.cache_s
            generated += 1
    return {"set": scene_set.name, "rooms": len(rooms), "generated": generated,
            "seconds": round(time.perf_counter() - start, 2),
            "generate_s_per_room": round(generate_s / generated, 3) if generated else None,
            "cache_s_per_room": round(cache_s / generated, 3) if generated and build_cache else None}


def ensure_rooms(names, build_cache: bool = False, workers: int | None = None,
                 progress: bool = True) -> None:
    """Generate whatever rooms of non-canonical sets among `names` are missing or do not match
    their record (first use), in this machine's processes. Other names are left alone."""
    by_set: dict[str, list[Room]] = {}
    for name in names:
        room = find_room(name)
        if room is not None and room.scene_set != CANONICAL:
            by_set.setdefault(room.scene_set, []).append(room)
    for set_name, rooms in by_set.items():
        generate_set(set_name, rooms, build_cache=build_cache, workers=workers, progress=progress)


def set_status(scene_set: SceneSet) -> dict:
    """What of a set is on disk: rooms recorded and present (by file existence and record,
    without hashing every file), and caches built."""
    from cirn_mj.nav.navcache import cache_dir

    if scene_set.is_canonical:
        names = [r.name for r in scene_set.rooms()]
        present = sum((scene_set.folder / f"{n}.xml").is_file() for n in names)
    else:
        record = read_record(scene_set.folder) if scene_set.folder.is_dir() else {}
        names = [r.name for r in scene_set.rooms()]
        present = sum(n in record and (scene_set.folder / f"{n}.xml").is_file() for n in names)
    cached_names = {p.name.rsplit("-", 1)[0] for p in cache_dir().glob("*.npz")} if cache_dir().is_dir() else set()
    return {"rooms": len(names), "present": present, "cached": sum(n in cached_names for n in names)}
