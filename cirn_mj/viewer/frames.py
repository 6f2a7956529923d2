"""What the agent saw at each step of an episode: ego RGB, detection boxes, its CIRN state.

A step k of a record is its state `states[k]` (the view after k actions). Its pose comes from
the scene's navigation graph (`NavGraph.pose_of`), or from the record's `poses` for an episode
under a continuous motion model. Its ground-truth detections come from the navigation cache
(the same `SceneRenderer.detect` output that online and cached episodes observe), or, at a
continuous pose, from `SceneRenderer.detect` there, packed as the env packs them. What the
agent observed is that ground truth through the run's perception model (`observed`: exactly
the env's observation, noise included), and its RGB is rendered on demand by the project's
`SceneRenderer` (online). A physics run's record also says where each body the agent pushed
was at each step (`observed.object_poses_at`): before a step's views are rendered, those
bodies are put there in the renderer's model (`MovedObjects`), so its RGB, detections and
CIRN state show them as the agent saw them. `FrameRenderer` computes frames and keeps them
per episode; it owns OpenGL contexts, so every call must come from one thread: the viewer's
server wraps it in a `RenderThread`, video and benchmarks call it directly.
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
import mujoco
import numpy as np

from cirn_mj.agents.states import cirn_state, class_boxes, similarity_table, stack_observations
from cirn_mj.core.errors import CirnError
from cirn_mj.envs.env import pack_detections
from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.nav.navcache import SceneCache, load_scene_cache
from cirn_mj.render.sim import IMAGE_SIZE, Pose, SceneRenderer
from cirn_mj.robustness.physics import body_corners, moved_aabb  # how physics boxes moved bodies
from cirn_mj.robustness.perception import PerceptionModel, load_perception
from cirn_mj.spec.rules import view_sees_target
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY
from cirn_mj.viewer.observed import (GROUND_TRUTH, ObjectPose, ViewDetections, episode_seed,
                                     object_poses_at, record_objects, record_perception,
                                     record_poses, suite_seed)

ANNOTATION_SCALE = 2  # boxes and labels are drawn on a 2x upscale, so the text stays legible
TARGET_COLOUR = (40, 200, 60)  # RGB
FALSE_POSITIVE_COLOUR = (0, 220, 255)  # cyan: in neither the similarity colour map nor green
EPISODES_KEPT = 4  # episodes whose frames stay in memory (a 200-step episode: about 55 MB)


class _Observed:
    """A field of a frame's observation, read from `Frame.observed` under the same name."""

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, frame, owner=None):
        return self if frame is None else getattr(frame.observed, self.name)


@dataclass(frozen=True)
class Frame:
    """One step of an episode as the viewer shows it. What is drawn from the detections
    (the annotated view, the CIRN state) is made when asked, so that rendering an episode's
    frames costs little more than its RGB renders, and kept frames cost only their RGB.

    `observed` is what the agent observed (the env's observation of the view, through the
    run's `perception` model); `truth` the view's ground-truth detections, which the task's
    success rule reads (the same object under "gt")."""

    step: int
    pose: Pose
    rgb: np.ndarray  # (H, W, 3) uint8 ego view
    observed: ViewDetections
    truth: ViewDetections
    target_id: int
    similarity_table: np.ndarray = field(repr=False)  # vocabulary x vocabulary cosines
    perception: str = GROUND_TRUTH

    # The agent's observation, detection by detection (observation order): class ids, boxes
    # ((n, 4) x1, y1, x2, y2 in ego pixels, x2 and y2 exclusive), pixel counts, distances
    # ((n,) float32 metres, as observations hold them) and which detections are false
    # positives (no object there).
    class_id, boxes, pixels, distance, false_positive = (_Observed() for _ in range(5))

    @cached_property
    def missed(self) -> ViewDetections:
        """Ground-truth detections of the view that the agent did not observe."""
        if self.observed is self.truth:
            return self.truth.rows(np.zeros(len(self.truth), dtype=bool))
        return self.truth.missing_from(self.observed)

    @property
    def similarity(self) -> np.ndarray:
        """(n,) cosine similarity of each observed detection's class to the target."""
        return self.similarity_table[self.target_id, self.class_id]

    @property
    def sees_target(self) -> bool:
        """Done here would succeed (`rules.view_sees_target` on the ground truth, as the env
        decides)."""
        t = self.truth
        return view_sees_target(t.class_id, t.pixels, t.distance, self.target_id)

    def annotated(self) -> np.ndarray:
        """(2H, 2W, 3) the ego view with its boxes drawn (about 2 ms): the observed ones
        labelled, false positives in cyan, missed objects as dashed outlines."""
        missed = self.missed
        return annotate(self.rgb, self.class_id, self.boxes, self.similarity, self.target_id,
                        false_positive=self.false_positive, missed_class=missed.class_id,
                        missed_boxes=missed.boxes,
                        missed_similarity=self.similarity_table[self.target_id, missed.class_id])

    @cached_property
    def cirn_state(self) -> tuple[np.ndarray, tuple[str, ...]]:
        """The (20, 5) CIRN state of the observed view and the class of each non-empty row."""
        return state_of_view(self.class_id, self.boxes, self.pixels, self.distance, self.target_id,
                             self.similarity_table)


