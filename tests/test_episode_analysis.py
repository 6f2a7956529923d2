"""`cirn-mj analyse`: behaviour numbers read from an agent's records and the scene caches."""

from __future__ import annotations

from conftest import SCENES, run_cli, write_small_suite


def test_analyse_reads_what_an_agent_did(tmp_path, capsys, scene_cache):
    from cirn_mj.eval.episode_analysis import analyse_results

    for name in SCENES.values():
        scene_cache(name)
    suite = write_small_suite(tmp_path / "suite", "mini-analyse", per_group=8)
    out = tmp_path / "results"
    for agent in ("spin", "random"):
        assert run_cli(capsys, "eval", "--suite", str(suite), "--agent", agent, "--out", str(out)).returncode == 0
    numbers = analyse_results(out, "mini-analyse", ["spin", "random"], "train_class")
    spin, random = numbers["spin"], numbers["random"]
    assert spin["episodes"] == random["episodes"] > 0
    assert spin["ended: failed Done"] == 0  # spin calls Done only in reach
    assert spin["starts in reach: Done at once"] in (None, 100.0)
    assert 20 <= spin["actions that are MoveAhead"] <= 30  # one step in four
    for agent in numbers.values():
        assert agent["SR, Done at first in-reach view"] >= agent["SR"]
        ends = agent["ended: success"] + agent["ended: failed Done"] + agent["ended: step limit"]
        assert abs(ends - 100) < 0.2 and agent["ended: success"] == agent["SR"]
    assert random["ended: failed Done"] > 0  # random calls Done anywhere
    shown = run_cli(capsys, "analyse", str(out), "--suite", "mini-analyse", "--agents", "spin", "random")
    assert shown.returncode == 0 and "| SR, Done at first in-reach view |" in shown.stdout
    missing = run_cli(capsys, "analyse", str(out), "--suite", "mini-analyse", "--agents", "cirn")
    assert missing.returncode == 2 and "no records of 'cirn'" in missing.stderr
