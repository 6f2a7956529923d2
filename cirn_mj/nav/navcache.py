"""Per-scene navigation caches: the graph, every state's detections and the visibility table.

A cache is one compressed `.npz` in the cache directory (`$CIRN_MJ_CACHE`, by default
`~/.cache/cirn-mj`), named `<scene>-<key>.npz` where the key hashes the scene's MJCF and
manifest bytes with the render settings, so that a changed scene is rebuilt and never
read stale. Detections come from the same `SceneRenderer.detect` that online mode uses.
"""

from __future__ import annotations

import glob
import hashlib
import io
import json
import re
import time
import warnings
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.geometry import GRID
from cirn_mj.core.parallel import map_with_progress
from cirn_mj.core.paths import cache_dir
from cirn_mj.core.provenance import mujoco_version
from cirn_mj.nav.navgraph import HEADINGS, HORIZONS, NavGraph, build_transitions
from cirn_mj.render.detections import Detections
from cirn_mj.render.sim import IMAGE_SIZE, Pose, SceneRenderer, compile_with_agent
from cirn_mj.spec.rules import MIN_PIXELS, SUCCESS_DISTANCE, keep_most_visible, within_reach
from cirn_mj.spec.taxonomy import CLASS_ID
from cirn_mj.world.scene import Scene, load_scene

CACHE_VERSION = 1


def scene_key(scene: Scene, size: int = IMAGE_SIZE) -> str:
    xml_path = Path(scene.xml_path)
    return key_of(xml_path.read_bytes(), xml_path.with_suffix(".json").read_bytes(), size)


def key_of(xml: bytes, manifest: bytes, size: int = IMAGE_SIZE) -> str:
    """The cache key of a scene's MJCF and manifest bytes at render size `size`."""
    h = hashlib.sha256()
    h.update(xml)
    h.update(manifest)
    # The simulator renders the detections: another MuJoCo makes another cache.
    h.update(f"v{CACHE_VERSION}:size{size}:min{MIN_PIXELS}:dist{SUCCESS_DISTANCE}:"
             f"mujoco{mujoco_version()}".encode())
    return h.hexdigest()[:16]


@dataclass
class SceneCache:
    """A scene's graph and the detections of each of its states (flat, with offsets)."""

    scene: Scene
    key: str
    graph: NavGraph
    det_offsets: np.ndarray  # (n_states + 1,) int64: state s owns rows offsets[s]:offsets[s+1]
    det_instance: np.ndarray  # (n,) int16
    det_boxes: np.ndarray  # (n, 4) int16 x1, y1, x2, y2 (x2, y2 exclusive)
    det_pixels: np.ndarray  # (n,) int32
    det_distance: np.ndarray  # (n,) float32
    build_seconds: float

    def detections(self, state: int):
        """(instance, boxes, pixels, distance) of one state's view."""
        a, b = self.det_offsets[state], self.det_offsets[state + 1]
        return self.det_instance[a:b], self.det_boxes[a:b], self.det_pixels[a:b], self.det_distance[a:b]


def _cache_path(scene: Scene, key: str, directory: Path) -> Path:
    return directory / cache_file_name(scene.name, key)


def _is_current(scene: Scene, directory: Path, size: int) -> bool:
    """Whether `directory` holds the cache of the scene as it is now (its key's file)."""
    return _cache_path(scene, scene_key(scene, size), directory).exists()


def cache_file_name(name: str, key: str) -> str:
    return f"{name}-{key}.npz"


def visible_instances(offsets, det_instance, det_pixels, det_distance, n_instances: int) -> np.ndarray:
    """(states, instances) bool: from which state's view each instance counts as seen by the
    success rule. Judged on the views the agent gets, cut as observations are, so that goal
    states (and with them L and the starts) are the states where Done succeeds."""
    offsets = np.asarray(offsets)
    visible = np.zeros((len(offsets) - 1, n_instances), dtype=bool)
    near = within_reach(det_distance)
    keep = keep_most_visible(det_pixels, offsets)
    if keep is not None:
        near &= keep
    rows = np.repeat(np.arange(len(offsets) - 1), np.diff(offsets))
    visible[rows[near], np.asarray(det_instance)[near]] = True
    return visible


def cells_in_reach(points: np.ndarray, boxes: np.ndarray) -> list[int]:
    """The cells (rows of `points`, (n, 2) metres) whose horizontal distance to the nearest of
    `boxes`' footprints (AABBs, (m, 6)) is within reach by the success rule, nearest first: a
    view from any other cell is farther than that from every box. Decided by
    `rules.within_reach` (float32), like success itself: a cell whose float64 distance rounds
    to the limit can still succeed, so it must not be left out."""
    dx = np.maximum(np.maximum(boxes[:, 0] - points[:, :1], points[:, :1] - boxes[:, 3]), 0)
    dy = np.maximum(np.maximum(boxes[:, 1] - points[:, 1:], points[:, 1:] - boxes[:, 4]), 0)
    near = np.hypot(dx, dy).min(axis=1)
    reach = within_reach(near)
    return [int(c) for c in np.argsort(near, kind="stable") if reach[c]]