def episode_poses(record: EpisodeRecord, cache: SceneCache) -> list[Pose]:
    """The pose of every step: the record's `poses` where it has them (continuous motion),
    else its states' poses, checked against the record's start."""
    graph = cache.graph
    bad = [s for s in record.states if not 0 <= s < graph.n_states]
    if bad:
        raise CirnError(f"episode {record.id} has state {bad[0]}, but scene {record.scene!r} has "
                        f"{graph.n_states} states; the scene changed since the episode was run")
    continuous = record_poses(record)
    if continuous is not None:
        return continuous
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


def _dashed_rectangle(image: np.ndarray, lo: tuple[int, int], hi: tuple[int, int],
                      colour: tuple[int, int, int], thickness: int = 2, dash: int = 8) -> None:
    """The outline of the box `lo`..`hi` (inclusive corners) in dashes of `dash` pixels."""
    (x1, y1), (x2, y2) = lo, hi
    for a, b in (((x1, y1), (x2, y1)), ((x2, y1), (x2, y2)), ((x2, y2), (x1, y2)), ((x1, y2), (x1, y1))):
        length = max(abs(b[0] - a[0]), abs(b[1] - a[1]))
        for start in range(0, length + 1, 2 * dash):
            t0, t1 = start / max(length, 1), min(start + dash, length) / max(length, 1)
            p = (round(a[0] + (b[0] - a[0]) * t0), round(a[1] + (b[1] - a[1]) * t0))
            q = (round(a[0] + (b[0] - a[0]) * t1), round(a[1] + (b[1] - a[1]) * t1))
            cv2.line(image, p, q, colour, thickness)


def annotate(rgb: np.ndarray, class_id: np.ndarray, boxes: np.ndarray, similarity: np.ndarray,
             target_id: int, scale: int = ANNOTATION_SCALE, false_positive: np.ndarray | None = None,
             missed_class: np.ndarray | None = None, missed_boxes: np.ndarray | None = None,
             missed_similarity: np.ndarray | None = None) -> np.ndarray:
    """The ego view upscaled by `scale`, each detection's box labelled `Class 0.42`
    (similarity to the target); the target's boxes green, the others by similarity, false
    positives (`false_positive`) cyan and labelled `FP`. Objects the agent missed
    (`missed_*`: ground truth it did not observe) are dashed outlines in the colour they
    would have had, without a label."""
    h, w = rgb.shape[:2]
    out = cv2.resize(rgb, (w * scale, h * scale), interpolation=cv2.INTER_LINEAR)
    if missed_boxes is not None:
        for i in range(len(missed_boxes)):
            is_target = int(missed_class[i]) == target_id
            colour = _label_colour(float(missed_similarity[i]), is_target)
            x1, y1, x2, y2 = (int(v) * scale for v in missed_boxes[i])
            _dashed_rectangle(out, (x1, y1), (x2 - 1, y2 - 1), colour, 2)
    areas = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    font, font_scale = cv2.FONT_HERSHEY_SIMPLEX, 0.45
    for i in np.argsort(-areas, kind="stable"):  # small boxes last, their labels on top
        is_target = int(class_id[i]) == target_id
        spurious = false_positive is not None and bool(false_positive[i])
        colour = FALSE_POSITIVE_COLOUR if spurious else _label_colour(float(similarity[i]), is_target)
        x1, y1, x2, y2 = (int(v) * scale for v in boxes[i])
        cv2.rectangle(out, (x1, y1), (x2 - 1, y2 - 1), colour, 3 if is_target else 2)
        text = f"{VOCABULARY[int(class_id[i])]} {float(similarity[i]):.2f}" + (" FP" if spurious else "")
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


