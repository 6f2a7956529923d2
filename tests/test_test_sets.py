"""Suites on another scene set's test rooms (`Suite.for_test_set`), their committed datasets,
and the resumable training queue's file."""

from __future__ import annotations

import shutil

import pytest

from cirn_mj.errors import CirnError
from cirn_mj.tasks import load_suite
from cirn_mj.tasks.suite import Dataset, _write_datasets


def test_a_suite_on_test_400_draws_its_groups_on_that_sets_test_rooms():
    suite = load_suite("zs-18-4")
    big = suite.for_test_set("test-400")
    assert big.test_set == "test-400" and suite.test_set == "canonical"
    assert big.for_test_set(None) is big and suite.for_test_set("canonical") is suite
    assert len(big.group_scenes("test_class")) == 400
    assert all("_t400_test_" in n for n in big.group_scenes("train_class"))
    assert big.scenes("train") == suite.scenes("train")  # training never moves
    assert big.test_episodes_per_room == 1000 and suite.test_episodes_per_room == 250
    with pytest.raises(CirnError, match="drawn on the suite's own rooms"):
        big.dataset("val")
    cross = load_suite("cross-kitchen-bedroom").for_test_set("test-400")
    assert {n.split("_t400")[0] for n in cross.group_scenes("test_class")} == {"bedroom"}


def test_an_unknown_test_set_is_refused_naming_the_known_ones():
    with pytest.raises(CirnError, match="unknown scene set .test-40.; allowed: canonical"):
        load_suite("zs-18-4").for_test_set("test-40")


def test_test_set_datasets_round_trip_through_the_suite_file(tmp_path):
    src = load_suite("zs-18-4")
    path = tmp_path / "zs-18-4.toml"
    shutil.copy(src.path, path)
    suite = load_suite(path)
    made = {g: Dataset(g, tmp_path / "episodes" / "zs-18-4" / "test-400" / f"{g}.json.gz", "ab" * 32)
            for g in ("test_class", "train_class")}
    _write_datasets(path, suite.datasets, {"test-400": made})
    again = load_suite(path)
    assert {g: d.sha256 for g, d in again.datasets.items()} == {g: d.sha256 for g, d in src.datasets.items()}
    assert again.test_datasets["test-400"]["train_class"].path == made["train_class"].path
    with pytest.raises(CirnError, match="episode file .* does not exist"):
        again.for_test_set("test-400").episodes("test_class")


def test_queue_files_are_checked_before_any_run(tmp_path):
    from pathlib import Path

    from cirn_mj.eval.train_queue import read_queue

    for name in ("seeds", "scaling"):
        runs = read_queue(Path(__file__).parent.parent / "eval" / "queues" / f"{name}.toml")
        assert len({r["name"] for r in runs}) == len(runs)
    bad = tmp_path / "q.toml"
    bad.write_text('[[run]]\nname = "a"\nagent = "cirn"\nsuite = "zs-18-4"\nlr = -1.0\n')
    with pytest.raises(CirnError, match="learning rate must be positive"):
        read_queue(bad)
    bad.write_text('[[run]]\nname = "a"\nagent = "cirn"\nsuite = "zs-18-4"\nscene_set = "p5k"\n')
    with pytest.raises(CirnError, match="unknown scene set 'p5k'"):
        read_queue(bad)
    bad.write_text('[[run]]\nagent = "cirn"\nsuite = "zs-18-4"\n')
    with pytest.raises(CirnError, match="unique name"):
        read_queue(bad)


def test_eval_runs_refuses_a_run_that_has_not_finished(tmp_path, capsys):
    from conftest import run_cli

    run = tmp_path / "cirn-zs-18-4-seed1"
    run.mkdir()
    result = run_cli(capsys, "eval-runs", str(run))
    assert result.returncode == 2 and "is not a training run folder (no config.json)" in result.stderr
    (run / "config.json").write_text('{"agent": "cirn", "suite": "zs-18-4"}')
    (run / "last.pt").write_bytes(b"")
    result = run_cli(capsys, "eval-runs", str(run))
    assert result.returncode == 2 and "has not finished (no done.json or best.pt)" in result.stderr
