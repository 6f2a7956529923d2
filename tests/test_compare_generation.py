"""`python -m cirn_mj.eval.compare_generation`: this checkout against an older commit, on the
same rooms at once. Here the older commit is HEAD itself, on one small room."""

from __future__ import annotations

import pytest

from cirn_mj.errors import CirnError
from cirn_mj.eval.compare_generation import compare, main
from cirn_mj.scene_sets import load_scene_set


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


def test_bad_input_is_one_sentence(capsys):
    with pytest.raises(CirnError, match="not a commit"):
        compare("no-such-revision-anywhere", rooms=1)
    with pytest.raises(CirnError, match="is not one of side-by-side, alternate"):
        compare("HEAD", mode="sideways")
    with pytest.raises(CirnError, match="passes the 10000 rooms"):
        compare("HEAD", rooms=2, every=9999, start=5)
    assert main(["--against", "no-such-revision-anywhere"]) == 2
    assert "not a commit" in capsys.readouterr().err
