"""Scene sets: the declared files, their errors, and generation (local and Ray alike, resumable
after SIGKILL, a tampered room regenerated)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.world.scene_sets import (CANONICAL, check_disjoint, find_room, load_scene_set,
                                parse_scene_set, room_location, scene_sets)
from cirn_mj.spec.taxonomy import ROOM_TYPES
from conftest import run_cli

TINY = """
name = "tiny"
title = "two test rooms"
tag = "tiny"
generator_version = "0.2.0"
[rooms.bathroom]
test = { count = 2, first_seed = 990000 }
[rooms.kitchen]
test = { count = 1, first_seed = 991000 }
"""


def tiny(text: str = TINY):
    return parse_scene_set(text, "'tiny.toml'")


# --- the declared sets -------------------------------------------------------------------------

def test_declared_sets_have_their_sizes_and_disjoint_seeds():
    sets = scene_sets()
    assert list(sets)[0] == CANONICAL
    sizes = {name: {sp: s.count(sp) for sp in ("train", "val", "test")} for name, s in sets.items()}
    assert sizes["canonical"] == {"train": 80, "val": 20, "test": 40}
    assert sizes["procedural-1k"] == {"train": 800, "val": 100, "test": 100}
    assert sizes["procedural-10k"] == {"train": 9600, "val": 200, "test": 200}
    assert sizes["test-400"] == {"train": 0, "val": 0, "test": 400}
    names, seeds = set(), set()
    for s in sets.values():
        for room in s.rooms():
            names.add(room.name)
            seeds.add(room.seed)
    total = sum(s.count() for s in sets.values())
    assert len(names) == len(seeds) == total  # no name and no seed appears twice
    canonical_seeds = {r.seed for r in sets["canonical"].rooms()}
    assert min(canonical_seeds) == 1000 and max(canonical_seeds) == 4209
    for name, s in sets.items():
        if name != CANONICAL:
            assert not canonical_seeds & {r.seed for r in s.rooms()}


def test_canonical_set_is_the_committed_scenes():
    canonical = load_scene_set(CANONICAL)
    for r, room in enumerate(ROOM_TYPES):
        for split, offset in (("train", 0), ("val", 100), ("test", 200)):
            rooms = canonical.rooms(split, room)
            assert [x.seed for x in rooms] == [1000 * (r + 1) + offset + i for i in range(len(rooms))]
            for x in rooms:
                assert (canonical.folder / f"{x.name}.xml").is_file()


def test_room_names_resolve_to_their_set():
    room = find_room("bedroom_t400_test_07")
    assert (room.scene_set, room.room_type, room.split, room.seed) == ("test-400", "bedroom", "test", 320007)
    assert find_room("bedroom_p10k_train_2399").seed == 222399
    assert find_room("kitchen_test_03").scene_set == CANONICAL
    assert room_location("kitchen_test_03") is None  # canonical rooms live in scenes_xml/
    assert find_room("bedroom_t400_test_100") is None  # past the set's count
    assert find_room("garage_t400_test_00") is None
    assert room_location("bedroom_t400_test_07").parent.name == "test-400"


@pytest.mark.parametrize("edit, message", [
    (('[rooms.bathroom]', '[rooms.garage]'), "unknown room type 'garage'"),
    (("count = 2", "count = 0"), "count must be a positive integer, got 0"),
    (("count = 2", "count = -3"), "count must be a positive integer, got -3"),
    (("first_seed = 991000", "first_seed = 990001"), "overlap"),
    (('tag = "tiny"', 'tag = "Tiny!"'), "tag 'Tiny!' must be lower-case"),
    (('title = "two test rooms"', 'titel = "x"'), "unknown key(s) ['titel']"),
    (("test = { count = 1", "tset = { count = 1"), "unknown split 'tset'"),
    (("count = 2, first_seed = 990000", "count = 2"), "must be { count = N, first_seed = S }"),
])
def test_bad_scene_set_files_fail_in_one_sentence(edit, message):
    old, new = edit
    with pytest.raises(CirnError) as error:
        tiny(TINY.replace(old, new, 1))
    assert message in str(error.value)
    assert "tiny.toml" in str(error.value)


def test_sets_must_not_share_seeds_or_tags():
    other = tiny(TINY.replace('name = "tiny"', 'name = "other"').replace('tag = "tiny"', 'tag = "oth"')
                 .replace("first_seed = 991000", "first_seed = 4205"))
    with pytest.raises(CirnError, match=r"scene set 'canonical' \(bathroom.test: 4200-4209\) overlap those of 'other'"):
        check_disjoint([load_scene_set(CANONICAL), other])
    twin = tiny(TINY.replace('name = "tiny"', 'name = "twin"').replace("990000", "980000")
                .replace("991000", "981000"))
    with pytest.raises(CirnError, match="share the tag 'tiny'"):
        check_disjoint([tiny(), twin])


def test_unknown_set_lists_the_known_ones(capsys):
    with pytest.raises(CirnError, match="unknown scene set 'test-4000'; allowed: canonical"):
        load_scene_set("test-4000")
    result = run_cli(capsys, "generate", "--set", "test-4000")
    assert result.returncode == 2
    assert "procedural-10k" in result.stderr


def test_scene_sets_command_lists_sizes_and_disk(capsys):
    result = run_cli(capsys, "scene-sets", "--json")
    assert result.returncode == 0
    rows = {r["name"]: r for r in json.loads(result.stdout)}
    assert rows["canonical"]["present"] == 140
    assert rows["test-400"]["test"] == 400
    assert rows["procedural-10k"]["seeds"][0] == [200000, 202399]


# --- generation --------------------------------------------------------------------------------

def _expected_bytes(room) -> tuple[bytes, bytes]:
    from cirn_mj.scenegen.pipeline import generate_scene, manifest_bytes

    scene = generate_scene(room.room_type, room.seed, split=room.split, name=room.name)
    return scene.xml.encode(), manifest_bytes(scene.manifest)


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.xml")) + sorted(folder.glob("*.json"))}


@pytest.mark.scenegen
def test_generated_rooms_are_their_seeds_and_a_tampered_room_is_regenerated(tmp_path, monkeypatch):
    from cirn_mj.scenegen.set_generation import generate_set, read_record, sha256

    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path))
    s = tiny()
    rooms = s.rooms()[:2]
    result = generate_set(s, rooms, workers=1, build_cache=False, progress=False)
    assert result["generated"] == 2
    record = read_record(s.folder)
    for room in rooms:
        xml, manifest = _expected_bytes(room)
        assert (s.folder / f"{room.name}.xml").read_bytes() == xml
        assert record[room.name]["xml_sha256"] == sha256(xml)
    assert generate_set(s, rooms, workers=1, build_cache=False, progress=False)["generated"] == 0
    victim = s.folder / f"{rooms[0].name}.xml"
    good = victim.read_bytes()
    victim.write_bytes(good.replace(b"<worldbody>", b"<worldbody><!-- edited -->"))
    with pytest.warns(UserWarning, match="does not match the sha256"):
        again = generate_set(s, rooms, workers=1, build_cache=False, progress=False)
    assert again["generated"] == 1 and victim.read_bytes() == good


@pytest.mark.scenegen
def test_a_room_cached_as_it_is_generated_has_the_cache_of_its_files(tmp_path, monkeypatch):
    """Generation caches an accepted room with its findability check's graph and renderer
    (`navcache.SceneViews`): the cache must be the one built afresh from the room's files."""
    import io

    import numpy as np

    from cirn_mj.nav.navcache import build_scene_cache, cache_bytes
    from cirn_mj.world.scene import load_scene
    from cirn_mj.scenegen.meshes import write_meshes
    from cirn_mj.scenegen.set_generation import make_room

    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path))
    room = tiny().rooms()[0]
    made = make_room((room, None, True, 300))
    assert (made.xml, made.manifest) == _expected_bytes(room)
    (tmp_path / f"{room.name}.xml").write_bytes(made.xml)
    (tmp_path / f"{room.name}.json").write_bytes(made.manifest)
    write_meshes(tmp_path / "meshes")
    fresh = build_scene_cache(load_scene(tmp_path / f"{room.name}.xml"))
    assert made.cache_key == fresh.key
    with np.load(io.BytesIO(made.cache)) as a, np.load(io.BytesIO(cache_bytes(fresh))) as b:
        assert a.files == b.files
        assert all(np.array_equal(a[k], b[k]) for k in a.files if k != "meta")  # meta: timings


