"""The scene generation pipeline: named stages, each with its own random generator.

    footprint -> walls -> style -> furnish -> settle -> validate -> MJCF + manifest

Validation asks for every target class of the room type, at least `MIN_CLASSES` classes,
enough free floor (a 2-D estimate), and then, on the composed MJCF, that every target is
*findable*: visible by the success rule from some state of the navigation graph that
MuJoCo's collision checks give the agent (`navcache.SceneViews.unfindable`).

Every stage draws from a child of `SeedSequence([seed, attempt])`, so a change to how many
numbers one stage draws does not shift what the others draw. A scene that fails validation
(a target did not fit or fell over, too little free floor) is drawn again with the next
attempt number; the result depends only on (room type, seed).
"""

from __future__ import annotations

import json
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import mujoco
import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.geometry import GRID, points_in_polygon
from cirn_mj.render.sim import AGENT_RADIUS
from cirn_mj.scenegen.compose import compose, mesh_files, to_xml, with_meshdir
from cirn_mj.scenegen.furnish import furnish_stage
from cirn_mj.scenegen.meshes import write_meshes
from cirn_mj.scenegen.planner import PlacementError, RoomPlanner
from cirn_mj.scenegen.settle import free_world, settle_stage
from cirn_mj.scenegen.shell import footprint_stage, style_stage, walls_stage
from cirn_mj.scenegen.spec import SceneLayout
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS, check_room_type

if TYPE_CHECKING:  # navcache renders, so it is imported only once a layout has passed
    from cirn_mj.nav.navcache import SceneViews

# 0.2.0: scenes whose targets cannot all be found from the navigation graph are rejected.
GENERATOR_VERSION = "0.2.0"
MANIFEST_FORMAT = 1
MAX_ATTEMPTS = 50
MIN_CLASSES = 15
MIN_REACHABLE = 0.35
AGENT_HEIGHT = 1.7  # what the agent's body and camera sweep; higher wall items do not block
STAGES = ("footprint", "walls", "style", "furnish")


@dataclass(frozen=True)
class GeneratedScene:
    name: str
    layout: SceneLayout
    xml: str  # refers to meshes under meshes/ beside it
    manifest: dict


def _stage_rngs(seed: int, attempt: int) -> dict[str, np.random.Generator]:
    children = np.random.SeedSequence([seed, attempt]).spawn(len(STAGES))
    return {name: np.random.default_rng(child) for name, child in zip(STAGES, children)}


def instance_aabbs(xml: str, assets: dict[str, bytes], names) -> dict[str, list[float]]:
    """World AABBs of instance bodies, from the compiled model (meshes included)."""
    model = mujoco.MjModel.from_xml_string(xml, assets)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return body_aabbs(model, data, names)