@dataclass(frozen=True)
class _Home:
    """Where a movable body of a renderer's model stands in the scene as built."""

    body: int  # MuJoCo body id
    index: int  # scene instance index
    pos: np.ndarray  # model.body_pos (its world position: a child of the world body)
    quat: np.ndarray  # model.body_quat
    aabb: np.ndarray  # the instance's AABB there
    corners: np.ndarray  # its corners in the body's frame there (`physics.body_corners`)


class MovedObjects:
    """Puts bodies of a `SceneRenderer`'s model where a record says they were, and back.

    The viewer's model has the pushable objects as plain bodies without joints, children of
    the world body, so each one's world pose is its `body_pos` / `body_quat`: `place` writes
    them, runs `mj_kinematics` and `SceneRenderer.sync` with the moved instances' AABBs (boxed
    as the physics mover boxes them, `physics.moved_aabb`), so detections, their distances
    and `render_rgb` (which rebuilds its scene from the same model and data) show the bodies
    there. Bodies at their home pose are left alone, so a step where nothing moved renders
    exactly as a grid view does; `place({})` puts everything back."""

    POSITION_TOLERANCE = 1e-9  # metres: closer to home than this is home
    ROTATION_TOLERANCE = 1e-12  # 1 - |q . q_home|

    def __init__(self, renderer: SceneRenderer):
        self.renderer = renderer
        self._instance = {inst.body: k for k, inst in enumerate(renderer.instances)}
        self._homes: dict[str, _Home] = {}
        self.moved: dict[str, ObjectPose] = {}  # bodies away from home now, where they are

    def _home(self, body: str, where: str) -> _Home:
        home = self._homes.get(body)
        if home is not None:
            return home
        m, d = self.renderer.model, self.renderer.data
        name = self.renderer.scene.name
        index = self._instance.get(body)
        if index is None:
            raise CirnError(f"{where} moves object {body!r}, which scene {name!r} does not have; the "
                            "scene changed since the episode was run")
        i = m.body(body).id
        if m.body_parentid[i] != 0 or m.body_jntnum[i] != 0:
            raise CirnError(f"object {body!r} of scene {name!r} is not a fixed body under the world "
                            "body, so the viewer cannot move it where the episode's track says")
        # Read before this body is ever moved: the renderer's data holds the built scene.
        aabb = np.array(self.renderer.scene.instances[index].aabb, dtype=np.float64)
        home = _Home(i, index, m.body_pos[i].copy(), m.body_quat[i].copy(), aabb,
                     body_corners(aabb, d.xpos[i], d.xmat[i].reshape(3, 3)))
        self._homes[body] = home
        return home

    def _at_home(self, home: _Home, pos: np.ndarray, quat: np.ndarray) -> bool:
        q = quat / np.linalg.norm(quat)
        h = home.quat / np.linalg.norm(home.quat)
        return bool(np.abs(pos - home.pos).max() <= self.POSITION_TOLERANCE
                    and 1.0 - abs(float(q @ h)) <= self.ROTATION_TOLERANCE)

    def place(self, poses: dict[str, ObjectPose], where: str = "the episode") -> None:
        """Show each body of `poses` (body -> world position, quaternion) there and every other
        body at home. Nothing is done when that is what the renderer shows already."""
        target = {}
        for body, (pos, quat) in poses.items():
            pos, quat = np.asarray(pos, dtype=np.float64), np.asarray(quat, dtype=np.float64)
            if not self._at_home(self._home(body, where), pos, quat):
                target[body] = (pos, quat)
        if target.keys() == self.moved.keys() and all(
                np.array_equal(p, self.moved[b][0]) and np.array_equal(q, self.moved[b][1])
                for b, (p, q) in target.items()):
            return
        m, d = self.renderer.model, self.renderer.data
        aabbs = {}
        for body in self.moved.keys() - target.keys():
            home = self._homes[body]
            m.body_pos[home.body], m.body_quat[home.body] = home.pos, home.quat
            aabbs[home.index] = home.aabb
        for body, (pos, quat) in target.items():
            home = self._homes[body]
            m.body_pos[home.body], m.body_quat[home.body] = pos, quat
        mujoco.mj_kinematics(m, d)
        mujoco.mj_camlight(m, d)
        for body in target:
            home = self._homes[body]
            aabbs[home.index] = moved_aabb(home.corners, d.xpos[home.body],
                                           d.xmat[home.body].reshape(3, 3))
        self.renderer.sync(aabbs)
        self.moved = target


