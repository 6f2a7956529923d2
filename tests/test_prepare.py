"""Looking a scene up only resolves; the entry points prepare (generate, then cache); two
processes generating one set wait for each other and never delete each other's files."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.world import scene_sets as scene_sets_module
from test_scene_sets import TINY, tiny

pytestmark = pytest.mark.scenegen


@pytest.fixture
def declared_tiny(tmp_path, monkeypatch):
    """The tiny set declared beside the real ones (so that its bare room names resolve), its
    data folder in `tmp_path`."""
    folder = tmp_path / "sets"
    folder.mkdir()
    for path in scene_sets_module.scene_sets_dir().glob("*.toml"):
        (folder / path.name).write_text(path.read_text())
    (folder / "tiny.toml").write_text(TINY)
    monkeypatch.setattr(scene_sets_module, "scene_sets_dir", lambda: folder)
    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path / "data"))
    return scene_sets_module.load_scene_set("tiny")


def test_a_lookup_of_a_room_not_generated_yet_names_the_command_and_writes_nothing(declared_tiny):
    from cirn_mj.world.scene import load_scene

    name = declared_tiny.rooms()[0].name
    with pytest.raises(CirnError, match=rf"scene '{name}' is a room of scene set 'tiny' that is "
                                        r"not generated yet; run `cirn-mj generate --set tiny`"):
        load_scene(name)
    assert not declared_tiny.folder.exists()


def test_prepare_generates_each_set_once_with_caches_then_only_checks(declared_tiny, monkeypatch):
    from cirn_mj.core.paths import cache_dir
    from cirn_mj.scenegen import prepare, set_generation
    from cirn_mj.world.scene import load_scene

    calls = []
    real = set_generation.generate_set
    monkeypatch.setattr(set_generation, "generate_set",
                        lambda *a, **k: calls.append(a[1]) or real(*a, **k))
    names = [r.name for r in declared_tiny.rooms("test", "bathroom")] + ["kitchen_test_00"]
    assert prepare.missing_set_rooms(names + names[:1])["tiny"] == declared_tiny.rooms("test", "bathroom")
    results = prepare.prepare_scenes(names[:2], workers=1, progress=False)
    assert len(calls) == 1 and [r.name for r in calls[0]] == names[:2]  # one call for the set
    assert [r[2] for r in results] == [-1, -1]  # cached as they were generated
    assert len(list(cache_dir().glob("bathroom_tiny_test_*.npz"))) == 2
    assert load_scene(names[0]).room_type == "bathroom"
    record = (declared_tiny.folder / "rooms.jsonl").read_text()
    assert prepare.missing_set_rooms(names[:2]) == {}
    prepare.prepare_scenes(names[:2], caches=False, progress=False)
    assert len(calls) == 1 and (declared_tiny.folder / "rooms.jsonl").read_text() == record


_SECOND = ("import sys; from cirn_mj.world.scene_sets import parse_scene_set; "
           "from cirn_mj.scenegen.set_generation import generate_set; "
           "s = parse_scene_set(sys.stdin.read(), 'tiny'); "
           "print(generate_set(s, s.rooms()[:1], workers=1, build_cache=False, progress=False)"
           "['generated'], flush=True)")


def test_a_second_process_waits_for_the_set_and_then_has_nothing_to_do(tmp_path, monkeypatch):
    from cirn_mj.core.locks import file_lock
    from cirn_mj.scenegen.set_generation import _generate_locked, lock_path

    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path))
    s = tiny()
    s.folder.mkdir(parents=True)
    in_flight = s.folder / ".bathroom_tiny_test_00.xml.in-flight"  # a live writer's temporary
    with file_lock(lock_path(s)):
        second = subprocess.Popen([sys.executable, "-c", _SECOND], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  env={**os.environ, "CIRN_MJ_CACHE": str(tmp_path)})
        second.stdin.write(TINY)
        second.stdin.close()
        second.stdin = None  # (communicate() below has nothing more to send)
        waiting = second.stderr.readline()  # it says so, then blocks on the lock
        assert "another process is generating scene set 'tiny'" in waiting and "waiting" in waiting
        in_flight.write_bytes(b"half a room")
        time.sleep(0.5)
        assert second.poll() is None and in_flight.read_bytes() == b"half a room"
        # What the first process does while it holds the lock: the room the second one wants.
        first = _generate_locked(s, s.rooms()[:1], tmp_path, False,
                                 dict(backend="local", workers=1, address=None, progress=False))
        assert first["generated"] == 1
    out, err = second.communicate(timeout=120)
    assert second.returncode == 0, err
    assert out.strip() == "0"  # no room made twice
    assert not list(s.folder.glob(".*.*"))  # the dead writer's leftovers go only now
    assert Path(s.folder / f"{s.rooms()[0].name}.xml").is_file()