def body_aabbs(model: mujoco.MjModel, data: mujoco.MjData, names) -> dict[str, list[float]]:
    """World AABBs (rounded to 0.1 mm) of the named bodies of a forwarded model."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    out = {}
    for name in names:
        body = model.body(name).id
        geoms = np.flatnonzero(model.geom_bodyid == body)
        pts = []
        for g in geoms:
            centre, half = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
            local = centre + signs * half
            pts.append(local @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g])
        pts = np.concatenate(pts)
        out[name] = [round(float(v), 4) + 0.0 for v in (*pts.min(axis=0), *pts.max(axis=0))]
    return out


def reachable_fraction(layout: SceneLayout, aabbs: dict[str, list[float]], res: float = 0.05) -> float:
    """The share of the floor area that the agent can reach from the largest open region:
    a 2-D estimate (AABBs dilated by the agent's radius) used to reject cramped layouts.
    The navigation graph decides reachability exactly with MuJoCo's collision checks."""
    x0, y0, x1, y1 = layout.footprint.bounds
    w, h = int(round((x1 - x0) / res)), int(round((y1 - y0) / res))
    xs = x0 + (np.arange(w) + 0.5) * res
    ys = y0 + (np.arange(h) + 0.5) * res
    inside = points_in_polygon(xs[None, :], ys[:, None], layout.footprint.polygon)
    blocked = (~inside).astype(np.uint8)
    blocked = np.pad(blocked, 1, constant_values=1)
    for box in aabbs.values():
        if box[2] > AGENT_HEIGHT:
            continue
        c0, c1 = int(np.floor((box[0] - x0) / res)) + 1, int(np.ceil((box[3] - x0) / res)) + 1
        r0, r1 = int(np.floor((box[1] - y0) / res)) + 1, int(np.ceil((box[4] - y0) / res)) + 1
        blocked[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = 1
    k = int(np.ceil(AGENT_RADIUS / res))
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * k + 1, 2 * k + 1))
    blocked = cv2.dilate(blocked, kernel)[1:-1, 1:-1]
    # Grid points (multiples of GRID) whose centre cell is free, joined 8-connectedly.
    gx = np.arange(np.ceil(x0 / GRID), np.floor(x1 / GRID) + 1) * GRID
    gy = np.arange(np.ceil(y0 / GRID), np.floor(y1 / GRID) + 1) * GRID
    cols = np.clip(((gx - x0) / res).astype(int), 0, w - 1)
    rows = np.clip(((gy - y0) / res).astype(int), 0, h - 1)
    free = (blocked[np.ix_(rows, cols)] == 0).astype(np.uint8)
    n, labels = cv2.connectedComponents(free, connectivity=8)
    if n <= 1:
        return 0.0
    largest = np.bincount(labels.ravel())[1:].max()
    return float(largest * GRID * GRID / layout.footprint.area)


def plan_layout(room_type: str, seed: int, split: str = "custom", attempt: int = 0) -> SceneLayout:
    """Every stage before settling: the room as planned, small objects just above their
    surfaces. Raises `PlacementError` when a required piece does not fit."""
    rngs = _stage_rngs(seed, attempt)
    footprint = footprint_stage(room_type, rngs["footprint"])
    walls, openings = walls_stage(footprint, room_type, rngs["walls"])
    style = style_stage(room_type, rngs["style"])
    layout = SceneLayout(room_type, seed, split, footprint, walls, openings, style)
    planner = RoomPlanner(layout, room_type)
    return layout.with_placements(furnish_stage(planner, rngs["furnish"]))


def _attempt(room_type: str, seed: int, split: str, attempt: int) -> SceneLayout:
    return settle_checked(plan_layout(room_type, seed, split, attempt), room_type)


def settle_checked(layout: SceneLayout, room_type: str) -> SceneLayout:
    """A furnished layout settled, with the checks around settling: every target and
    `MIN_CLASSES` classes before and after, enough free floor before. `PlacementError`
    when a check fails. (A house's rooms go through it one by one.)"""
    # Settling only removes objects and moves small ones, and adding boxes to the floor plan
    # can only shrink its largest open region. So a layout that already lacks a target or
    # classes, or whose fixed pieces alone leave too little free floor, fails the checks
    # after settling as well: rejected before it is simulated (about 40% of the attempts
    # of procedural rooms, most of them for the floor), with the same outcome, faster.
    _require_classes(layout, room_type, "not placed")
    world = free_world(layout)
    fixed = [p.name for p in layout.placements if p.kind != "small"]
    reach = reachable_fraction(layout, body_aabbs(*world, fixed))
    if reach < MIN_REACHABLE:
        raise PlacementError(f"reachable floor at most {reach:.2f} before settling")
    layout = layout.with_placements(settle_stage(layout, world))
    _require_classes(layout, room_type, "fell while settling")
    return layout


def _require_classes(layout: SceneLayout, room_type: str, missing_means: str) -> None:
    """Every target of the room type and at least MIN_CLASSES classes, or `PlacementError`."""
    present = {p.cls for p in layout.placements}
    missing = [c for c in TARGETS[room_type] if c not in present]
    if missing:
        raise PlacementError(f"targets {missing_means}: {missing}")
    if len(present) < MIN_CLASSES:
        raise PlacementError(f"only {len(present)} classes")


