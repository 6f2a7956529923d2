"""The task's rules have one home (`cirn_mj.spec.rules`), and every part that plays the task agrees
with it on the edge cases: a target at exactly the success distance (and just past it, and
a float64 distance that float32 rounds onto it), a target box at the image border, and
views of 49 detections where the cut to 48 keeps or drops the target.

The views are written into a real scene's cache, then judged by the rules, the single env
(cached), the vector env, the cache's own goal states, the viewer's frames and the
detector's `Detections.sees`."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cirn_mj.spec import rules
from cirn_mj.render.detections import Detections
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.nav.navcache import save_scene_cache, visible_instances
from cirn_mj.nav.navgraph import NavGraph
from cirn_mj.render.sim import IMAGE_SIZE
from cirn_mj.spec.taxonomy import CLASS_ID
from cirn_mj.envs.vector_env import VectorObjectNavEnv
from cirn_mj.viewer.frames import FrameRenderer

from conftest import SCENES

SCENE = SCENES["bathroom"]
F32_LIMIT = rules.SUCCESS_DISTANCE_F32
JUST_PAST = np.nextafter(F32_LIMIT, np.float32(np.inf))


def _views(target_instance: int, other_instance: int) -> dict[str, tuple[list, bool]]:
    """name -> (detections [(instance, box, pixels, distance)], Done succeeds)."""
    full = [0, 0, IMAGE_SIZE, IMAGE_SIZE]
    crowd = [(other_instance, [10, 10, 20, 20], 500, 1.0)] * 48
    return {
        "exactly 1.5 m": ([(target_instance, [100, 100, 140, 140], 400, F32_LIMIT)], True),
        "just past 1.5 m": ([(target_instance, [100, 100, 140, 140], 400, JUST_PAST)], False),
        "at the image border": ([(other_instance, [50, 50, 60, 60], 90, 0.5),
                                 (target_instance, [IMAGE_SIZE - 6, 0, IMAGE_SIZE, 6], 36, 1.2)], True),
        "whole image": ([(target_instance, full, IMAGE_SIZE ** 2, 0.3)], True),
        "49th cut away": (crowd + [(target_instance, [0, 0, 5, 5], 20, 1.0)], False),
        "49, target kept": (crowd[:24] + [(target_instance, [0, 0, 30, 30], 900, 1.0)] + crowd[24:], True),
        "nothing in view": ([], False),
    }


@pytest.fixture(scope="module")
def crafted(scene_cache, tmp_path_factory):
    """The bathroom's cache with the edge-case views written into its first states, saved
    into a folder of its own; (cache, folder, target class, {name: (state, expected)})."""
    cache = scene_cache(SCENE)
    graph = cache.graph
    classes = graph.instance_class
    target = next(c for c in ("Towel", "SoapBar", "ToiletPaper", "Mirror") if CLASS_ID[c] in classes)
    t_inst = int(np.flatnonzero(classes == CLASS_ID[target])[0])
    o_inst = int(np.flatnonzero(classes != CLASS_ID[target])[0])
    views = _views(t_inst, o_inst)
    # States at horizon 0 far from any real view of the target, so only the crafted views count.
    goal = graph.goal_states(CLASS_ID[target])
    free = [s for s in range(graph.n_states) if not goal[s] and graph.pose_of(s)[3] == 0.0]
    chosen = dict(zip(views, free[: len(views)]))
    per_state = {s: [(cache.det_instance[a], cache.det_boxes[a], cache.det_pixels[a], cache.det_distance[a])
                     for a in range(cache.det_offsets[s], cache.det_offsets[s + 1])]
                 for s in range(graph.n_states)}
    for name, state in chosen.items():
        per_state[state] = views[name][0]
    rows = [d for s in range(graph.n_states) for d in per_state[s]]
    offsets = np.concatenate([[0], np.cumsum([len(per_state[s]) for s in range(graph.n_states)])])
    det_instance = np.array([r[0] for r in rows], dtype=np.int16)
    det_boxes = np.array([r[1] for r in rows], dtype=np.int16).reshape(-1, 4)
    det_pixels = np.array([r[2] for r in rows], dtype=np.int32)
    det_distance = np.array([r[3] for r in rows], dtype=np.float32)
    visible = visible_instances(offsets, det_instance, det_pixels, det_distance, graph.visible.shape[1])
    new_graph = NavGraph(graph.cells, graph.next_state, visible, classes)
    new = replace(cache, graph=new_graph, det_offsets=offsets, det_instance=det_instance,
                  det_boxes=det_boxes, det_pixels=det_pixels, det_distance=det_distance)
    folder = tmp_path_factory.mktemp("crafted-cache")
    save_scene_cache(new, folder)
    expected = {name: (state, views[name][1]) for name, state in chosen.items()}
    return new, folder, target, expected


def _start(graph, state):
    return graph.pose_of(state)


def test_the_rules_on_each_edge_case(crafted):
    cache, _, target, expected = crafted
    for name, (state, succeeds) in expected.items():
        instance, _, pixels, distance = cache.detections(state)
        classes = cache.graph.instance_class[instance.astype(np.intp)]
        assert rules.view_sees_target(classes, pixels, distance, CLASS_ID[target]) == succeeds, name


def test_single_env_vector_env_cache_and_viewer_agree(crafted, monkeypatch):
    cache, folder, target, expected = crafted
    tid = CLASS_ID[target]
    env = ObjectNavEnv(scenes=[SCENE], cache_directory=folder)
    vec = VectorObjectNavEnv([SCENE], len(expected), cache_directory=folder, autoreset=False,
                             targets={"bathroom": [target]})
    names = list(expected)
    states = np.array([expected[n][0] for n in names])
    vec.set_episodes(np.zeros(len(names), dtype=np.int64), np.full(len(names), tid), states)
    _, _, terminated, _, info = vec.step(np.full(len(names), rules.DONE))
    assert terminated.all()
    monkeypatch.setenv("CIRN_MJ_CACHE", str(folder))
    frames = FrameRenderer()
    try:
        for k, name in enumerate(names):
            state, succeeds = expected[name]
            env.reset(options={"scene": SCENE, "target": target, "start": _start(cache.graph, state)})
            _, reward, done, _, single = env.step(rules.DONE)
            assert done and single["success"] == succeeds, f"single env, {name}"
            assert reward == (rules.SUCCESS_REWARD if succeeds else rules.STEP_PENALTY)
            assert bool(info["success"][k]) == succeeds, f"vector env, {name}"
            assert bool(vec.goal_states(0, tid)[state]) == succeeds, f"vector env table, {name}"
            assert bool(env.graph.goal_states(tid)[state]) == succeeds, f"cache goal states, {name}"
            record = EpisodeRecord.finished(f"edge-{k}", SCENE, "bathroom", target, _start(cache.graph, state),
                                            1, [], [state], "running", False, -1)
            assert frames.frame(record, 0).sees_target == succeeds, f"viewer, {name}"
            instance, boxes, pixels, distance = cache.detections(state)
            det = Detections(instance.astype(np.int32), cache.graph.instance_class[instance.astype(np.intp)],
                             boxes.astype(np.int32), pixels, distance.astype(np.float64), IMAGE_SIZE, IMAGE_SIZE)
            assert det.sees(tid) == succeeds, f"detections, {name}"
    finally:
        frames.close()
        env.close()


def test_a_float64_distance_is_judged_as_float32_everywhere():
    # 1.5 + 1e-9 is past 1.5 in float64 but is 1.5 in float32, which observations hold.
    d = np.array([1.5 + 1e-9])
    assert rules.sees_target([3], d, 3) and rules.sees_target([3], d.astype(np.float32), 3)
    det = Detections(np.array([0], np.int32), np.array([3], np.int32), np.zeros((1, 4), np.int32),
                     np.array([100], np.int32), d, IMAGE_SIZE, IMAGE_SIZE)
    assert det.sees(3)


def test_reward_and_ends():
    # A rise in the best similarity earns 0.1 x the new best; anything else -0.01; Done with
    # the target in reach +5, without it -0.01 (and the best never moves on Done).
    reward, success, terminated, truncated, best = rules.judge_steps(
        [rules.MOVE_AHEAD, rules.ROTATE_LEFT, rules.DONE, rules.DONE, rules.LOOK_UP],
        [False, False, True, False, False], [0.8, 0.2, 0.9, 0.9, 0.5], [0.5, 0.5, 0.5, 0.5, 0.5],
        [3, 3, 3, 3, 30], 30)
    assert reward.dtype == np.float32
    assert reward.tolist() == pytest.approx([0.08, -0.01, 5.0, -0.01, -0.01])
    assert success.tolist() == [False, False, True, False, False]
    assert terminated.tolist() == [False, False, True, True, False]
    assert truncated.tolist() == [False, False, False, False, True]
    assert best.tolist() == pytest.approx([0.8, 0.5, 0.5, 0.5, 0.5])
    single, *_ = rules.judge_steps([rules.ROTATE_LEFT], [False], [0.1], [0.5], 1, 30, dtype=np.float64)
    assert float(single[0]) == -0.01  # exactly, for gymnasium's Python float


def test_actions_and_lengths():
    assert rules.check_action(np.int64(3)) == 3 and rules.as_action(np.array(5)) == 5
    for bad in (6, -1, 1.5, True, "a", None, np.array([1])):
        assert rules.as_action(bad) is None
        with pytest.raises(rules.BadAction, match="allowed: 0..5"):
            rules.check_action(bad)
    with pytest.raises(rules.BadAction, match="action 7 is not an action"):
        rules.check_actions(np.array([0, 7]), 2)
    table = np.array([[1, 2, 3, 4, 5]])
    assert rules.next_states(table, np.array([0, 0]), np.array([rules.DONE, rules.LOOK_DOWN])).tolist() == [0, 5]
    assert rules.episode_length(None, "living_room") == 200 and rules.episode_length(None, "kitchen") == 100
    assert rules.episode_length({"kitchen": 30}, "kitchen") == 30 and rules.episode_length(7, "bedroom") == 7
    with pytest.raises(rules.CirnError, match="max_steps must be a positive integer"):
        rules.episode_length(0, "kitchen")


def test_the_rules_are_defined_only_in_rules_py():
    """No other module redefines a rule's constant (they import it)."""
    import pathlib
    import re

    root = pathlib.Path(rules.__file__).resolve().parents[1]
    names = ("ACTIONS", "N_ACTIONS", "DONE", "MIN_PIXELS", "SUCCESS_DISTANCE", "SUCCESS_REWARD",
             "STEP_PENALTY", "SHAPING_SCALE", "MAX_DETECTIONS", "TRAIN_STEPS", "EVAL_STEPS")
    pattern = re.compile(rf"^({'|'.join(names)})\s*=", re.M)
    offenders = []
    for folder in ("cirn_mj", "agents", "eval", "tasks"):
        for path in (root / folder).rglob("*.py"):
            if path.name != "rules.py" and pattern.search(path.read_text()):
                offenders.append(str(path.relative_to(root)))
    assert not offenders, offenders


