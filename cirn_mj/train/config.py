"""The settings of a training run, apart from the training loop (`cirn_mj.train.loop`), so that the
command line reads its defaults here without importing torch (`cirn-mj --help` stays fast)."""

from __future__ import annotations

from dataclasses import MISSING, asdict, dataclass, fields

from cirn_mj.core.errors import CirnError

LEARNED_AGENTS = ("cirn", "ssnet")  # trained by A2C from scratch (what `cirn-mj reproduce` trains)
# How a run learns (`cirn_mj.train.imitation` for all but a2c): "a2c", the paper's actor-critic
# from scratch; "bc", behaviour cloning on the graph teacher's rollouts; "dagger", the student
# drives (mixed with the teacher, beta decaying from 1) and the teacher labels every state;
# "finetune", the same A2C from an imitation checkpoint (`init`).
METHODS = ("a2c", "bc", "dagger", "finetune")
IMITATION_AGENTS = ("cirn-il",)  # the agents the imitation methods train
TRAINABLE_AGENTS = LEARNED_AGENTS + IMITATION_AGENTS
# Settings only imitation runs have: an a2c run's records leave them out at their defaults,
# so its config.json and checkpoints hold what they held before these existed.
IMITATION_FIELDS = ("method", "init", "beta_episodes", "student")
PAPER_EPISODES = 900_000  # the paper's training budget, the shipped models'

# The settings chosen on val for each agent (README, "Learning rate"): CIRN's learning rate on
# zs-18-4; SSNet's learning rate and entropy weight on cross-kitchen-living_room, among
# 1e-4 / 3e-4 / 1e-3 and 0.003 / 0.01 / 0.03. A config that leaves one unset gets its agent's.
AGENT_DEFAULTS = {
    "cirn": {"lr": 3e-4, "entropy_coef": 0.01},
    "ssnet": {"lr": 1e-3, "entropy_coef": 0.03},
    # cirn-il: CIRN's network by imitation; its rate chosen on zs-18-4 val (docs/training.md,
    # "Imitation"); the entropy weight is the A2C fine-tuning's (imitation has no entropy term).
    "cirn-il": {"lr": 1e-3, "entropy_coef": 0.01},
}
# A method's own settings over the agent's: fine-tuning is CIRN's A2C, at CIRN's chosen rate
# (not tuned apart; the imitation rate 1e-3 is for cross-entropy, not the actor-critic loss).
METHOD_DEFAULTS = {"finetune": {"lr": 3e-4}}


def chosen_settings(agent: str, method: str = "a2c") -> dict:
    """The learning rate and entropy weight a run of `agent` by `method` takes unless told."""
    return {**AGENT_DEFAULTS[agent], **METHOD_DEFAULTS.get(method, {})}


