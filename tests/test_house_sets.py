"""Scene sets of houses: `houses` and `houses-1k` declared as sets of `[rooms.house]`, their
names and seeds; a set of houses and rooms refused; the house generator's version checked;
and, marked `ray` and `scenegen`, two houses of `houses` generated locally and through Ray
into byte-identical files (checked against the committed digest where there is one)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.world.scene_sets import HOUSE, load_scene_set, parse_scene_set, scene_sets


def test_house_sets_are_declared_with_their_sizes():
    sets = scene_sets()
    for name, tag, sizes in (("houses", "h100", (60, 10, 30)), ("houses-1k", "h1k", (800, 100, 100))):
        s = sets[name]
        assert s.is_houses and s.tag == tag
        assert tuple(s.count(split) for split in ("train", "val", "test")) == sizes
        assert {r.room_type for r in s.rooms()} == {HOUSE}
    assert load_scene_set("houses").rooms("test")[7].name == "house_h100_test_07"
    assert load_scene_set("houses-1k").rooms("train")[0].name == "house_h1k_train_000"
    assert not any(s.is_houses for n, s in sets.items() if not n.startswith("houses"))


def test_a_set_of_houses_and_rooms_is_one_sentence():
    text = ('name = "mixed"\ntitle = "x"\ntag = "mx"\ngenerator_version = "0.1.0"\n'
            '[rooms.house]\ntest = { count = 2, first_seed = 990700 }\n'
            '[rooms.kitchen]\ntest = { count = 1, first_seed = 990800 }\n')
    with pytest.raises(CirnError, match="houses and rooms") as error:
        parse_scene_set(text, "'mixed.toml'")
    assert "\n" not in str(error.value)


def test_a_house_set_is_checked_against_the_house_generator():
    from cirn_mj.scenegen.set_generation import check_generator

    check_generator(load_scene_set("houses"))
    stale = parse_scene_set('name = "old"\ntitle = "x"\ntag = "old"\ngenerator_version = "0.2.0"\n'
                            '[rooms.house]\ntest = { count = 1, first_seed = 990900 }\n', "'old.toml'")
    with pytest.raises(CirnError, match="house generator version 0.2.0"):
        check_generator(stale)


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.glob("house_*")) if p.suffix in (".xml", ".json")}


@pytest.mark.ray
@pytest.mark.scenegen
def test_houses_generate_the_same_bytes_locally_and_through_ray(tmp_path, monkeypatch):
    from cirn_mj.core.parallel import RaySession
    from cirn_mj.scenegen.set_generation import generate_set, read_digest, read_record, sha256

    s = load_scene_set("houses")
    rooms = s.rooms("test")[:2]
    out = {}
    for backend in ("local", "ray"):
        monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path / backend))
        session = RaySession(None, workers=2) if backend == "ray" else None
        try:
            result = generate_set(s, rooms, backend=backend, workers=2, build_cache=False,
                                  progress=False)
        finally:
            if session is not None:
                session.close()
        assert result["generated"] == 2
        out[backend] = _files(s.folder)
        record = read_record(s.folder)
    assert len(out["local"]) == 4 and out["local"] == out["ray"]
    digest = read_digest(s)  # generate_set refuses a house that differs from it
    for room in rooms:
        hashes = (sha256(out["local"][f"{room.name}.xml"]), sha256(out["local"][f"{room.name}.json"]))
        assert (record[room.name]["xml_sha256"], record[room.name]["json_sha256"]) == hashes
        assert digest.get(room.name, hashes) == hashes
