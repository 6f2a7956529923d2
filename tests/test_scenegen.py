"""Scene generation: determinism, validity of every canonical scene, physics at rest."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.core.provenance import PINNED, installed_version, simulator_mismatch
from cirn_mj.scenegen import canonical_scenes, generate_canonical, generate_scene, write_scene
from cirn_mj.scenegen.pipeline import MIN_CLASSES, MIN_REACHABLE, manifest_bytes, plan_layout
from cirn_mj.scenegen.settle import MAX_DROP, rest_report
from cirn_mj.scenegen.shell import ROOM_SIZES
from cirn_mj.spec.taxonomy import ROOM_TYPES, TARGETS, VOCABULARY

SCENES = Path(__file__).resolve().parents[1] / "scenes_xml"
CANONICAL = canonical_scenes()


def _manifest(name: str) -> dict:
    return json.loads((SCENES / f"{name}.json").read_text())


def test_canonical_set_is_complete():
    assert len(CANONICAL) == 140
    for room in ROOM_TYPES:
        for split, n in (("train", 20), ("val", 5), ("test", 10)):
            names = [c.name for c in canonical_scenes(split, room)]
            assert len(names) == n
            for name in names:
                assert (SCENES / f"{name}.xml").is_file() and (SCENES / f"{name}.json").is_file()
    index = json.loads((SCENES / "index.json").read_text())
    assert sorted(index["scenes"]["test"]["kitchen"]) == [f"kitchen_test_{i:02d}" for i in range(10)]


def _same_simulator() -> None:
    """Fail with one sentence, not a byte offset, when another MuJoCo is installed than the
    one that made the committed scenes."""
    index = json.loads((SCENES / "index.json").read_text())
    problem = simulator_mismatch(index.get("mujoco"), "the committed scenes")
    if problem:
        pytest.fail(problem, pytrace=False)


def test_the_simulator_is_pinned_to_what_made_the_scenes():
    index = json.loads((SCENES / "index.json").read_text())
    assert (index["mujoco"], index["dm-control"]) == (PINNED["mujoco"], PINNED["dm-control"])
    pyproject = (SCENES.parent / "pyproject.toml").read_text()
    for package, version in PINNED.items():
        assert f'"{package}=={version}"' in pyproject, f"pyproject.toml must pin {package}=={version}"
    _same_simulator()
    assert installed_version("mujoco") == PINNED["mujoco"]
    assert installed_version("trimesh") == PINNED["trimesh"]  # the meshes' bytes
    # the reference for the MJCF form, the composer of houses and the dm_env interface
    assert installed_version("dm-control") == PINNED["dm-control"] == "1.0.52"


def test_a_simulator_mismatch_is_one_sentence(monkeypatch):
    import cirn_mj.core.provenance as provenance

    monkeypatch.setattr(provenance, "mujoco_version", lambda: "9.9.9")
    message = provenance.simulator_mismatch("4.0.1", "the committed scenes")
    assert message.startswith("the committed scenes were made with MuJoCo 4.0.1 but MuJoCo 9.9.9 "
                              "is installed") and message.count(". ") == 0
    assert provenance.simulator_mismatch("9.9.9", "x") is None


@pytest.mark.scenegen
@pytest.mark.parametrize("spec", CANONICAL[::7], ids=lambda c: c.name)
def test_regenerating_gives_identical_bytes(spec, tmp_path):
    """A sample of the canonical set, regenerated from its seed, is byte-identical."""
    _same_simulator()
    scene = generate_scene(spec.room_type, spec.seed, split=spec.split, name=spec.name)
    write_scene(scene, tmp_path)
    for suffix in (".xml", ".json"):
        assert (tmp_path / f"{spec.name}{suffix}").read_bytes() == \
            (SCENES / f"{spec.name}{suffix}").read_bytes(), suffix
    for mesh in (tmp_path / "meshes").iterdir():
        assert mesh.read_bytes() == (SCENES / "meshes" / mesh.name).read_bytes()


def test_mjcf_text_is_in_schema_order_with_numbers_as_six_digits():
    """compose writes attributes in the schema's order whatever order they are given in,
    numbers as %.6g (rounded, not truncated; no -0 from _f), and refuses an attribute it
    has no place for rather than writing it somewhere."""
    from cirn_mj.scenegen.compose import Element, _f, to_xml

    root = Element("mujoco", {"model": "a&b"})
    body = root.add("worldbody").add("body", quat=(1.0, 0.0, 0.0, 0.0), name="b", pos=_f((-0.0, 1e-5, 2.2)))
    body.add("geom", rgba=(0.1 + 0.2, 1, 0.5, 1.0), group=1, type="box", size=(1234567.0, 0.5, 2.0))
    body.add("freejoint", name="f")
    assert to_xml(root, meshdir=None) == (
        '<mujoco model="a&amp;b">\n  <worldbody>\n'
        '    <body name="b" pos="0 1e-05 2.2" quat="1 0 0 0">\n'
        '      <geom type="box" group="1" size="1.23457e+06 0.5 2" rgba="0.3 1 0.5 1"/>\n'
        '      <freejoint name="f"/>\n    </body>\n  </worldbody>\n</mujoco>\n')
    body.add("geom", density=1000.0)
    with pytest.raises(ValueError, match="density"):
        to_xml(root)


@pytest.mark.slow
def test_regenerating_the_whole_canonical_set(tmp_path):
    _same_simulator()
    generate_canonical(tmp_path, progress=False)
    for spec in CANONICAL:
        for suffix in (".xml", ".json"):
            assert (tmp_path / f"{spec.name}{suffix}").read_bytes() == \
                (SCENES / f"{spec.name}{suffix}").read_bytes()


def test_every_canonical_scene_compiles_and_matches_its_manifest():
    for spec in CANONICAL:
        model = mujoco.MjModel.from_xml_path(str(SCENES / f"{spec.name}.xml"))
        m = _manifest(spec.name)
        assert (m["room_type"], m["seed"], m["split"], m["name"]) == \
            (spec.room_type, spec.seed, spec.split, spec.name)
        assert model.njnt == 0, "scene files are static: settling is baked in"
        bodies = {model.body(i).name for i in range(model.nbody)}
        for inst in m["instances"]:
            assert inst["body"] in bodies
            assert inst["body"].rsplit("_", 1)[0] == inst["class"]
            assert VOCABULARY[inst["class_id"]] == inst["class"]
            lo, hi = np.array(inst["aabb"][:3]), np.array(inst["aabb"][3:])
            assert np.all(hi > lo)
        # Every object geom belongs to an instance body; the rest is the room's shell.
        instance_bodies = {model.body(i["body"]).id for i in m["instances"]}
        for g in range(model.ngeom):
            name = model.geom(g).name
            assert name.startswith("shell_") or model.geom_bodyid[g] in instance_bodies, name


def test_every_target_class_in_every_scene_of_its_type():
    for spec in CANONICAL:
        m = _manifest(spec.name)
        classes = {i["class"] for i in m["instances"]}
        missing = set(TARGETS[spec.room_type]) - classes
        assert not missing, (spec.name, missing)
        assert len(classes) >= MIN_CLASSES, spec.name
        assert m["reachable_fraction"] >= MIN_REACHABLE, spec.name


def test_room_sizes_follow_room_type():
    areas = {room: [] for room in ROOM_TYPES}
    for spec in CANONICAL:
        x0, y0, x1, y1 = _manifest(spec.name)["bounds"]
        areas[spec.room_type].append((x1 - x0) * (y1 - y0))
    assert max(areas["bathroom"]) < min(areas["living_room"])
    assert np.mean(areas["bathroom"]) < np.mean(areas["bedroom"]) < np.mean(areas["living_room"])
    for room, ((w0, w1), (d0, d1), _) in ROOM_SIZES.items():
        assert all(w0 * d0 * 0.6 <= a <= w1 * d1 + 1e-9 for a in areas[room]), room


@pytest.mark.scenegen
@pytest.mark.parametrize("room", ROOM_TYPES)
def test_settled_objects_are_at_rest_and_not_interpenetrating(room):
    for seed in (3, 11):
        scene = generate_scene(room, seed)
        report = rest_report(scene.layout, seconds=0.5)
        assert report["penetration"] < 0.003, report  # MuJoCo's soft contacts sink ~0.2 mm
        assert report["displacement"] < 0.005, report


def test_small_objects_rest_on_their_support():
    scene = generate_scene("kitchen", 5)
    m = scene.manifest
    boxes = {i["body"]: np.array(i["aabb"]) for i in m["instances"]}
    on_something = 0
    for inst in m["instances"]:
        if inst["kind"] != "small":
            continue
        support = boxes[inst["support"]]
        box = boxes[inst["body"]]
        # Its bottom is at or below the top of its support, its centre above the support.
        assert box[2] <= support[5] + 0.01
        cx, cy = (box[0] + box[3]) / 2, (box[1] + box[4]) / 2
        assert support[0] - 0.02 <= cx <= support[3] + 0.02 and support[1] - 0.02 <= cy <= support[4] + 0.02
        on_something += 1
    assert on_something >= 8


@pytest.mark.scenegen
def test_settling_bakes_simulated_rest_poses():
    """Small objects are planned just above their surfaces; the scene holds where MuJoCo
    let them come to rest (a little lower), and objects that fell are gone."""
    scene = generate_scene("living_room", 2)
    planned = {p.name: p for p in plan_layout("living_room", 2, attempt=scene.manifest["attempt"]).placements}
    settled = [p for p in scene.layout.placements if p.kind == "small"]
    assert settled
    for p in settled:
        drop = planned[p.name].pos[2] - p.pos[2]
        assert 0.0 < drop < MAX_DROP, (p.name, drop)
    for p in scene.layout.placements:
        if p.kind != "small":
            assert p == planned[p.name]


@pytest.mark.scenegen
def test_a_layout_rejected_before_settling_fails_the_full_check_too():
    """The floor check before settling uses the fixed pieces only; where it rejects an
    attempt, settling it and checking every box (as before that shortcut) rejects it too,
    with the fixed pieces' boxes exactly as the final check sees them."""
    from cirn_mj.scenegen.compose import compose, mesh_files, to_xml
    from cirn_mj.scenegen.pipeline import body_aabbs, instance_aabbs, reachable_fraction
    from cirn_mj.scenegen.planner import PlacementError
    from cirn_mj.scenegen.settle import free_world, settle_stage

    rejected = 0
    for seed in range(40):
        try:
            layout = plan_layout("kitchen", seed)
        except PlacementError:
            continue
        world = free_world(layout)
        fixed = [p.name for p in layout.placements if p.kind != "small"]
        early = body_aabbs(*world, fixed)
        if reachable_fraction(layout, early) >= MIN_REACHABLE:
            continue
        settled = layout.with_placements(settle_stage(layout, world))
        root = compose(settled, "check")
        boxes = instance_aabbs(to_xml(root, meshdir=None), mesh_files(root),
                               [p.name for p in settled.placements])
        assert {name: boxes[name] for name in fixed} == early
        assert reachable_fraction(settled, boxes) <= reachable_fraction(layout, early) < MIN_REACHABLE
        rejected += 1
        if rejected == 3:
            break
    assert rejected == 3


