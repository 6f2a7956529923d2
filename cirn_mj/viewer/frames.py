"""What the agent saw at each step of an episode: ego RGB, detection boxes, its CIRN state.

A step k of a record is its state `states[k]` (the view after k actions). Its pose comes from
the scene's navigation graph (`NavGraph.pose_of`), its detections from the navigation cache
(the same `SceneRenderer.detect` output that online and cached episodes observe, so the boxes
are exactly the agent's), and its RGB is rendered on demand by the project's `SceneRenderer`
(online). `FrameRenderer` computes frames and keeps them per episode; it owns OpenGL
contexts, so every call must come from one thread: the viewer's server wraps it in a
`RenderThread`, video and benchmarks call it directly.
"""

from __future__ import annotations

import itertools
import queue
import threading
from collections import OrderedDict
from concurrent.futures import Future
from dataclasses import dataclass, field
from functools import cached_property

import cv2
import numpy as np

from cirn_mj.agents.states import cirn_state, class_boxes, similarity_table, stack_observations
from cirn_mj.env import pack_detections
from cirn_mj.rules import view_sees_target
from cirn_mj.errors import CirnError
from cirn_mj.navcache import SceneCache, load_scene_cache
from cirn_mj.sim import IMAGE_SIZE, Pose, SceneRenderer
from cirn_mj.taxonomy import CLASS_ID, VOCABULARY
from cirn_mj.eval.records import EpisodeRecord

ANNOTATION_SCALE = 2  # boxes and labels are drawn on a 2x upscale, so the text stays legible
TARGET_COLOUR = (40, 200, 60)  # RGB
EPISODES_KEPT = 4  # episodes whose frames stay in memory (a 200-step episode: about 55 MB)


@dataclass(frozen=True)
class Frame:
    """One step of an episode as the viewer shows it. What is drawn from the detections
    (the annotated view, the CIRN state) is made when asked, so that rendering an episode's
    frames costs little more than its RGB renders, and kept frames cost only their RGB."""

    step: int
    pose: Pose
    rgb: np.ndarray  # (H, W, 3) uint8 ego view
    class_id: np.ndarray  # (n,) detections (instance order): class ids
    boxes: np.ndarray  # (n, 4) x1, y1, x2, y2 in ego pixels (x2, y2 exclusive)
    pixels: np.ndarray  # (n,) visible pixels
    distance: np.ndarray  # (n,) float32 metres, as observations hold them
    target_id: int
    similarity_table: np.ndarray = field(repr=False)  # vocabulary x vocabulary cosines

    @property
    def similarity(self) -> np.ndarray:
        """(n,) cosine similarity of each detection's class to the target."""
        return self.similarity_table[self.target_id, self.class_id]

    @property
    def sees_target(self) -> bool:
        """Done here would succeed (`rules.view_sees_target`, as the env decides)."""
        return view_sees_target(self.class_id, self.pixels, self.distance, self.target_id)

    def annotated(self) -> np.ndarray:
        """(2H, 2W, 3) the ego view with its boxes drawn (about 2 ms)."""
        return annotate(self.rgb, self.class_id, self.boxes, self.similarity, self.target_id)

    @cached_property
    def cirn_state(self) -> tuple[np.ndarray, tuple[str, ...]]:
        """The (20, 5) CIRN state of the view and the class of each non-empty row."""
        return state_of_view(self.class_id, self.boxes, self.pixels, self.distance, self.target_id,
                             self.similarity_table)


def episode_poses(record: EpisodeRecord, cache: SceneCache) -> list[Pose]:
    """The pose of every step, checked against the record's start."""
    graph = cache.graph
    bad = [s for s in record.states if not 0 <= s < graph.n_states]
    if bad:
        raise CirnError(f"episode {record.id} has state {bad[0]}, but scene {record.scene!r} has "
                        f"{graph.n_states} states; the scene changed since the episode was run")
    poses = [Pose(*graph.pose_of(s)) for s in record.states]
    first = poses[0]
    if not np.allclose((first.x, first.y, first.heading_deg % 360, first.horizon_deg),
                       (record.start[0], record.start[1], record.start[2] % 360, record.start[3])):
        raise CirnError(f"episode {record.id} starts at {list(record.start)}, but its first state is "
                        f"{[first.x, first.y, first.heading_deg, first.horizon_deg]} in scene "
                        f"{record.scene!r}; the scene changed since the episode was run")
    return poses


