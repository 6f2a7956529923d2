"""The episode viewer: records, frames and states, the room as the browser gets it, the
panel, live mode, videos, the .viser export, bad input, and the viewer itself in a real
headless Chromium (Playwright; software WebGL)."""

from __future__ import annotations

import json
import re
import socket
import subprocess
import sys
import time

import cv2
import mujoco
import numpy as np
import pytest

from cirn_mj.agents import make_agent
from cirn_mj.agents.states import cirn_state, similarity_table, stack_observations
from cirn_mj.cli import main
from cirn_mj.core.errors import CirnError
from cirn_mj.eval.evaluate import EvalRequest, evaluate
from cirn_mj.eval.records import find_episode, load_records, read_records
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.tasks import load_suite
from cirn_mj.viewer import browser, panel
from cirn_mj.viewer.frames import FrameRenderer
from cirn_mj.viewer.live import LiveRun, live_specs
from cirn_mj.viewer.room import opening_camera, room_model
from cirn_mj.viewer.server import free_port, loopback_viewer

from conftest import SCENES, run_cli, write_small_suite

SCENE_LIST = sorted(SCENES.values())
EPISODES_PER_GROUP = 8


@pytest.fixture(scope="module")
def suite_file(tmp_path_factory, scene_cache):
    """A copy of zs-18-4 whose episodes lie on the four scenes the tests cache."""
    for name in SCENE_LIST:
        scene_cache(name)
    return write_small_suite(tmp_path_factory.mktemp("viewer_suite"), "viewer-mini",
                             per_group=EPISODES_PER_GROUP, seed=10)


@pytest.fixture(scope="module")
def results(suite_file, tmp_path_factory):
    """`cirn-mj eval` results of the oracle and the random agent on the test group."""
    out = tmp_path_factory.mktemp("viewer_results")
    for agent in ("oracle", "random"):
        evaluate(EvalRequest(suite=str(suite_file), agent=agent, groups=("test_class",), episodes=2),
                 out=out, progress=False)
    return out


@pytest.fixture(scope="module")
def renderer():
    r = FrameRenderer()
    yield r
    r.close()


def longest(records):
    return max(records, key=lambda r: r.steps)


# --- records --------------------------------------------------------------------------------------

def test_records_are_read_from_a_folder_a_file_or_a_parent(results):
    oracle = results / "viewer-mini" / "oracle"
    folder = load_records(oracle)
    assert [r.id for r in folder] == [r.id for r in load_records(oracle / "episodes.jsonl")]
    assert {(r.suite, r.agent) for r in folder} == {("viewer-mini", "oracle")}
    every = load_records(results)
    assert {r.agent for r in every} == {"oracle", "random"} and len(every) == 2 * len(folder)
    r = folder[0]
    assert len(r.states) == len(r.actions) + 1 == r.P + 1 and r.success and r.spl == 1.0
    assert find_episode(every, r.id).agent == "oracle"  # the first run's, when ids repeat
    assert find_episode(every, f"viewer-mini/random/{r.id}").agent == "random"


def test_two_folders_of_one_suite_and_agent_keep_apart(results, tmp_path):
    import shutil

    for seed in ("seed0", "seed1"):
        shutil.copytree(results / "viewer-mini" / "oracle", tmp_path / seed)
    records = load_records(tmp_path)
    assert {r.agent for r in records} == {"oracle (seed0)", "oracle (seed1)"}
    assert len({r.key for r in records}) == len(records)


def test_a_torn_last_line_is_dropped_and_a_bad_line_is_named(results, tmp_path):
    lines = (results / "viewer-mini" / "oracle" / "episodes.jsonl").read_text().splitlines()
    torn = tmp_path / "torn" / "episodes.jsonl"
    torn.parent.mkdir()
    torn.write_text("\n".join(lines) + "\n" + lines[0][:40])
    assert len(read_records(torn)) == len(lines)
    bad = tmp_path / "bad.jsonl"
    bad.write_text(lines[0] + "\nnot json\n" + lines[1] + "\n")
    with pytest.raises(CirnError, match="line 2 of .* is not JSON"):
        read_records(bad)
    missing = tmp_path / "missing.jsonl"
    missing.write_text(json.dumps({"id": "x"}) + "\n")
    with pytest.raises(CirnError, match="has no 'scene'"):
        read_records(missing)


# --- frames, states, the room -----------------------------------------------------------------

