"""`cirn-mj robustness`: both sweeps run as `cirn-mj eval` runs, the summary says what each
agent scored under each condition, and the report gains its section and plot."""

from __future__ import annotations

import json

import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.eval import robustness
from cirn_mj.eval.robustness import MOTION_SWEEP, PERCEPTION_SWEEP, load_summaries, run_robustness

from conftest import SCENES, run_cli, write_small_suite


@pytest.fixture(scope="module")
def summary(tmp_path_factory, scene_cache):
    for name in SCENES.values():
        scene_cache(name)
    root = tmp_path_factory.mktemp("robustness")
    suite = write_small_suite(root / "suite", "mini-robust", per_group=6)
    out = root / "results"
    # The extra-seed sweep's path, with approach standing in for a seeded agent: its "seed 1"
    # is the same deterministic agent, so its figures must equal the shipped row's.
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(robustness, "seed_checkpoints",
                      lambda v, suite: [(1, None)] if v.label == "approach" else [])
        return run_robustness(str(suite), agents=["approach", "oracle"], out=out, workers=1,
                              motion_episodes=1, progress=False), out


def test_both_sweeps_give_every_agent_every_condition(summary):
    result, out = summary
    seeded = [r for r in result["rows"] if "seed" in r]
    rows = [r for r in result["rows"] if "seed" not in r]
    assert len(rows) == 2 * (len(PERCEPTION_SWEEP) + len(MOTION_SWEEP)) * 2
    sr = {(r["axis"], r["condition"], r["agent"], r["group"]): r for r in rows}
    # the extra seed: the perception sweep only, into a folder of its own
    assert result["extra_seeds"] == {"approach": [1]}
    assert sorted((r["condition"], r["group"]) for r in seeded) == sorted(
        (c, g) for c in PERCEPTION_SWEEP for g in ("test_class", "train_class"))
    for r in seeded:
        shipped = sr[("perception", r["condition"], "approach", r["group"])]
        assert (r["SR"], r["SPL"], r["n"]) == (shipped["SR"], shipped["SPL"], shipped["n"])
    assert (out / "robustness" / "approach-seed1" / "perception").is_dir()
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
    section = text.split("### mini-robust")[1]
    assert "| approach |" in section
    assert "the perception sweep over training seeds" in section
    assert "| approach | 2 | " in section and " ± 0.0 / " in section  # two equal "seeds"
    assert (tmp_path / "robustness.png").stat().st_size > 10_000
    # The sweep's own runs (42 of them) stay out of the shipped tables: only the plain run.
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


def _fake_checkpoint(path, run_budget=None, **config):
    from cirn_mj.agents.learned import save_checkpoint

    base = {"agent": "cirn", "suite": "zs-18-4", "episodes": 900000, "seed": 0, "lr": 3e-4,
            "threads": 0, "train_scenes": None}
    training = {"config": {**base, **config}} | ({"run_budget": run_budget} if run_budget else {})
    save_checkpoint(path, {"agent": "cirn", "suite": "zs-18-4", "weights": {}, "training": training})
    return path


def test_extra_seeds_are_the_shipped_config_but_the_seed(tmp_path):
    """`seed_checkpoints` takes a checkpoint as another seed of the shipped model only when its
    training config differs from the shipped one's in the seed (and thread count) alone."""
    from cirn_mj.eval.robustness import Variant, seed_checkpoints

    seeds = tmp_path / "seeds"
    seeds.mkdir()
    shipped = _fake_checkpoint(tmp_path / "cirn-zs-18-4.pt")
    _fake_checkpoint(seeds / "cirn-zs-18-4-seed2.pt", seed=2, threads=1, scene_set=None)
    _fake_checkpoint(seeds / "cirn-zs-18-4-seed1.pt", seed=1, perception="gt")
    _fake_checkpoint(seeds / "cirn-zs-18-4-p1k-seed1.pt", seed=1, scene_set="procedural-1k")
    _fake_checkpoint(seeds / "cirn-zs-18-4-noisy3-seed1.pt", seed=1, perception="noisy:3")
    _fake_checkpoint(seeds / "cirn-zs-18-4-lr-seed3.pt", seed=3, lr=1e-3)
    _fake_checkpoint(seeds / "cirn-zs-18-4-again.pt", seed=0)  # the shipped seed itself
    # seed 1 carried on to a longer budget, its kept checkpoint from the first 900k episodes
    _fake_checkpoint(seeds / "cirn-zs-18-4-seed1-2700k.pt", seed=1, run_budget=2_700_000)
    clean = Variant("cirn", "cirn", str(shipped))
    expected = [(1, seeds / "cirn-zs-18-4-seed1.pt"), (2, seeds / "cirn-zs-18-4-seed2.pt")]
    assert seed_checkpoints(clean, "zs-18-4", seeds) == expected
    # a shipped run that records fields its older seeds predate (at their defaults) keeps them
    newer = Variant("cirn", "cirn", str(_fake_checkpoint(tmp_path / "newer.pt", perception="gt",
                                                         scene_set=None, val_scenes=None)))
    assert seed_checkpoints(newer, "zs-18-4", seeds) == expected
    noisy = Variant("cirn-noisy3", "cirn", str(_fake_checkpoint(tmp_path / "n.pt", perception="noisy:3")))
    assert seed_checkpoints(noisy, "zs-18-4", seeds) == [(1, seeds / "cirn-zs-18-4-noisy3-seed1.pt")]
    assert seed_checkpoints(Variant("ssnet", "ssnet", str(shipped)), "zs-18-4", seeds) == []
    _fake_checkpoint(seeds / "cirn-zs-18-4-seed1-copy.pt", seed=1)
    with pytest.raises(CirnError, match="both training seed 1 of cirn on zs-18-4; remove one"):
        seed_checkpoints(clean, "zs-18-4", seeds)


def test_seed_spread_table():
    from cirn_mj.eval.robustness import seeds_table

    rows = [{"axis": "perception", "condition": c, "agent": "cirn", "group": "test_class",
             "SR": sr + k, "SPL": 20.0, **({} if seed is None else {"seed": seed})}
            for k, c in enumerate(PERCEPTION_SWEEP) for seed, sr in ((None, 60.0), (1, 70.0), (2, 80.0))]
    summary = {"agents": ["random", "cirn"], "rows": rows, "extra_seeds": {"cirn": [1, 2]}}
    table = seeds_table(summary)
    assert table.splitlines()[2].startswith("| cirn | 3 | 70.0 ± 10.0 / 20.0 ± 0.0 | 71.0 ± 10.0 / ")
    assert "random" not in table  # swept from one checkpoint only
    assert seeds_table({**summary, "extra_seeds": {}}) == ""
    assert robustness._value(rows, "perception", "gt", "cirn", "test_class") == 60.0  # the shipped row
