"""A synthetic box room with a manifest (`"generator_version": "synthetic"`), for tests that
need known geometry or a scene without the generator: `write_synthetic_scene`."""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from cirn_mj.render.sim import IMAGE_SIZE
from cirn_mj.spec.taxonomy import CLASS_ID, room_classes

_CUBE_OBJ = """# unit cube, centred at the origin
v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v 0.5 0.5 0.5
v -0.5 0.5 0.5
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
"""


def _fmt(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


BoxSpec = tuple[str, Sequence[float], Sequence[float]]  # class, centre xyz, half-sizes xyz


def write_synthetic_scene(directory: str | os.PathLike, name: str = "synthetic_room",
                          boxes: Sequence[BoxSpec] | None = None,
                          n_instances: int = 40, geoms_per_instance: int = 4,
                          room: tuple[float, float] = (4.0, 3.0), room_type: str = "kitchen",
                          seed: int = 0, with_mesh: bool = True) -> Path:
    """Write a box room `room` metres wide (x) and deep (y) as `<name>.xml` + `<name>.json`.

    `boxes`: (class, centre xyz, half-sizes xyz), one single-box instance each, for tests
    that need known geometry. Without it, `n_instances` random instances of
    `geoms_per_instance` primitives (boxes and cylinders) stand in the room. `with_mesh`
    adds one mesh instance so that `meshdir` resolution is exercised. Returns the xml path.
    """
    directory = Path(directory)
    (directory / "meshes").mkdir(parents=True, exist_ok=True)
    (directory / "meshes" / "cube.obj").write_text(_CUBE_OBJ)
    rng = np.random.default_rng(seed)
    w, d = room
    wall, height = 0.1, 2.5
    shell = [
        f'<geom name="floor" type="plane" size="{w} {d} 0.1" pos="{w / 2} {d / 2} 0" '
        'rgba="0.6 0.5 0.4 1"/>',
        f'<geom name="ceiling" type="box" size="{w / 2 + wall} {d / 2 + wall} {wall / 2}" '
        f'pos="{w / 2} {d / 2} {height + wall / 2}" rgba="0.9 0.9 0.9 1"/>',
    ]
    for k, (cx, cy, hx, hy) in enumerate([(w / 2, -wall / 2, w / 2 + wall, wall / 2),
                                          (w / 2, d + wall / 2, w / 2 + wall, wall / 2),
                                          (-wall / 2, d / 2, wall / 2, d / 2),
                                          (w + wall / 2, d / 2, wall / 2, d / 2)]):
        shell.append(f'<geom name="wall_{k}" type="box" size="{hx} {hy} {height / 2}" '
                     f'pos="{cx} {cy} {height / 2}" rgba="0.85 0.85 0.8 1"/>')

    bodies, records = [], []
    counter: dict[str, int] = {}

    def add_instance(cls: str, geoms: list[str], aabb, kind="fixture", support="floor"):
        index = counter.get(cls, 0)
        counter[cls] = index + 1
        body = f"{cls}_{index}"
        bodies.append(f'<body name="{body}">' + "".join(geoms) + "</body>")
        records.append({"body": body, "class": cls, "class_id": CLASS_ID[cls], "kind": kind,
                        "support": support, "aabb": [round(float(v), 6) for v in aabb]})

    if boxes is not None:
        for cls, centre, half in boxes:
            c, h = np.asarray(centre, float), np.asarray(half, float)
            add_instance(cls, [f'<geom type="box" pos="{_fmt(c)}" size="{_fmt(h)}" '
                               'rgba="0.8 0.2 0.2 1"/>'], np.concatenate([c - h, c + h]))
    else:
        classes = room_classes(room_type)
        for _ in range(n_instances):
            cls = classes[int(rng.integers(len(classes)))]
            cx, cy = rng.uniform(0.3, w - 0.3), rng.uniform(0.3, d - 0.3)
            geoms, lo, hi = [], np.full(3, np.inf), np.full(3, -np.inf)
            z = 0.0
            for _ in range(geoms_per_instance):  # a small stack of parts
                r, hz = rng.uniform(0.03, 0.15), rng.uniform(0.03, 0.2)
                gx, gy = cx + rng.uniform(-0.1, 0.1), cy + rng.uniform(-0.1, 0.1)
                rgba = _fmt([*rng.uniform(0.1, 0.9, 3), 1])
                kind = "box" if rng.random() < 0.6 else "cylinder"
                size = f"{r} {r} {hz}" if kind == "box" else f"{r} {hz}"
                geoms.append(f'<geom type="{kind}" size="{size}" pos="{gx} {gy} {z + hz}" '
                             f'rgba="{rgba}"/>')
                lo = np.minimum(lo, [gx - r, gy - r, z])
                hi = np.maximum(hi, [gx + r, gy + r, z + 2 * hz])
                z += 2 * hz
            add_instance(cls, geoms, np.concatenate([lo, hi]))
    if with_mesh:
        c, s = np.array([w - 0.3, d - 0.3, 0.1]), 0.2
        add_instance("Box", [f'<geom type="mesh" mesh="cube" pos="{_fmt(c)}" '
                             'rgba="0.2 0.3 0.8 1"/>'],
                     np.concatenate([c - s / 2, c + s / 2]), kind="small")

    xml = f"""<mujoco model="{name}">
  <compiler meshdir="meshes" angle="radian"/>
  <visual>
    <quality offsamples="0" numslices="12" numstacks="6"/>
    <global offwidth="{IMAGE_SIZE}" offheight="{IMAGE_SIZE}"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.4 0.4 0.4"/>
  </visual>
  <asset><mesh name="cube" file="cube.obj" scale="0.2 0.2 0.2"/></asset>
  <worldbody>
    <light name="sun" pos="{w / 2} {d / 2} {height - 0.1}" dir="0 0 -1"/>
    {chr(10).join('    ' + g for g in shell).strip()}
    {chr(10).join('    ' + b for b in bodies).strip()}
  </worldbody>
</mujoco>
"""
    manifest = {"format": 1, "generator_version": "synthetic", "name": name,
                "room_type": room_type, "seed": seed, "split": "train",
                "footprint": [[0, 0], [w, 0], [w, d], [0, d]], "bounds": [0, 0, w, d],
                "instances": records}
    xml_path = directory / f"{name}.xml"
    xml_path.write_text(xml)
    xml_path.with_suffix(".json").write_text(json.dumps(manifest, indent=1))
    return xml_path