def test_frames_show_what_the_agent_observed(results, renderer):
    """Boxes and CIRN state of every step are the env's own (cached observations)."""
    from cirn_mj.envs.env import ObjectNavEnv

    record = longest(load_records(results / "viewer-mini" / "oracle"))
    env = ObjectNavEnv(scenes=[record.scene], mode="cached")
    obs, _ = env.reset(options={"scene": record.scene, "target": record.target, "start": list(record.start)})
    table = similarity_table()
    for step in range(record.steps + 1):
        frame = renderer.frame(record, step)
        n = obs["count"]
        assert frame.class_id.tolist() == obs["class_id"][:n].tolist()
        assert np.array_equal(frame.boxes, obs["boxes"][:n])
        state, classes = frame.cirn_state
        np.testing.assert_array_equal(state, cirn_state(stack_observations([obs]), table)[0])
        assert len(classes) == min(20, len(set(frame.class_id.tolist())))
        assert frame.rgb.shape == (300, 300, 3) and frame.annotated().shape == (600, 600, 3)
        if step < len(record.actions):
            obs, *_ = env.step(record.actions[step])
    assert frame.sees_target, "the oracle ends where Done succeeds"
    env.close()


def test_the_room_has_no_ceiling_and_its_near_walls_cut_away(renderer):
    scene = renderer.scene_cache("living_room_test_00").scene
    model = room_model(scene)
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]
    ceiling = names.index("shell_ceiling")
    assert model.geom_rgba[ceiling, 3] == 0, "mjviser skips geoms with alpha 0"
    tops = {n: model.geom_pos[g, 2] + model.geom_size[g, 2] for g, n in enumerate(names)
            if n.startswith("shell_wall")}
    assert 0 < sum(t < 0.5 for t in tops.values()) < len(tops), "some walls cut, some not"
    view = opening_camera(scene)
    x0, y0, x1, y1 = scene.bounds
    assert view.position[2] > 4 and not scene.contains(*view.position[:2]), "above, from outside"
    assert x0 <= view.look_at[0] <= x1 + 1 and y0 - 1 <= view.look_at[1] <= y1


# --- the panel, the viewer without a browser, live ------------------------------------------------

def test_picker_filters_and_labels(results):
    records = load_records(results)
    choices = panel.filter_choices(records)
    assert choices["agent"] == ("all", "oracle", "random") and choices["outcome"] == panel.OUTCOMES
    labels, total = panel.picker_options(records, panel.Filters(agent="oracle", outcome="success"))
    assert total == len(labels) == sum(r.agent == "oracle" and r.success for r in records)
    room = records[0].room_type
    _, in_room = panel.picker_options(records, panel.Filters(room_type=room))
    assert in_room == sum(r.room_type == room for r in records)
    assert len(set(map(panel.option_label, records))) == len(records), "labels tell runs apart"


def test_viewer_opens_steps_plays_and_picks(results):
    records = load_records(results)
    with loopback_viewer(records) as (viewer, _):
        record = longest(records)
        viewer.open(record)
        assert viewer.step == 0 and viewer.g_slider.max == record.steps
        assert "CIRN state" in viewer.g_state.content and f"Step 0 / {record.steps}" in viewer.g_step.content
        viewer.g_slider.value = record.steps  # what the browser's slider does
        assert viewer.step == record.steps and "end: " in viewer.g_step.content
        viewer.step_by(-1)
        assert viewer.step == record.steps - 1
        assert viewer.server.scene.get_handle_by_name("/episode/path/line") is not None
        assert viewer.server.scene.get_handle_by_name("/episode/goals/0") is not None
        assert viewer.server.scene.get_handle_by_name("/room/opaque") is not None
        # The picker: filter, then choose an episode of another run.
        viewer.g_filters["agent"].value = "random"
        options = viewer.g_pick.options
        assert options[0] == "(choose an episode)" and all("/random/" in o for o in options[1:])
        viewer.g_pick.value = options[1]
        assert viewer.record.agent == "random" and viewer.step == 0
        viewer.g_speed.value = 20
        viewer.toggle_play()
        deadline = time.monotonic() + 10
        while viewer.step < viewer.record.steps and time.monotonic() < deadline:
            time.sleep(0.05)
        assert viewer.step == viewer.record.steps


def test_runner_on_step_sees_every_step_and_changes_nothing(suite_file):
    suite = load_suite(str(suite_file))
    specs = specs_for(suite.episodes("test_class")[:4], "test_class", suite.seed)
    seen = []
    with_hook = run_episodes(make_agent("random", seed=1), specs, max_steps=suite.eval_steps,
                             on_step=lambda r: seen.append((r.id, len(r.actions), r.states, r.end)))
    plain = run_episodes(make_agent("random", seed=1), specs, max_steps=suite.eval_steps)
    key = lambda r: r.id  # noqa: E731
    assert [r.to_json() for r in sorted(with_hook, key=key)] == [r.to_json() for r in sorted(plain, key=key)]
    for r in with_hook:
        calls = [(n, states, end) for i, n, states, end in seen if i == r.id]
        assert [n for n, _, _ in calls] == list(range(len(r.actions) + 1))
        assert calls[-1][1] == r.states and {end for _, _, end in calls} == {"running"}


