"""Training CIRN and SSNet: synchronous batched advantage actor-critic on the vectorised env.

The paper trained with A3C (8-16 asynchronous workers on 4 GPUs); we keep its loss and
hyper-parameters and run `num_envs` episodes at once in `VectorObjectNavEnv` (seen classes,
train scenes, 30-step episodes, the suite's start rule), one rollout of `rollout` steps per
update. The loss is the released code's (SAVN's `a3c_loss`), per env, averaged over envs:

    sum over steps of  -log pi(a|s) * GAE  -  0.01 * entropy  +  0.5 * (0.5 * (R - V)^2)

with GAE(gamma 0.99, tau 1.0), gradient-norm clip 100 and Adam (amsgrad). An episode's end,
by Done or by the step limit, is terminal (no bootstrap), as there.

A run lives in one folder: `config.json`; `log.jsonl` (one line per evaluation);
`last.pt`, written atomically every `eval_every` updates with everything needed to continue
exactly (weights, optimiser, env slots and generator states, recurrent states); `best.pt`,
the weights that did best on the suite's val episodes (val scenes, seen classes, evaluation
lengths; test scenes are never looked at); and `curve.png`, redrawn at a checkpoint when
`CURVE_EVERY_S` have passed since the last drawing, and at the end (matplotlib takes some
0.3 s a drawing, more than a short run's updates between checkpoints). `--resume` continues from
`last.pt`, and a resumed run ends with the same weights as one never interrupted.

Suites that train alike (`training_inputs`: the same train rooms, seen classes, episode length,
start rule and network, as the two cross-scene suites from kitchens) get the same weights,
step for step, from the same config and seed; only their val episodes, and so the kept
checkpoint, differ. One run then serves them all (`twins`): it evaluates each twin's val
episodes at every checkpoint and writes each twin's `config.json`, `log.jsonl`, `best.pt` and
`curve.png` to the twin's own folder, what training it alone would have written (`last.pt`,
which carries the twins' selection state too, stays in the run's own folder).

A run's settings are a `TrainConfig` (`cirn_mj.train.config`); shipping its kept checkpoint
is `cirn_mj.train.shipping`. Its `method` says how it learns: "a2c" is this module's loop;
"bc" and "dagger" (agent cirn-il) imitate the navigation graph's teacher with the same
machinery (`cirn_mj.train.imitation`, `cirn_mj.train.teacher`); "finetune" is this A2C
started from an imitation checkpoint (`init`).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np
import torch

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.provenance import machine
from cirn_mj.train.config import TrainConfig

CURVE_EVERY_S = 30.0  # the least wall time between two drawings of curve.png during a run


def default_run_dir(agent: str, suite: str, seed: int, method: str = "a2c") -> Path:
    """`runs/<agent>-<suite>-seed<k>` in the data folder; an imitation method's run (which
    a fine-tuning run of the same agent starts from) has `-<method>` after it."""
    from cirn_mj.core.paths import cache_dir

    tag = "" if method == "a2c" else f"-{method}"
    return cache_dir() / "runs" / f"{agent}-{suite}-seed{seed}{tag}"


def _agent_class(name: str):
    from cirn_mj.agents.cirn import CirnAgent
    from cirn_mj.agents.cirn_il import CirnILAgent
    from cirn_mj.agents.ssnet import SSNetAgent

    return {"cirn": CirnAgent, "ssnet": SSNetAgent, "cirn-il": CirnILAgent}[name]


@dataclass
class _Stats:
    """Counters of finished training episodes (since the start of the run)."""

    episodes: int = 0
    env_steps: int = 0
    updates: int = 0
    successes: int = 0
    wall_s: float = 0.0
    recent_success: list = field(default_factory=list)  # of the last few thousand episodes
    recent_reward: list = field(default_factory=list)


@dataclass
class _Selection:
    """Checkpoint selection for one suite: its val episodes, the agent that plays them with the
    weights being trained, the best val SR so far, its log, and the folder its `best.pt`,
    `log.jsonl` and `curve.png` go to."""

    suite: object
    out: Path
    specs: list
    agent: object
    best_val: float = -1.0
    log: list = field(default_factory=list)


def _scenes(cfg: TrainConfig, suite) -> tuple[list[str], list[str] | None, int]:
    """Train scenes, val scenes (None: the suite's committed val episodes) and how many val
    episodes to draw on them."""
    if cfg.scene_set:
        from cirn_mj.world.scene_sets import load_scene_set

        scene_set = load_scene_set(cfg.scene_set)
        train = scene_set.names("train", suite.train_room_types)
        val = scene_set.names("val", suite.train_room_types)
        if not train or not val:
            raise CirnError(f"scene set {cfg.scene_set!r} has no train or no val rooms of "
                            f"{', '.join(suite.train_room_types)}")
        return (cfg.train_scenes or train, cfg.val_scenes or val,
                suite.episodes_per_room * len(suite.train_room_types))
    return cfg.train_scenes or suite.scenes("train"), cfg.val_scenes, 200


def training_inputs(cfg: TrainConfig, suite, agent=None) -> dict:
    """What a run's weights depend on besides its `TrainConfig`: two suites that agree on all
    of it train the same weights from the same config (`agent`: one built for `suite`)."""
    from cirn_mj.tasks import load_suite

    suite = load_suite(suite) if isinstance(suite, str) else suite
    agent = agent or _agent_class(cfg.agent)(suite=suite, untrained=True)
    return {"train rooms": list(_scenes(cfg, suite)[0]), "seen classes": suite.seen,
            "episode length": suite.train_steps, "start rule": suite.start_rule,
            "network": agent.network_config()}


def shared_trainings(cfg: TrainConfig, suites) -> list[tuple[str, list[str]]]:
    """`suites` (names) grouped by what they train on (`training_inputs` under `cfg`'s agent
    and settings): (the suite whose run trains, the twins it also selects for), in order."""
    groups: list[tuple[dict, str, list[str]]] = []
    for name in suites:
        inputs = training_inputs(replace(cfg, suite=name), name)
        for key, _, twins in groups:
            if key == inputs:
                twins.append(name)
                break
        else:
            groups.append((inputs, name, []))
    return [(first, twins) for _, first, twins in groups]


def a2c_loss(logps, entropies, values, rewards, dones, bootstrap, cfg: TrainConfig):
    """The released code's actor-critic loss over one rollout (lists of (N,) tensors)."""
    T = len(rewards)
    R = bootstrap
    gae = torch.zeros_like(bootstrap)
    next_value = bootstrap
    policy_loss = value_loss = 0.0
    for t in reversed(range(T)):
        alive = 1.0 - dones[t]
        R = rewards[t] + cfg.gamma * R * alive
        advantage = R - values[t]
        value_loss = value_loss + 0.5 * advantage.pow(2).mean()
        delta = rewards[t] + cfg.gamma * next_value * alive - values[t].detach()
        gae = gae * cfg.gamma * cfg.tau * alive + delta
        policy_loss = policy_loss - (logps[t] * gae).mean() - cfg.entropy_coef * entropies[t].mean()
        next_value = values[t].detach()
    return policy_loss + cfg.value_coef * value_loss


class Trainer:
    """One training run (see the module docstring)."""

    def __init__(self, cfg: TrainConfig, out: Path, cache_directory=None, progress: bool = True,
                 twins: dict | None = None):
        """`twins`: {suite name: run folder} of suites that train alike (module docstring)."""
        from cirn_mj.envs.vector_env import VectorObjectNavEnv
        from cirn_mj.tasks import load_suite

        self.cfg, self.out, self.progress = cfg, Path(out), progress
        self._curves_drawn = -CURVE_EVERY_S  # the first checkpoint draws its curves
        self.cache_directory = cache_directory
        self.suite = load_suite(cfg.suite)
        if cfg.threads:
            torch.set_num_threads(cfg.threads)
        cls = _agent_class(cfg.agent)
        self.agent = cls(suite=self.suite, untrained=True, seed=cfg.seed)
        self.net = self.agent.network
        self.net.train()
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=cfg.lr, amsgrad=True)
        self.generator = torch.Generator().manual_seed(cfg.seed)
        twins = dict(twins or {})
        suites = [self.suite, *(self._twin_suite(name) for name in twins)]
        scenes = _scenes(cfg, self.suite)[0]
        if cfg.scene_set:  # a set's rooms: generated and cached first, on every core
            from cirn_mj.scenegen.prepare import prepare_scenes

            needed = set(scenes).union(*(_scenes(cfg, suite)[1] or () for suite in suites))
            prepare_scenes(sorted(needed), cache_directory, progress=progress)
        self.env = VectorObjectNavEnv(scenes, cfg.num_envs, max_steps=self.suite.train_steps,
                                      targets=self.suite.seen, seed=cfg.seed,
                                      start_rule=self.suite.start_rule,
                                      cache_directory=cache_directory, perception=cfg.perception)
        outs = [self.out, *map(Path, twins.values())]
        self.selections = [self._selection(suite, path) for suite, path in zip(suites, outs)]
        self.stats = _Stats()
        self._returns = np.zeros(cfg.num_envs, dtype=np.float64)

    def _twin_suite(self, name: str):
        from cirn_mj.tasks import load_suite

        suite = load_suite(name)
        if suite.name == self.suite.name:
            raise CirnError(f"suite {suite.name!r} is the run's own; list only other suites as twins")
        mine = training_inputs(self.cfg, self.suite, self.agent)
        theirs = training_inputs(replace(self.cfg, suite=suite.name), suite)
        differ = [key for key in mine if mine[key] != theirs[key]]
        if differ:
            raise CirnError(f"suite {suite.name!r} does not train like {self.suite.name!r} (their "
                            f"{', '.join(differ)} differ), so one run cannot serve both; train it on its own")
        return suite

    def _selection(self, suite, out: Path) -> _Selection:
        """The val episodes of `suite` (its committed ones, or drawn on the val scenes with its
        seed) and an agent built for it that acts with the weights being trained, greedily."""
        from cirn_mj.eval.runner import specs_for

        cfg = self.cfg
        _, val_scenes, val_count = _scenes(cfg, suite)
        if val_scenes:
            from cirn_mj.nav.episodes import sample_episodes

            episodes = sample_episodes(val_scenes, cfg.val_episodes or val_count, seed=suite.seed,
                                       targets=suite.seen, cache_directory=self.cache_directory,
                                       start_rule=suite.start_rule)
        else:
            episodes = suite.episodes("val")
        if cfg.val_episodes:
            episodes = episodes[:cfg.val_episodes]
        agent = _agent_class(cfg.agent)(suite=suite, untrained=True)
        agent.network = self.net
        return _Selection(suite, out, specs_for(episodes, "val", suite.seed), agent)

    @property
    def twins(self) -> list[_Selection]:
        return self.selections[1:]

    @property
    def best_val(self) -> float:
        return self.selections[0].best_val

    @property
    def log(self) -> list[dict]:
        return self.selections[0].log

    # --- state of a run --------------------------------------------------------------------------
    def _snapshot(self) -> dict:
        env = self.env
        return {
            "agent": self.cfg.agent, "suite": self.suite.name, "config": self.cfg.record(),
            "network": self.agent.network_config(), "weights": self.net.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "rng": {"torch": self.generator.get_state(),
                    "env": json.dumps(env.rng.bit_generator.state)},
            "env": {k: torch.from_numpy(getattr(env, k).copy())
                    for k in ("scene", "target", "state", "steps", "best_sim", "optimal")},
            "recurrent": list(self.recurrent), "first": torch.from_numpy(self.first.copy()),
            "returns": torch.from_numpy(self._returns.copy()),
            "stats": asdict(self.stats), "best_val": self.best_val, "log": json.dumps(self.log),
            "twins": json.dumps({t.suite.name: {"best_val": t.best_val, "log": t.log} for t in self.twins}),
        }

    def _restore(self, record: dict) -> None:
        env = self.env
        self.net.load_state_dict(record["weights"])
        self.optimizer.load_state_dict(record["optimizer"])
        self.generator.set_state(record["rng"]["torch"])
        env.rng.bit_generator.state = json.loads(record["rng"]["env"])
        for k, v in record["env"].items():
            getattr(env, k)[:] = v.numpy()
        self.recurrent = tuple(record["recurrent"])
        self.first = record["first"].numpy().copy()
        self._returns = record["returns"].numpy().copy()
        self.stats = _Stats(**record["stats"])
        for selection, (best, log) in zip(self.selections, self._selection_state(record)):
            selection.best_val, selection.log = best, log
        self.obs = env.observe()

    def _selection_state(self, record: dict) -> list[tuple[float, list]]:
        """(best val SR, log) of each selection as `record` saved them; the twins must be the
        run's (a `last.pt` from before twins existed has none)."""
        twins = json.loads(record.get("twins", "{}"))
        if sorted(twins) != sorted(t.suite.name for t in self.twins):
            raise CirnError(f"the run in {str(self.out)!r} also selects for "
                            f"{', '.join(sorted(twins)) or 'no other suite'}; resume it with the same twins")
        return [(float(record["best_val"]), json.loads(record["log"]))] + [
            (float(twins[t.suite.name]["best_val"]), twins[t.suite.name]["log"]) for t in self.twins]

    def start(self, resume: bool = False) -> None:
        from cirn_mj.agents.learned import read_checkpoint

        last = self.out / "last.pt"
        check_run_folder(self.out, resume, [t.out for t in self.twins])
        if resume:
            record = read_checkpoint(last)
            changed = self.cfg.changed(record["config"])
            if record.get("agent") != self.cfg.agent or record.get("suite") != self.suite.name or changed:
                raise CirnError(f"the run in {str(self.out)!r} is {record.get('agent')!r} on "
                                f"{record.get('suite')!r} with other settings ({', '.join(changed) or 'agent/suite'}); "
                                "resume it with the same ones")
            self.recurrent = self.net.initial_state(self.cfg.num_envs)
            self.first = np.ones(self.cfg.num_envs, dtype=bool)
            self._restore(record)
        else:
            if self.cfg.init is not None:  # fine-tuning: the imitation weights (a resumed run has its own)
                from cirn_mj.train.finetune import init_weights

                self.net.load_state_dict(init_weights(self.cfg, self.agent))
            self.obs, _ = self.env.reset(seed=self.cfg.seed)
            self.recurrent = self.net.initial_state(self.cfg.num_envs)
            self.first = np.ones(self.cfg.num_envs, dtype=bool)
        # (rewritten on resume: a run resumed with a larger budget states the one it trains to)
        for selection in self.selections:
            config = self.config_of(selection).record()
            atomic_write(selection.out / "config.json", (json.dumps(config, indent=1) + "\n").encode())

    def config_of(self, selection: _Selection) -> TrainConfig:
        """The run's settings as those of `selection`'s suite (what training it alone states)."""
        return replace(self.cfg, suite=selection.suite.name)

    # --- one update ----------------------------------------------------------------------------
    def update(self) -> None:
        from cirn_mj.agents.learned import detach_recurrent, reset_recurrent

        cfg, env, net = self.cfg, self.env, self.net
        logps, entropies, values, rewards, dones = [], [], [], [], []
        recurrent = detach_recurrent(self.recurrent)
        obs, first = self.obs, self.first
        for _ in range(cfg.rollout):
            recurrent = reset_recurrent(recurrent, first)
            state = torch.from_numpy(self.agent.build_state(obs))
            logits, value, recurrent = net(state, recurrent)
            logp_all = torch.log_softmax(logits, dim=1)
            probs = logp_all.exp()
            action = torch.multinomial(probs.detach(), 1, generator=self.generator).squeeze(1)
            obs, reward, terminated, truncated, info = env.step(action.numpy())
            done = terminated | truncated
            logps.append(logp_all.gather(1, action.unsqueeze(1)).squeeze(1))
            entropies.append(-(probs * logp_all).sum(1))
            values.append(value)
            rewards.append(torch.from_numpy(reward))
            dones.append(torch.from_numpy(done.astype(np.float32)))
            self._count(done, info["success"], reward)
            first = done
        with torch.no_grad():
            state = torch.from_numpy(self.agent.build_state(obs))
            _, bootstrap, _ = net(state, reset_recurrent(recurrent, first))
        loss = a2c_loss(logps, entropies, values, rewards, dones, bootstrap, cfg)
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), cfg.grad_clip)
        self.optimizer.step()
        self.obs, self.first, self.recurrent = obs, first, recurrent
        self.stats.updates += 1
        self.stats.env_steps += cfg.rollout * cfg.num_envs

    def _count(self, done: np.ndarray, success: np.ndarray, reward: np.ndarray) -> None:
        # Episode returns are summed per slot; a slot's sum is read when its episode ends.
        self._returns += reward
        n = int(done.sum())
        if n:
            s = self.stats
            s.episodes += n
            s.successes += int(success[done].sum())
            s.recent_success = (s.recent_success + success[done].astype(int).tolist())[-4096:]
            s.recent_reward = (s.recent_reward + np.round(self._returns[done], 3).tolist())[-4096:]
            self._returns[done] = 0.0

    # --- evaluation and checkpoints -------------------------------------------------------------
    def val_records(self, selection: _Selection | None = None) -> list:
        """The val episodes of `selection` (default: the run's own suite) played greedily by the
        weights being trained, under the run's perception (selection judges the model as it
        was trained to see)."""
        from cirn_mj.eval.runner import run_episodes

        selection = selection or self.selections[0]
        self.net.eval()
        try:
            return run_episodes(selection.agent, selection.specs, batch=256,
                                cache_directory=self.cache_directory, perception=self.cfg.perception)
        finally:
            self.net.train()

    def evaluate(self, selection: _Selection | None = None) -> dict:
        from cirn_mj.eval.metrics import compute_metrics

        start = time.perf_counter()
        m = compute_metrics(self.val_records(selection))
        return {"val_SR": m["L>=1"]["SR"], "val_SPL": m["L>=1"]["SPL"],
                "val_SR_L>=5": m["L>=5"]["SR"], "val_mean_length": m["mean_length"], "val_seconds": round(time.perf_counter() - start, 2)}

    def checkpoint(self) -> dict:
        """Evaluate every selection's val episodes, keep each one's best weights, and write
        `last.pt`, the logs and the curves; returns the run's own log row."""
        from cirn_mj.agents.learned import save_checkpoint

        row = self._row()
        for selection in self.selections:
            selected = {**row, **self.evaluate(selection)}
            selection.log.append(selected)
            if selected["val_SR"] > selection.best_val:
                selection.best_val = selected["val_SR"]
                save_checkpoint(selection.out / "best.pt", {
                    "agent": self.cfg.agent, "suite": selection.suite.name,
                    "network": self.agent.network_config(), "weights": self.net.state_dict(),
                    "training": self.training_info(selected, selection)})
        save_checkpoint(self.out / "last.pt", self._snapshot())
        for selection in self.selections:
            lines = "".join(json.dumps(r) + "\n" for r in selection.log)
            atomic_write(selection.out / "log.jsonl", lines.encode())
        if time.monotonic() - self._curves_drawn >= CURVE_EVERY_S:
            self.draw_curves()
        return self.log[-1]

    def _row(self) -> dict:
        """A log row's training columns (before the val ones)."""
        s = self.stats
        return {"updates": s.updates, "episodes": s.episodes, "env_steps": s.env_steps,
                "wall_s": round(s.wall_s, 1),
                "train_SR": round(100.0 * float(np.mean(s.recent_success)), 2) if s.recent_success else 0.0,
                "train_reward": round(float(np.mean(s.recent_reward)), 3) if s.recent_reward else 0.0}

    def draw_curves(self) -> None:
        """Write every selection's `curve.png` from its log."""
        for selection in self.selections:
            plot_curve(selection.log, selection.out / "curve.png", f"{self.cfg.agent} on {selection.suite.name}")
        self._curves_drawn = time.monotonic()

    def training_info(self, row: dict, selection: _Selection | None = None) -> dict:
        info = {"episodes": row["episodes"], "env_steps": row["env_steps"], "updates": row["updates"],
                "wall_s": row["wall_s"], "val_SR": row["val_SR"], "val_SPL": row["val_SPL"],
                "config": self.config_of(selection or self.selections[0]).record(), "machine": machine(),
                "torch_threads": torch.get_num_threads()}
        if selection is not None and selection is not self.selections[0]:
            info["trained_with"] = self.suite.name  # one run for both (module docstring)
        return info

    # --- the loop -------------------------------------------------------------------------------
    def run(self) -> dict:
        from tqdm import tqdm

        cfg, s = self.cfg, self.stats
        bar = tqdm(total=cfg.episodes, initial=min(s.episodes, cfg.episodes), unit="ep",
                   desc=f"training {cfg.agent} on {self.suite.name}", disable=not self.progress,
                   dynamic_ncols=True, smoothing=0.05)
        try:
            while s.episodes < cfg.episodes:
                start = time.perf_counter()
                before = s.episodes
                self.update()
                s.wall_s += time.perf_counter() - start
                bar.update(min(s.episodes, cfg.episodes) - min(before, cfg.episodes))
                if s.updates % cfg.eval_every == 0:
                    row = self.checkpoint()
                    bar.set_postfix(steps_s=f"{s.env_steps / max(s.wall_s, 1e-9):,.0f}",
                                    reward=f"{row['train_reward']:.2f}", train_SR=f"{row['train_SR']:.1f}",
                                    val_SR=f"{row['val_SR']:.1f}", best=f"{self.best_val:.1f}")
            if not self.log or self.log[-1]["updates"] != s.updates:
                self.checkpoint()
            self.draw_curves()  # the whole run's, however soon after the last drawing
        finally:
            bar.close()
        result = {"best_val_SR": self.best_val, **self.log[-1]}
        if self.twins:
            result["twins"] = {t.suite.name: {"best_val_SR": t.best_val, **t.log[-1], "out": str(t.out)}
                               for t in self.twins}
        return result


