"""Imitation: the graph teacher's actions are the shortest paths', no unseen class and no val,
test or test-set room reaches an imitation batch, a short DAgger run beats random on val,
an interrupted run resumes to the same weights, and bad requests are one sentence."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from cirn_mj.agents import make_agent
from cirn_mj.agents.learned import read_checkpoint, save_checkpoint
from cirn_mj.core.errors import CirnError
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY
from cirn_mj.tasks import load_suite
from cirn_mj.train.config import TrainConfig
from cirn_mj.train.imitation import train

from conftest import SCENES, run_cli

# The smallest bathrooms of the canonical train and val splits: caches in ~2 s each. Both
# hold a ToiletPaper, one of zs-18-4's unseen classes, so an env that let unseen classes
# through would be seen to.
TRAIN = ["bathroom_train_09", "bathroom_train_01"]
VAL = ["bathroom_val_04"]
SUITE = "zs-18-4"


@pytest.fixture(scope="module")
def caches(scene_cache, navcache_dir):
    from cirn_mj.nav.navcache import build_caches

    scene_cache(SCENES["bathroom"])  # a test room, and the session's four
    build_caches(TRAIN + VAL, navcache_dir, workers=2, progress=False)


def small(**kw) -> TrainConfig:
    base = dict(agent="cirn-il", suite=SUITE, method="dagger", episodes=3_000, num_envs=32, rollout=8,
                eval_every=8, train_scenes=TRAIN, val_scenes=VAL, val_episodes=60, threads=1,
                beta_episodes=1_500)
    base.update(kw)
    return TrainConfig(**base)


def _env(scenes, targets, num_envs=64, seed=0):
    from cirn_mj.envs.vector_env import VectorObjectNavEnv

    return VectorObjectNavEnv(scenes, num_envs, max_steps=30, targets=targets, seed=seed)


def test_the_teachers_rollouts_follow_shortest_paths(caches):
    from cirn_mj.train.teacher import GraphTeacher

    suite = load_suite(SUITE)
    env = _env(TRAIN, suite.seen)
    teacher = GraphTeacher(env, suite)
    rng = np.random.default_rng(0)
    checked = 0
    for k in range(len(TRAIN)):
        graph = env.graph(k)
        for t, class_id in enumerate(env.target_classes):
            goal = env.goal_states(k, class_id)
            if not teacher.allowed[k, t] or not goal.any():
                continue
            dist = graph.distances_to(goal)
            table = teacher.scene_actions(k, class_id)
            for start in rng.choice(np.flatnonzero(dist >= 0), 40, replace=False):
                path = graph.shortest_path(int(start), dist)  # the oracle's actions
                assert table[start] == path[0]
                checked += 1
    assert checked >= 300
    # Rollouts in the env itself: from the env's own episode draws, the teacher succeeds in
    # exactly the oracle's L actions (the episode's optimal length), every one of them.
    obs, _ = env.reset(seed=1)
    lengths, steps = env.optimal.copy(), np.zeros(env.num_envs, dtype=int)
    done = np.zeros(env.num_envs, dtype=bool)
    for _ in range(30):
        _, _, terminated, truncated, info = env.step(teacher.act())
        steps += ~done
        newly = (terminated | truncated) & ~done
        assert info["success"][newly].all()
        done |= newly
    assert done.all() and (steps == lengths).all() and lengths.max() >= 5


def test_no_unseen_class_and_no_val_or_test_room_reaches_a_batch(caches, tmp_path):
    from cirn_mj.train.imitation import ImitationTrainer

    suite = load_suite(SUITE)
    trainer = ImitationTrainer(small(beta_episodes=800), tmp_path / "run", progress=False)
    drawn = []  # what every labelled step of the data collection asked the teacher about
    actions = trainer.teacher.actions

    def recording(state, scene, target):
        drawn.extend(zip(np.asarray(scene).tolist(), np.asarray(target).tolist()))
        return actions(state, scene, target)

    trainer.teacher.actions = recording
    trainer.start()
    for _ in range(24):  # beta falls to 0 on the way: the student drives too
        trainer.update()
    assert trainer.beta() == 0.0 and len(drawn) == 24 * 8 * 32
    rooms = {trainer.env.scenes[k] for k, _ in drawn}
    classes = {VOCABULARY[trainer.env.target_classes[t]] for _, t in drawn}
    assert rooms == set(TRAIN) and classes <= set(suite.seen["bathroom"]) and len(classes) >= 3
    test_set_rooms = set(suite.for_test_set("test-400").scenes("test"))
    assert not rooms & (set(suite.scenes("val")) | set(suite.scenes("test")) | test_set_rooms)
    assert not classes & set(suite.unseen)
    present = {VOCABULARY[c] for k in range(len(TRAIN)) for c in trainer.env.graph(k).instance_class}
    assert "ToiletPaper" in present and "ToiletPaper" in suite.unseen  # there, but never a target


def test_the_mixing_schedule_and_the_students_actions(caches, tmp_path):
    from cirn_mj.train.imitation import ImitationTrainer

    label = torch.zeros(2000, dtype=torch.long)
    logits = torch.tensor([[0.0, 0.5, 0.2, 0.0, 0.0, 0.1]]).repeat(2000, 1)
    sample = ImitationTrainer(small(), tmp_path / "s", progress=False)
    assert torch.equal(sample._mix(label, logits, 1.0), label)
    drawn = sample._mix(label, logits, 0.0)
    assert (drawn == 1).float().mean() < 0.5 and len(set(drawn.tolist())) == 6  # drawn from the policy
    half = sample._mix(label, logits, 0.5)
    assert 0.5 < (half == 0).float().mean() < 0.7  # the teacher's half, and the student's zeros
    greedy = ImitationTrainer(small(student="greedy"), tmp_path / "g", progress=False)
    assert torch.equal(greedy._mix(label, logits, 0.0), torch.ones(2000, dtype=torch.long))
    sample.stats.episodes = 1_200  # beta falls linearly over beta_episodes (1,500)
    assert sample.beta() == pytest.approx(0.2)
    assert ImitationTrainer(small(method="bc"), tmp_path / "b", progress=False).beta() == 1.0


def test_the_teacher_refuses_unseen_classes_and_rooms_outside_training(caches, tmp_path):
    from cirn_mj.train.teacher import GraphTeacher

    suite = load_suite(SUITE)
    for room in (VAL[0], SCENES["bathroom"]):  # a val room, a test room
        with pytest.raises(CirnError, match=f"room '{room}' is not a training room of suite 'zs-18-4'"):
            GraphTeacher(_env([TRAIN[0], room], suite.seen), suite)
        with pytest.raises(CirnError, match="is not a training room"):
            train(small(train_scenes=[room]), out=tmp_path / room, progress=False)
    everything = _env(TRAIN, None)  # every target class, the unseen ones too
    with pytest.raises(CirnError, match="class '.*' is not a seen class of suite 'zs-18-4'"):
        GraphTeacher(everything, suite)
    # a seen class of another room type (a kitchen's) asked of a bathroom
    env = _env(TRAIN, {"bathroom": suite.seen["bathroom"], "kitchen": suite.seen["kitchen"]})
    teacher = GraphTeacher(env, suite)
    kitchen = env.target_classes.index(CLASS_ID[suite.seen["kitchen"][0]])
    with pytest.raises(CirnError, match="is not a seen class of room 'bathroom_train_09'"):
        teacher.actions([0], [0], [kitchen])
    with pytest.raises(CirnError, match="'ToiletPaper' is not a seen class of suite"):
        teacher.scene_actions(0, CLASS_ID["ToiletPaper"])


@pytest.mark.train
def test_a_short_dagger_run_beats_random_on_val(caches, tmp_path):
    from cirn_mj.eval.metrics import compute_metrics
    from cirn_mj.eval.runner import run_episodes, specs_for
    from cirn_mj.nav.episodes import sample_episodes

    # ~110 updates; val SR takes off after ~60 (0-19% before, 73-82% at the end on seeds 0 and 1)
    cfg = small(episodes=12_000, num_envs=64, rollout=10, eval_every=20, val_episodes=100, lr=3e-3,
                beta_episodes=8_000)
    result = train(cfg, out=tmp_path / "run", progress=False)
    suite = load_suite(SUITE)
    val = specs_for(sample_episodes(VAL, 100, seed=suite.seed, targets=suite.seen,
                                    start_rule=suite.start_rule), "val", suite.seed)
    il = compute_metrics(run_episodes(make_agent("cirn-il", checkpoint=tmp_path / "run" / "best.pt",
                                                 suite=SUITE), val))["L>=1"]
    rand = compute_metrics(run_episodes(make_agent("random"), val))["L>=1"]
    assert il["SR"] == pytest.approx(result["best_val_SR"], abs=0.01)
    assert il["SR"] > rand["SR"] + 25 and il["SPL"] > rand["SPL"] + 15, (il, rand)


@pytest.mark.train
def test_an_interrupted_dagger_run_resumes_to_the_same_weights(caches, tmp_path, capsys):
    from cirn_mj.train.imitation import ImitationTrainer

    cfg = small(episodes=800, eval_every=4)
    whole = train(cfg, out=tmp_path / "whole", progress=False)
    # Cut after its second checkpoint: the trainer is dropped as a killed process would be.
    cut = ImitationTrainer(cfg, tmp_path / "cut", progress=False)
    cut.start()
    for _ in range(2 * cfg.eval_every):
        cut.update()
        if cut.stats.updates % cfg.eval_every == 0:
            cut.checkpoint()
    assert 2 * cfg.eval_every < whole["updates"]
    del cut
    args = ["train", "--agent", "cirn-il", "--method", "dagger", "--suite", SUITE, "--episodes", cfg.episodes,
            "--num-envs", cfg.num_envs, "--rollout", cfg.rollout, "--eval-every", cfg.eval_every,
            "--threads", 1, "--beta-episodes", cfg.beta_episodes, "--train-scenes", *TRAIN,
            "--val-scenes", *VAL, "--val-episodes", cfg.val_episodes, "--out", tmp_path / "cut", "--resume"]
    result = run_cli(capsys, *args)
    assert result.returncode == 0, result.stderr
    a, b = read_checkpoint(tmp_path / "whole" / "last.pt"), read_checkpoint(tmp_path / "cut" / "last.pt")
    assert a["stats"]["updates"] == b["stats"]["updates"] == whole["updates"]
    for key in a["weights"]:
        assert torch.equal(a["weights"][key], b["weights"][key]), key
    assert a["config"]["method"] == "dagger"


@pytest.mark.train
def test_finetuning_starts_from_the_imitation_weights_and_refuses_foreign_ones(caches, tmp_path, capsys):
    from cirn_mj.train.loop import Trainer

    train(small(method="bc", episodes=200), out=tmp_path / "bc", progress=False)
    init = tmp_path / "bc" / "best.pt"
    trainer = Trainer(small(method="finetune", init=str(init)), tmp_path / "ft", progress=False)
    trainer.start()
    for key, value in read_checkpoint(init)["weights"].items():
        assert torch.equal(trainer.net.state_dict()[key], value.float()), key
    trainer.update()  # the A2C's update, from there
    assert trainer.stats.updates == 1
    record = read_checkpoint(init)
    for agent, suite, message in (("cirn", SUITE, "is a 'cirn' checkpoint; fine-tuning 'cirn-il' starts"),
                                  ("cirn-il", "zs-14-8", "was trained on suite 'zs-14-8', not 'zs-18-4'")):
        save_checkpoint(tmp_path / f"{agent}-{suite}.pt", {**record, "agent": agent, "suite": suite})
        result = run_cli(capsys, "train", "--agent", "cirn-il", "--method", "finetune", "--suite", SUITE,
                         "--init", tmp_path / f"{agent}-{suite}.pt", "--out", tmp_path / "refused")
        lines = [x for x in result.stderr.splitlines() if x.startswith("cirn-mj: error:")]
        assert result.returncode == 2 and len(lines) == 1 and message in lines[0], result.stderr
    assert not (tmp_path / "refused").exists()


@pytest.mark.parametrize("args, message", [
    (["--agent", "cirn-il", "--method", "ppo"], "unknown training method 'ppo'; allowed: a2c, bc, dagger, finetune"),
    (["--agent", "cirn-il"], "agent 'cirn-il' learns by imitation; train it with --method bc, dagger or finetune"),
    (["--agent", "cirn", "--method", "dagger"], "method 'dagger' trains cirn-il"),
    (["--agent", "cirn-il", "--method", "finetune"], "--init CHECKPOINT goes with --method finetune"),
    (["--agent", "cirn-il", "--method", "dagger", "--beta-episodes", "0"], "beta_episodes must be a positive"),
    (["--agent", "cirn-il", "--method", "dagger", "--student", "lazy"], "unknown student 'lazy'; allowed: sample"),
])
def test_bad_imitation_input(args, message, tmp_path, capsys):
    result = run_cli(capsys, "train", "--suite", SUITE, *args, "--out", tmp_path / "run")
    lines = [x for x in result.stderr.splitlines() if x.startswith("cirn-mj: error:")]
    assert result.returncode == 2 and len(lines) == 1 and message in lines[0], result.stderr
    assert not (tmp_path / "run").exists()


def test_an_a2c_run_records_what_it_recorded_before_the_methods():
    """An a2c config records every setting but the imitation ones, so its config.json and
    checkpoints are what they were; a shipped CIRN checkpoint (older still) reads as a2c."""
    from dataclasses import fields

    from cirn_mj.agents.learned import shipped_checkpoint
    from cirn_mj.train.config import IMITATION_FIELDS

    record = TrainConfig(agent="cirn", suite=SUITE).record()
    assert set(record) == {f.name for f in fields(TrainConfig)} - set(IMITATION_FIELDS)
    assert set(small().record()) == set(record) | set(IMITATION_FIELDS)
    shipped = read_checkpoint(shipped_checkpoint("cirn", SUITE))["training"]["config"]
    assert set(shipped) <= set(record) and TrainConfig.from_json(shipped).method == "a2c"
    assert TrainConfig(agent="cirn", suite=SUITE, beta_episodes=7).record()["beta_episodes"] == 7
