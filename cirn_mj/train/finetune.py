"""Fine-tuning's start: the imitation checkpoint (`--init`) a `finetune` run's A2C begins
from, refused in one sentence unless it is one of the run's agent and suite. Apart from the
training loop (`cirn_mj.train.loop` reads it when a run starts), so that the imitation trainer,
which builds on the loop, and the loop import each other in one direction only."""

from __future__ import annotations

import torch

from cirn_mj.core.errors import CirnError
from cirn_mj.train.config import IMITATION_AGENTS, TrainConfig


def check_init(cfg: TrainConfig) -> dict:
    """The record of a fine-tuning run's `init` checkpoint, refused in one sentence unless it
    is an imitation checkpoint of the run's agent and suite."""
    from cirn_mj.agents.learned import read_checkpoint

    record = read_checkpoint(cfg.init)
    if record.get("agent") not in IMITATION_AGENTS or record.get("agent") != cfg.agent:
        raise CirnError(f"checkpoint {cfg.init!r} is a {record.get('agent')!r} checkpoint; fine-tuning "
                        f"{cfg.agent!r} starts from one of {cfg.agent!r} (an imitation run's best.pt)")
    if record.get("suite") != cfg.suite:
        raise CirnError(f"checkpoint {cfg.init!r} was trained on suite {record.get('suite')!r}, not "
                        f"{cfg.suite!r}; fine-tune from a checkpoint of the same suite")
    return record


def init_weights(cfg: TrainConfig, agent) -> dict:
    """The float32 weights of `cfg.init`, checked against `agent`'s network."""
    record = check_init(cfg)
    if record.get("network") != agent.network_config():
        raise CirnError(f"checkpoint {cfg.init!r} holds a network {record.get('network')!r}; "
                        f"{cfg.agent} builds {agent.network_config()!r}")
    return {k: v.to(torch.float32) for k, v in record["weights"].items()}