def generate_scene(room_type: str, seed: int, split: str = "custom", name: str | None = None
                   ) -> GeneratedScene:
    """One scene of `room_type`, fully determined by `seed` (a non-negative integer)."""
    scene, views = generate_checked(room_type, seed, split, name)
    views.close()
    return scene


def generate_checked(room_type: str, seed: int, split: str = "custom", name: str | None = None
                     ) -> tuple[GeneratedScene, SceneViews]:
    """`generate_scene`, and the accepted scene's `navcache.SceneViews` (its graph and an
    open renderer, made for the findability check), still open: the caller closes it, and
    may build the room's cache with it first."""
    check_room_type(room_type)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise CirnError(f"seed must be a non-negative integer, got {seed!r}")
    seed = int(seed)
    name = name or f"{room_type}_seed{seed}"
    reasons = []
    for attempt in range(MAX_ATTEMPTS):
        try:
            layout = _attempt(room_type, seed, split, attempt)
        except PlacementError as error:
            reasons.append(str(error))
            continue
        root = compose(layout, name)
        assets = mesh_files(root)
        bare = to_xml(root, meshdir=None)  # for the in-memory compile; the file's names meshes/
        xml = with_meshdir(bare)
        aabbs = instance_aabbs(bare, assets, [p.name for p in layout.placements])
        reach = reachable_fraction(layout, aabbs)
        if reach < MIN_REACHABLE:
            reasons.append(f"reachable floor {reach:.2f}")
            continue
        manifest = {
            "format": MANIFEST_FORMAT,
            "generator_version": GENERATOR_VERSION,
            "name": name,
            "room_type": room_type,
            "seed": seed,
            "split": split,
            "attempt": attempt,
            "footprint": [list(p) for p in layout.footprint.polygon],
            "bounds": list(layout.footprint.bounds),
            "reachable_fraction": round(reach, 4),
            "instances": [{"body": p.name, "class": p.cls, "class_id": CLASS_ID[p.cls],
                           "kind": p.kind, "support": p.support, "aabb": aabbs[p.name]}
                          for p in layout.placements],
        }
        scene = GeneratedScene(name, layout, xml, manifest)
        views = _views(scene)
        try:
            missing = views.unfindable(TARGETS[room_type])
        except BaseException:
            views.close()
            raise
        if missing:
            views.close()
            reasons.append(f"targets not findable from the navigation graph: {missing}")
            continue
        return scene, views
    raise RuntimeError(f"no valid {room_type} scene for seed {seed} in {MAX_ATTEMPTS} attempts; "
                       f"last reasons: {reasons[-3:]}")


def _views(scene: GeneratedScene) -> SceneViews:
    """The scene's `navcache.SceneViews`, for the findability check (see module doc): built
    from the scene written to a temporary folder, which it no longer needs once made."""
    from cirn_mj.nav.navcache import SceneViews
    from cirn_mj.world.scene import load_scene

    with tempfile.TemporaryDirectory(prefix="cirn-mj-validate-") as tmp:
        return SceneViews(load_scene(write_scene(scene, tmp)))


def manifest_bytes(manifest: dict) -> bytes:
    return (json.dumps(manifest, indent=1) + "\n").encode()


def write_scene(scene: GeneratedScene, out_dir: str | Path) -> Path:
    """Write `<name>.xml`, `<name>.json` and the shared meshes into `out_dir`; each file is
    written to a temporary name and renamed, so no half-written scene is ever left."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_meshes(out_dir / "meshes")
    atomic_write(out_dir / f"{scene.name}.json", manifest_bytes(scene.manifest))
    atomic_write(out_dir / f"{scene.name}.xml", scene.xml.encode())
    return out_dir / f"{scene.name}.xml"
