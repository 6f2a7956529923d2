"""Physics settling: drop the small objects with free joints and bake where they come to rest.

Small objects are put down a few millimetres above their surface; MuJoCo simulates until
every free body is still, and the rest poses (rounded, so that files are byte-stable)
replace the planned ones. An object that ends far from where it was put (rolled off, fell
to the floor) is removed; a missing target makes the pipeline draw again.
"""

from __future__ import annotations

import mujoco
import numpy as np

from cirn_mj.scenegen.compose import compose, mesh_files, to_xml
from cirn_mj.scenegen.spec import Placement, SceneLayout

MAX_SECONDS = 3.0
CHECK_EVERY = 0.1  # seconds between rest checks
REST_SPEED = 0.01  # m/s (and rad/s): below this every free body counts as at rest
MAX_DRIFT = 0.12  # m: further than this from where it was put, an object has fallen
MAX_DROP = 0.05  # m: below its surface by more than this, an object has fallen


def free_model(layout: SceneLayout) -> mujoco.MjModel:
    """The scene with a free joint on every small object (in memory, nothing on disk)."""
    root = compose(layout, "settle", free_small=True)
    return mujoco.MjModel.from_xml_string(to_xml(root, meshdir=None), mesh_files(root))


def simulate_to_rest(model: mujoco.MjModel, data: mujoco.MjData, max_seconds: float = MAX_SECONDS
                     ) -> bool:
    """Step until every joint velocity is below REST_SPEED; True when that happened.

    A drop can blow up (objects spawned interpenetrating): MuJoCo then warns of a bad
    acceleration and resets the state, time included, so the loop would never end. That
    layout cannot be settled: `PlacementError`, and the pipeline draws again."""
    from cirn_mj.scenegen.planner import PlacementError

    steps = max(1, int(round(CHECK_EVERY / model.opt.timestep)))
    checks = 0
    while data.time < max_seconds:
        mujoco.mj_step(model, data, nstep=steps)
        checks += 1
        if data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number or checks > 10 * max_seconds / CHECK_EVERY:
            raise PlacementError("physics settling went unstable")
        if model.nv == 0 or np.abs(data.qvel).max() < REST_SPEED:
            return True
    return False


def free_world(layout: SceneLayout) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """`free_model` and its state at the planned poses (forwarded: every body placed)."""
    model = free_model(layout)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def settle_stage(layout: SceneLayout, world: tuple[mujoco.MjModel, mujoco.MjData] | None = None
                 ) -> tuple[Placement, ...]:
    """The layout's placements with small objects at their rest poses; fallen ones dropped.
    `world`: the layout's `free_world`, if already made (it is simulated here)."""
    model, data = world if world is not None else free_world(layout)
    simulate_to_rest(model, data)
    settled = []
    for p in layout.placements:
        if p.kind != "small":
            settled.append(p)
            continue
        body = model.body(p.name).id
        pos, quat = data.xpos[body], data.xquat[body]
        drift = float(np.linalg.norm(pos[:2] - np.asarray(p.pos[:2])))
        if drift > MAX_DRIFT or pos[2] < p.pos[2] - MAX_DROP:
            continue
        quat = quat / np.linalg.norm(quat) * (1 if quat[0] >= 0 else -1)
        settled.append(p.moved(tuple(round(float(v), 4) + 0.0 for v in pos),
                               tuple(round(float(v), 5) + 0.0 for v in quat)))
    return tuple(settled)


def rest_report(layout: SceneLayout, seconds: float = 0.5) -> dict[str, float]:
    """How far the baked scene is from rest: the deepest contact penetration at the baked
    poses, and the largest displacement of a small object after `seconds` of simulation."""
    model, data = free_world(layout)
    depth = max([-data.contact[i].dist for i in range(data.ncon)] + [0.0])
    start = data.xpos.copy()
    while data.time < seconds:
        mujoco.mj_step(model, data)
    small = [model.body(p.name).id for p in layout.placements if p.kind == "small"]
    moved = float(np.linalg.norm(data.xpos[small] - start[small], axis=1).max()) if small else 0.0
    return {"penetration": float(depth), "displacement": moved}
