"""Pictures of scenes: an ego view's RGB, its segmentation in colour, its boxes; contact sheets.

Everything here draws what `SceneRenderer` and the detector produce; nothing is faked for the
picture. Files are written atomically (no half-written PNG on a bad input).
"""

from __future__ import annotations

import colorsys
import math
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

from cirn_mj.core.files import atomic_write
from cirn_mj.core.geometry import GRID
from cirn_mj.render.detections import Detections
from cirn_mj.render.sim import AGENT_RADIUS, Pose, SceneRenderer
from cirn_mj.spec.taxonomy import ROOM_TYPES
from cirn_mj.world.scene import Scene


def instance_colours(n: int) -> np.ndarray:
    """n distinct, stable colours (RGB uint8): hues spaced by the golden ratio."""
    hues = (np.arange(n) * 0.618034) % 1.0
    return np.array([[int(255 * c) for c in colorsys.hsv_to_rgb(h, 0.75, 0.95)] for h in hues],
                    dtype=np.uint8).reshape(n, 3)


def colour_segmentation(labels: np.ndarray, n_instances: int) -> np.ndarray:
    """RGB image of an instance-label image; -1 (walls, floor, nothing) is dark grey."""
    palette = np.vstack([instance_colours(n_instances), np.full((1, 3), 40, np.uint8)])
    return palette[np.where(labels < 0, n_instances, labels)]


def draw_detections(rgb: np.ndarray, detections: Detections, scene: Scene,
                    font_scale: float = 0.4) -> np.ndarray:
    """A copy of `rgb` with each detection's box and class name."""
    out = np.ascontiguousarray(rgb[:, :, ::-1]).copy()  # OpenCV draws in BGR
    colours = instance_colours(len(scene.instances))
    for inst, (x1, y1, x2, y2) in zip(detections.instance, detections.boxes):
        colour = tuple(int(c) for c in colours[inst][::-1])
        cv2.rectangle(out, (int(x1), int(y1)), (int(x2) - 1, int(y2) - 1), colour, 1)
        label = scene.instances[inst].cls
        (tw, th), _ = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, font_scale, 1)
        ty = max(int(y1), th + 2)
        cv2.rectangle(out, (int(x1), ty - th - 2), (int(x1) + tw + 2, ty), colour, -1)
        cv2.putText(out, label, (int(x1) + 1, ty - 2), cv2.FONT_HERSHEY_SIMPLEX, font_scale,
                    (0, 0, 0), 1, cv2.LINE_AA)
    return out[:, :, ::-1]


def write_png(path: str | Path, rgb: np.ndarray) -> Path:
    ok, data = cv2.imencode(".png", np.ascontiguousarray(rgb[:, :, ::-1]))
    if not ok:
        raise RuntimeError(f"could not encode {path}")
    return atomic_write(path, data.tobytes())


def open_grid_points(scene: Scene, clearance: float = AGENT_RADIUS + 0.1) -> list[tuple[float, float]]:
    """Grid points inside the room with `clearance` to every wall and floor-standing object
    (a quick picture-taking estimate; the navigation graph decides this with MuJoCo)."""
    x0, y0, x1, y1 = scene.bounds
    aabbs = scene.aabbs
    low = aabbs[aabbs[:, 2] < 1.7]
    points = []
    for gx in np.arange(math.ceil(x0 / GRID), math.floor(x1 / GRID) + 1) * GRID:
        for gy in np.arange(math.ceil(y0 / GRID), math.floor(y1 / GRID) + 1) * GRID:
            ring = [(gx + dx, gy + dy) for dx in (-clearance, 0, clearance) for dy in (-clearance, 0, clearance)]
            if not all(scene.contains(x, y) for x, y in ring):
                continue
            dx = np.maximum(np.maximum(low[:, 0] - gx, gx - low[:, 3]), 0)
            dy = np.maximum(np.maximum(low[:, 1] - gy, gy - low[:, 4]), 0)
            if np.all(np.hypot(dx, dy) > clearance):
                points.append((float(gx), float(gy)))
    return points


def best_view(renderer: SceneRenderer, rng: np.random.Generator, candidates: int = 48) -> Pose:
    """Of random open poses, the one whose view holds the most distinct classes."""
    points = open_grid_points(renderer.scene)
    if not points:
        x0, y0, x1, y1 = renderer.scene.bounds
        points = [((x0 + x1) / 2, (y0 + y1) / 2)]
    best, best_score = Pose(*points[0]), -np.inf
    for _ in range(candidates):
        x, y = points[int(rng.integers(len(points)))]
        pose = Pose(x, y, 45.0 * int(rng.integers(8)), 30.0 * int(rng.integers(2)))
        det = renderer.detect(pose)
        if len(det) == 0:
            continue
        # Many classes in view; a close-up where one object fills the frame scores low.
        crowding = float(det.pixels.max()) / (renderer.size * renderer.size)
        score = len(set(det.class_id.tolist())) - (10.0 if crowding > 0.3 else 0.0)
        if score > best_score:
            best, best_score = pose, score
    return best


def render_views(scene: Scene | str, pose: Pose, out_dir: str | Path, size: int = 300) -> dict[str, Path]:
    """Save `rgb.png`, `segmentation.png` and `boxes.png` of one ego view into `out_dir`."""
    with SceneRenderer(scene, size) as renderer:
        rgb = renderer.render_rgb(pose)
        labels = renderer.render_segmentation(pose)
        det = renderer.detect(pose)
        n = len(renderer.scene.instances)
        out_dir = Path(out_dir)
        return {"rgb": write_png(out_dir / "rgb.png", rgb),
                "segmentation": write_png(out_dir / "segmentation.png", colour_segmentation(labels, n)),
                "boxes": write_png(out_dir / "boxes.png", draw_detections(rgb, det, renderer.scene))}


def _caption(tile: np.ndarray, text: str) -> np.ndarray:
    out = np.ascontiguousarray(tile[:, :, ::-1]).copy()
    cv2.rectangle(out, (0, 0), (out.shape[1], 16), (20, 20, 20), -1)
    cv2.putText(out, text, (4, 12), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (240, 240, 240), 1, cv2.LINE_AA)
    return out[:, :, ::-1]


def contact_sheet(scenes_by_room: dict[str, list[Scene | str]], out: str | Path, size: int = 240,
                  seed: int = 0, boxes: bool = True, progress: bool = True) -> Path:
    """One PNG: a row per room type, a column per scene, each tile the scene's best view."""
    rows = []
    jobs = [(room, s) for room in ROOM_TYPES for s in scenes_by_room.get(room, [])]
    tiles: dict[str, list[np.ndarray]] = {}
    rng = np.random.default_rng(seed)
    for room, scene in tqdm(jobs, desc="contact sheet", unit="scene", disable=not progress):
        with SceneRenderer(scene, size) as renderer:
            pose = best_view(renderer, rng)
            rgb = renderer.render_rgb(pose)
            if boxes:
                rgb = draw_detections(rgb, renderer.detect(pose), renderer.scene, font_scale=0.33)
            tiles.setdefault(room, []).append(_caption(rgb, renderer.scene.name))
    width = max(len(t) for t in tiles.values())
    for room in ROOM_TYPES:
        if room in tiles:
            row = tiles[room] + [np.full((size, size, 3), 255, np.uint8)] * (width - len(tiles[room]))
            rows.append(np.hstack(row))
    return write_png(out, np.vstack(rows))


__all__ = ["best_view", "colour_segmentation", "contact_sheet", "draw_detections",
           "open_grid_points", "render_views", "write_png"]
