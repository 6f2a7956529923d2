"""Training: a short run learns, a killed run resumes to the same weights, checkpoints load
(and bad ones are refused with one sentence)."""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pytest
import torch

from cirn_mj.agents import make_agent
from cirn_mj.agents.learned import read_checkpoint, save_checkpoint
from cirn_mj.core.errors import CirnError
from cirn_mj.eval.metrics import compute_metrics
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.train.loop import TrainConfig, read_log, train

from conftest import SCENES, run_cli

FEW = [SCENES["bathroom"], SCENES["bedroom"]]


def small(**kw) -> TrainConfig:
    base = dict(agent="cirn", suite="zs-18-4", episodes=2_000, num_envs=16, rollout=5,
                eval_every=4, train_scenes=FEW, val_scenes=FEW, val_episodes=20, threads=1)
    base.update(kw)
    return TrainConfig(**base)


def cli_args(cfg: TrainConfig, out) -> list[str]:
    return ["train", "--agent", cfg.agent, "--suite", cfg.suite, "--episodes", str(cfg.episodes),
            "--num-envs", str(cfg.num_envs), "--rollout", str(cfg.rollout), "--eval-every",
            str(cfg.eval_every), "--threads", str(cfg.threads), "--train-scenes", *cfg.train_scenes,
            "--val-scenes", *cfg.val_scenes, "--val-episodes", str(cfg.val_episodes), "--out", str(out)]


@pytest.fixture(scope="module")
def caches(scene_cache):
    for name in FEW:
        scene_cache(name)


@pytest.mark.train
def test_a_short_run_beats_random_on_its_val_episodes(caches, tmp_path):
    # One small bathroom, a high learning rate: the policy takes off within ~200 updates.
    cfg = small(episodes=20_000, num_envs=64, rollout=10, eval_every=40, val_episodes=200,
                threads=0, lr=3e-3, train_scenes=[SCENES["bathroom"]], val_scenes=[SCENES["bathroom"]])
    result = train(cfg, out=tmp_path / "run", progress=False)
    log = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    assert log[-1]["episodes"] >= cfg.episodes and (tmp_path / "run" / "curve.png").is_file()
    # The kept checkpoint, evaluated again through the protocol, against random on the same
    # val episodes.
    from cirn_mj.nav.episodes import sample_episodes
    from cirn_mj.tasks import load_suite

    suite = load_suite("zs-18-4")
    val = specs_for(sample_episodes([SCENES["bathroom"]], 200, seed=suite.seed, targets=suite.seen,
                                    start_rule=suite.start_rule), "val", suite.seed)
    cirn = compute_metrics(run_episodes(make_agent("cirn", checkpoint=tmp_path / "run" / "best.pt",
                                                   suite="zs-18-4"), val))["L>=1"]["SR"]
    rand = compute_metrics(run_episodes(make_agent("random"), val))["L>=1"]["SR"]
    assert cirn == pytest.approx(result["best_val_SR"], abs=0.01)
    assert cirn > rand + 25, (cirn, rand)