def test_live_mode_streams_steps_and_keeps_finished_episodes(suite_file):
    suite = load_suite(str(suite_file))
    specs = live_specs(suite, 3)
    assert len({s.episode.scene for s in specs}) == 3, "room types in turn"
    shown = []
    with loopback_viewer([], live=True) as (viewer, _):
        original = viewer.show_step
        viewer.show_step = lambda step: (shown.append((viewer.record.key, step)), original(step))
        run = LiveRun(viewer, make_agent("oracle"), specs, suite, "oracle", pace=False)
        run.run()
        assert [r.id for r in run.finished] == [s.id for s in specs]
        assert [r.key for r in viewer.records] == [r.key for r in run.finished]
        last = run.finished[-1]
        assert viewer.record.key == last.key and viewer.record.end == last.end and viewer.step == last.steps
        assert {(last.key, k) for k in range(last.steps + 1)} <= set(shown), "every step was shown"
        assert "all 3 episodes done" in viewer.g_live.content
        viewer.g_pick.value = panel.option_label(run.finished[0])  # finished ones stay browsable
        assert viewer.record.key == run.finished[0].key and not viewer.following()


class _SightedOracle:
    """The oracle's actions, noting the depth images it is given (the live run renders them)."""

    observations = ("depth", "pose")
    image_size = 40
    privileged = True

    def __init__(self):
        from cirn_mj.agents.oracle import OracleAgent

        self.oracle, self.depths = OracleAgent(), []

    def reset(self, task):
        self.oracle.reset(task)

    def act(self, obs):
        self.depths.append(np.asarray(obs["depth"]).copy())
        return self.oracle.act(obs)


def test_live_mode_gives_a_pixel_agent_its_pixels_in_the_run_thread(suite_file):
    import threading

    suite = load_suite(str(suite_file))
    specs = live_specs(suite, 2)
    agent = _SightedOracle()
    with loopback_viewer([], live=True) as (viewer, _):
        run = LiveRun(viewer, agent, specs, suite, "sighted", pace=False)
        thread = threading.Thread(target=run.run)  # as serve_live runs it: GL in that thread
        thread.start()
        thread.join(timeout=120)
        assert [r.end for r in run.finished] == ["success", "success"]
    assert len(agent.depths) == sum(r.steps for r in run.finished)
    assert all(d.shape == (40, 40) and d.dtype == np.float32 and d.max() > 0.2 for d in agent.depths)


# --- bad input: one sentence, exit 2 --------------------------------------------------------------

def run_main(capsys, *args) -> str:
    result = run_cli(capsys, *args)
    err = result.stderr.strip()
    assert result.returncode == 2 and err.startswith("cirn-mj: error: ") and "\n" not in err, err
    return err


def test_bad_input_is_one_sentence_and_exit_2(results, suite_file, tmp_path, capsys):
    oracle = str(results / "viewer-mini" / "oracle")
    n = len(load_records(oracle))
    assert "does not exist" in run_main(capsys, "view", str(tmp_path / "nowhere" / "run"))
    assert f"among the {n} episodes" in run_main(capsys, "view", oracle, "--episode", "test_class-9999")
    assert "neither a results folder nor a known scene" in run_main(capsys, "view", "kitchen_test_99")
    assert "not found" in run_main(capsys, "view", str(tmp_path / "room.xml"))
    assert "unknown agent" in run_main(capsys, "view", "--live", "--agent", "no_such_agent",
                                       "--suite", str(suite_file)).lower()
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        err = run_main(capsys, "view", oracle, "--port", str(port))
    assert f"port {port}" in err and "--port" in err
    assert "no episodes" in run_main(capsys, "view", "bathroom_test_00", "--episode", "test_class-0000")
    assert "must end in .viser" in run_main(capsys, "view", "bathroom_test_00", "--export", str(tmp_path / "x.zip"))
    assert ".mp4 or .webm" in run_main(capsys, "video", oracle, "--episode", "test_class-0000",
                                       "-o", str(tmp_path / "x.avi"))
    assert not list(tmp_path.glob("*.avi")) and not list(tmp_path.glob(".x*")), "nothing half-written"


# --- in a real browser ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def chromium():
    why = browser.browser_missing()
    if why:
        pytest.skip(why)
    with browser.headless_chromium() as context:
        yield context