def _label_colour(similarity: float, is_target: bool) -> tuple[int, int, int]:
    if is_target:
        return TARGET_COLOUR
    value = np.uint8(np.clip(similarity, 0.0, 1.0) * 255)
    bgr = cv2.applyColorMap(np.array([[value]], dtype=np.uint8), cv2.COLORMAP_PLASMA)[0, 0]
    return int(bgr[2]), int(bgr[1]), int(bgr[0])


def annotate(rgb: np.ndarray, class_id: np.ndarray, boxes: np.ndarray, similarity: np.ndarray,
             target_id: int, scale: int = ANNOTATION_SCALE) -> np.ndarray:
    """The ego view upscaled by `scale`, each detection's box labelled `Class 0.42`
    (similarity to the target); the target's boxes green, the others by similarity."""
    h, w = rgb.shape[:2]
    out = cv2.resize(rgb, (w * scale, h * scale), interpolation=cv2.INTER_LINEAR)
    areas = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    font, font_scale = cv2.FONT_HERSHEY_SIMPLEX, 0.45
    for i in np.argsort(-areas, kind="stable"):  # small boxes last, their labels on top
        is_target = int(class_id[i]) == target_id
        colour = _label_colour(float(similarity[i]), is_target)
        x1, y1, x2, y2 = (int(v) * scale for v in boxes[i])
        cv2.rectangle(out, (x1, y1), (x2 - 1, y2 - 1), colour, 3 if is_target else 2)
        text = f"{VOCABULARY[int(class_id[i])]} {float(similarity[i]):.2f}"
        (tw, th), base = cv2.getTextSize(text, font, font_scale, 1)
        ty = y1 - 3 if y1 - th - base - 3 >= 0 else y1 + th + 3
        tx = min(max(x1, 0), out.shape[1] - tw - 2)
        cv2.rectangle(out, (tx, ty - th - 2), (tx + tw + 2, ty + base - 1), colour, -1)
        ink = (0, 0, 0) if sum(colour) > 380 else (255, 255, 255)
        cv2.putText(out, text, (tx + 1, ty - 1), font, font_scale, ink, 1, cv2.LINE_AA)
    return out


def state_of_view(class_id, boxes, pixels, distance, target_id: int,
                  similarity: np.ndarray) -> tuple[np.ndarray, tuple[str, ...]]:
    """The CIRN state of one view's detections, built as the agents build it from the env's
    observation (the same packing into 48 slots first), and the class of each non-empty row
    (the same ranking: similarity descending, ties by class id)."""
    n = len(class_id)
    # pack_detections maps instances to classes; here the detections' own indices do.
    obs = pack_detections(np.arange(n), boxes, pixels, distance, np.asarray(class_id))
    obs["target"], obs["target_name"] = target_id, VOCABULARY[target_id]
    batch = stack_observations([obs])
    state = cirn_state(batch, similarity)[0]
    groups = class_boxes(batch["class_id"], batch["boxes"], batch["count"], similarity.shape[1])
    s = similarity[target_id, groups.cls]
    ranked = groups.cls[np.argsort(-s, kind="stable")][: len(state)]
    return state, tuple(VOCABULARY[int(c)] for c in ranked)


