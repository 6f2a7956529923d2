"""`cirn-mj robustness`: both sweeps run as `cirn-mj eval` runs, the summary says what each
agent scored under each condition, and the report gains its section and plot."""

from __future__ import annotations

import json

import pytest

from cirn_mj.eval.robustness import MOTION_SWEEP, PERCEPTION_SWEEP, load_summaries, run_robustness

from conftest import SCENES, run_cli, write_small_suite


@pytest.fixture(scope="module")
def summary(tmp_path_factory, scene_cache):
    for name in SCENES.values():
        scene_cache(name)
    root = tmp_path_factory.mktemp("robustness")
    suite = write_small_suite(root / "suite", "mini-robust", per_group=6)
    out = root / "results"
    return run_robustness(str(suite), agents=["approach", "oracle"], out=out, workers=1,
                          motion_episodes=1, progress=False), out


def test_both_sweeps_give_every_agent_every_condition(summary):
    result, out = summary
    rows = result["rows"]
    assert len(rows) == 2 * (len(PERCEPTION_SWEEP) + len(MOTION_SWEEP)) * 2
    sr = {(r["axis"], r["condition"], r["agent"], r["group"]): r for r in rows}
    for condition in PERCEPTION_SWEEP:  # success is judged on the truth: the oracle never misses
        assert sr[("perception", condition, "oracle", "test_class")]["SR"] == 100.0
    for motion in MOTION_SWEEP:  # and replans its way under noisy and physics motion
        assert sr[("motion", motion, "oracle", "train_class")]["SR"] >= 50.0
        assert sr[("motion", motion, "oracle", "train_class")]["SPL_geo"] is not None
    # An agent that follows boxes sees the noise: its episodes change.
    clean = [sr[("perception", "gt", "approach", g)] for g in ("test_class", "train_class")]
    noisy = [sr[("perception", "noisy:5", "approach", g)] for g in ("test_class", "train_class")]
    assert [(r["SR"], r["SPL"]) for r in clean] != [(r["SR"], r["SPL"]) for r in noisy]
    assert sr[("motion", "grid", "oracle", "test_class")]["n"] == 4  # one per room type
    assert load_summaries(out)[0]["suite"] == "mini-robust"
    physics = out / "robustness" / "oracle" / "motion-1-per-room" / "motion-physics" / "mini-robust" / "oracle"
    records = [json.loads(line) for line in (physics / "episodes.jsonl").read_text().splitlines()]
    assert all(len(r["poses"]) == len(r["states"]) for r in records)


def test_the_report_gains_the_robustness_section(summary, tmp_path):
    from cirn_mj.eval.report import write_report

    _, out = summary
    # The report needs the shipped tables' runs too: one plain evaluation beside the sweep.
    from cirn_mj.eval.evaluate import EvalRequest, evaluate

    evaluate(EvalRequest(suite=str(out.parent / "suite" / "mini-robust.toml"), agent="approach"),
             out=out, progress=False)
    md, _ = write_report(out, tmp_path / "REPORT.md")
    text = md.read_text()
    assert "## Robustness: noisy perception and physical motion" in text
    assert "| approach |" in text.split("### mini-robust")[1]
    assert (tmp_path / "robustness.png").stat().st_size > 10_000
    # The sweep's own runs (36 of them) stay out of the shipped tables: only the plain run.
    from cirn_mj.eval.report import load_runs

    assert [(r.suite, r.agent, r.depth) for r in load_runs(out)] == [("mini-robust", "approach", 3)]


@pytest.mark.parametrize("args, message", [
    (["--suite", "zs-18-4", "--motion-episodes", "0"], "--motion-episodes must be a positive number"),
    (["--suite", "zs-14-8", "--agents", "cirn-noisy3"], "no noise-aware CIRN is shipped for suite 'zs-14-8'"),
    (["--suite", "zs-18-4", "--agents", "nobody"], "unknown agent 'nobody'"),
])
def test_bad_robustness_input(args, message, capsys, tmp_path):
    result = run_cli(capsys, "robustness", *args, "--out", str(tmp_path / "r"))
    assert result.returncode == 2 and message in result.stderr, result.stderr
    assert not (tmp_path / "r").exists()