class SceneViews:
    """A scene's navigation-graph cells and transitions (MuJoCo's collision checks) with an
    open renderer of its views: what both scene generation's findability check and the
    cache need, made once. Scene generation checks a room with one and hands it on, so
    that `cirn-mj generate` caches the room it accepted without building both again.
    Use as a context manager or call `close`."""

    def __init__(self, scene: Scene, size: int = IMAGE_SIZE, optimise: bool = True):
        self._start = time.perf_counter()
        self.scene, self.size = scene, int(size)
        self.key = scene_key(scene, self.size)  # now, while the scene's files are on disk
        model = compile_with_agent(scene, self.size)  # one compile for both
        self.cells, self.next_state = build_transitions(scene, model)
        self.renderer = SceneRenderer(scene, self.size, model=model, optimise=optimise)
        # states -> poses (the visibility table is the cache's to make)
        self._graph = NavGraph(self.cells, self.next_state, np.zeros((0, 0), bool), scene.class_ids)
        self._seen: dict[int, Detections] = {}  # the findability check's views, for the cache

    def detect(self, state: int) -> Detections:
        """The detections of a state's view: rendered, or kept from the findability check
        (the scene is static, so a view renders the same each time)."""
        seen = self._seen.pop(state, None)
        return seen if seen is not None else self.renderer.detect(Pose(*self._graph.pose_of(state)))

    def unfindable(self, classes) -> list[str]:
        """The classes of `classes` that no episode could find (`unfindable_targets`).

        Only views from cells whose horizontal distance to an instance's AABB is at most the
        success distance can succeed, so those are rendered, nearest first, until one does:
        typically a few views per class instead of the whole cache's. The views rendered
        are kept for `cache`.
        """
        points = self.cells.astype(np.float64) * GRID
        missing = []
        for cls in classes:
            instances = [k for k, inst in enumerate(self.scene.instances) if inst.cls == cls]
            if not instances:
                missing.append(cls)
                continue
            order = cells_in_reach(points, self.scene.aabbs[instances])
            target = CLASS_ID[cls]
            if not any(self._check(NavGraph.state_of(int(c), h, v), target)
                       for c in order for h in range(HEADINGS) for v in range(len(HORIZONS))):
                missing.append(cls)
        return missing

    def _check(self, state: int, target: int) -> bool:
        """Whether the state's view sees `target` by the success rule (the view is kept)."""
        if state not in self._seen:
            self._seen[state] = self.renderer.detect(Pose(*self._graph.pose_of(state)))
        return self._seen[state].sees(target)

    def cache(self) -> SceneCache:
        """The scene's cache (not saved): every state's detections and the visibility table.
        Its `build_seconds` count from this object's construction."""
        n_states = self._graph.n_states
        offsets = np.zeros(n_states + 1, dtype=np.int64)
        parts = []
        for s in range(n_states):
            det = self.detect(s)
            parts.append(det)
            offsets[s + 1] = offsets[s] + len(det)
        det_instance = np.concatenate([d.instance for d in parts]).astype(np.int16) if parts else np.zeros(0, np.int16)
        det_boxes = np.concatenate([d.boxes for d in parts]).astype(np.int16).reshape(-1, 4)
        det_pixels = np.concatenate([d.pixels for d in parts]).astype(np.int32)
        det_distance = np.concatenate([d.distance for d in parts]).astype(np.float32)
        visible = visible_instances(offsets, det_instance, det_pixels, det_distance, len(self.scene.instances))
        graph = NavGraph(self.cells, self.next_state, visible, self.scene.class_ids)
        return SceneCache(self.scene, self.key, graph, offsets, det_instance, det_boxes,
                          det_pixels, det_distance, time.perf_counter() - self._start)

    def close(self) -> None:
        self.renderer.close()

    def __enter__(self) -> SceneViews:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def build_scene_cache(scene: Scene | str, size: int = IMAGE_SIZE,
                      optimise: bool = True) -> SceneCache:
    """Build (without saving) the cache of one scene: graph, detections, visibility.
    `optimise=False` renders without `SceneRenderer`'s speed-ups (same bytes; for tests)."""
    scene = scene if isinstance(scene, Scene) else load_scene(scene)
    with SceneViews(scene, size, optimise) as views:
        return views.cache()


