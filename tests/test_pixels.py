"""Agents that see pixels: `rgb`, `depth` and `pose` through the env, the runner (one by one and
in lockstep), `cirn-mj eval` locally and through Ray; depth against the scene's geometry, pose
against the grid, odometry under noisy motion, the colour pass against MuJoCo's own path,
and the bad requests, each one sentence."""

from __future__ import annotations

import collections
import hashlib
import json
import math
import re

import mujoco
import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.envs.sensors import relative_pose
from cirn_mj.eval.evaluate import EvalRequest, evaluate
from cirn_mj.eval.runner import agent_sensors, run_episodes, specs_for
from cirn_mj.render.sim import Pose, SceneRenderer, set_pose
from cirn_mj.spec.rules import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT

from conftest import SCENES, run_cli, write_small_suite

KITCHEN = SCENES["kitchen"]
SIZE = 48
SENSORS = ("rgb", "depth", "pose")
PLAN = (ROTATE_LEFT, MOVE_AHEAD, LOOK_DOWN, MOVE_AHEAD, ROTATE_RIGHT, LOOK_UP, MOVE_AHEAD)

# An agent that notes a digest of every observation it is given (to the file OUT), with the
# shapes and dtypes, and plays PLAN then Done: `act` one by one, `act_batch` in lockstep.
SEER = '''
import hashlib, json
import numpy as np
OUT = {out!r}
PLAN = {plan!r}
KEYS = ("rgb", "depth", "pose")

def note(obs):
    digest = hashlib.sha256()
    for key in KEYS:
        digest.update(np.ascontiguousarray(obs[key]).tobytes())
    shapes = {{k: [list(np.shape(obs[k])), np.asarray(obs[k]).dtype.str] for k in KEYS}}
    with open(OUT, "a") as f:
        f.write(json.dumps([digest.hexdigest(), shapes]) + "\\n")

class Seer:
    observations = KEYS
    image_size = {size}
    def reset(self, task):
        self.n = 0
    def act(self, obs):
        note(obs)
        self.n += 1
        return PLAN[self.n - 1] if self.n <= len(PLAN) else 5

class BatchSeer:
    observations = KEYS
    image_size = {size}
    def __init__(self):
        self.n = np.zeros(0, dtype=int)
    def reset(self, task):
        pass
    def act(self, obs):
        raise AssertionError("batched agents run in lockstep")
    def act_batch(self, obs, first):
        if len(self.n) != len(first):
            self.n = np.zeros(len(first), dtype=int)
        self.n[first] = 0
        actions = []
        for i in range(len(first)):
            note({{k: obs[k][i] for k in KEYS}})
            self.n[i] += 1
            actions.append(PLAN[self.n[i] - 1] if self.n[i] <= len(PLAN) else 5)
        return np.array(actions)
'''


def seer_file(tmp_path):
    path = tmp_path / "seer.py"
    path.write_text(SEER.format(out=str(tmp_path / "seen.jsonl"), plan=PLAN, size=SIZE))
    return path


def digest(obs) -> str:
    h = hashlib.sha256()
    for key in SENSORS:
        h.update(np.ascontiguousarray(obs[key]).tobytes())
    return h.hexdigest()


def seen(tmp_path) -> list:
    return [json.loads(x) for x in (tmp_path / "seen.jsonl").read_text().splitlines()]


def replayed_digests(folder, suite) -> collections.Counter:
    """What `ObjectNavEnv(observations=...)` renders on each recorded episode's steps."""
    rows = [json.loads(x) for x in (folder / "episodes.jsonl").read_text().splitlines()]
    env = ObjectNavEnv(sorted({r["scene"] for r in rows}), mode="online", observations=SENSORS,
                       image_size=SIZE)
    out = collections.Counter()
    try:
        for r in rows:
            obs, _ = env.reset(options={"scene": r["scene"], "target": r["target"],
                                        "start": r["start"], "max_steps": suite.eval_steps[r["room_type"]]})
            out[digest(obs)] += 1
            for action in r["actions"][:-1] if r["actions"][-1] == DONE else r["actions"]:
                obs, *_ = env.step(action)
                out[digest(obs)] += 1
    finally:
        env.close()
    return out


@pytest.fixture(scope="module")
def pixel_suite(tmp_path_factory, scene_cache):
    for name in SCENES.values():
        scene_cache(name)
    return write_small_suite(tmp_path_factory.mktemp("suite"), "pix", per_group=2)