@dataclass
class TrainConfig:
    """Everything that decides a training run's result: the agent and suite, the budget, the
    batch (`num_envs` episodes stepped at once, `rollout` steps per update), the loss and
    optimiser settings, and how often the run is evaluated on val and checkpointed.

    `train(cfg)` runs it; it is saved as the run folder's `config.json` and inside every
    checkpoint, and `--resume` refuses a run whose saved config differs (except `episodes`
    and `eval_every`). The defaults are the ones the shipped checkpoints were trained with
    (the learning rate and entropy weight per agent: `AGENT_DEFAULTS`), and the `cirn-mj train`
    flags take theirs from here (`defaults()`).
    """

    agent: str
    suite: str
    episodes: int = PAPER_EPISODES
    seed: int = 0
    num_envs: int = 256
    rollout: int = 20
    lr: float | None = None  # None: the agent's (AGENT_DEFAULTS); the paper's 1e-4 was for A3C workers
    gamma: float = 0.99
    tau: float = 1.0
    entropy_coef: float | None = None  # None: the agent's (AGENT_DEFAULTS)
    value_coef: float = 0.5
    grad_clip: float = 100.0
    eval_every: int = 100  # updates between val evaluations and checkpoints
    val_episodes: int = 0  # 0: all of the suite's val episodes
    threads: int = 0  # torch threads; 0: every core
    # Other scenes than the suite's (e.g. a quick run on a few): train scenes, and scenes
    # on which val episodes of the seen classes are drawn with the suite's seed.
    train_scenes: list[str] | None = None
    val_scenes: list[str] | None = None
    # Or a scene set's rooms (`cirn-mj scene-sets`): its train split for training, its val split
    # for selection (the suite's number of val episodes, drawn with the suite's seed).
    scene_set: str | None = None
    # What the agent observes while training and at selection (`cirn_mj.robustness.perception`:
    # "gt", or "noisy:S" for the robustness track's noise-aware model); val runs under it too.
    perception: str = "gt"
    # How it learns (METHODS); `init`: the imitation checkpoint a "finetune" run starts from;
    # `beta_episodes`: DAgger's mixing schedule, the teacher's share of the actions falling
    # linearly from 1 to 0 over that many training episodes.
    method: str = "a2c"
    init: str | None = None
    beta_episodes: int = 200_000
    # DAgger's student, where it drives: "sample" draws from its policy, "greedy" takes its most
    # probable action (as it acts at evaluation).
    student: str = "sample"

    def __post_init__(self):
        if self.agent not in TRAINABLE_AGENTS:
            raise CirnError(f"unknown agent to train {self.agent!r}; allowed: {', '.join(TRAINABLE_AGENTS)}")
        self._check_method()
        for key, value in chosen_settings(self.agent, self.method).items():
            if getattr(self, key) is None:
                setattr(self, key, value)
        for key in ("episodes", "num_envs", "rollout", "eval_every"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise CirnError(f"{key} must be a positive integer, got {value!r}")
        if not self.lr > 0:
            raise CirnError(f"learning rate must be positive, got {self.lr!r}")
        if self.scene_set is not None:
            from cirn_mj.world.scene_sets import load_scene_set

            load_scene_set(self.scene_set)  # an unknown set fails here, naming the known ones
        from cirn_mj.robustness.perception import as_perception

        as_perception(self.perception)  # an unknown model or severity fails here
        if not self.entropy_coef >= 0:
            raise CirnError(f"entropy weight must be zero or positive, got {self.entropy_coef!r}")

    def _check_method(self) -> None:
        if self.method not in METHODS:
            raise CirnError(f"unknown training method {self.method!r}; allowed: {', '.join(METHODS)}")
        if self.method == "a2c" and self.agent in IMITATION_AGENTS:
            raise CirnError(f"agent {self.agent!r} learns by imitation; train it with --method bc, dagger "
                            "or finetune (A2C from scratch is agent 'cirn')")
        if self.method != "a2c" and self.agent not in IMITATION_AGENTS:
            raise CirnError(f"method {self.method!r} trains {', '.join(IMITATION_AGENTS)} (the paper's CIRN "
                            f"network by imitation), not {self.agent!r}; use --agent cirn-il")
        if (self.method == "finetune") != (self.init is not None):
            raise CirnError("--init CHECKPOINT goes with --method finetune, and finetune needs it "
                            "(the imitation checkpoint it starts from)")
        if self.student not in ("sample", "greedy"):
            raise CirnError(f"unknown student {self.student!r}; allowed: sample, greedy")
        if isinstance(self.beta_episodes, bool) or not isinstance(self.beta_episodes, int) or self.beta_episodes < 1:
            raise CirnError(f"beta_episodes must be a positive integer, got {self.beta_episodes!r}")

    def record(self) -> dict:
        """The config as saved (config.json, checkpoints): every field, except the imitation
        settings of an a2c run (`IMITATION_FIELDS`), which read back as their defaults."""
        record = asdict(self)
        if self.method == "a2c":
            defaults_ = {f.name: f.default for f in fields(self)}
            for key in IMITATION_FIELDS:
                if record[key] == defaults_[key]:
                    del record[key]
        return record

    def changed(self, saved: dict, may_differ=("episodes", "eval_every")) -> list[str]:
        """The settings of this config that differ from a saved run's (`saved`: its config
        record; a setting added since reads as its default), except those in `may_differ`
        (what a resumed run may change)."""
        before = self.from_json(saved)
        return sorted(f.name for f in fields(self)
                      if f.name not in may_differ and getattr(self, f.name) != getattr(before, f.name))

    @classmethod
    def from_json(cls, record: dict) -> TrainConfig:
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in record.items() if k in known})


def defaults(agent: str | None = None) -> dict:
    """Each setting's default, by field name (`agent` and `suite` have none); with `agent`,
    its learning rate and entropy weight filled in (else None: "the agent's")."""
    values = {f.name: f.default for f in fields(TrainConfig) if f.default is not MISSING}
    return {**values, **AGENT_DEFAULTS.get(agent, {})}