class FrameRenderer:
    """Frames of episodes, rendered on demand and kept per episode (`EPISODES_KEPT`).

    Not thread-safe: it owns OpenGL contexts (one `SceneRenderer` per recent scene)."""

    def __init__(self, size: int = IMAGE_SIZE, scenes_kept: int = 2):
        self.size = size
        self._scenes_kept = scenes_kept
        self._renderers: OrderedDict[str, SceneRenderer] = OrderedDict()
        self._caches: OrderedDict[str, SceneCache] = OrderedDict()
        self._frames: OrderedDict[str, dict[int, Frame]] = OrderedDict()
        self._poses: dict[str, list[Pose]] = {}
        self._similarity = similarity_table()

    def scene_cache(self, scene: str) -> SceneCache:
        if scene not in self._caches:
            self._caches[scene] = load_scene_cache(scene, size=self.size)
            while len(self._caches) > 8:
                self._caches.popitem(last=False)
        self._caches.move_to_end(scene)
        return self._caches[scene]

    def scene_renderer(self, scene: str) -> SceneRenderer:
        if scene not in self._renderers:
            self._renderers[scene] = SceneRenderer(self.scene_cache(scene).scene, self.size)
            while len(self._renderers) > self._scenes_kept:
                self._renderers.popitem(last=False)[1].close()
        self._renderers.move_to_end(scene)
        return self._renderers[scene]

    def poses(self, record: EpisodeRecord) -> list[Pose]:
        # A live episode grows: its poses are recomputed when it has more states.
        poses = self._poses.get(record.key)
        if poses is None or len(poses) != len(record.states):
            poses = self._poses[record.key] = episode_poses(record, self.scene_cache(record.scene))
        return poses

    def frame(self, record: EpisodeRecord, step: int) -> Frame:
        frames = self._frames.setdefault(record.key, {})
        self._frames.move_to_end(record.key)
        while len(self._frames) > EPISODES_KEPT:
            old = self._frames.popitem(last=False)[0]
            self._poses.pop(old, None)
        if step not in frames:
            frames[step] = self._render(record, step)
        return frames[step]

    def render_all(self, record: EpisodeRecord) -> list[Frame]:
        return [self.frame(record, k) for k in range(record.steps + 1)]

    def forget(self, record: EpisodeRecord) -> None:
        self._frames.pop(record.key, None)
        self._poses.pop(record.key, None)

    def _render(self, record: EpisodeRecord, step: int) -> Frame:
        if not 0 <= step <= record.steps:
            raise CirnError(f"step {step} is outside episode {record.id}, which has steps 0..{record.steps}")
        cache = self.scene_cache(record.scene)
        pose = self.poses(record)[step]
        instance, boxes, pixels, distance = cache.detections(record.states[step])
        classes = cache.graph.instance_class[np.asarray(instance, dtype=np.intp)].astype(np.int32)
        rgb = self.scene_renderer(record.scene).render_rgb(pose)
        return Frame(step, pose, rgb, classes, np.asarray(boxes, dtype=np.int32),
                     np.asarray(pixels, dtype=np.int32), np.asarray(distance, dtype=np.float32),
                     CLASS_ID[record.target], self._similarity)

    def close(self) -> None:
        for renderer in self._renderers.values():
            renderer.close()
        self._renderers.clear()


class RenderThread:
    """A `FrameRenderer` on a thread of its own, so that GUI callbacks from many threads can
    ask for frames: requests (`frame`) go before background work (`prefetch`)."""

    _URGENT, _BACKGROUND = 0, 1

    def __init__(self, size: int = IMAGE_SIZE):
        self._queue: queue.PriorityQueue = queue.PriorityQueue()
        self._order = itertools.count()
        self._renderer: FrameRenderer | None = None
        self._size = size
        self._thread = threading.Thread(target=self._run, name="cirn-mj-frames", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        self._renderer = FrameRenderer(self._size)  # GL contexts are made on this thread
        while True:
            _, _, job, future = self._queue.get()
            if job is None:
                self._renderer.close()
                return
            if not future.set_running_or_notify_cancel():
                continue
            try:
                future.set_result(job(self._renderer))
            except BaseException as error:  # handed to the caller, which reports it
                future.set_exception(error)

    def submit(self, job, urgent: bool = True) -> Future:
        """Run `job(frame_renderer)` on the render thread."""
        future: Future = Future()
        self._queue.put((self._URGENT if urgent else self._BACKGROUND, next(self._order), job, future))
        return future

    def frame(self, record: EpisodeRecord, step: int) -> Frame:
        return self.submit(lambda r: r.frame(record, step)).result()

    def poses(self, record: EpisodeRecord) -> list[Pose]:
        return self.submit(lambda r: r.poses(record)).result()

    def prefetch(self, record: EpisodeRecord, chunk: int = 8) -> list[Future]:
        """Render every step of `record` in the background, a few steps per job so that
        requests for frames never wait long behind it."""
        steps = range(record.steps + 1)
        return [self.submit(lambda r, ks=steps[i:i + chunk]: [r.frame(record, k) for k in ks], urgent=False)
                for i in range(0, len(steps), chunk)]

    def close(self) -> None:
        self._queue.put((self._BACKGROUND + 1, next(self._order), None, None))
        self._thread.join(timeout=10)