def check_run_folder(out: Path, resume: bool, twins=()) -> None:
    """A run starts in a folder without one and resumes in a folder with one; a twin's folder
    (`twins`) holds nothing of another run when the run starts."""
    last = Path(out) / "last.pt"
    if resume and not last.is_file():
        trained_with = _trained_with(Path(out))
        if trained_with:  # a twin: the run that trained it holds the one last.pt of both
            raise CirnError(f"{str(out)!r} was trained by a run on {trained_with!r} that also selected "
                            f"for its suite; resume that run (with --also-select-for), which resumes both")
        raise CirnError(f"nothing to resume in {str(out)!r} (no last.pt); start the run without "
                        "--resume")
    if not resume and last.is_file():
        raise CirnError(f"{str(out)!r} already holds a run; continue it with --resume or choose "
                        "another --out")
    for twin in twins:
        if not resume and any((Path(twin) / name).exists() for name in ("last.pt", "log.jsonl", "best.pt")):
            raise CirnError(f"{str(twin)!r} already holds a run; a twin's folder must be empty "
                            "when the run starts")


def _trained_with(folder: Path) -> str | None:
    """The suite of the run that kept `folder`'s `best.pt` for it as a twin (None otherwise)."""
    from cirn_mj.agents.learned import read_checkpoint

    if not (folder / "best.pt").is_file():
        return None
    return read_checkpoint(folder / "best.pt").get("training", {}).get("trained_with")


