"""dm_control.mjcf as the reference for the scenes' MJCF, and as the composer of models from
parts: the project's writer gives dm_control's bytes on committed rooms, and rooms attached
into one house compile with their names namespaced and their bodies where they were placed."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.scenegen.compose import compose, mesh_files, to_xml
from cirn_mj.scenegen.mjcf_model import (RoomPlacement, as_mjcf, attach_rooms, compile_mjcf,
                                         mjcf_xml)
from cirn_mj.scenegen.pipeline import _attempt, plan_layout

SCENES = Path(__file__).resolve().parents[1] / "scenes_xml"
# One committed room of each type: their layouts as planned (before settling) cover every
# element and attribute the writer knows, with and without free joints.
SAMPLE = ("kitchen_test_03", "living_room_val_02", "bedroom_train_11", "bathroom_test_07")


def _planned(name: str):
    m = json.loads((SCENES / f"{name}.json").read_text())
    return plan_layout(m["room_type"], m["seed"], m["split"], m["attempt"])


@pytest.mark.parametrize("name", SAMPLE)
def test_the_project_writer_gives_dm_controls_bytes(name):
    layout = _planned(name)
    for free_small in (False, True):
        root = compose(layout, name, free_small=free_small)
        for meshdir in ("meshes", None):
            ours = to_xml(root, meshdir=meshdir)
            assert ours == mjcf_xml(as_mjcf(root), meshdir=meshdir)
    assert 'class="' not in ours and "<default" not in ours and "<freejoint" in ours


def test_dm_controls_text_of_a_settled_room_is_the_committed_file():
    """Settled as the generator settles it, a committed room's dm_control text is its file."""
    name = "kitchen_test_03"
    m = json.loads((SCENES / f"{name}.json").read_text())
    layout = _attempt(m["room_type"], m["seed"], m["split"], m["attempt"])
    model = as_mjcf(compose(layout, name))
    assert mjcf_xml(model) == (SCENES / f"{name}.xml").read_text()


def test_the_conversion_refuses_what_mjcf_does_not_allow():
    root = compose(_planned("kitchen_test_03"), "k")
    root.children[-1].add("texture", name="t")  # a texture under <worldbody>
    with pytest.raises(CirnError, match="<texture> is not allowed under <worldbody>"):
        as_mjcf(root)


def _room(name: str):
    root = compose(_planned(name), name)
    alone = mujoco.MjModel.from_xml_string(to_xml(root, meshdir=None), mesh_files(root))
    return root, as_mjcf(root), alone


def _positions(model: mujoco.MjModel) -> dict[str, np.ndarray]:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return {model.body(i).name: data.xpos[i].copy() for i in range(model.nbody)}


def test_two_rooms_attached_compile_namespaced_at_their_placements():
    (_, room_a, alone_a), (_, room_b, alone_b) = (_room("kitchen_test_03"),
                                                _room("bedroom_test_01"))
    placements = {"kitchen_test_03": RoomPlacement(0.0, 0.0),
                  "bedroom_test_01": RoomPlacement(9.0, -2.5, np.pi / 2)}
    house = attach_rooms([(room_a, (0.0, 0.0)), (room_b, (9.0, -2.5, np.pi / 2))], "house_0")
    model = compile_mjcf(house)
    assert model.ngeom == alone_a.ngeom + alone_b.ngeom
    assert model.nlight == alone_a.nlight + alone_b.nlight
    # the house's world, and each room's world as its attachment frame
    assert model.nbody == 1 + alone_a.nbody + alone_b.nbody
    positions = _positions(model)
    for room, alone in (("kitchen_test_03", alone_a), ("bedroom_test_01", alone_b)):
        where = placements[room]
        c, s = np.cos(where.yaw), np.sin(where.yaw)
        for body, xyz in _positions(alone).items():
            if body == "world":
                continue
            expected = [where.x + c * xyz[0] - s * xyz[1], where.y + s * xyz[0] + c * xyz[1],
                        xyz[2]]
            np.testing.assert_allclose(positions[f"{room}/{body}"], expected, atol=1e-5)
        # static geoms (walls, floor) too, by their namespaced names
        floor = model.geom(f"{room}/shell_floor").id
        assert model.geom_bodyid[floor] == model.body(f"{room}/").id
    assert {model.geom(i).name.split("/")[0] for i in range(model.ngeom)} == set(placements)
    # The text is dm_control's, at the scenes' precision, and compiles from that text.
    assert 'name="bedroom_test_01/shell_floor"' in mjcf_xml(house)


def test_attaching_refuses_repeated_names_free_joints_and_bad_placements():
    root = compose(_planned("kitchen_test_03"), "k")
    with pytest.raises(CirnError, match="'k' is given more than once"):
        attach_rooms([(as_mjcf(root), (0, 0)), (as_mjcf(root), (5, 0))], "house")
    with pytest.raises(CirnError, match="has joints"):
        attach_rooms([(as_mjcf(compose(_planned("kitchen_test_03"), "k", free_small=True)),
                       (0, 0))], "house")
    with pytest.raises(CirnError, match=r"must be \(x, y\) or \(x, y, yaw radians\)"):
        attach_rooms([(as_mjcf(root), (0, "east"))], "house")
    with pytest.raises(CirnError, match="at least one room"):
        attach_rooms([], "house")