@pytest.mark.train
def test_sigkill_and_resume_give_the_same_weights(caches, tmp_path, capsys):
    # 13 checkpoints in ~200 updates: killed after the first, resumed through the other twelve
    cfg = small(episodes=3_000, eval_every=16)
    whole = train(cfg, out=tmp_path / "whole", progress=False)
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "cirn_mj.cli", *cli_args(cfg, out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while not (out / "last.pt").exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    killed_at = read_checkpoint(out / "last.pt")["stats"]["updates"]
    assert killed_at < whole["updates"], "killed before the end"
    result = run_cli(capsys, *cli_args(cfg, out), "--resume")
    assert result.returncode == 0, result.stderr
    a = read_checkpoint(tmp_path / "whole" / "last.pt")
    b = read_checkpoint(out / "last.pt")
    assert a["stats"]["episodes"] == b["stats"]["episodes"]
    for key in a["weights"]:
        assert torch.equal(a["weights"][key], b["weights"][key]), key
    timing = ("wall_s", "val_seconds")
    untimed = lambda log: [{k: v for k, v in r.items() if k not in timing} for r in json.loads(log)]  # noqa: E731
    assert untimed(a["log"]) == untimed(b["log"])


@pytest.mark.train
def test_the_curve_is_redrawn_at_most_every_interval_and_at_the_end(caches, tmp_path, monkeypatch):
    import cirn_mj.train.loop as training

    drawn = []
    monkeypatch.setattr(training, "plot_curve", lambda log, path, title: drawn.append(len(log)))
    monkeypatch.setattr(training, "CURVE_EVERY_S", 1e9)
    train(small(episodes=120), out=tmp_path / "slow", progress=False)
    checkpoints = len(read_log(tmp_path / "slow"))
    assert checkpoints > 2 and drawn == [1, checkpoints]  # the first checkpoint, then the end
    drawn.clear()
    monkeypatch.setattr(training, "CURVE_EVERY_S", 0.0)
    train(small(episodes=120), out=tmp_path / "every", progress=False)
    assert drawn == [*range(1, checkpoints + 1), checkpoints]


@pytest.mark.train
def test_checkpoints_load_weights_only_and_bad_ones_are_refused(caches, tmp_path):
    train(small(episodes=300), out=tmp_path / "run", progress=False)
    best = tmp_path / "run" / "best.pt"
    record = torch.load(best, weights_only=True)
    assert record["agent"] == "cirn" and record["suite"] == "zs-18-4"
    agent = make_agent("cirn", checkpoint=best, suite="zs-18-4")
    for key, value in agent.network.state_dict().items():
        assert torch.equal(value, record["weights"][key].float())
    with pytest.raises(CirnError, match="is a 'cirn' checkpoint, not 'ssnet'"):
        make_agent("ssnet", checkpoint=best, suite="zs-18-4")
    with pytest.raises(CirnError, match="was trained on suite 'zs-18-4', not 'zs-14-8'"):
        make_agent("cirn", checkpoint=best, suite="zs-14-8")
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(best.read_bytes()[:1000])
    with pytest.raises(CirnError, match="is not a readable cirn-mj checkpoint"):
        make_agent("cirn", checkpoint=corrupt)
    reshaped = dict(record)
    reshaped["weights"] = {k: (v[:, :3] if k == "lstm.weight_ih" else v) for k, v in record["weights"].items()}
    save_checkpoint(tmp_path / "reshaped.pt", reshaped)
    with pytest.raises(CirnError, match="does not fit the cirn network"):
        make_agent("cirn", checkpoint=tmp_path / "reshaped.pt")
    with pytest.raises(CirnError, match="does not exist"):
        make_agent("cirn", checkpoint=tmp_path / "none.pt")


@pytest.mark.parametrize("args, message", [
    (["--agent", "cirn", "--suite", "zs-99"], "unknown suite 'zs-99'; allowed: cross-kitchen-bedroom"),
    (["--agent", "random", "--suite", "zs-18-4"], "unknown agent to train 'random'; allowed: cirn, ssnet"),
    (["--agent", "cirn", "--suite", "zs-18-4", "--resume"], "nothing to resume in"),
    (["--agent", "cirn", "--suite", "zs-18-4", "--episodes", "0"], "episodes must be a positive integer"),
    (["--agent", "cirn", "--suite", "zs-18-4", "--perception", "noisy:7"],
     "perception severity 7 in 'noisy:7' is out of range"),
])
def test_bad_training_input(args, message, tmp_path, capsys):
    result = run_cli(capsys, "train", *args, "--out", str(tmp_path / "run"))
    assert result.returncode == 2, result.stderr
    lines = [x for x in result.stderr.splitlines() if x.startswith("cirn-mj: error:")]
    assert len(lines) == 1 and message in lines[0], result.stderr
    assert not (tmp_path / "run").exists() or not any((tmp_path / "run").iterdir())


@pytest.mark.train
def test_a_finished_run_is_not_overwritten(caches, tmp_path):
    train(small(episodes=100, eval_every=2), out=tmp_path / "run", progress=False)
    with pytest.raises(CirnError, match="already holds a run; continue it with --resume"):
        train(small(episodes=100), out=tmp_path / "run", progress=False)
    with pytest.raises(CirnError, match="other settings"):
        train(small(episodes=100, lr=1e-3), out=tmp_path / "run", resume=True, progress=False)


def test_noise_aware_training_trains_and_selects_under_its_perception(caches, tmp_path):
    from cirn_mj.train.loop import Trainer

    trainer = Trainer(small(perception="noisy:5"), tmp_path / "run", progress=False)
    assert not trainer.env.perception.identity
    # An untrained network acts alike on any view; an agent that follows boxes shows the noise.
    trainer.selections[0].agent = make_agent("approach")
    noisy = {r.id: r.states for r in trainer.val_records()}
    trainer.cfg = small()  # the same agent on clean views: selection saw the noise
    clean = {r.id: r.states for r in trainer.val_records()}
    assert noisy.keys() == clean.keys() and noisy != clean
    assert Trainer(small(), tmp_path / "clean", progress=False).env.perception.identity


def test_shipped_checkpoints_load_weights_only_and_fit_their_suite():
    from cirn_mj.agents.learned import CHECKPOINTS_DIR

    shipped = sorted(CHECKPOINTS_DIR.glob("*.pt"))
    assert shipped, "checkpoints are committed"
    for path in shipped:
        record = torch.load(path, weights_only=True)
        from cirn_mj.train.shipping import shipped_name, trained_perception

        assert path.name == shipped_name(record)
        assert all(v.dtype == torch.float16 for v in record["weights"].values())
        assert path.stat().st_size < 8_000_000
        agent = make_agent(record["agent"], suite=record["suite"], checkpoint=None)
        if trained_perception(record) == "gt":  # the default; a noise-aware one is asked for by path
            assert agent.checkpoint_path == str(path)
        assert record["training"]["episodes"] <= record["training"]["run_episodes"]


def test_the_seed_checkpoints_table_has_a_row_per_committed_run_with_its_wall_time(capsys):
    from cirn_mj.core.paths import checkpoints_dir

    runs = sorted(p.stem for p in (checkpoints_dir() / "seeds").glob("*.pt"))
    assert runs, "extra seeds are committed"
    result = run_cli(capsys, "checkpoints", "--seeds")
    assert result.returncode == 0, result.stderr
    rows = {row.split(" ")[1]: row.split(" | ") for row in result.stdout.splitlines()[2:]}
    assert sorted(rows) == runs
    curves = Path(__file__).parent.parent / "eval" / "curves" / "seeds"
    for run, cells in rows.items():  # the whole run's wall time, from its committed val log
        last = json.loads((curves / f"{run}.log.jsonl").read_text().splitlines()[-1])
        assert cells[5] == f"{last['wall_s'] / 60:.0f} min" and cells[3].endswith(f" / {last['episodes']:,}"), run


def test_the_checkpoints_table_replaces_its_own_in_a_file(tmp_path, capsys):
    readme = tmp_path / "README.md"
    result = run_cli(capsys, "checkpoints", "--seeds", "--into", str(readme))
    assert result.returncode == 2 and "does not exist" in result.stderr
    readme.write_text("# x\n\nno table here\n")
    result = run_cli(capsys, "checkpoints", "--seeds", "--into", str(readme))
    assert result.returncode == 2 and "holds no table with the header '| run | suite |" in result.stderr
    table = run_cli(capsys, "checkpoints", "--seeds").stdout.strip()
    header = table.splitlines()[0]
    readme.write_text(f"# x\n\nbefore\n\n{header}\n|---|\n| old | row |\n\nafter\n")
    result = run_cli(capsys, "checkpoints", "--seeds", "--into", str(readme))
    assert result.returncode == 0, result.stderr
    assert readme.read_text() == f"# x\n\nbefore\n\n{table}\n\nafter\n"


def test_each_agent_trains_at_its_own_chosen_settings_unless_told():
    """The learning rate and entropy weight default per agent, to the values chosen on val."""
    from cirn_mj.agents.learned import CHECKPOINTS_DIR
    from cirn_mj.train.config import AGENT_DEFAULTS, chosen_settings, defaults

    assert (TrainConfig(agent="cirn", suite="zs-18-4").lr, TrainConfig(agent="cirn", suite="zs-18-4").entropy_coef) \
        == (3e-4, 0.01)
    ssnet = TrainConfig(agent="ssnet", suite="zs-18-4")
    assert (ssnet.lr, ssnet.entropy_coef) == (1e-3, 0.03)
    told = TrainConfig(agent="ssnet", suite="zs-18-4", lr=3e-4, entropy_coef=0.0)
    assert (told.lr, told.entropy_coef) == (3e-4, 0.0)  # an explicit 0 is not "unset"
    assert defaults("ssnet")["lr"] == 1e-3 and defaults()["lr"] is None
    with pytest.raises(CirnError, match="learning rate must be positive, got -0.1"):
        TrainConfig(agent="ssnet", suite="zs-18-4", lr=-0.1)
    # `cirn-mj train --agent A` with no flags trains what was shipped for A.
    for path in sorted(CHECKPOINTS_DIR.glob("*.pt")):
        record = torch.load(path, weights_only=True)
        config = record["training"]["config"]
        chosen = chosen_settings(record["agent"], config.get("method", "a2c"))
        assert {k: config[k] for k in chosen} == chosen, path.name


KITCHEN = [SCENES["kitchen"]]


@pytest.mark.train
def test_one_run_serves_suites_that_train_alike(scene_cache, tmp_path):
    # The two cross-scene suites from kitchens train the same weights; their val episodes
    # (drawn with each suite's own seed) differ, and so may the kept checkpoint.
    scene_cache(KITCHEN[0])
    cfg = small(suite="cross-kitchen-bedroom", episodes=400, eval_every=2, train_scenes=KITCHEN,
                val_scenes=KITCHEN)
    twin = tmp_path / "twin"
    shared = train(cfg, out=tmp_path / "shared", twins={"cross-kitchen-living_room": twin}, progress=False)
    alone = tmp_path / "alone"
    train(small(suite="cross-kitchen-living_room", episodes=400, eval_every=2, train_scenes=KITCHEN,
                val_scenes=KITCHEN), out=alone, progress=False)
    timing = ("wall_s", "val_seconds")
    untimed = lambda path: [{k: v for k, v in json.loads(line).items() if k not in timing}  # noqa: E731
                            for line in (path / "log.jsonl").read_text().splitlines()]
    assert untimed(twin) == untimed(alone) and len(untimed(twin)) > 3
    # the same training columns as the run's own log, other val episodes
    own = untimed(tmp_path / "shared")
    assert [r["train_SR"] for r in own] == [r["train_SR"] for r in untimed(twin)]
    assert [r["val_SR"] for r in own] != [r["val_SR"] for r in untimed(twin)]
    a, b = read_checkpoint(twin / "best.pt"), read_checkpoint(alone / "best.pt")
    assert a["suite"] == b["suite"] == "cross-kitchen-living_room"
    assert a["training"]["trained_with"] == "cross-kitchen-bedroom"
    assert a["training"]["config"] == b["training"]["config"]
    for key in a["weights"]:
        assert torch.equal(a["weights"][key], b["weights"][key]), key
    assert json.loads((twin / "config.json").read_text()) == json.loads((alone / "config.json").read_text())
    assert shared["twins"]["cross-kitchen-living_room"]["out"] == str(twin)
    with pytest.raises(CirnError, match="resume it with the same twins"):
        train(replace(cfg, episodes=800), out=tmp_path / "shared", resume=True, progress=False)


def test_twins_must_train_alike_and_start_in_empty_folders(caches, tmp_path):
    from cirn_mj.train.loop import TrainConfig, shared_trainings

    with pytest.raises(CirnError, match="suite 'cross-kitchen-bedroom' does not train like 'zs-18-4' "
                                        r"\(their seen classes differ\)"):
        train(small(), out=tmp_path / "run", twins={"cross-kitchen-bedroom": tmp_path / "twin"}, progress=False)
    (tmp_path / "used").mkdir()
    (tmp_path / "used" / "log.jsonl").write_text("{}\n")
    with pytest.raises(CirnError, match="a twin's folder must be empty"):
        train(small(), out=tmp_path / "run", twins={"zs-14-8": tmp_path / "used"}, progress=False)
    assert not (tmp_path / "run").exists()
    # a twin has no last.pt of its own: resuming it points at the run that trained it
    from cirn_mj.core.paths import checkpoints_dir
    from cirn_mj.train.loop import check_run_folder

    (tmp_path / "twin").mkdir()
    shutil.copy(checkpoints_dir() / "seeds" / "cirn-cross-living_room-kitchen-seed1.pt", tmp_path / "twin" / "best.pt")
    with pytest.raises(CirnError, match="trained by a run on 'cross-living_room-bathroom' that also selected"):
        check_run_folder(tmp_path / "twin", resume=True)
    with pytest.raises(CirnError, match="nothing to resume"):
        check_run_folder(tmp_path / "used", resume=True)
    # The benchmark's six suites need four trainings per agent: cross-scene suites from the same
    # room type share theirs; the zero-shot ones differ in their seen classes.
    names = ["zs-18-4", "zs-14-8", "cross-kitchen-bedroom", "cross-kitchen-living_room",
             "cross-living_room-bathroom", "cross-living_room-kitchen"]
    for agent in ("cirn", "ssnet"):
        assert shared_trainings(TrainConfig(agent=agent, suite="zs-18-4"), names) == [
            ("zs-18-4", []), ("zs-14-8", []), ("cross-kitchen-bedroom", ["cross-kitchen-living_room"]),
            ("cross-living_room-bathroom", ["cross-living_room-kitchen"])]
    # `cirn-mj reproduce` trains the 12 models in 8 runs, unless a twin was started alone before
    from cirn_mj.eval.reproduce import training_jobs

    runs = {(agent, name): tmp_path / "reproduce" / f"{agent}-{name}" for agent in ("cirn", "ssnet") for name in names}
    jobs = training_jobs(runs, names, 1000, 1, False)
    assert len(jobs) == 8 and sum(len(job[-1]) for job in jobs) == 4
    (runs[("ssnet", "cross-living_room-kitchen")]).mkdir(parents=True)
    (runs[("ssnet", "cross-living_room-kitchen")] / "last.pt").write_bytes(b"")
    jobs = training_jobs(runs, names, 1000, 1, False)
    assert len(jobs) == 9 and ("ssnet", "cross-living_room-kitchen") in [(j[0], j[1]) for j in jobs]
    # a run started alone keeps going alone: its twin is not left out
    (runs[("cirn", "cross-kitchen-bedroom")]).mkdir(parents=True)
    (runs[("cirn", "cross-kitchen-bedroom")] / "last.pt").write_bytes(b"")
    jobs = training_jobs(runs, names, 1000, 1, False)
    assert len(jobs) == 10 and [j[-1] for j in jobs if j[:2] == ("cirn", "cross-kitchen-bedroom")] == [{}]