def check_eval(tmp_path, suite_path, agent: str, **request):
    from cirn_mj.tasks import load_suite

    out = tmp_path / "r"
    metrics = evaluate(EvalRequest(suite=str(suite_path), agent=f"{seer_file(tmp_path)}:{agent}",
                                   mode="online", episodes=1, **request), out=out, progress=False)
    noted = seen(tmp_path)
    assert {json.dumps(s) for _, s in noted} == {json.dumps(
        {"rgb": [[SIZE, SIZE, 3], "|u1"], "depth": [[SIZE, SIZE], "<f4"], "pose": [[3], "<f4"]})}
    folder = out / "pix" / agent
    rows = [json.loads(x) for x in (folder / "episodes.jsonl").read_text().splitlines()]
    assert rows and all(r["end"] != "agent_error" for r in rows)
    assert collections.Counter(d for d, _ in noted) == replayed_digests(folder, load_suite(suite_path))
    return metrics


@pytest.mark.parametrize("agent", ["Seer", "BatchSeer"])
def test_eval_gives_an_agent_the_pixels_the_env_renders(agent, pixel_suite, tmp_path):
    check_eval(tmp_path, pixel_suite, agent)


@pytest.mark.ray
def test_ray_gives_the_same_pixels(pixel_suite, tmp_path):
    pytest.importorskip("ray", reason="the ray extra is not installed")
    check_eval(tmp_path, pixel_suite, "BatchSeer", backend="ray", workers=2)


def test_lockstep_and_one_by_one_give_the_same_records(pixel_suite, tmp_path):
    from cirn_mj.agents import load_agent_class
    from cirn_mj.tasks import load_suite

    suite = load_suite(pixel_suite)
    specs = [s for group in ("test_class", "train_class", "val")
             for s in specs_for(suite.episodes(group), group, suite.seed)]
    path = seer_file(tmp_path)
    runs = {}
    for name in ("Seer", "BatchSeer"):
        agent = load_agent_class(f"{path}:{name}")()
        records = run_episodes(agent, specs, mode="online", max_steps=suite.eval_steps, batch=4)
        runs[name] = sorted((r.id, r.actions, r.states, r.end) for r in records)
    assert runs["Seer"] == runs["BatchSeer"] and len(runs["Seer"]) == len(specs) >= 5


# --- what the sensors measure ---------------------------------------------------------------------

def test_depth_is_the_distance_to_the_wall_along_the_optical_axis(scene_cache):
    """At horizon 0 the centre pixel looks straight along the heading: where MuJoCo's ray from
    the camera meets a wall of the room's shell, the depth there is the ray's length (the
    optical axis) and, for walls along x or y, the distance to the wall's plane."""
    graph = scene_cache(KITCHEN).graph
    checked = 0
    with SceneRenderer(KITCHEN, 300, image_size=65) as renderer:
        model, data = renderer.model, renderer.data
        x0, y0, x1, y1 = renderer.scene.bounds
        for state in range(0, graph.n_states, 7):
            x, y, heading, horizon = graph.pose_of(state)
            if horizon != 0 or heading % 90:
                continue
            pose = Pose(x, y, heading, 0.0)
            geom = np.zeros(1, dtype=np.int32)
            length = mujoco.mj_ray(model, data, pose.camera_pos, pose.forward, None, 1, -1, geom)
            if not model.geom(int(geom[0])).name.startswith("shell_wall"):
                continue
            plane = {0.0: x1 - x, 90.0: y1 - y, 180.0: x - x0, 270.0: y - y0}[heading]
            _, depth = renderer.render_rgbd(pose)
            assert abs(depth[32, 32] - length) < 0.01 and abs(depth[32, 32] - plane) < 0.01
            checked += 1
    assert checked >= 5


def test_pose_is_the_true_grid_pose_in_the_start_frame(scene_cache):
    scene_cache(KITCHEN)
    env = ObjectNavEnv([KITCHEN], observations=("pose",))  # no pixels: cached mode works
    try:
        obs, info = env.reset(seed=3)
        x0, y0, h0 = info["pose"][0], info["pose"][1], math.radians(info["pose"][2])
        np.testing.assert_array_equal(obs["pose"], np.zeros(3, dtype=np.float32))
        rng = np.random.default_rng(0)
        for _ in range(40):
            obs, *_, info = env.step(int(rng.integers(0, DONE)))
            px, py, turn = (float(v) for v in obs["pose"])
            world = (x0 + math.cos(h0) * px - math.sin(h0) * py, y0 + math.sin(h0) * px + math.cos(h0) * py)
            assert np.allclose(world, info["pose"][:2], atol=1e-5)
            heading = math.radians(info["pose"][2]) - h0
            assert abs(math.remainder(turn - heading, 2 * math.pi)) < 1e-5 and -math.pi <= turn < math.pi
    finally:
        env.close()