def train(cfg: TrainConfig, out: Path | None = None, resume: bool = False, twins: dict | None = None,
          trainer_class=None, **kwargs) -> dict:
    """Train (or `resume`) one run in `out`; `twins`: {suite: folder} it also selects for.
    `trainer_class`: the run's trainer, for a bc or dagger run the imitation one
    (`cirn_mj.train.imitation.train` passes it)."""
    out = Path(out) if out else default_run_dir(cfg.agent, cfg.suite, cfg.seed, cfg.method)
    trainer_class = trainer_class or Trainer
    if cfg.method in ("bc", "dagger") and trainer_class is Trainer:
        raise CirnError(f"a {cfg.method} run trains with cirn_mj.train.imitation.train, not the A2C loop's")
    check_run_folder(out, resume, (twins or {}).values())  # before anything is built
    if cfg.init is not None and not resume:
        from cirn_mj.train.finetune import check_init

        check_init(cfg)  # a foreign checkpoint is refused before anything is built
    trainer = trainer_class(cfg, out, twins=twins, **kwargs)
    trainer.start(resume=resume)
    result = trainer.run()
    result["out"] = str(out)
    return result


def read_config(run_dir: str | Path) -> dict:
    """A run's `config.json`: its `TrainConfig` as a dict (a resumed run's latest budget)."""
    return json.loads((Path(run_dir) / "config.json").read_text())