@pytest.mark.scenegen
def test_seed_changes_the_scene_and_same_seed_does_not():
    a, b, c = generate_scene("bedroom", 1), generate_scene("bedroom", 1), generate_scene("bedroom", 2)
    assert a.xml == b.xml and manifest_bytes(a.manifest) == manifest_bytes(b.manifest)
    assert a.xml != c.xml


@pytest.mark.scenegen
@pytest.mark.parametrize("room_type, seed, match", [
    ("garage", 1, "unknown room type 'garage'; allowed: kitchen"),
    ("kitchen", -3, "seed must be a non-negative integer, got -3"),
    ("kitchen", 1.5, "seed must be a non-negative integer, got 1.5"),
])
def test_bad_generation_input(room_type, seed, match, tmp_path):
    with pytest.raises(CirnError, match=match):
        generate_scene(room_type, seed)


@pytest.mark.scenegen
@pytest.mark.parametrize("room", ROOM_TYPES)
def test_every_canonical_target_is_findable(room):
    """Every target class of every canonical scene is visible by the success rule from some
    state of the scene's navigation graph, so episodes can use every (scene, target) pair
    (before generator 0.2.0, 10 pairs in 8 scenes, e.g. bedroom_test_04/CD, were not)."""
    from cirn_mj.nav.navcache import unfindable_targets
    from cirn_mj.world.scene import load_scene

    for spec in canonical_scenes(room_type=room):
        assert unfindable_targets(load_scene(spec.name), TARGETS[room]) == [], spec.name


