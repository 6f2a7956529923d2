"""What CIRN and SSNet share: the recurrent actor-critic head, checkpoints, and acting.

Both networks end the same way (docs/design.md §3): the flattened state, concatenated with the
previous step's action probabilities (6), goes through `LSTMCell(in, 512)`, then an actor
`Linear(512, 6)` and a critic `Linear(512, 1)`. A network's recurrent state is
`(h, c, previous action probabilities)`, zero at the start of an episode.

A checkpoint is a `torch.save` dict that loads with `torch.load(..., weights_only=True)`:
`{"format": CHECKPOINT_FORMAT, "agent", "suite", "network": {...}, "weights": state_dict,
"training": {...}}`, plus `"optimizer"` and `"rng"` in the training run's own checkpoints.
Shipped checkpoints store float16 weights (half the bytes); agents compute in float32 from
exactly those values.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from cirn_mj.core.errors import CirnError
from cirn_mj.core.paths import checkpoints_dir
from cirn_mj.spec.rules import N_ACTIONS

CHECKPOINT_FORMAT = "cirn-mj-checkpoint-1"
HIDDEN = 512
CHECKPOINTS_DIR = checkpoints_dir()


def shipped_checkpoint(agent: str, suite: str) -> Path:
    return CHECKPOINTS_DIR / f"{agent}-{suite}.pt"


class RecurrentActorCritic(nn.Module):
    """`encode(state) -> (B, features)` (the subclass's), then LSTMCell + actor + critic."""

    def __init__(self, features: int, hidden: int = HIDDEN):
        super().__init__()
        self.hidden = hidden
        self.lstm = nn.LSTMCell(features + N_ACTIONS, hidden)
        self.actor = nn.Linear(hidden, N_ACTIONS)
        self.critic = nn.Linear(hidden, 1)
        # As the released code (SAVN's norm_col_init): a near-uniform first policy, a
        # critic on the scale of the returns, zero LSTM biases.
        for layer, std in ((self.actor, 0.01), (self.critic, 1.0)):
            w = torch.randn_like(layer.weight)
            layer.weight.data = w * std / w.pow(2).sum(1, keepdim=True).sqrt()
            layer.bias.data.zero_()
        self.lstm.bias_ih.data.zero_()
        self.lstm.bias_hh.data.zero_()

    def encode(self, state: torch.Tensor) -> torch.Tensor:
        raise NotImplementedError

    def initial_state(self, batch: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        z = torch.zeros(batch, self.hidden)
        return z, z.clone(), torch.zeros(batch, N_ACTIONS)

    def forward(self, state: torch.Tensor, recurrent):
        """(logits (B, 6), value (B,), next recurrent state)."""
        h, c, probs = recurrent
        x = torch.cat([self.encode(state), probs], dim=1)
        h, c = self.lstm(x, (h, c))
        logits = self.actor(h)
        value = self.critic(h).squeeze(1)
        return logits, value, (h, c, torch.softmax(logits, dim=1).detach())


def reset_recurrent(recurrent, first: np.ndarray):
    """Zero the recurrent state of the slots where a new episode begins."""
    if not first.any():
        return recurrent
    keep = torch.from_numpy(~first).to(torch.float32).unsqueeze(1)
    return tuple(x * keep for x in recurrent)


def detach_recurrent(recurrent):
    return tuple(x.detach() for x in recurrent)


# --- checkpoints --------------------------------------------------------------------------------

def save_checkpoint(path: str | Path, record: dict) -> Path:
    """Write atomically (temporary file, then rename): a killed run never leaves half a file."""
    import io

    from cirn_mj.core.files import atomic_write

    buffer = io.BytesIO()
    torch.save(dict(record, format=CHECKPOINT_FORMAT), buffer)
    return atomic_write(path, buffer.getvalue())


def read_checkpoint(path: str | Path) -> dict:
    """A checkpoint's record; a missing, corrupt or foreign file is one clear `CirnError`."""
    path = Path(path)
    if not path.is_file():
        raise CirnError(f"checkpoint {str(path)!r} does not exist")
    try:
        # TorchVersion (a str) is allowed for files whose training record kept torch.__version__
        # as it is (runs before that record stored it as a plain string).
        with torch.serialization.safe_globals([torch.torch_version.TorchVersion]):
            record = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:
        raise CirnError(f"checkpoint {str(path)!r} is not a readable cirn-mj checkpoint "
                        f"({type(error).__name__}: {str(error).splitlines()[0][:120]})") from None
    if not isinstance(record, dict) or record.get("format") != CHECKPOINT_FORMAT:
        raise CirnError(f"checkpoint {str(path)!r} is not a cirn-mj checkpoint (format "
                        f"{record.get('format') if isinstance(record, dict) else None!r}; "
                        f"expected {CHECKPOINT_FORMAT!r})")
    return record


def half_weights(state_dict: dict) -> dict:
    return {k: v.detach().to(torch.float16).clone() for k, v in state_dict.items()}


class LearnedAgent:
    """An agent acting with a `RecurrentActorCritic` (see the protocol in `cirn_mj.agents`).

    Subclasses say `name`, build their network from the suite (`make_network`) and their
    state from observations (`build_state`). `checkpoint`: a path; without one, the shipped
    checkpoint of `suite` when there is one, else an untrained network (for training).
    Acting is greedy (the most probable action, as the released code evaluates) unless
    `greedy=False`, which samples from the policy with a generator seeded by `seed`.
    Without a suite or checkpoint (or with `untrained=True`, as training starts) the network
    is untrained, its initial weights drawn from `seed`.
    """

    name = "learned"

    def __init__(self, checkpoint: str | Path | None = None, suite=None, greedy: bool = True,
                 seed: int = 0, untrained: bool = False):
        from cirn_mj.tasks import load_suite

        self.suite = load_suite(suite) if suite is not None else None
        self.greedy = bool(greedy)
        self.generator = torch.Generator().manual_seed(int(seed))
        self.training_info: dict = {}
        self.checkpoint_path = None
        if checkpoint is None and self.suite is not None and not untrained:
            shipped = shipped_checkpoint(self.name, self.suite.name)
            if not shipped.is_file():
                raise CirnError(f"no shipped {self.name} checkpoint for suite {self.suite.name!r} "
                                f"({shipped}); train one with `cirn-mj train --agent {self.name} "
                                f"--suite {self.suite.name}` and pass --checkpoint")
            checkpoint = shipped
        record = read_checkpoint(checkpoint) if checkpoint is not None else None
        if record is not None:
            self._check_record(record, checkpoint)
            if self.suite is None:
                self.suite = load_suite(record["suite"])
        torch.manual_seed(int(seed))  # an untrained network's weights, reproducibly
        self.network = self.make_network(self.suite)
        if record is not None:
            self._load_weights(record, checkpoint)
            self.training_info = dict(record.get("training", {}))
            self.checkpoint_path = str(checkpoint)
        self.network.eval()
        self._recurrent = None

    # --- subclasses ----------------------------------------------------------------------------
    def make_network(self, suite) -> RecurrentActorCritic:
        raise NotImplementedError

    def network_config(self) -> dict:
        """What must match between a checkpoint and the network built for a suite."""
        return {}

    def build_state(self, observations: dict) -> np.ndarray:
        raise NotImplementedError

    # --- checkpoints ---------------------------------------------------------------------------
    def _check_record(self, record: dict, path) -> None:
        if record.get("agent") != self.name:
            raise CirnError(f"checkpoint {str(path)!r} is a {record.get('agent')!r} checkpoint, "
                            f"not {self.name!r}")
        if self.suite is not None and record.get("suite") != self.suite.name:
            raise CirnError(f"checkpoint {str(path)!r} was trained on suite {record.get('suite')!r}, "
                            f"not {self.suite.name!r}")

    def _load_weights(self, record: dict, path) -> None:
        if record.get("network") != self.network_config():
            raise CirnError(f"checkpoint {str(path)!r} holds a network {record.get('network')!r}; "
                            f"this {self.name} agent builds {self.network_config()!r}")
        weights = {k: v.to(torch.float32) for k, v in record["weights"].items()}
        try:
            self.network.load_state_dict(weights)
        except RuntimeError as error:
            raise CirnError(f"checkpoint {str(path)!r} does not fit the {self.name} network: "
                            f"{str(error).splitlines()[0][:200]}") from None

    # --- acting --------------------------------------------------------------------------------
    @torch.no_grad()
    def act_batch(self, observations: dict, first: np.ndarray) -> np.ndarray:
        first = np.asarray(first, dtype=bool)
        if self._recurrent is None or self._recurrent[0].shape[0] != len(first):
            self._recurrent = self.network.initial_state(len(first))
        self._recurrent = reset_recurrent(self._recurrent, first)
        state = torch.from_numpy(self.build_state(observations))
        logits, _, self._recurrent = self.network(state, self._recurrent)
        if self.greedy:
            return logits.argmax(dim=1).numpy()
        return torch.multinomial(torch.softmax(logits, 1), 1, generator=self.generator).squeeze(1).numpy()

    def reset(self, task) -> None:
        self._first = True

    def act(self, observation: dict) -> int:
        from cirn_mj.agents.states import stack_observations

        first = np.array([self._first])
        self._first = False
        if first[0]:
            self._recurrent = None
        return int(self.act_batch(stack_observations([observation]), first)[0])