def test_noisy_motion_gives_odometry_not_the_true_pose(scene_cache):
    scene_cache(KITCHEN)
    env = ObjectNavEnv([KITCHEN], mode="online", observations=("pose",), motion="noisy")
    try:
        _, info = env.reset(seed=1)
        start = info["pose"]
        travelled, apart = 0.0, 0.0
        for action in [MOVE_AHEAD, ROTATE_LEFT, MOVE_AHEAD, MOVE_AHEAD, ROTATE_RIGHT] * 4:
            before = info["pose"]
            obs, *_, info = env.step(action)
            travelled += math.dist(before[:2], info["pose"][:2])
            # turns are the commanded 45 degrees: the heading is a multiple of pi/4
            assert abs(math.remainder(float(obs["pose"][2]), math.pi / 4)) < 1e-5
            truth = relative_pose(start, info["pose"])
            apart = max(apart, float(np.hypot(*(obs["pose"][:2] - truth[:2]))))
        # odometry measures the distance travelled, not where the noise took the agent
        assert travelled > 0.5 and 0 < apart < travelled
    finally:
        env.close()


def test_the_colour_pass_draws_what_mujocos_own_path_draws(scene_cache):
    scene_cache(KITCHEN)
    graph = scene_cache(KITCHEN).graph
    with SceneRenderer(KITCHEN, 300, image_size=96) as renderer:
        model, data = renderer.model, renderer.data
        for state in range(3, graph.n_states, max(1, graph.n_states // 6)):
            pose = Pose(*graph.pose_of(state))
            rgb = renderer.render_rgb(pose)
            set_pose(model, data, pose)
            scene = mujoco.MjvScene(model, model.ngeom + 64)
            mujoco.mjv_updateScene(model, data, renderer._option, None, renderer._camera,
                                   mujoco.mjtCatBit.mjCAT_ALL, scene)
            rect = mujoco.MjrRect(0, 0, 96, 96)
            mujoco.mjr_render(rect, scene, renderer._con)
            reference = np.empty((96, 96, 3), dtype=np.uint8)
            mujoco.mjr_readPixels(reference, None, rect, renderer._con)
            differ = np.abs(rgb.astype(int) - reference[::-1]).max(axis=-1)
            assert (differ > 0).mean() < 1e-3 and differ.max() <= 2 and rgb.std() > 5


# --- bad requests ---------------------------------------------------------------------------------

class _Agent:
    def reset(self, task):
        pass

    def act(self, obs):
        return DONE


@pytest.mark.parametrize("attrs, mode, message", [
    ({"observations": ("rgb", "sonar")}, "online", "unknown observation 'sonar' (asked for by agent Asker); allowed: rgb, depth, pose, segmentation"),
    ({"observations": ("segmentation",)}, "online", "only agents with privileged = True"),
    ({"observations": ("rgb",), "image_size": 16}, "online", "image size 16 is not allowed; allowed: whole numbers of pixels from 32 to 640"),
    ({"observations": ("depth",)}, "cached", "asks for depth, which are rendered online"),
])
def test_bad_sensor_requests_get_one_sentence(attrs, mode, message):
    agent = type("Asker", (_Agent,), attrs)()
    with pytest.raises(CirnError, match=re.escape(message)):
        agent_sensors(agent, mode)
    privileged = type("Asker", (_Agent,), {"observations": ("segmentation",), "privileged": True})()
    assert agent_sensors(privileged, "online") == (("segmentation",), 300)


def test_eval_refuses_pixels_in_cached_mode(tmp_path, capsys, pixel_suite):
    result = run_cli(capsys, "eval", "--suite", str(pixel_suite), "--agent", f"{seer_file(tmp_path)}:Seer",
                     "--episodes", "1", "--out", str(tmp_path / "r"))
    assert result.returncode == 2
    lines = [x for x in result.stderr.splitlines() if x.startswith("cirn-mj: error:")]
    assert len(lines) == 1 and "rendered online" in lines[0] and "use mode 'online'" in lines[0]
    assert not (tmp_path / "r").exists() or not any((tmp_path / "r").rglob("episodes.jsonl"))


def test_the_example_pixel_agent_runs_as_its_docstring_says(pixel_suite, tmp_path, capsys):
    from cirn_mj.agents import example_pixel_agent as example  # the file a user copies

    assert example.DepthWanderer.observations == ("rgb", "depth")
    result = run_cli(capsys, "eval", "--suite", str(pixel_suite), "--agent",
                     f"{example.__file__}:DepthWanderer", "--mode", "online", "--episodes", "1",
                     "--out", str(tmp_path / "r"))
    assert result.returncode == 0, result.stderr[-2000:]
    rows = [json.loads(x) for x in (tmp_path / "r" / "pix" / "DepthWanderer" / "episodes.jsonl")
            .read_text().splitlines()]
    assert len(rows) >= 4 and all(r["end"] in ("success", "done", "max_steps") for r in rows)
    # it moves: depth tells it where the floor ahead is clear
    assert any(r["actions"].count(0) >= 3 for r in rows)
