"""`python -m cirn_mj.eval.probe_physics`: random physics actions, checked for what `physics`
motion promises (`cirn_mj.robustness.motion`): no pushed object overlaps a wall or fixture by a
centimetre, none leaves the room, the base touches no fixed obstacle. The committed probe
runs 1,200 actions in eight rooms; here 300 in the three small test rooms that hold one."""

from __future__ import annotations

import pytest

from cirn_mj.eval.probe_physics import MAX_OVERLAP, main, probe

from conftest import SCENES

ROOMS = [SCENES["kitchen"], SCENES["bedroom"], SCENES["bathroom"]]  # a can, a hamper, a can


def test_random_physics_actions_keep_objects_out_of_walls_and_in_the_room(scene_cache):
    for room in ROOMS:
        scene_cache(room)
    out = probe(ROOMS, actions=300, seed=3)
    assert out["actions"] == 300 and [r["actions"] for r in out["per_room"]] == [100, 100, 100]
    assert out["pushes"] >= 10  # the starts put objects in the base's way: pushing is tested
    assert out["bumps"] >= 10
    assert out["objects_left_room"] == 0
    assert out["max_object_overlap_m"] <= MAX_OVERLAP
    assert out["max_base_overlap_m"] == 0.0
    assert out["ok"]


@pytest.mark.parametrize("args, message", [
    (["--actions", "1", "--rooms", "kitchen_test_00", "bedroom_test_00"],
     "--actions 1 must be at least the number of rooms (2)"),
    (["--actions", "10", "--rooms", "no_such_room"], "no_such_room"),
])
def test_bad_probe_input_is_one_sentence(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
