"""The command line as a user runs it: outputs on success, one clear sentence and exit 2 on bad input."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

from cirn_mj.cli import main

from conftest import run_cli

SCENES = Path(__file__).resolve().parents[1] / "scenes_xml"


def test_generate_writes_a_loadable_scene(tmp_path):
    out = tmp_path / "new"
    assert main(["generate", "--room-type", "kitchen", "--seed", "7", "--out", str(out)]) == 0
    manifest = json.loads((out / "kitchen_seed7.json").read_text())
    assert manifest["seed"] == 7 and manifest["room_type"] == "kitchen"
    assert (out / "meshes" / "mug_handle.obj").is_file()
    import mujoco
    mujoco.MjModel.from_xml_path(str(out / "kitchen_seed7.xml"))


@pytest.mark.parametrize("args, message", [
    (["generate", "--room-type", "garage", "--seed", "1"], "unknown room type 'garage'; allowed: kitchen"),
    (["generate", "--room-type", "kitchen", "--seed", "-2"], "seed must be a non-negative integer, got -2"),
    (["render", "no_such_scene", "--pose", "1", "1", "0", "0"], "no_such_scene"),
    (["render", "kitchen_test_00", "--pose", "1", "1", "0", "45"], "horizon 45 is not allowed"),
    (["render", "kitchen_test_00", "--pose", "-5", "1", "0", "0"], "outside the room"),
    (["bench", "physics"], "unknown benchmark 'physics'; allowed: render"),
])
def test_bad_input_is_one_sentence_and_exit_2(args, message, tmp_path, capsys):
    out = tmp_path / "out"
    result = run_cli(capsys, *args, "--out", str(out)) if args[0] != "bench" else run_cli(capsys, *args)
    assert result.returncode == 2, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.startswith("cirn-mj: error:")]
    assert len(lines) == 1 and message in lines[0], result.stderr
    assert "Traceback" not in result.stderr
    assert not out.exists() or not any(out.iterdir()), "nothing half-written"


def test_render_of_a_malformed_scene_names_the_file(tmp_path, capsys):
    bad = tmp_path / "broken.xml"
    bad.write_text("<mujoco><worldbody><geom type='box'/></worldbody")  # not even XML
    shutil.copy(SCENES / "kitchen_test_00.json", tmp_path / "broken.json")
    result = run_cli(capsys, "render", str(bad), "--pose", "1", "1", "0", "0", "--out", str(tmp_path / "o"))
    assert result.returncode == 2 and "broken.xml" in result.stderr
    assert not (tmp_path / "o").exists()


def test_render_without_manifest(tmp_path, capsys):
    shutil.copy(SCENES / "kitchen_test_00.xml", tmp_path / "lonely.xml")
    result = run_cli(capsys, "render", str(tmp_path / "lonely.xml"), "--pose", "1", "1", "0", "0")
    assert result.returncode == 2 and "lonely.json" in result.stderr


def test_render_saves_three_pictures(tmp_path):
    assert main(["render", "bedroom_test_01", "--pose", "1.5", "1.5", "90", "30",
                 "--out", str(tmp_path), "--size", "120"]) == 0
    for name in ("rgb.png", "segmentation.png", "boxes.png"):
        image = cv2.imread(str(tmp_path / name))
        assert image is not None and image.shape == (120, 120, 3)
        assert image.std() > 5, f"{name} is blank"
    assert not (cv2.imread(str(tmp_path / "rgb.png")) == cv2.imread(str(tmp_path / "boxes.png"))).all()


def test_contact_sheet_has_a_row_per_room_type(tmp_path):
    out = tmp_path / "sheet.png"
    assert main(["contact-sheet", "--out", str(out), "--per-room", "2", "--size", "96"]) == 0
    image = cv2.imread(str(out))
    assert image.shape == (4 * 96, 2 * 96, 3)


@pytest.mark.parametrize("args, message", [
    (["build-cache", "no_such_scene"], "no_such_scene"),
    (["episodes", "stats", "--room-type", "garage"], "unknown room type 'garage'"),
    (["episodes", "juggle"], "unknown episodes action 'juggle'; allowed: sample, stats, show"),
    (["episodes", "show", "--file", "missing.json.gz"], "does not exist"),
    (["bench", "physics"], "allowed: render, env"),
])
def test_navigation_commands_bad_input(args, message, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path / "cache"))
    result = run_cli(capsys, *args)
    assert result.returncode == 2 and message in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


def test_episodes_sample_and_show(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "eps.json.gz"
    result = run_cli(capsys, "episodes", "sample", "--scenes", "bathroom_test_02", "--count", "7",
                     "--seed", "3", "--out", str(out))
    assert result.returncode == 0, result.stderr
    from cirn_mj.nav.episodes import load_episodes
    episodes = load_episodes(out)
    assert len(episodes) == 7 and {e.scene for e in episodes} == {"bathroom_test_02"}
    shown = run_cli(capsys, "episodes", "show", "--file", str(out), "--count", "3")
    assert shown.returncode == 0 and len(shown.stdout.strip().splitlines()) == 3


def test_suites_lists_the_six_with_their_counts(capsys):
    result = run_cli(capsys, "suites")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == 7 and lines[0].startswith("suite")
    zs = next(x for x in lines if x.startswith("zs-18-4"))
    assert zs.split()[1:6] == ["1", "4", "18", "4", "80/20/40"] and zs.endswith("1000 / 1000 / 1000")


def test_train_flags_default_to_the_train_config():
    from cirn_mj.cli import build_parser
    from cirn_mj.cli.training import CONFIG_FLAGS
    from cirn_mj.train.config import TrainConfig, defaults

    parser = build_parser()
    args = parser.parse_args(["train", "--agent", "cirn", "--suite", "zs-18-4"])
    assert {k: getattr(args, k) for k in CONFIG_FLAGS} == {k: defaults()[k] for k in CONFIG_FLAGS}
    assert TrainConfig(agent="cirn", suite="zs-18-4", **{k: getattr(args, k) for k in CONFIG_FLAGS}) \
        == TrainConfig(agent="cirn", suite="zs-18-4")
    args = parser.parse_args(["reproduce"])
    assert (args.episodes, args.threads) == (defaults()["episodes"], defaults()["threads"])


def test_the_parser_is_built_without_torch():
    """`cirn-mj --help` stays fast: command groups import their heavy modules when run."""
    code = ("import sys\nfrom cirn_mj.cli import build_parser\nbuild_parser()\n"
            "assert 'torch' not in sys.modules, 'torch imported'\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    # The console script's own process, as a user starts it.
    help_text = subprocess.run([sys.executable, "-m", "cirn_mj.cli", "--help"], capture_output=True,
                               text=True).stdout
    commands = ["generate", "scene-sets", "render", "contact-sheet", "bench", "build-cache", "episodes", "suites",
                "train", "curves", "checkpoints", "eval", "eval-runs", "analyse", "robustness", "report", "benchmark",
                "reproduce", "view", "video", "bench-view"]
    assert "{" + ",".join(commands) + "}" in help_text
