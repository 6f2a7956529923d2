"""The settings of a training run, apart from the training loop (`cirn_mj.train.loop`), so that the
command line reads its defaults here without importing torch (`cirn-mj --help` stays fast)."""

from __future__ import annotations

from dataclasses import MISSING, dataclass, fields

from cirn_mj.core.errors import CirnError

LEARNED_AGENTS = ("cirn", "ssnet")
PAPER_EPISODES = 900_000  # the paper's training budget, the shipped models'

# The settings chosen on val for each agent (README, "Learning rate"): CIRN's learning rate on
# zs-18-4; SSNet's learning rate and entropy weight on cross-kitchen-living_room, among
# 1e-4 / 3e-4 / 1e-3 and 0.003 / 0.01 / 0.03. A config that leaves one unset gets its agent's.
AGENT_DEFAULTS = {
    "cirn": {"lr": 3e-4, "entropy_coef": 0.01},
    "ssnet": {"lr": 1e-3, "entropy_coef": 0.03},
}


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

    def __post_init__(self):
        if self.agent not in LEARNED_AGENTS:
            raise CirnError(f"unknown agent to train {self.agent!r}; allowed: {', '.join(LEARNED_AGENTS)}")
        for key, value in AGENT_DEFAULTS[self.agent].items():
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