@pytest.mark.ray
@pytest.mark.scenegen
def test_ray_backend_writes_the_same_bytes_as_local(tmp_path, monkeypatch):
    import numpy as np

    from cirn_mj.core.parallel import RaySession
    from cirn_mj.scenegen.set_generation import generate_set

    s = tiny()
    out = {}
    for backend in ("local", "ray"):
        monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path / backend))
        rooms = s.rooms()
        # One local Ray instance for both calls (started after the data folder is set, so its
        # workers see it): `generate_set` uses a Ray that is already up and leaves it running,
        # which spares the test a second start of Ray and of its workers.
        session = RaySession(None, workers=2) if backend == "ray" else None
        try:
            generate_set(s, rooms[:1], backend=backend, workers=2, build_cache=True, progress=False)
            generate_set(s, rooms, backend=backend, workers=2, build_cache=False, progress=False)
        finally:
            if session is not None:
                session.close()
        caches = {}
        for path in sorted((tmp_path / backend).glob("*.npz")):
            with np.load(path) as z:
                caches[path.name] = {k: z[k] for k in z.files if k != "meta"}  # meta: timings
        out[backend] = (_files(s.folder), caches)
    assert len(out["local"][0]) == 2 * len(s.rooms())
    assert out["local"][0] == out["ray"][0]
    (name, local), = out["local"][1].items()
    ray_cache = out["ray"][1][name]  # the same file name: the same cache key
    assert all(np.array_equal(local[k], ray_cache[k]) for k in local)