def cache_bytes(cache: SceneCache) -> bytes:
    """The `.npz` file of a cache, as bytes (so that a Ray task can hand a cache back)."""
    meta = {"version": CACHE_VERSION, "scene": cache.scene.name, "key": cache.key,
            "build_seconds": cache.build_seconds, "mujoco": mujoco_version()}
    arrays = {"meta": np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8),
              "cells": cache.graph.cells, "next_state": cache.graph.next_state,
              "visible": np.packbits(cache.graph.visible, axis=1),
              "n_instances": np.int64(cache.graph.visible.shape[1]),
              "det_offsets": cache.det_offsets, "det_instance": cache.det_instance,
              "det_boxes": cache.det_boxes, "det_pixels": cache.det_pixels,
              "det_distance": cache.det_distance}
    # np.savez_compressed's archive at zlib's fastest level: 16 -> 4 ms a room, 5% larger
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
        for name, array in arrays.items():
            with archive.open(f"{name}.npy", "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(array), allow_pickle=False)
    return buffer.getvalue()


def store_cache(name: str, key: str, data: bytes, directory: Path | None = None) -> Path:
    """Write a cache file (atomically) and remove the scene's stale ones."""
    directory = directory or cache_dir()
    path = atomic_write(directory / cache_file_name(name, key), data)
    # Stale keys of this scene only: "room-<key>" must not match scene "room-2"'s files.
    for old in directory.glob(f"{glob.escape(name)}-*.npz"):
        stale_key = old.stem[len(name) + 1:]
        if old != path and re.fullmatch(r"[0-9a-f]{16}", stale_key):
            old.unlink(missing_ok=True)
    return path


def save_scene_cache(cache: SceneCache, directory: Path | None = None) -> Path:
    return store_cache(cache.scene.name, cache.key, cache_bytes(cache), directory)


def load_scene_cache(scene: Scene | str, directory: Path | None = None, build: bool = True,
                     size: int = IMAGE_SIZE) -> SceneCache:
    """The scene's cache, built and saved first when missing or stale (if `build`)."""
    scene = scene if isinstance(scene, Scene) else load_scene(scene)
    directory = directory or cache_dir()
    key = scene_key(scene, size)
    path = _cache_path(scene, key, directory)
    if not path.exists():
        if not build:
            raise CirnError(f"no navigation cache for scene {scene.name!r} in {directory}; "
                            f"run `cirn-mj build-cache {scene.name}`")
        cache = build_scene_cache(scene, size)
        save_scene_cache(cache, directory)
        return cache
    try:
        with np.load(path) as z:
            meta = json.loads(z["meta"].tobytes())
            n_inst = int(z["n_instances"])
            visible = np.unpackbits(z["visible"], axis=1, count=n_inst).astype(bool)
            graph = NavGraph(z["cells"], z["next_state"], visible, scene.class_ids)
            return SceneCache(scene, key, graph, z["det_offsets"], z["det_instance"], z["det_boxes"],
                              z["det_pixels"], z["det_distance"], float(meta["build_seconds"]))
    except (zipfile.BadZipFile, OSError, EOFError, KeyError, ValueError) as error:
        if not build:
            raise CirnError(f"navigation cache {str(path)!r} is corrupt ({type(error).__name__}); "
                            f"delete it or run `cirn-mj build-cache {scene.name}`") from None
        # A truncated or corrupt file (a killed build, a full disk): build it again.
        warnings.warn(f"navigation cache {path} is corrupt ({type(error).__name__}: {error}); "
                      "rebuilding it", stacklevel=2)
        path.unlink(missing_ok=True)
        cache = build_scene_cache(scene, size)
        save_scene_cache(cache, directory)
        return cache


def unfindable_targets(scene: Scene, classes, size: int = IMAGE_SIZE) -> list[str]:
    """The classes of `classes` that no episode could find in `scene`: absent, or visible
    by the success rule (detected, within `SUCCESS_DISTANCE`) from no state of its
    navigation graph. Scene generation rejects layouts for which this is not empty."""
    with SceneViews(scene, size) as views:
        return views.unfindable(classes)


def _build_one(args) -> tuple[str, float, int]:
    name, directory, size = args
    scene = load_scene(name)
    if _is_current(scene, Path(directory), size):
        return scene.name, 0.0, -1
    cache = build_scene_cache(scene, size)
    save_scene_cache(cache, Path(directory))
    return scene.name, cache.build_seconds, cache.graph.n_states


def build_caches(scenes: list[str], directory: Path | None = None, workers: int | None = None,
                 size: int = IMAGE_SIZE, progress: bool = True) -> list[tuple[str, float, int]]:
    """Build the missing or stale caches of `scenes` in parallel; (name, seconds, states)
    per scene (seconds 0 and states -1 where the cache was already up to date)."""
    directory = directory or cache_dir()
    directory.mkdir(parents=True, exist_ok=True)
    # Up-to-date caches are found here, so that a run whose caches all exist starts no
    # worker processes (spawning them costs most of a second); bad names fail here too.
    results: dict[int, tuple[str, float, int]] = {}
    missing = []
    for k, name in enumerate(scenes):
        scene = load_scene(name)
        if _is_current(scene, directory, size):
            results[k] = (scene.name, 0.0, -1)
        else:
            missing.append(k)
    if missing:
        jobs = [(scenes[k], str(directory), size) for k in missing]
        built = map_with_progress(_build_one, jobs, "building caches", workers=workers, progress=progress)
        results.update(zip(missing, built))
    return [results[k] for k in range(len(scenes))]
