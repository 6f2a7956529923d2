"""`ObjectNavEnv`: zero-shot object-goal navigation as a gymnasium environment.

One episode at a time, by the task's rules (`cirn_mj.spec.rules`: actions, success, reward, the
detection cut, episode lengths; docs/design.md says where they come from). Starts: horizon 0,
any heading, a grid point from which the target is reachable; by the paper's rule
(`start_rule="paper"`, the default) the target may already be in view there, with
`start_rule="not-visible"` it may not (see `navgraph.START_RULES`). Episodes end by
truncation after `max_steps` actions: by default the evaluation lengths; `max_steps` may be
an int or map room types to lengths, and `reset(options={"max_steps": n})` sets one episode's.

`mode="online"` renders every observation with MuJoCo; `mode="cached"` reads the
detections that the same renderer stored in the scene's cache. Both read moves and the
goal distances from the cached navigation graph, and give identical observations.

`observations` adds sensors to the detections (`cirn_mj.envs.sensors`: `rgb`, `depth` at
`image_size`, `pose`, and `segmentation`); pixels need `mode="online"`. The detections
keep their own view size (`size`, 300) whatever the image size: they are the task's rules.

`motion` (`cirn_mj.robustness.motion`): "grid" (the graph's moves, the default), "noisy[:M]" or
"physics", the last two from continuous poses and in online mode only. Under them `info`'s
`state` is the graph state nearest the true pose (the goal distance is read there), `pose`
the true pose, `poses` the true poses so far and `objects` where the bodies it can push are
(body -> x, y, z, quaternion; empty under noisy motion). Every motion reports `geodesic_m`, the
start's geodesic distance to the nearest goal cell in metres, and `path_m`, the metres
walked, for Habitat's SPL.
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.error import ResetNeeded

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.envs import sensors
from cirn_mj.envs.spaces import detection_spaces
from cirn_mj.nav.navcache import SceneCache, load_scene_cache
from cirn_mj.nav.navgraph import (DEFAULT_START_RULE, HEADINGS, HORIZONS, STATES_PER_CELL,
                                  UNREACHABLE, NavGraph, check_start_rule)
from cirn_mj.render.sim import IMAGE_SIZE, Pose
from cirn_mj.robustness.motion import check_motion_mode, load_motion, make_mover
from cirn_mj.robustness.perception import as_perception
from cirn_mj.spec import rules
from cirn_mj.spec.embeddings import load_embeddings
from cirn_mj.spec.rules import (ACTIONS, MAX_DETECTIONS, N_ACTIONS, BadAction, episode_length,
                                eval_steps)
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY
from cirn_mj.world.scene import available_scenes

RESET_OPTIONS = ("scene", "target", "start", "max_steps", "episode_seed")


class EpisodeOver(CirnError, ResetNeeded):
    """`step` after the episode ended."""


def pack_detections(instance, boxes, pixels, distance, class_of_instance, k: int = MAX_DETECTIONS):
    """Fixed-size observation arrays from one view's detections (instance order), cut to `k`
    by `rules.keep_most_visible`."""
    keep = rules.keep_most_visible(pixels, [0, len(instance)], k)
    if keep is not None:
        instance, boxes, pixels, distance = instance[keep], boxes[keep], pixels[keep], distance[keep]
    n = len(instance)
    padding = _padding(k)  # copies of one empty view's arrays: cheaper than filling new ones
    obs_class, obs_instance = padding["class_id"].copy(), padding["instance"].copy()
    obs_boxes, obs_pixels = padding["boxes"].copy(), padding["pixels"].copy()
    obs_distance = padding["distance"].copy()
    obs_instance[:n] = instance
    obs_class[:n] = class_of_instance[np.asarray(instance, dtype=np.intp)]
    obs_boxes[:n] = boxes
    obs_pixels[:n] = pixels
    obs_distance[:n] = distance
    return {"count": n, "class_id": obs_class, "instance": obs_instance, "boxes": obs_boxes,
            "pixels": obs_pixels, "distance": obs_distance}


@functools.cache
def _padding(k: int) -> dict:
    """The observation arrays of a view without detections, `k` slots (class and instance
    -1, zeros); `pack_detections` fills copies of them. Read-only."""
    arrays = {"class_id": np.full(k, -1, dtype=np.int32), "instance": np.full(k, -1, dtype=np.int32),
              "boxes": np.zeros((k, 4), dtype=np.int32), "pixels": np.zeros(k, dtype=np.int32),
              "distance": np.zeros(k, dtype=np.float32)}
    for a in arrays.values():
        a.flags.writeable = False
    return arrays


class ObjectNavEnv(gym.Env):
    """See the module docstring. `scenes`: names the env draws from when `reset` is not
    told one (default: the canonical test scenes)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenes=None, mode: str = "cached", max_steps: int | None = None,
                 observations=(), render_mode: str | None = None, embeddings=None,
                 cache_directory=None, size: int = IMAGE_SIZE,
                 start_rule: str = DEFAULT_START_RULE, max_renderers: int = 8, perception="gt",
                 motion="grid", image_size: int = IMAGE_SIZE, share_with: ObjectNavEnv | None = None):
        if mode not in ("online", "cached"):
            raise unknown("mode", mode, ("online", "cached"))
        self.motion = load_motion(motion)
        check_motion_mode(self.motion.name, mode)
        self.continuous = self.motion.name != "grid"
        self._movers: dict[str, object] = {}  # continuous motion: one per scene, least recent first
        # What the agent observes of each view (`cirn_mj.robustness.perception`); the task's rules keep
        # judging the ground truth.
        self.perception = as_perception(perception)
        self.observations = sensors.check_observations(observations, image_size)
        sensors.check_mode(self.observations, mode)
        self.image_size = int(image_size)
        if render_mode not in (None, "rgb_array"):
            raise unknown("render mode", render_mode, ("rgb_array",))
        self.scenes = list(scenes) if scenes is not None else \
            sorted(n for n in available_scenes() if "_test_" in n)
        if not self.scenes:
            raise CirnError("no scenes to draw episodes from")
        self.mode, self.render_mode, self.size = mode, render_mode, size
        self.start_rule = check_start_rule(start_rule)
        self.max_steps_override = max_steps
        self.embeddings = embeddings or load_embeddings()
        self.cache_directory = cache_directory
        self._caches: dict[str, SceneCache] = {}
        self._renderers: dict[str, object] = {}  # least recently used first
        self.max_renderers = max(1, int(max_renderers))
        self._similarity: dict[str, np.ndarray] = {}
        self._distances: dict[tuple[str, int], np.ndarray] = {}
        self._start_states: dict[tuple[str, int], np.ndarray] = {}
        self._metres: dict[tuple[str, int], np.ndarray] = {}
        # Per scene, what its graph said of the states and moves an episode met: a state's
        # pose and a cell-to-cell move's metres (each a few microseconds to compute, asked for
        # at every step; at most one entry per state and per move).
        self._graph_answers: dict[str, tuple[dict, dict]] = {}
        self.action_space = spaces.Discrete(N_ACTIONS)
        obs = detection_spaces(size)
        obs.update(sensors.sensor_spaces(self.observations, self.image_size, size))
        self.observation_space = spaces.Dict(obs)
        if share_with is not None:
            self._share(share_with)
        self._state: int | None = None
        self._done = True
        self.cache: SceneCache | None = None

    def _share(self, other: ObjectNavEnv) -> None:
        """Use `other`'s scene caches, goal tables and renderers (the runner's lockstep slots:
        one renderer per scene, not one per slot). Views are stateless under grid motion;
        continuous motion keeps a mover per env, so it shares nothing."""
        same = (other.mode, other.size, other.image_size, other.cache_directory, other.start_rule)
        if same != (self.mode, self.size, self.image_size, self.cache_directory, self.start_rule) \
                or self.continuous:
            raise CirnError("share_with needs an env of the same mode, sizes, cache directory and "
                            "start rule, under grid motion")
        for name in ("_caches", "_renderers", "_similarity", "_distances", "_start_states",
                     "_metres", "_graph_answers", "embeddings"):
            setattr(self, name, getattr(other, name))

    # --- scenes and their tables ----------------------------------------------------------
    def scene_cache(self, name: str) -> SceneCache:
        if name not in self._caches:
            from cirn_mj.scenegen.prepare import prepare_scenes

            prepare_scenes([name], self.cache_directory, caches=False, progress=False)
            self._caches[name] = load_scene_cache(name, self.cache_directory, size=self.size)
        return self._caches[name]

    def goal_distances(self, name: str, class_id: int) -> np.ndarray:
        """Per state of scene `name`: actions to the nearest goal of `class_id` (kept)."""
        return self._per_goal(self._distances, NavGraph.distances_to, name, class_id)

    def goal_metres(self, name: str, class_id: int) -> np.ndarray:
        """Per state: geodesic metres to the nearest goal cell of `class_id` (kept)."""
        return self._per_goal(self._metres, NavGraph.metres_to, name, class_id)

    def _per_goal(self, kept: dict, measure, name: str, class_id: int) -> np.ndarray:
        key = (name, class_id)
        if key not in kept:
            graph = self.scene_cache(name).graph
            kept[key] = measure(graph, graph.goal_states(class_id))
        return kept[key]

    def _starts(self, name: str, class_id: int) -> np.ndarray:
        """The start states of episodes for `class_id` in scene `name` (kept: every reset
        asks for those of each of the room's targets)."""
        key = (name, class_id)
        if key not in self._start_states:
            starts = self.scene_cache(name).graph.start_states(self.goal_distances(name, class_id),
                                                               self.start_rule)
            starts.flags.writeable = False
            self._start_states[key] = starts
        return self._start_states[key]

    def _similarities(self, target: str) -> np.ndarray:
        """Cosine of every vocabulary class to `target`, indexed by class id."""
        if target not in self._similarity:
            self._similarity[target] = self.embeddings.similarities(target, VOCABULARY).astype(np.float32)
        return self._similarity[target]

    def _renderer(self, name: str):
        from cirn_mj.render.sim import SceneRenderer  # online mode only: needs a GL context
        renderer = self._renderers.pop(name, None)
        if renderer is None:
            # Online runs over many scenes keep at most `max_renderers` GL contexts alive
            # (about 20 MiB each): the least recently used one is closed first.
            while len(self._renderers) >= self.max_renderers:
                self._renderers.pop(next(iter(self._renderers))).close()
            renderer = SceneRenderer(self.scene_cache(name).scene, self.size,
                                     image_size=self.image_size)
        self._renderers[name] = renderer
        return renderer

    def _mover(self, name: str):
        mover = self._movers.pop(name, None)
        if mover is None:
            while len(self._movers) >= self.max_renderers:  # a physics mover holds a GL context
                self._movers.pop(next(iter(self._movers))).close()
            mover = make_mover(self.motion, self.scene_cache(name).scene, self.size,
                               self.image_size)
        self._movers[name] = mover
        return mover

    def _view_renderer(self):
        """The renderer whose world matches the episode's (a physics mover's own)."""
        mover = self._movers.get(self.scene_name) if self.continuous else None
        return (mover.renderer if mover is not None else None) or self._renderer(self.scene_name)

    def _view_pose(self) -> Pose:
        return self._pose if self.continuous else Pose(*self.graph.pose_of(self._state))

    # --- gymnasium API --------------------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown_keys = set(options) - set(RESET_OPTIONS)
        if unknown_keys:
            raise unknown("reset option", sorted(unknown_keys)[0], RESET_OPTIONS)
        rng = self.np_random
        name = options.get("scene") or self.scenes[int(rng.integers(len(self.scenes)))]
        cache = self.scene_cache(name)  # an unknown scene fails here, clearly
        graph = cache.graph
        present = sorted({c for c in graph.instance_class.tolist()})
        target = options.get("target")
        if target is None:  # as the vector env and the sampler draw: reachable targets only
            choices = [c for c in cache.scene.targets if CLASS_ID[c] in present
                       and len(self._starts(name, CLASS_ID[c]))]
            if not choices:
                raise CirnError(f"scene {name!r} has no target reachable from any start")
            target = choices[int(rng.integers(len(choices)))]
        if target not in CLASS_ID:
            raise unknown("target class", target, VOCABULARY)
        target_id = CLASS_ID[target]
        if target_id not in present:
            raise CirnError(f"target class {target!r} is not in scene {name!r}; its classes: "
                            f"{', '.join(VOCABULARY[c] for c in present)}")
        dist = self.goal_distances(name, target_id)
        if options.get("start") is not None:
            state = self._start_state(graph, cache, options["start"])
        else:
            starts = self._starts(name, target_id)
            if len(starts) == 0:
                raise CirnError(f"no start in {name!r} from which {target!r} is reachable "
                                f"(start rule {self.start_rule!r})")
            state = int(starts[int(rng.integers(len(starts)))])
        self.cache, self.graph, self._dist = cache, graph, dist
        self._poses, self._move_metres = self._graph_answers.setdefault(name, ({}, {}))
        self.scene_name, self.target, self.target_id = name, target, target_id
        self._sim = self._similarities(target)
        self._state, self._steps, self._done = state, 0, False
        # The noise of a noisy perception model is a function of this seed, the step and the
        # view; drawn only then, so that ground-truth runs consume the generator as before.
        if options.get("episode_seed") is not None:
            self._episode_seed = int(options["episode_seed"])
        else:
            noiseless = self.perception.identity and not self.continuous
            self._episode_seed = 0 if noiseless else int(rng.integers(2**31))
        if self.continuous:
            self._pose = Pose(*graph.pose_of(state))
            self._mover(name).reset(self._pose, self._episode_seed)
            # the trajectory as info reports it, kept as tuples: copying a list each step is
            # cheap where converting every pose of a long episode each step was not
            self._pose_tuples = [self._pose.astuple()]
        self._start_pose = self._view_pose().astuple()
        self._odometry = sensors.Odometry(self._start_pose) if self.motion.name == "noisy" else None
        self._geodesic = float(self.goal_metres(name, target_id)[state])
        self._path_m = 0.0
        self._start = state
        self._optimal = int(dist[state]) + 1 if dist[state] != UNREACHABLE else UNREACHABLE
        self._path = [state]
        self.max_steps = episode_length(options.get("max_steps") or self.max_steps_override,
                                        cache.scene.room_type)
        obs = self._observe()
        self._best_sim = self._view_similarity(self._truth)
        return obs, self._info(False)

    def step(self, action):
        if self._done:
            raise EpisodeOver("the episode has ended; call reset() before step()")
        action = rules.check_action(action)
        self._steps += 1
        if self.continuous:
            before, self._pose = self._pose, self._movers[self.scene_name].step(action, self._steps)
            self._state = self.graph.nearest_state(*self._pose.astuple())
            self._path_m += float(np.hypot(self._pose.x - before.x, self._pose.y - before.y))
            if action != rules.DONE:
                self._pose_tuples.append(self._pose.astuple())
            if self._odometry is not None:
                self._odometry.step(action, before.astuple(), self._pose.astuple())
        else:
            before = self._state
            self._state = rules.next_states(self.graph.next_state, self._state, action)
            move = (before // STATES_PER_CELL, self._state // STATES_PER_CELL)
            if move[0] != move[1]:  # moved to another cell
                metres = self._move_metres.get(move)
                if metres is None:
                    metres = self._move_metres[move] = self.graph.path_metres((before, self._state))
                self._path_m += metres
        if action != rules.DONE:
            self._path.append(self._state)
        obs = self._observe()
        # judge_steps reads whether the view sees the target only on Done, and the view's
        # similarity only on other actions: compute just the one it reads.
        done = action == rules.DONE
        sees = self._sees_target(self._truth) if done else False
        similarity = self._best_sim if done else self._view_similarity(self._truth)
        reward, success, terminated, truncated, best = rules.judge_steps(
            action, sees, similarity, self._best_sim, self._steps, self.max_steps, dtype=np.float64)
        self._best_sim = float(best)
        self._done = terminated or truncated
        return obs, reward, terminated, truncated, self._info(success)

    def render(self):
        if self.render_mode != "rgb_array" or self._state is None:
            return None
        return self._view_renderer().render_rgb(self._view_pose())

    def close(self):
        for renderer in self._renderers.values():
            renderer.close()
        self._renderers.clear()
        for mover in self._movers.values():
            mover.close()
        self._movers.clear()

    def planned_action(self) -> int:
        """Privileged: the replanning oracle's next action. Done when the true view would
        succeed; else the first action of a shortest path from the graph state nearest the
        true pose (ties in ACTIONS order, as `NavGraph.shortest_path`); where that state is
        already a goal but the true view misses the target (the pose is off the grid), a turn
        toward the nearest target instance, or a step closer when it is ahead."""
        if self._sees_target(self._truth):
            return rules.DONE
        state, dist = self._state, self._dist
        if dist[state] > 0:
            for action in range(rules.DONE):
                if dist[self.graph.next_state[state, action]] == dist[state] - 1:
                    return action
        pose = self._view_pose()
        if pose.horizon_deg > 0:
            return rules.LOOK_UP
        centres = [0.5 * (i.lo + i.hi) for i in self.cache.scene.instances if i.cls == self.target]
        centre = min(centres, key=lambda c: np.hypot(c[0] - pose.x, c[1] - pose.y))
        bearing = np.degrees(np.arctan2(centre[1] - pose.y, centre[0] - pose.x)) - pose.heading_deg
        bearing = (bearing + 180.0) % 360.0 - 180.0
        if abs(bearing) > 22.5:
            return rules.ROTATE_LEFT if bearing > 0 else rules.ROTATE_RIGHT
        return rules.MOVE_AHEAD

    # --- pieces -----------------------------------------------------------------------------
    def _start_state(self, graph: NavGraph, cache: SceneCache, start) -> int:
        try:
            x, y, heading, horizon = (float(v) for v in start)
        except (TypeError, ValueError):
            raise CirnError(f"start {start!r} must be (x, y, heading degrees, horizon degrees)") from None
        if not np.isfinite([x, y, heading, horizon]).all():  # NaN would crash round() below
            raise CirnError(f"start {tuple(start)!r} must be finite numbers")
        state = graph.state_at(x, y, heading, horizon)
        if state is not None:
            return state
        if horizon not in HORIZONS or (heading / 45.0) % 1:
            raise CirnError(f"start heading {heading:g} / horizon {horizon:g} not allowed; headings "
                            f"are multiples of 45, horizons {', '.join(f'{h:g}' for h in HORIZONS)}")
        if (x / 0.25) % 1 or (y / 0.25) % 1:
            raise CirnError(f"start ({x:g}, {y:g}) is off the 0.25 m grid")
        raise CirnError(f"start ({x:g}, {y:g}) is not a free grid point of {cache.scene.name!r} "
                        f"(inside furniture, outside the room, or cut off from the rest)")

    def _observe(self) -> dict:
        cache, state = self.cache, self._state
        if self.mode == "cached":
            instance, boxes, pixels, distance = cache.detections(state)
            extra = {}
        else:
            det, extra = self._render_view()
            # Distances as the cache stores them (float32), so both modes decide alike.
            instance, boxes, pixels, distance = (det.instance, det.boxes, det.pixels,
                                                 det.distance.astype(np.float32))
        obs = pack_detections(instance, boxes, pixels, distance, self.graph.instance_class)
        obs["target"] = self.target_id
        obs["target_name"] = self.target
        if "pose" in self.observations:
            obs["pose"] = self._pose_sensor()
        obs.update(extra)
        self._truth = obs  # what success and the reward are judged on
        return self.perception.apply_one(obs, self._episode_seed, self._steps, state)

    def _render_view(self):
        """The view's detections, and the pictures asked for, rendered from the true pose."""
        renderer, pose, wanted, extra = self._view_renderer(), self._view_pose(), self.observations, {}
        if "segmentation" in wanted:  # one segmentation render serves both
            det, extra["segmentation"] = renderer.detect_and_segment(pose)
        else:
            det = renderer.detect(pose)
        if "depth" in wanted:
            rgb, extra["depth"] = renderer.render_rgbd(pose)
            if "rgb" in wanted:
                extra["rgb"] = rgb
        elif "rgb" in wanted:
            extra["rgb"] = renderer.render_rgb(pose)
        return det, extra

    def _pose_sensor(self) -> np.ndarray:
        """GPS+compass (`sensors.relative_pose`): the true pose, or odometry under noisy motion."""
        now = self._odometry.pose if self._odometry is not None else self._view_pose().astuple()
        return sensors.relative_pose(self._start_pose, now)

    def _view_similarity(self, obs) -> float:
        n = obs["count"]
        return float(rules.best_similarity(self._sim, obs["class_id"], (0, n))[0])

    def _sees_target(self, obs) -> bool:
        n = obs["count"]
        return rules.sees_target(obs["class_id"][:n], obs["distance"][:n], self.target_id)

    def _grid_pose(self, state: int) -> tuple:
        """`graph.pose_of(state)`, asked of the graph once per state of a scene."""
        pose = self._poses.get(state)
        if pose is None:
            pose = self._poses[state] = self.graph.pose_of(state)
        return pose

    def _info(self, success: bool) -> dict:
        d = self._dist[self._state]
        info = {"success": success, "scene": self.scene_name, "target": self.target,
                "pose": self._grid_pose(self._state), "state": self._state,
                "distance_to_goal": int(d), "optimal_length": self._optimal,
                "steps": self._steps, "path": list(self._path),
                "geodesic_m": self._geodesic, "path_m": self._path_m}
        if self.continuous:
            info["pose"] = self._pose.astuple()
            info["poses"] = list(self._pose_tuples)
            # Bodies the motion model can move (physics: pushable objects): position, quaternion.
            info["objects"] = self._movers[self.scene_name].object_poses()
        return info


__all__ = ["ACTIONS", "BadAction", "EpisodeOver", "HEADINGS", "ObjectNavEnv", "eval_steps"]