@pytest.mark.scenegen
def test_killed_generation_resumes_with_no_room_lost_or_half_written(tmp_path):
    s = tiny()
    env = {**os.environ, "CIRN_MJ_CACHE": str(tmp_path)}
    script = ("import sys; from cirn_mj.world.scene_sets import parse_scene_set; "
              "from cirn_mj.scenegen.set_generation import generate_set; "
              "s = parse_scene_set(sys.stdin.read(), 'tiny'); "
              "print(generate_set(s, workers=1, build_cache=False, progress=False)['generated'])")
    folder = tmp_path / "scene_sets" / "tiny"
    record = folder / "rooms.jsonl"
    process = subprocess.Popen([sys.executable, "-c", script], env=env, stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, text=True)
    process.stdin.write(TINY)
    process.stdin.close()
    deadline = time.time() + 240
    while time.time() < deadline and not (record.is_file() and record.read_text().count("\n") >= 1):
        time.sleep(0.05)
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    lines = record.read_text().count("\n")
    assert 1 <= lines < 3, "killed after the first room and before the last"
    for line in record.read_text().splitlines():  # every recorded room is whole on disk
        row = json.loads(line)
        assert (folder / f"{row['name']}.xml").is_file() and (folder / f"{row['name']}.json").is_file()
    resumed = subprocess.run([sys.executable, "-c", script], env=env, input=TINY, text=True,
                             capture_output=True, check=True)
    assert int(resumed.stdout.strip()) == 3 - lines  # only what was missing
    assert not list(folder.glob(".*"))  # no temporary file left behind
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CIRN_MJ_CACHE", str(tmp_path))
        expected = {}
        for room in s.rooms():
            xml, manifest = _expected_bytes(room)
            expected[f"{room.name}.xml"], expected[f"{room.name}.json"] = xml, manifest
    assert _files(folder) == expected


@pytest.mark.scenegen
def test_a_room_that_differs_from_the_committed_digest_is_refused(tmp_path, monkeypatch):
    from dataclasses import replace

    from cirn_mj.scenegen.set_generation import generate_set, write_digest

    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path))
    s = replace(tiny(), path=tmp_path / "tiny.toml")
    generate_set(s, workers=1, build_cache=False, progress=False)
    digest = write_digest(s)
    assert len(digest.read_text().splitlines()) == 1 + s.count()
    generate_set(s, workers=1, build_cache=False, progress=False)  # the same bytes: accepted
    first = s.rooms()[0].name
    digest.write_text(digest.read_text().replace(f"{first} ", f"{first} 00", 1))
    (s.folder / f"{first}.xml").unlink()
    with pytest.raises(CirnError, match=f"room '{first}' generated here differs from the one recorded in tiny.sha256"):
        generate_set(s, workers=1, build_cache=False, progress=False)
    assert not (s.folder / f"{first}.xml").exists()  # nothing written for it