@pytest.mark.scenegen
def test_a_target_no_state_sees_is_reported(tmp_path):
    """The check is not vacuous: hoist a target out of the agent's reach and it is reported."""
    import shutil

    from cirn_mj.nav.navcache import unfindable_targets
    from cirn_mj.world.scene import load_scene

    name = "bathroom_test_00"
    for suffix in (".xml", ".json"):
        shutil.copy(SCENES / f"{name}{suffix}", tmp_path / f"{name}{suffix}")
    shutil.copytree(SCENES / "meshes", tmp_path / "meshes")
    manifest = json.loads((tmp_path / f"{name}.json").read_text())
    towels = [i for i in manifest["instances"] if i["class"] == "Towel"]
    spec = mujoco.MjSpec.from_file(str(tmp_path / f"{name}.xml"))
    for inst in towels:  # 3 m up: above the camera, beyond 1.5 m of it from anywhere
        spec.body(inst["body"]).pos[2] += 3.0
        inst["aabb"][2] += 3.0
        inst["aabb"][5] += 3.0
    (tmp_path / f"{name}.xml").write_text(spec.to_xml())
    (tmp_path / f"{name}.json").write_text(json.dumps(manifest))
    assert unfindable_targets(load_scene(tmp_path / f"{name}.xml"), TARGETS["bathroom"]) == ["Towel"]


@pytest.mark.scenegen
def test_a_drop_that_blows_up_is_drawn_again_not_simulated_forever():
    """Seed 900005's first bathroom layout blows up when settled (MuJoCo resets the state,
    time included); settling must give that layout up rather than loop."""
    import subprocess
    import sys

    code = ("from cirn_mj.scenegen.pipeline import generate_scene\n"
            "print(generate_scene('bathroom', 900005).manifest['attempt'])\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert int(result.stdout.strip()) > 0