def test_scalar_and_array_paths_agree():
    """The single env calls the rules with scalars, the vector env with arrays: same outcomes."""
    rng = np.random.default_rng(0)
    n = 400
    action = rng.integers(0, rules.N_ACTIONS, n)
    sees = rng.random(n) < 0.5
    view = rng.random(n).astype(np.float32)
    view[::7] = rules.NOTHING_IN_VIEW
    best = rng.random(n).astype(np.float32)
    steps, limit = rng.integers(1, 40, n), 30
    for dtype in (np.float32, np.float64):
        arrays = rules.judge_steps(action, sees, view, best, steps, limit, dtype=dtype)
        for i in range(n):
            one = rules.judge_steps(int(action[i]), bool(sees[i]), float(view[i]), float(best[i]),
                                    int(steps[i]), limit, dtype=dtype)
            assert one[0] == arrays[0][i] and one[4] == arrays[4][i], i
            assert one[1:4] == tuple(bool(a[i]) for a in arrays[1:4]), i
    table = rng.integers(0, 50, (50, 5))
    states = rng.integers(0, 50, n)
    many = rules.next_states(table, states, action)
    assert [rules.next_states(table, int(s), int(a)) for s, a in zip(states, action)] == many.tolist()
    sim = rng.random(10).astype(np.float32)
    cls = rng.integers(0, 10, 30)
    offsets = np.array([0, 0, 4, 4, 30, 30])
    flat = rules.best_similarity(sim, cls, offsets)
    for v in range(len(offsets) - 1):
        a, b = offsets[v], offsets[v + 1]
        assert rules.best_similarity(sim, cls[a:b], [0, b - a])[0] == flat[v]