def start_cli(*args: str) -> tuple[subprocess.Popen, str]:
    """`cirn-mj ARGS` in the background, once it prints its URL."""
    proc = subprocess.Popen([sys.executable, "-m", "cirn_mj.cli", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    line = proc.stdout.readline()
    match = re.search(r"http://\S+", line)
    if not match:
        proc.kill()
        raise AssertionError(f"the viewer did not start: {line}{proc.stdout.read()}")
    return proc, match.group(0)


def stop_cli(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


def changed_share(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2) > 30).mean())


@pytest.mark.browser
def test_the_viewer_in_headless_chromium_shows_the_room_and_follows_the_slider(results, chromium):
    records = load_records(results / "viewer-mini" / "oracle")
    record = longest(records)
    assert record.steps >= 3
    proc, url = start_cli("view", str(results / "viewer-mini" / "oracle"), "--episode", record.id,
                          "--port", str(free_port()))
    try:
        assert url.startswith("http://127.0.0.1:"), "binds 127.0.0.1 unless --host says otherwise"
        page = browser.open_viewer(chromium, url)
        first = browser.wait_for_scene(page)
        assert browser.scene_coverage(first) > 0.15, "the canvas itself shows the room"
        assert page.get_by_text("CIRN state").count() and page.get_by_text(f"Target: {record.target}").count()
        same = browser.settled_canvas(page)
        noise = changed_share(first, same)
        browser.move_slider(page, "End", record.steps)
        last = browser.settled_canvas(page)
        moved = changed_share(same, last)
        assert moved > max(5 * noise, 0.002), f"the view follows the slider ({moved:.4f} vs noise {noise:.4f})"
        browser.move_slider(page, "Home", 0)
        back = browser.settled_canvas(page)
        assert changed_share(same, back) < moved / 2, "step 0 again looks like step 0"
    finally:
        stop_cli(proc)


@pytest.mark.browser
def test_videos_play_in_a_browser_video_element(results, chromium, tmp_path, renderer):
    from cirn_mj.viewer.video import write_failure_videos, write_video

    record = longest(load_records(results / "viewer-mini" / "oracle"))
    path, codec = write_video(record, tmp_path / "episode.mp4", renderer=renderer)
    capture = cv2.VideoCapture(str(path))
    assert int(capture.get(cv2.CAP_PROP_FRAME_COUNT)) == record.steps + 1
    assert (capture.get(cv2.CAP_PROP_FRAME_WIDTH), capture.get(cv2.CAP_PROP_FRAME_HEIGHT)) == (1200, 664)
    capture.release()
    (tmp_path / "page.html").write_text("<video id='v' src='episode.mp4' muted></video>")
    page = chromium.new_page()
    try:
        page.goto((tmp_path / "page.html").as_uri())
        page.wait_for_function("document.getElementById('v').readyState >= 2", timeout=15000)
        width, duration = page.evaluate("[document.getElementById('v').videoWidth, document.getElementById('v').duration]")
        assert width == 1200 and duration > 0, codec
    finally:
        page.close()
    failures = [r for r in load_records(results / "viewer-mini" / "random") if not r.success]
    paths = write_failure_videos(failures[:1] + [record], tmp_path / "failures")
    assert [p.name for p in paths] == [f"viewer-mini_random_{failures[0].id}.mp4"]


def test_a_scene_exports_as_a_room_recording(tmp_path, capsys):
    out = tmp_path / "room.viser"
    assert main(["view", "bathroom_test_00", "--export", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out
    data = out.read_bytes()
    assert len(data) > 10_000 and not list(tmp_path.glob(".room*")), "one whole file"


@pytest.mark.browser
def test_a_viser_export_replays_in_the_static_client(results, chromium, tmp_path):
    from cirn_mj.viewer.export import RECORDING_NAME

    oracle = results / "viewer-mini" / "oracle"
    record = longest(load_records(oracle))
    out = tmp_path / "episode.viser"
    assert main(["view", str(oracle), "--episode", record.id, "--export", str(out)]) == 0
    assert out.stat().st_size > 10_000
    proc, url = start_cli("view", str(out), "--port", str(free_port()))
    try:
        assert url.endswith(f"playbackPath={RECORDING_NAME}")
        page = chromium.new_page()
        try:
            page.goto(url + "&fixedDpr=1")
            # Without the side panel the opening view leaves more margin around the room.
            image = browser.wait_for_scene(page, min_coverage=0.08)
            assert browser.scene_coverage(image) > 0.08
        finally:
            page.close()
    finally:
        stop_cli(proc)
