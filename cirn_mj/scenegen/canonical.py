"""The canonical scene set in `scenes_xml/`: per room type 20 train, 5 val and 10 test scenes.

Names are `<room_type>_<split>_<index>` and seeds follow from the scene set file
`tasks/scene_sets/canonical.toml`, so the whole set is a pure function of that file and the
generator: `cirn-mj generate --canonical` rebuilds it,
and a test checks that the files do not change.
"""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.core.parallel import map_with_progress
from cirn_mj.world.scene_sets import CANONICAL, Room, load_scene_set


def canonical_scenes(split: str | None = None, room_type: str | None = None) -> list[Room]:
    """The canonical rooms (`tasks/scene_sets/canonical.toml`), optionally of one split and
    room type."""
    return load_scene_set(CANONICAL).rooms(split, room_type)


def _generate_one(args) -> str:
    spec, out_dir = args
    from cirn_mj.scenegen.pipeline import generate_scene, write_scene
    scene = generate_scene(spec.room_type, spec.seed, split=spec.split, name=spec.name)
    write_scene(scene, out_dir)
    return spec.name


def generate_canonical(out_dir: str | Path, specs: list[Room] | None = None,
                       workers: int | None = None, progress: bool = True) -> list[str]:
    """Generate `specs` (all canonical scenes by default) into `out_dir`, in parallel."""
    specs = canonical_scenes() if specs is None else specs
    jobs = [(s, str(out_dir)) for s in specs]
    done = map_with_progress(_generate_one, jobs, "generating scenes", workers=workers, progress=progress)
    if specs == canonical_scenes():
        write_index(out_dir)
    return done


def write_index(out_dir: str | Path) -> None:
    """`index.json`: the canonical scene names by split and room type, and the generator and
    simulator versions that made them (settling runs MuJoCo's physics, so another MuJoCo
    gives other bytes), and the dm-control release whose `mjcf` form the MJCF text is in
    (`scenegen.mjcf_model` holds the two byte-identical)."""
    from cirn_mj.core.files import atomic_write
    from cirn_mj.core.provenance import installed_version, mujoco_version
    from cirn_mj.scenegen.pipeline import GENERATOR_VERSION

    index = {"generator_version": GENERATOR_VERSION, "mujoco": mujoco_version(),
             "dm-control": installed_version("dm-control"), "scenes": {}}
    for c in canonical_scenes():
        index["scenes"].setdefault(c.split, {}).setdefault(c.room_type, []).append(c.name)
    atomic_write(Path(out_dir) / "index.json", (json.dumps(index, indent=1) + "\n").encode())
