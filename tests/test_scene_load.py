"""Loading scenes: the synthetic fixture loads and compiles, and every bad input is a
`CirnError` that names the bad value."""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.world.scene import load_scene, resolve_scene
from cirn_mj.render.sim import (AGENT_CAMERA, AGENT_GEOM, AGENT_GEOM_GROUP, CAMERA_FOVY,
                         compile_with_agent)
from cirn_mj.spec.taxonomy import CLASS_ID

from synthetic_scene import write_synthetic_scene

BOXES = [("Apple", (2.0, 1.5, 0.5), (0.2, 0.2, 0.2)),
         ("Mug", (3.0, 1.0, 0.1), (0.05, 0.05, 0.1))]


@pytest.fixture
def scene_xml(tmp_path):
    return write_synthetic_scene(tmp_path, "tiny", boxes=BOXES)


def _edit_manifest(xml_path, edit):
    path = xml_path.with_suffix(".json")
    manifest = json.loads(path.read_text())
    edit(manifest)
    path.write_text(json.dumps(manifest))


def test_synthetic_scene_loads(scene_xml):
    scene = load_scene(scene_xml)
    assert scene.name == "tiny" and scene.room_type == "kitchen"
    assert [i.body for i in scene.instances] == ["Apple_0", "Mug_0", "Box_0"]
    assert scene.instances[0].class_id == CLASS_ID["Apple"]
    np.testing.assert_allclose(scene.instances[0].aabb, [1.8, 1.3, 0.3, 2.2, 1.7, 0.7])
    assert scene.aabbs.shape == (3, 6) and scene.class_ids.tolist()[1] == CLASS_ID["Mug"]
    assert scene.contains(1.0, 1.0) and not scene.contains(5.0, 1.0)


def test_l_shaped_footprint_contains(scene_xml):
    _edit_manifest(scene_xml, lambda m: m.update(
        footprint=[[0, 0], [4, 0], [4, 2], [2, 2], [2, 3], [0, 3]]))
    scene = load_scene(scene_xml)
    assert scene.contains(1.0, 2.5) and scene.contains(3.0, 1.0)
    assert not scene.contains(3.0, 2.5)


def test_points_in_polygon_is_the_crossing_test_point_by_point():
    """The vectorised test gives what the one-point crossing test gives (in plain Python
    floats here), on grid points that lie on edges and corners as well as between them."""
    from cirn_mj.core.geometry import points_in_polygon

    def crossing(x, y, polygon):
        inside = False
        for i in range(len(polygon)):
            (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % len(polygon)]
            if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
                inside = not inside
        return inside

    polygon = [(0.0, 0.0), (4.0, 0.0), (4.0, 2.0), (2.0, 2.0), (2.0, 3.0), (0.3, 3.1)]
    x, y = np.meshgrid(np.arange(-0.5, 4.6, 0.25), np.arange(-0.5, 3.6, 0.05))
    expected = np.array([[crossing(a, b, polygon) for a, b in zip(r, c)] for r, c in zip(x, y)])
    assert np.array_equal(points_in_polygon(x, y, polygon), expected)
    assert expected.any() and not expected.all()


def test_compile_resolves_meshes_and_adds_agent(scene_xml, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path.parent)  # mesh paths must not depend on the working directory
    scene = load_scene(scene_xml)
    model = scene.compile()
    assert model.nmesh == 1
    for inst in scene.instances:
        assert model.body(inst.body).id > 0
    with_agent = compile_with_agent(scene, size=640)
    assert with_agent.geom_group[with_agent.geom(AGENT_GEOM).id] == AGENT_GEOM_GROUP
    assert with_agent.cam_fovy[with_agent.camera(AGENT_CAMERA).id] == CAMERA_FOVY
    assert with_agent.vis.global_.offwidth >= 640 and with_agent.vis.global_.offheight >= 640


def test_bare_name_resolves_in_scenes_dir(scene_xml, monkeypatch):
    monkeypatch.setenv("CIRN_MJ_SCENES", str(scene_xml.parent))
    assert resolve_scene("tiny") == scene_xml
    assert load_scene("tiny").name == "tiny"
    with pytest.raises(CirnError, match=r"'nope'.*available scenes: tiny"):
        resolve_scene("nope")


def test_missing_file(tmp_path):
    with pytest.raises(CirnError, match="absent.xml"):
        load_scene(tmp_path / "absent.xml")


def test_missing_manifest(scene_xml):
    scene_xml.with_suffix(".json").unlink()
    with pytest.raises(CirnError, match=r"no manifest.*tiny\.json"):
        load_scene(scene_xml)


def test_malformed_mjcf(scene_xml):
    scene_xml.write_text("<mujoco><worldbody><geom type='box'</worldbody>")
    with pytest.raises(CirnError, match=r"cannot parse MJCF .*tiny\.xml"):
        load_scene(scene_xml)


def test_missing_mesh_fails_at_compile(scene_xml):
    scene = load_scene(scene_xml)
    (scene_xml.parent / "meshes" / "cube.obj").unlink()
    with pytest.raises(CirnError, match=r"cannot compile MJCF .*tiny\.xml"):
        scene.compile()


def test_malformed_manifest_json(scene_xml):
    scene_xml.with_suffix(".json").write_text("{not json")
    with pytest.raises(CirnError, match=r"cannot read scene manifest .*tiny\.json"):
        load_scene(scene_xml)


@pytest.mark.parametrize("key", ["room_type", "instances", "bounds", "format"])
def test_manifest_missing_key(scene_xml, key):
    _edit_manifest(scene_xml, lambda m: m.pop(key))
    with pytest.raises(CirnError, match=f"no key '{key}'"):
        load_scene(scene_xml)


def test_instance_missing_key(scene_xml):
    _edit_manifest(scene_xml, lambda m: m["instances"][1].pop("aabb"))
    with pytest.raises(CirnError, match=r"instance 1 has no key 'aabb'"):
        load_scene(scene_xml)


def test_bad_aabb(scene_xml):
    _edit_manifest(scene_xml, lambda m: m["instances"][0].update(aabb=[0, 0, 0]))
    with pytest.raises(CirnError, match=r"aabb \[0, 0, 0\]"):
        load_scene(scene_xml)


def test_unknown_room_type(scene_xml):
    _edit_manifest(scene_xml, lambda m: m.update(room_type="garage"))
    with pytest.raises(CirnError, match=r"room type 'garage'.*kitchen"):
        load_scene(scene_xml)


def test_class_not_in_vocabulary(scene_xml):
    _edit_manifest(scene_xml, lambda m: m["instances"][0].update({"class": "Spaceship"}))
    with pytest.raises(CirnError, match="'Spaceship'"):
        load_scene(scene_xml)


def test_class_id_mismatch(scene_xml):
    _edit_manifest(scene_xml, lambda m: m["instances"][0].update(class_id=999))
    with pytest.raises(CirnError, match=r"class_id 999 .*'Apple'"):
        load_scene(scene_xml)


def test_manifest_body_missing_from_model(scene_xml):
    def add_ghost(m):
        m["instances"].append(dict(m["instances"][0], body="Ghost_0"))
    _edit_manifest(scene_xml, add_ghost)
    with pytest.raises(CirnError, match="'Ghost_0'"):
        load_scene(scene_xml)


def test_compile_extra_edits_spec(scene_xml):
    scene = load_scene(scene_xml)
    model = scene.compile(lambda spec: spec.worldbody.add_body(name="probe").add_geom(
        type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.1, 0, 0]))
    assert model.body("probe").id > 0