def read_log(run_dir: str | Path) -> list[dict]:
    """A run's `log.jsonl`: one record per val evaluation."""
    path = Path(run_dir) / "log.jsonl"
    if not path.is_file():
        raise CirnError(f"{str(run_dir)!r} is not a training run folder (no log.jsonl)")
    return [json.loads(x) for x in path.read_text().splitlines()]


def plot_curve(log: list[dict], path: Path, title: str) -> None:
    """Train and val success rate against training episodes, the kept checkpoint marked."""
    from cirn_mj.core.plots import figure, save_png, success_axes

    if not log:
        return
    episodes = [r["episodes"] for r in log]
    fig, ax = figure()
    ax.plot(episodes, [r["train_SR"] for r in log], label="train SR (30-step episodes, sampled)",
            color="#9aa5b1")
    ax.plot(episodes, [r["val_SR"] for r in log], label="val SR (val scenes, greedy)", color="#1f6feb")
    best = max(range(len(log)), key=lambda i: (log[i]["val_SR"], -i))
    ax.scatter([episodes[best]], [log[best]["val_SR"]], color="#d1242f", zorder=3,
               label=f"kept: {log[best]['val_SR']:.1f}% at {episodes[best]:,} episodes")
    success_axes(ax, title)
    ax.legend(loc="lower right", fontsize=8)
    save_png(fig, path)


def compare_runs(run_dirs, out: Path, title: str = "val SR of training runs") -> Path:
    """Val SR against training episodes of several runs on one plot (their config in the
    legend): how learning rates and batches were chosen."""
    from cirn_mj.core.plots import figure, save_png, success_axes

    fig, ax = figure()
    for run in map(Path, run_dirs):
        log = read_log(run)
        cfg = read_config(run)
        ax.plot([r["episodes"] for r in log], [r["val_SR"] for r in log],
                label=f"{cfg['agent']} {cfg['suite']}, lr {cfg['lr']:g}, {cfg['num_envs']} envs x {cfg['rollout']}")
    success_axes(ax, title, ylabel="val SR (%)")
    ax.legend(loc="lower right", fontsize=8)
    return save_png(fig, out)