def _frames_key(record: EpisodeRecord) -> str:
    """What a record's kept frames are filed under: its key, and how it was observed."""
    return f"{record.key}|{record_perception(record)}"


class FrameRenderer:
    """Frames of episodes, rendered on demand and kept per episode (`EPISODES_KEPT`).

    `suite_seeds`: suite name -> seed, for records of suites that `load_suite` does not find
    by name (a suite file elsewhere); a noisy run's perception is replayed from it.

    Not thread-safe: it owns OpenGL contexts (one `SceneRenderer` per recent scene)."""

    def __init__(self, size: int = IMAGE_SIZE, scenes_kept: int = 2,
                 suite_seeds: dict[str, int] | None = None):
        self.size = size
        self._scenes_kept = scenes_kept
        self._renderers: OrderedDict[str, SceneRenderer] = OrderedDict()
        self._moved: dict[str, MovedObjects] = {}  # per renderer: the bodies it shows moved
        self._caches: OrderedDict[str, SceneCache] = OrderedDict()
        self._frames: OrderedDict[str, dict[int, Frame]] = OrderedDict()
        self._poses: dict[str, list[Pose]] = {}
        self._similarity = similarity_table()
        self._suite_seeds = dict(suite_seeds or {})
        self._perceptions: dict[str, PerceptionModel] = {}

    def scene_cache(self, scene: str) -> SceneCache:
        if scene not in self._caches:
            self._caches[scene] = load_scene_cache(scene, size=self.size)
            while len(self._caches) > 8:
                self._caches.popitem(last=False)
        self._caches.move_to_end(scene)
        return self._caches[scene]

    def scene_renderer(self, scene: str) -> SceneRenderer:
        if scene not in self._renderers:
            self._renderers[scene] = renderer = SceneRenderer(self.scene_cache(scene).scene, self.size)
            self._moved[scene] = MovedObjects(renderer)
            while len(self._renderers) > self._scenes_kept:
                old, closed = self._renderers.popitem(last=False)
                self._moved.pop(old, None)
                closed.close()
        self._renderers.move_to_end(scene)
        return self._renderers[scene]

    def poses(self, record: EpisodeRecord) -> list[Pose]:
        # A live episode grows: its poses are recomputed when it has more states.
        key = _frames_key(record)
        poses = self._poses.get(key)
        if poses is None or len(poses) != len(record.states):
            poses = self._poses[key] = episode_poses(record, self.scene_cache(record.scene))
        return poses

    def perception(self, record: EpisodeRecord) -> PerceptionModel:
        """The perception model of the record's run (one instance per spec)."""
        spec = record_perception(record)
        if spec not in self._perceptions:
            self._perceptions[spec] = load_perception(spec, size=self.size)
        return self._perceptions[spec]

    def episode_seed(self, record: EpisodeRecord) -> int:
        """The record's per-episode seed, as the eval runner gave it."""
        seed = self._suite_seeds.get(record.suite)
        if seed is None:
            seed = self._suite_seeds[record.suite] = suite_seed(record.suite)
        return episode_seed(record.id, seed)

    def place_objects(self, record: EpisodeRecord, step: int) -> None:
        """Put the bodies the record's agent pushed where they were at `step` in the scene's
        renderer (and every other body at home: a record without tracks shows the scene as
        built)."""
        self.scene_renderer(record.scene)
        poses = object_poses_at(record_objects(record), step)
        self._moved[record.scene].place(poses, f"episode {record.id}")

    def observe(self, record: EpisodeRecord, step: int,
                pose: Pose | None = None) -> tuple[ViewDetections, ViewDetections]:
        """(observed, truth) of step `step`: the ground-truth detections of the view packed as
        the env packs them, and what the run's perception model made of them (the same
        object under "gt"). `pose`: the continuous pose to detect at (default: the cache's
        detections of the step's state)."""
        cache = self.scene_cache(record.scene)
        state = record.states[step]
        if pose is None:
            instance, boxes, pixels, distance = cache.detections(state)
        else:
            self.place_objects(record, step)
            det = self.scene_renderer(record.scene).detect(pose)
            # Distances as the cache stores them (float32), as the env's online mode does.
            instance, boxes, pixels, distance = (det.instance, det.boxes, det.pixels,
                                                 det.distance.astype(np.float32))
        obs = pack_detections(np.asarray(instance), np.asarray(boxes), np.asarray(pixels),
                              np.asarray(distance, dtype=np.float32), cache.graph.instance_class)
        obs["target"], obs["target_name"] = CLASS_ID[record.target], record.target
        truth = ViewDetections.of_observation(obs)
        model = self.perception(record)
        if model.identity:
            return truth, truth
        seen = model.apply_one(obs, self.episode_seed(record), step, state)
        return ViewDetections.of_observation(seen), truth

    def frame(self, record: EpisodeRecord, step: int) -> Frame:
        key = _frames_key(record)
        frames = self._frames.setdefault(key, {})
        self._frames.move_to_end(key)
        while len(self._frames) > EPISODES_KEPT:
            old = self._frames.popitem(last=False)[0]
            self._poses.pop(old, None)
        if step not in frames:
            frames[step] = self._render(record, step)
        return frames[step]

    def render_all(self, record: EpisodeRecord) -> list[Frame]:
        return [self.frame(record, k) for k in range(record.steps + 1)]

    def forget(self, record: EpisodeRecord) -> None:
        self._frames.pop(_frames_key(record), None)
        self._poses.pop(_frames_key(record), None)

    def _render(self, record: EpisodeRecord, step: int) -> Frame:
        if not 0 <= step <= record.steps:
            raise CirnError(f"step {step} is outside episode {record.id}, which has steps 0..{record.steps}")
        pose = self.poses(record)[step]
        continuous = getattr(record, "poses", None) is not None
        self.place_objects(record, step)  # before the RGB render too, for every record
        observed, truth = self.observe(record, step, pose if continuous else None)
        rgb = self.scene_renderer(record.scene).render_rgb(pose)
        return Frame(step, pose, rgb, observed, truth, CLASS_ID[record.target], self._similarity,
                     self.perception(record).name)

    def close(self) -> None:
        for renderer in self._renderers.values():
            renderer.close()
        self._renderers.clear()
        self._moved.clear()


class RenderThread:
    """A `FrameRenderer` on a thread of its own, so that GUI callbacks from many threads can
    ask for frames: requests (`frame`) go before background work (`prefetch`)."""

    _URGENT, _BACKGROUND = 0, 1

    def __init__(self, size: int = IMAGE_SIZE, suite_seeds: dict[str, int] | None = None):
        self._queue: queue.PriorityQueue = queue.PriorityQueue()
        self._order = itertools.count()
        self._renderer: FrameRenderer | None = None
        self._size = size
        self._suite_seeds = suite_seeds
        self._thread = threading.Thread(target=self._run, name="cirn-mj-frames", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        # GL contexts are made on this thread.
        self._renderer = FrameRenderer(self._size, suite_seeds=self._suite_seeds)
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
