"""Evaluation: metrics on hand-computed cases, suites and their hashed episode files, the
runner CLI (resume after SIGKILL, online = cached, local = Ray), the report, bad input."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.evaluate import EvalRequest, evaluate
from cirn_mj.eval.metrics import bootstrap_ci, compute_metrics
from cirn_mj.tasks import GROUPS, all_suites, load_suite
from cirn_mj.tasks.suite import SUITES_DIR
from cirn_mj.spec.taxonomy import SPLITS, TARGETS

from conftest import SCENES, run_cli, write_small_suite

SCENE_LIST = sorted(SCENES.values())
SLOW_AGENT = '''
import time
class Slow:
    def reset(self, task):
        self.n = 0
    def act(self, obs):
        time.sleep(0.002)
        self.n += 1
        return 1 if self.n < 12 else 5
'''


def rec(success, L, P, d=0):
    return {"success": success, "L": L, "P": P, "distance_to_goal": d}


# --- metrics ------------------------------------------------------------------------------------

def test_metrics_by_hand():
    results = [rec(True, 1, 1), rec(True, 5, 10, 0), rec(False, 7, 100, 4), rec(True, 6, 3)]
    m = compute_metrics(results)
    assert m["L>=1"]["n"] == 4 and m["L>=5"]["n"] == 3
    assert m["L>=1"]["SR"] == 75.0
    # SPL: 1/1, 5/10, 0, 6/max(3, 6) -> (1 + 0.5 + 0 + 1) / 4
    assert m["L>=1"]["SPL"] == pytest.approx(62.5)
    assert m["L>=5"]["SR"] == pytest.approx(66.67, abs=0.01)
    assert m["L>=5"]["SPL"] == pytest.approx(50.0)
    assert m["mean_length"] == pytest.approx(28.5) and m["mean_distance_to_goal"] == 1.0


def test_bootstrap_interval_is_seeded_and_brackets_the_mean():
    values = np.array([1.0] * 30 + [0.0] * 70)
    a, b = bootstrap_ci(values), bootstrap_ci(values)
    assert a == b and a[0] < 0.3 < a[1] and a[1] - a[0] < 0.25
    assert bootstrap_ci(np.ones(10)) == [1.0, 1.0]


# --- suites ---------------------------------------------------------------------------------------

def test_the_six_suites_follow_the_class_splits():
    suites = {s.name: s for s in all_suites()}
    assert set(suites) == {"zs-18-4", "zs-14-8", "cross-kitchen-bedroom", "cross-kitchen-living_room",
                           "cross-living_room-bathroom", "cross-living_room-kitchen"}
    zs = suites["zs-18-4"]
    assert zs.split is SPLITS["18/4"] and set(zs.unseen) == {"Toaster", "Laptop", "Pillow", "ToiletPaper"}
    assert len(zs.scenes("train")) == 80 and len(zs.scenes("val")) == 20 and len(zs.group_scenes("test_class")) == 40
    cross = suites["cross-kitchen-bedroom"]
    assert cross.targets("test_class") == {"bedroom": TARGETS["bedroom"]}, "all bedroom targets"
    assert cross.seen == {"kitchen": TARGETS["kitchen"]} and cross.scenes("train")[0].startswith("kitchen_train")
    assert suites["zs-14-8"].eval_steps["living_room"] == 200 and zs.train_steps == 30
    for s in suites.values():
        for g in GROUPS:
            episodes = s.episodes(g)  # sha256 checked
            rooms = s.test_room_types if g == "test_class" else s.train_room_types
            assert len(episodes) == 250 * len(rooms)
            allowed = {c for cs in s.targets(g).values() for c in cs}
            assert {e.target for e in episodes} <= allowed
            split = "test" if g != "val" else "val"
            assert all(f"_{split}_" in e.scene for e in episodes)
        assert s.paper["cirn"]["test_class"]["L>=1"]["SR"] > 0
    # the paper's start rule: some episodes begin with the target in view
    lengths = [e.optimal_length for e in zs.episodes("test_class")]
    assert min(lengths) == 1 and 0.02 < np.mean(np.array(lengths) == 1) < 0.3


def test_a_tampered_episode_file_is_refused(tmp_path):
    suite = load_suite("zs-18-4")
    path = tmp_path / "zs-18-4.toml"
    text = suite.path.read_text().replace('file = "episodes/', f'file = "{SUITES_DIR}/episodes/')
    path.write_text(text)
    copy = load_suite(path)
    assert len(copy.episodes("val")) == 1000
    tampered = tmp_path / "val.json.gz"
    data = bytearray(copy.dataset("val").path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    tampered.write_bytes(bytes(data))
    path.write_text(text.replace(str(copy.dataset("val").path), str(tampered)))
    with pytest.raises(CirnError, match="has sha256 .* but suite 'zs-18-4' records"):
        load_suite(path).episodes("val")


@pytest.mark.parametrize("edit, message", [
    (("split = \"18/4\"", "split = \"17/5\""), "unknown class split '17/5'"),
    (("seed = 1000", "seed = -1"), "seed must be a non-negative integer"),
    (("start_rule = \"paper\"", "start_rule = \"anywhere\""), "unknown start rule 'anywhere'"),
    (("episodes_per_room = 250", "episodes_per_room = 250\ncolour = 1"), "unknown key 'colour'"),
    (("episodes_per_room = 250", "episodes_per_room = 250\neval_steps = { default = 50 }"),
     "'eval_steps' is not a suite setting; episode lengths are a rule of the task"),
    (("test = \"test\"", "test = \"val\""), "must not be the train or val scenes"),
])
def test_malformed_suite_files(edit, message, tmp_path):
    path = tmp_path / "zs-18-4.toml"
    path.write_text((SUITES_DIR / "zs-18-4.toml").read_text().replace(*edit))
    with pytest.raises(CirnError, match=message):
        load_suite(path)


# --- a small suite on the four cached test scenes ---------------------------------------------------

@pytest.fixture(scope="module")
def mini(tmp_path_factory, scene_cache):
    """A copy of zs-18-4 whose committed episodes lie on the four scenes the tests cache."""
    for name in SCENE_LIST:
        scene_cache(name)
    return write_small_suite(tmp_path_factory.mktemp("suite"), "mini", per_group=12)


def cli_process(*args: str, **kw) -> subprocess.CompletedProcess:
    """`cirn-mj ARGS` in a process of its own (for runs that are killed and resumed)."""
    return subprocess.run([sys.executable, "-m", "cirn_mj.cli", *args], capture_output=True, text=True, **kw)


def records(folder: Path) -> dict[str, dict]:
    rows = [json.loads(x) for x in (folder / "episodes.jsonl").read_text().splitlines()]
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids)), "no episode twice"
    return {r["id"]: r for r in rows}


def test_eval_writes_metrics_episodes_and_table(mini, tmp_path):
    m = evaluate(EvalRequest(suite=str(mini), agent="oracle"), out=tmp_path, progress=False)
    folder = tmp_path / "mini" / "oracle"
    saved = json.loads((folder / "metrics.json").read_text())
    assert saved["privileged"] is True and saved["suite"] == "mini"
    for group in ("test_class", "train_class"):
        assert saved[group]["L>=1"]["SR"] == 100.0 and saved[group]["L>=1"]["SPL"] == 100.0
    assert len(records(folder)) == m["test_class"]["L>=1"]["n"] + m["train_class"]["L>=1"]["n"]
    table = (folder / "table.md").read_text()
    assert "| oracle (privileged) | ours | 100.0" in table and "| CIRN | paper | 66.9" in table


def test_eval_resumes_after_sigkill_without_losing_or_repeating(mini, tmp_path):
    agent = tmp_path / "slow.py"
    agent.write_text(SLOW_AGENT)
    args = ["eval", "--suite", str(mini), "--agent", f"{agent}:Slow", "--out", str(tmp_path / "r")]
    whole = cli_process(*args[:-1], str(tmp_path / "whole"))
    assert whole.returncode == 0, whole.stderr
    proc = subprocess.Popen([sys.executable, "-m", "cirn_mj.cli", *args],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = tmp_path / "r" / "mini" / "Slow" / "episodes.jsonl"
    deadline = time.time() + 120
    while time.time() < deadline and (not out.exists() or out.read_bytes().count(b"\n") < 4):
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    partial = out.read_bytes().count(b"\n")
    assert 4 <= partial < 24
    with open(out, "ab") as f:  # a torn last line, as a kill mid-write leaves
        f.write(b'{"id": "test_cl')
    again = cli_process(*args)
    assert again.returncode == 0, again.stderr
    assert records(tmp_path / "r" / "mini" / "Slow") == records(tmp_path / "whole" / "mini" / "Slow")


def test_online_and_cached_give_the_same_results(mini, tmp_path):
    kw = dict(suite=str(mini), agent="agents/example_agent.py:TurnAndLookAgent", episodes=2)
    cached = evaluate(EvalRequest(**kw), out=tmp_path / "c", progress=False)
    online = evaluate(EvalRequest(mode="online", **kw), out=tmp_path / "o", progress=False)
    a = records(tmp_path / "c" / "mini" / "TurnAndLookAgent")
    b = records(tmp_path / "o" / "mini" / "TurnAndLookAgent")
    assert a == b and len(a) >= 10
    assert cached["test_class"] == online["test_class"] and cached["train_class"] == online["train_class"]


@pytest.mark.ray
def test_ray_backend_gives_the_local_metrics(mini, tmp_path):
    pytest.importorskip("ray", reason="the ray extra is not installed")
    kw = dict(suite=str(mini), agent="random")
    local = evaluate(EvalRequest(**kw), out=tmp_path / "l", progress=False)
    remote = evaluate(EvalRequest(backend="ray", workers=2, **kw), out=tmp_path / "r", progress=False)
    assert records(tmp_path / "l" / "mini" / "random") == records(tmp_path / "r" / "mini" / "random")
    assert local["test_class"] == remote["test_class"]


def test_report_puts_ours_beside_the_paper(mini, tmp_path):
    from cirn_mj.eval.report import write_report

    for agent in ("random", "oracle"):
        evaluate(EvalRequest(suite=str(mini), agent=agent, episodes=1), out=tmp_path / "res", progress=False)
    # the report looks suites up by name: give it a real suite's folder name
    (tmp_path / "res" / "mini").rename(tmp_path / "res" / "zs-18-4")
    md, png = write_report(tmp_path / "res", tmp_path / "REPORT.md")
    text = md.read_text()
    assert "## zs-18-4" in text and "| random | ours |" in text and "|  | paper | 10.8 |" in text
    assert "cirn-mj eval --suite" in text and png.stat().st_size > 10_000
    # the summary row: ours with the paper's in parentheses, oracle (no paper number) bare
    from cirn_mj.eval.report import load_results, suites_of, summary_table

    results = load_results(tmp_path / "res")
    row = summary_table(results, suites_of(results)).splitlines()[2]
    random_sr = results["zs-18-4"]["random"]["test_class"]["L>=1"]["SR"]
    assert row.startswith("| `zs-18-4` | 1 | ") and f"{random_sr:.1f} (10.8)" in row
    assert row in text


def test_benchmark_runs_every_agent_and_skips_missing_checkpoints(mini, tmp_path, capsys):
    from cirn_mj.eval.benchmark import run_benchmark

    results = run_benchmark(out=tmp_path / "res", agents=("random", "oracle", "frontier", "cirn"),
                            suites=[str(mini)], episodes=2, report=tmp_path / "REPORT.md")
    printed = capsys.readouterr().out
    assert set(results) == {("mini", "random"), ("mini", "oracle"), ("mini", "frontier")}
    # frontier sees pixels: it ran online, the others cached
    assert results[("mini", "frontier")]["mode"] == "online" and results[("mini", "random")]["mode"] == "cached"
    assert results[("mini", "frontier")]["test_class"]["L>=1"]["SR"] > results[("mini", "random")]["test_class"]["L>=1"]["SR"]
    assert results[("mini", "oracle")]["test_class"]["L>=1"]["SR"] == 100.0
    assert "not run, no shipped checkpoint yet" in printed and "cirn on mini" in printed
    assert "| oracle (privileged) | ours |" in printed and (tmp_path / "REPORT.md").is_file()


@pytest.mark.parametrize("args, message", [
    (["--suite", "zs-99", "--agent", "random"], "unknown suite 'zs-99'; allowed: cross-kitchen-bedroom"),
    (["--suite", "zs-18-4", "--agent", "random", "--episodes", "0"], "--episodes must be a positive"),
    (["--suite", "zs-18-4", "--agent", "nobody"], "unknown agent 'nobody'"),
    (["--suite", "zs-18-4", "--agent", "random", "--mode", "fast"], "unknown mode 'fast'"),
    (["--suite", "zs-18-4", "--agent", "cirn", "--checkpoint", "/no/such.pt"], "does not exist"),
    pytest.param(["--suite", "zs-18-4", "--agent", "random", "--backend", "ray", "--address", "127.0.0.1:1"],
                 "cannot connect to Ray at '127.0.0.1:1'", marks=pytest.mark.ray),
])
def test_bad_eval_input(args, message, tmp_path, capsys):
    args = ["eval", *args, "--episodes" if "--episodes" not in args else "--group",
            "1" if "--episodes" not in args else "both", "--out", str(tmp_path / "r")]
    if "ray" in args:  # Ray's client leaves state behind in a process: give it one of its own
        pytest.importorskip("ray", reason="the ray extra is not installed")
        result = cli_process(*args, timeout=300)
    else:
        result = run_cli(capsys, *args)
    assert result.returncode == 2, result.stderr[-2000:]
    lines = [x for x in result.stderr.splitlines() if x.startswith("cirn-mj: error:")]
    assert len(lines) == 1 and message in lines[0], result.stderr[-2000:]


def test_a_folder_of_another_run_is_not_resumed(mini, tmp_path):
    evaluate(EvalRequest(suite=str(mini), agent="random", episodes=1), out=tmp_path, progress=False)
    with pytest.raises(CirnError, match="holds a run with other settings .*episodes_per_room"):
        evaluate(EvalRequest(suite=str(mini), agent="random", episodes=2), out=tmp_path, progress=False)
    evaluate(EvalRequest(suite=str(mini), agent="random", episodes=2, fresh=True), out=tmp_path, progress=False)


def test_a_corrupt_cache_is_rebuilt_with_a_warning(tmp_path, monkeypatch):
    from cirn_mj.nav.navcache import build_scene_cache, load_scene_cache, save_scene_cache

    monkeypatch.setenv("CIRN_MJ_CACHE", str(tmp_path))
    name = SCENES["bathroom"]
    built = build_scene_cache(name)
    path = save_scene_cache(built, tmp_path)
    good = path.read_bytes()
    path.write_bytes(good[: len(good) // 2])
    with pytest.warns(UserWarning, match="is corrupt .*rebuilding it"):
        cache = load_scene_cache(name, tmp_path)
    np.testing.assert_array_equal(cache.det_instance, built.det_instance)
    np.testing.assert_array_equal(load_scene_cache(name, tmp_path, build=False).graph.next_state,
                                  built.graph.next_state)
    path.write_bytes(b"junk")
    with pytest.raises(CirnError, match="is corrupt"):
        load_scene_cache(name, tmp_path, build=False)
