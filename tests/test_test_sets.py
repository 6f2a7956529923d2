"""Suites on another scene set's test rooms (`Suite.for_test_set`), their committed datasets,
and the resumable training queue's file."""

from __future__ import annotations

import json

import shutil

import pytest

from cirn_mj.core.errors import CirnError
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

    for name in ("seeds", "scaling", "robustness"):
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
    bad.write_text('[[run]]\nname = "a"\nagent = "cirn"\nsuite = "cross-kitchen-bedroom"\n'
                   'twins = { "cross-kitchen-living_room" = "b" }\n\n'
                   '[[run]]\nname = "b"\nagent = "cirn"\nsuite = "cross-kitchen-living_room"\n')
    with pytest.raises(CirnError, match="twin folder 'b' is already another run's"):
        read_queue(bad)


def test_a_run_stopped_early_is_recorded_from_its_log_and_never_evaluated(tmp_path):
    import json

    from cirn_mj.eval.runs import finished_run
    from cirn_mj.eval.train_queue import run_queue

    run = tmp_path / "runs" / "a"
    run.mkdir(parents=True)
    (run / "config.json").write_text("{}")
    (run / "best.pt").write_bytes(b"")
    rows = [{"episodes": 10, "val_SR": 16.8}, {"episodes": 20, "val_SR": 0.0}]
    (run / "log.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    queue = tmp_path / "q.toml"
    # a run with nothing logged cannot be closed, and does not hold up the queue's other runs
    queue.write_text('[[run]]\nname = "empty"\nagent = "ssnet"\nsuite = "zs-18-4"\nstopped_early = "why"\n\n'
                     '[[run]]\nname = "a"\nagent = "ssnet"\nsuite = "zs-18-4"\nstopped_early = "val SR fell to 0"\n')
    run_queue(queue, tmp_path / "runs")  # must not train: the run is closed from its log
    assert not (tmp_path / "runs" / "empty" / "done.json").exists()
    done = json.loads((run / "done.json").read_text())
    assert done["stopped_early"] == "val SR fell to 0"
    assert done["best_val_SR"] == 16.8 and done["episodes"] == 20
    with pytest.raises(CirnError, match="stopped early .*val SR fell to 0.*tuning record"):
        finished_run(run)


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


def test_eval_runs_gives_a_noise_trained_run_its_checkpoint_only(tmp_path):
    """A noise-aware model's extra seed is not evaluated into the clean tables (where it would
    pass for CIRN's clean seed of the same number); its checkpoint is written for the
    robustness sweep."""
    from cirn_mj.agents.learned import read_checkpoint, save_checkpoint
    from cirn_mj.eval.runs import evaluate_runs

    run = tmp_path / "cirn-zs-18-4-noisy3-seed1"
    run.mkdir()
    config = {"agent": "cirn", "suite": "zs-18-4", "seed": 1, "perception": "noisy:3", "episodes": 900_000}
    (run / "config.json").write_text(json.dumps(config))
    (run / "done.json").write_text("{}")
    save_checkpoint(run / "best.pt", {"agent": "cirn", "suite": "zs-18-4", "weights": {},
                                      "training": {"config": config}})
    (run / "log.jsonl").write_text('{"episodes": 1000, "wall_s": 60.0, "val_SR": 12.5}\n')
    out, seeds, curves = tmp_path / "results", tmp_path / "seeds", tmp_path / "curves"
    assert evaluate_runs([run], out=out, progress=False, checkpoints=seeds, curves=curves) == []
    # its val log goes beside the other seeds' curves (there is no curve.png to copy)
    assert sorted(p.name for p in curves.iterdir()) == ["cirn-zs-18-4-noisy3-seed1.log.jsonl"]
    assert (curves / "cirn-zs-18-4-noisy3-seed1.log.jsonl").read_text() == (run / "log.jsonl").read_text()
    from cirn_mj.eval.runs import noise_trained_message

    # all else at the defaults, as the shipped noise-aware model was trained: another seed of it
    message = noise_trained_message(run.name, config, seeds / "cirn-zs-18-4-noisy3-seed1.pt")
    assert "sweeps beside the shipped noise-aware model" in message
    # another severity is no seed of it: said, with the way to evaluate it
    other = {**config, "perception": "noisy:5"}
    save_checkpoint(seeds / "cirn-zs-18-4-noisy5.pt", {"agent": "cirn", "suite": "zs-18-4", "weights": {},
                                                     "training": {"config": other}})
    message = noise_trained_message(run.name, other, seeds / "cirn-zs-18-4-noisy5.pt")
    assert "will not sweep it" in message and "--perception noisy:5" in message
    written = read_checkpoint(seeds / "cirn-zs-18-4-noisy3-seed1.pt")
    assert written["training"]["config"]["perception"] == "noisy:3"
    assert written["training"]["run"] == run.name
    assert not out.exists()  # nothing evaluated


def test_eval_under_noisy_perception_is_deterministic_and_kept_apart(tmp_path, capsys, scene_cache):
    """`cirn-mj eval --perception noisy:3` gives the same records in a second run, other ones
    than ground truth, goes to its own folder, and a bad spec is one sentence; the batched and
    the one-by-one engines give the same noisy records."""
    import json

    from conftest import SCENES, run_cli, write_small_suite

    for name in SCENES.values():
        scene_cache(name)
    suite = write_small_suite(tmp_path / "suite", "mini-noisy", per_group=6)
    args = ["eval", "--suite", str(suite), "--agent", "approach", "--episodes", "6"]
    first = run_cli(capsys, *args, "--perception", "noisy:3", "--out", str(tmp_path / "a"))
    assert first.returncode == 0, first.stderr
    again = run_cli(capsys, *args, "--perception", "noisy:3", "--out", str(tmp_path / "b"))
    clean = run_cli(capsys, *args, "--out", str(tmp_path / "c"))
    assert again.returncode == clean.returncode == 0
    [noisy_records] = list((tmp_path / "a").glob("perception-noisy-3/*/approach/episodes.jsonl"))
    [again_records] = list((tmp_path / "b").glob("perception-noisy-3/*/approach/episodes.jsonl"))
    [clean_records] = list((tmp_path / "c").glob("*/approach/episodes.jsonl"))
    rows = lambda p: sorted(p.read_text().splitlines())  # noqa: E731
    assert rows(noisy_records) == rows(again_records)
    assert rows(noisy_records) != rows(clean_records)
    metrics = json.loads((noisy_records.parent / "metrics.json").read_text())
    assert metrics["perception"] == "noisy:3" and "--perception noisy:3" in metrics["command"]
    bad = run_cli(capsys, *args, "--perception", "noisy:7", "--out", str(tmp_path / "d"))
    assert bad.returncode == 2 and "noisy:7" in bad.stderr and "0" in bad.stderr

    from cirn_mj.agents import make_agent
    from cirn_mj.eval.runner import run_episodes, specs_for
    from cirn_mj.tasks import load_suite

    mini = load_suite(suite)
    specs = specs_for(mini.episodes("test_class")[:8], "test_class", mini.seed)
    by_engine = {}
    for engine in ("batched", "single"):
        records = run_episodes(make_agent("approach"), specs, engine=engine, perception="noisy:3",
                               max_steps=mini.eval_steps)
        by_engine[engine] = sorted(json.dumps(r.to_json(), sort_keys=True) for r in records)
    assert by_engine["batched"] == by_engine["single"]


def test_a_finished_run_is_evaluated_from_a_float16_copy_named_after_it(tmp_path):
    import shutil

    import torch

    from cirn_mj.eval.runs import finished_run, half_checkpoint
    from cirn_mj.core.paths import checkpoints_dir

    run = tmp_path / "cirn-zs-18-4-seed7"
    run.mkdir()
    shutil.copy(checkpoints_dir() / "cirn-zs-18-4.pt", run / "best.pt")
    (run / "config.json").write_text('{"agent": "cirn", "suite": "zs-18-4", "seed": 7, "episodes": 900000}')
    (run / "done.json").write_text("{}")
    (run / "log.jsonl").write_text('{"episodes": 800, "wall_s": 60.0}\n{"episodes": 900123, "wall_s": 600.5}\n')
    assert finished_run(run)["seed"] == 7
    path = half_checkpoint(run, tmp_path / "seeds")
    assert path == tmp_path / "seeds" / "cirn-zs-18-4-seed7.pt"
    record = torch.load(path, weights_only=True)
    assert record["training"]["run"] == "cirn-zs-18-4-seed7"
    # the whole run's totals, for `cirn-mj checkpoints --seeds` (the kept checkpoint is earlier)
    assert record["training"]["run_episodes"] == 900123 and record["training"]["run_wall_s"] == 600.5
    assert record["training"]["run_budget"] == 900000
    assert all(w.dtype == torch.float16 for w in record["weights"].values() if w.is_floating_point())


def test_a_queued_run_finishes_its_twins_as_runs_of_their_own(scene_cache, tmp_path):
    import json

    from cirn_mj.eval.runs import finished_run
    from cirn_mj.eval.train_queue import run_queue
    from conftest import SCENES

    kitchen = SCENES["kitchen"]
    scene_cache(kitchen)
    queue = tmp_path / "q.toml"
    queue.write_text(f'[[run]]\nname = "a"\nagent = "cirn"\nsuite = "cross-kitchen-bedroom"\n'
                     f'episodes = 100\nnum_envs = 16\nrollout = 5\neval_every = 2\nthreads = 1\n'
                     f'val_episodes = 10\ntrain_scenes = ["{kitchen}"]\nval_scenes = ["{kitchen}"]\n'
                     f'twins = {{ "cross-kitchen-living_room" = "b" }}\n')
    run_queue(queue, tmp_path / "runs")
    twin = tmp_path / "runs" / "b"
    done = json.loads((twin / "done.json").read_text())
    assert done["trained_with"] == str(tmp_path / "runs" / "a") and done["episodes"] >= 100
    assert finished_run(twin)["suite"] == "cross-kitchen-living_room"
    (twin / "done.json").unlink()  # killed between the run's done.json and its twin's
    run_queue(queue, tmp_path / "runs")
    assert json.loads((twin / "done.json").read_text()) == done


def test_a_queued_run_carries_a_finished_one_on_to_a_larger_budget(scene_cache, tmp_path):
    """`continues`: the longer run starts from the finished one's last checkpoint and ends as a
    run trained to the larger budget from the start."""
    import torch

    from cirn_mj.agents.learned import read_checkpoint
    from cirn_mj.eval.train_queue import run_queue
    from cirn_mj.train.loop import read_config, read_log
    from conftest import SCENES

    kitchen = SCENES["kitchen"]
    scene_cache(kitchen)
    settings = (f'agent = "cirn"\nsuite = "zs-18-4"\nnum_envs = 16\nrollout = 5\neval_every = 2\n'
                f'threads = 1\nval_episodes = 10\ntrain_scenes = ["{kitchen}"]\nval_scenes = ["{kitchen}"]\n')
    queue = tmp_path / "q.toml"
    queue.write_text(f'[[run]]\nname = "short"\nepisodes = 100\n{settings}\n'
                     f'[[run]]\nname = "long"\ncontinues = "short"\nepisodes = 300\n{settings}\n'
                     f'[[run]]\nname = "direct"\nepisodes = 300\n{settings}')
    runs = tmp_path / "runs"
    run_queue(queue, runs)
    short, long, direct = (read_log(runs / n) for n in ("short", "long", "direct"))
    assert long[:len(short)] == short and long[-1]["episodes"] >= 300
    # the same evaluations as the direct run's, plus the one that closed the shorter run
    key = ("episodes", "updates", "val_SR", "val_SPL")
    assert [[r[k] for k in key] for r in long if r != short[-1]] == [[r[k] for k in key] for r in direct]
    weights = [read_checkpoint(runs / n / "last.pt")["weights"] for n in ("long", "direct")]
    assert all(torch.equal(weights[0][k], weights[1][k]) for k in weights[0])
    assert read_config(runs / "long")["episodes"] == 300 and read_config(runs / "short")["episodes"] == 100
    assert not (runs / "long.partial").exists()

    for bad, message in (('continues = "nothing"\nepisodes = 400', "has not finished"),
                         ('continues = "short"\nepisodes = 50', "already trained .*give a larger budget"),
                         ('continues = "short"\nepisodes = 400\nseed = 3',
                          r"with other settings \(seed\)")):
        queue.write_text(f'[[run]]\nname = "again"\n{bad}\n{settings}')
        with pytest.raises(CirnError, match=message):
            run_queue(queue, runs)
        assert not (runs / "again").exists()


def test_queues_sharing_a_file_pass_over_each_others_runs_and_a_killed_ones_claim_lapses(tmp_path, capsys):
    import signal
    import subprocess
    import sys
    import time

    from cirn_mj.eval.train_queue import claim, claim_holder, queue_status, run_queue

    runs = tmp_path / "runs"
    queue = tmp_path / "q.toml"
    settings = 'agent = "cirn"\nsuite = "zs-18-4"\nnum_envs = 16\nrollout = 5\nthreads = 1\n'
    queue.write_text(f'[[run]]\nname = "a"\nepisodes = 100\n{settings}\n'
                     f'[[run]]\nname = "b"\ncontinues = "a"\nepisodes = 300\n{settings}')
    with claim(runs, "a") as mine:
        assert mine is None
        with claim(runs, "a") as theirs:  # a second claim, as another process would make it
            assert theirs.startswith("pid ")
        run_queue(queue, runs)  # trains nothing: a is ours, b waits for it
        out = capsys.readouterr().out
        assert "a: being trained by another queue (pid " in out
        assert "b: waits for a, being trained by another queue" in out
        assert not (runs / "a").exists() and not (runs / "b").exists()
        status = {r["name"]: r["state"] for r in queue_status(queue, runs)}
        assert status["a"].startswith("training (pid ") and status["b"] == "waits for a"
    assert claim_holder(runs, "a") is None  # released with the block
    assert [r["state"] for r in queue_status(queue, runs)] == ["not started", "waits for a"]

    holder = subprocess.Popen([sys.executable, "-c", (
        "import sys, time; from pathlib import Path; from cirn_mj.eval.train_queue import claim\n"
        f"with claim(Path({str(runs)!r}), 'a') as h:\n"
        "    print('held' if h is None else h, flush=True); time.sleep(60)")],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        assert claim_holder(runs, "a") == f"pid {holder.pid} on {__import__('socket').gethostname()}"
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    deadline = time.monotonic() + 10
    while claim_holder(runs, "a") is not None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert claim_holder(runs, "a") is None  # the system dropped the killed process's lock


def test_eval_runs_with_a_queue_takes_its_finished_runs_and_twins_not_yet_evaluated(tmp_path):
    from cirn_mj.eval.runs import queue_runs_to_evaluate

    runs, out, seeds = tmp_path / "runs", tmp_path / "results", tmp_path / "seeds"
    queue = tmp_path / "q.toml"
    base = 'agent = "cirn"\nsuite = "cross-kitchen-bedroom"\n'
    queue.write_text(f'[[run]]\nname = "a"\n{base}twins = {{ "cross-kitchen-living_room" = "a-twin" }}\n\n'
                     f'[[run]]\nname = "b"\n{base}\n[[run]]\nname = "c"\n{base}not_in_report = "tuning"\n\n'
                     f'[[run]]\nname = "d"\n{base}stopped_early = "collapsed"\n\n'
                     f'[[run]]\nname = "e"\n{base}perception = "noisy:3"\n')
    for name in ("a", "a-twin", "c", "d", "e"):  # finished runs; b is still training
        (runs / name).mkdir(parents=True)
        (runs / name / "config.json").write_text('{"agent": "cirn", "suite": "cross-kitchen-bedroom"'
                                                 + (', "perception": "noisy:3"}' if name == "e" else "}"))
        (runs / name / "done.json").write_text("{}")
        (runs / name / "best.pt").write_bytes(b"")
    look = lambda: queue_runs_to_evaluate(queue, runs, out, ("canonical", "test-400"), seeds)
    assert look() == ([runs / "a", runs / "a-twin", runs / "e"], ["b"])
    seeds.mkdir()
    for name in ("a", "a-twin", "e"):
        (seeds / f"{name}.pt").write_bytes(b"")
    (out / "runs" / "a" / "cross-kitchen-bedroom" / "cirn").mkdir(parents=True)
    (out / "runs" / "a" / "cross-kitchen-bedroom" / "cirn" / "metrics.json").write_text("{}")
    # a: one of two test sets so far; the twin: none; e (noise-trained): its checkpoint is all
    assert look() == ([runs / "a", runs / "a-twin"], ["b"])
    for name in ("a", "a-twin"):
        folder = out / "runs" / name / "test-400" / "s" / "cirn"
        folder.mkdir(parents=True)
        (folder / "metrics.json").write_text("{}")
    (out / "runs" / "a-twin" / "s" / "cirn").mkdir(parents=True)
    (out / "runs" / "a-twin" / "s" / "cirn" / "metrics.json").write_text("{}")
    assert look() == ([], ["b"])

    queue.write_text(f'[[run]]\nname = "a"\n{base}not_in_report = true\n')
    with pytest.raises(CirnError, match="not_in_report must be a string saying why"):
        look()


@pytest.mark.parametrize("argv, message", [
    (["eval-runs"], "run folders or --queue FILE, not both and not neither"),
    (["eval-runs", "runs/x", "--queue", "q.toml"], "not both and not neither"),
    (["eval-runs", "runs/x", "--watch", "5"], "--watch and --runs-dir go with --queue"),
    (["eval-runs", "--queue", "eval/queues/seeds.toml", "--watch", "0"], "positive number of seconds"),
    (["eval-runs", "--queue", "nothing.toml"], "queue file 'nothing.toml' does not exist"),
])
def test_eval_runs_refuses_bad_arguments_in_one_sentence(argv, message, capsys):
    from cirn_mj.cli import main

    assert main(argv) == 2
    assert message in capsys.readouterr().err


def _seed_checkpoint(path, config):
    from cirn_mj.agents.learned import save_checkpoint

    path.parent.mkdir(parents=True, exist_ok=True)
    save_checkpoint(path, {"agent": config["agent"], "suite": config["suite"], "weights": {},
                           "training": {"config": config, "run_episodes": 900_100, "val_SR": 61.5}})


def test_a_fresh_clone_s_queue_trains_only_what_has_not_landed(tmp_path, capsys):
    """A checkout with the committed seed checkpoints and no run folders (a fresh clone) passes
    over runs whose checkpoint, and each twin's, has landed, and records committed elsewhere; it
    trains the rest, and a run with a folder here is decided by that folder."""
    from cirn_mj.eval.train_queue import landed, queue_status, read_queue, run_queue

    runs, seeds, queue = tmp_path / "runs", tmp_path / "seeds", tmp_path / "q.toml"
    base = 'agent = "cirn"\nsuite = "cross-kitchen-bedroom"\n'
    queue.write_text(f'[[run]]\nname = "a"\n{base}twins = {{ "cross-kitchen-living_room" = "a-twin" }}\n\n'
                     f'[[run]]\nname = "b"\n{base}twins = {{ "cross-kitchen-living_room" = "b-twin" }}\n\n'
                     f'[[run]]\nname = "c"\n{base}not_in_report = "tuning run"\n\n'
                     f'[[run]]\nname = "d"\n{base}\n'
                     f'[[run]]\nname = "e"\n{base}continues = "a"\nepisodes = 2_700_000\n')
    config = {"agent": "cirn", "suite": "cross-kitchen-bedroom", "seed": 1}
    for name in ("a", "a-twin", "b", "d"):  # b's twin has not landed
        _seed_checkpoint(seeds / f"{name}.pt", config)
    (runs / "d").mkdir(parents=True)
    (runs / "d" / "last.pt").write_bytes(b"")  # being trained here again: its folder decides
    verdicts = {run["name"]: landed(run, runs, seeds) for run in read_queue(queue)}
    assert verdicts["a"] == f"seed checkpoint in {seeds}" and verdicts["c"] == "a record: tuning run"
    assert verdicts["b"] is None and verdicts["d"] is None and verdicts["e"] is None
    rows = {r["name"]: r for r in queue_status(queue, runs, seeds)}
    assert [rows[n]["state"] for n in "abcde"] == ["landed", "not started", "landed", "resumable", "needs a here"]
    assert rows["a"]["episodes"] == 900_100 and rows["a"]["best_val_SR"] == 61.5  # from the checkpoint

    queue.write_text(f'[[run]]\nname = "a"\n{base}twins = {{ "cross-kitchen-living_room" = "a-twin" }}\n\n'
                     f'[[run]]\nname = "c"\n{base}not_in_report = "tuning run"\n\n'
                     f'[[run]]\nname = "e"\n{base}continues = "a"\nepisodes = 2_700_000\n')
    run_queue(queue, runs, checkpoints=seeds)  # trains nothing
    out = capsys.readouterr().out
    assert "[1/3] a: landed (seed checkpoint in" in out and "[2/3] c: landed (a record: tuning run)" in out
    assert "[3/3] e: continues a, which landed without its folder (its last.pt) under" in out
    assert sorted(p.name for p in runs.iterdir()) == [".claims", "d"]


def test_eval_runs_evaluates_a_landed_run_from_its_seed_checkpoint(tmp_path, capsys):
    """With no run folder here, eval-runs --queue takes a landed run's seed checkpoint, whose
    training config says what to evaluate, so the report's seed tables can be rebuilt on any
    machine; a noise-trained one needs nothing more than its checkpoint."""
    from cirn_mj.eval.runs import evaluate_runs, evaluated, queue_runs_to_evaluate, run_config, run_name

    runs, seeds, out, queue = tmp_path / "runs", tmp_path / "seeds", tmp_path / "results", tmp_path / "q.toml"
    base = 'agent = "cirn"\nsuite = "zs-18-4"\n'
    queue.write_text(f'[[run]]\nname = "a-0.5"\n{base}\n[[run]]\nname = "n"\n{base}perception = "noisy:3"\n\n'
                     f'[[run]]\nname = "x"\n{base}')
    clean = {"agent": "cirn", "suite": "zs-18-4", "seed": 1, "perception": "gt"}
    _seed_checkpoint(seeds / "a-0.5.pt", clean)
    _seed_checkpoint(seeds / "n.pt", {**clean, "perception": "noisy:3"})
    look = lambda: queue_runs_to_evaluate(queue, runs, out, ("canonical", "test-400"), seeds)
    assert look() == ([seeds / "a-0.5.pt"], ["x"])  # n: its checkpoint is all it needs
    assert run_name(seeds / "a-0.5.pt") == "a-0.5" and run_config(seeds / "a-0.5.pt")["seed"] == 1
    assert evaluated(seeds / "n.pt", out, ("canonical",), seeds)
    assert evaluate_runs([seeds / "n.pt"], out=out, checkpoints=seeds) == []
    assert "n: trained under noisy:3 perception; its checkpoint is" in capsys.readouterr().out
    assert not out.exists()
    for test_set in ("s", "test-400/s"):  # both test sets evaluated
        (out / "runs" / "a-0.5" / test_set / "cirn").mkdir(parents=True)
        (out / "runs" / "a-0.5" / test_set / "cirn" / "metrics.json").write_text("{}")
    assert look() == ([], ["x"])
    bare = tmp_path / "bare.pt"
    from cirn_mj.agents.learned import save_checkpoint

    save_checkpoint(bare, {"agent": "cirn", "suite": "zs-18-4", "weights": {}})
    with pytest.raises(CirnError, match="records no training config"):
        evaluate_runs([bare], out=out)
