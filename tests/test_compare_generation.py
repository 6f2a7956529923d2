"""`python -m cirn_mj.eval.compare_generation`: this checkout against an older commit, on the
same rooms at once. Here the older commit is HEAD itself, on one small room."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.compare_generation import compare, main, room_digest
from cirn_mj.world.scene_sets import load_scene_set
from cirn_mj.scenegen.set_generation import RoomFiles


def first_bathroom() -> int:
    return next(k for k, room in enumerate(load_scene_set("procedural-10k").rooms())
                if room.room_type == "bathroom")


@pytest.mark.parametrize("mode", ["alternate", "side-by-side"])
def test_a_checkout_against_its_own_head_makes_the_same_rooms(mode):
    result = compare("HEAD", rooms=1, every=1, start=first_bathroom(), mode=mode)
    assert len(result["against"]) == 40 and result["rooms"] == 1 and result["mode"] == mode
    for name in ("older", "this"):
        times = result[name]
        assert times["s_per_room"] >= times["generate_s_per_room"] + times["cache_s_per_room"] > 0
    assert result["ratio"] == pytest.approx(result["this"]["s_per_room"] / result["older"]["s_per_room"])
    assert result["identical"] and result["differing"] == []


def _room(xml=b"<mujoco/>", distance=(1.5, 2.0), seconds=1.0):
    buffer = io.BytesIO()
    meta = json.dumps({"version": 1, "key": "k", "build_seconds": seconds}).encode()
    np.savez_compressed(buffer, meta=np.frombuffer(meta, np.uint8),
                        det_distance=np.array(distance, np.float32))
    return RoomFiles(load_scene_set("procedural-10k").rooms()[0], xml, b"{}", "k",
                     buffer.getvalue(), 0.1, 0.2)


def test_a_room_digest_sees_files_and_arrays_but_not_the_build_time():
    digest = room_digest(_room())
    assert room_digest(_room(seconds=7.5)) == digest  # and a zip written at another time
    assert room_digest(_room(xml=b"<mujoco />")) != digest
    assert room_digest(_room(distance=(1.5, np.nextafter(np.float32(2), np.float32(3))))) != digest


def test_bad_input_is_one_sentence(capsys):
    with pytest.raises(CirnError, match="not a commit"):
        compare("no-such-revision-anywhere", rooms=1)
    with pytest.raises(CirnError, match="is not one of side-by-side, alternate"):
        compare("HEAD", mode="sideways")
    with pytest.raises(CirnError, match="passes the 10000 rooms"):
        compare("HEAD", rooms=2, every=9999, start=5)
    assert main(["--against", "no-such-revision-anywhere"]) == 2
    assert "not a commit" in capsys.readouterr().err
