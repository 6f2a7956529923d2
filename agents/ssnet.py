"""`ssnet`: the SSNet baseline (docs/design.md §3), in the same recurrent actor-critic as CIRN.

State: one row per class of a fixed vocabulary, the full one minus the suite's unseen
classes, `[present, xc, yc, area, cos(class, target)]` (`states.ssnet_state`); detections of
unseen classes are removed. Network: self-attention over the rows with `Linear(5, 5)`
queries, keys and values, flattened, then the shared LSTM and heads.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from cirn_mj.agents.learned import LearnedAgent, RecurrentActorCritic
from cirn_mj.agents.states import FEATURES, similarity_table, ssnet_state
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY


def ssnet_vocabulary(suite) -> list[int]:
    """Class ids of SSNet's rows for a suite: the vocabulary minus its unseen classes (the
    whole vocabulary without a suite)."""
    unseen = {CLASS_ID[c] for c in suite.unseen} if suite is not None else set()
    return [i for i in range(len(VOCABULARY)) if i not in unseen]


class SSNetNetwork(RecurrentActorCritic):
    def __init__(self, rows: int):
        super().__init__(rows * FEATURES)
        self.query = nn.Linear(FEATURES, FEATURES)
        self.key = nn.Linear(FEATURES, FEATURES)
        self.value = nn.Linear(FEATURES, FEATURES)

    def encode(self, state: torch.Tensor) -> torch.Tensor:
        q, k, v = self.query(state), self.key(state), self.value(state)
        attention = torch.softmax(q @ k.transpose(1, 2) / math.sqrt(FEATURES), dim=-1)
        return (attention @ v).flatten(1)


class SSNetAgent(LearnedAgent):
    name = "ssnet"

    def make_network(self, suite) -> SSNetNetwork:
        self._similarity = similarity_table()
        self._vocabulary = np.array(ssnet_vocabulary(suite), dtype=np.int64)
        return SSNetNetwork(len(self._vocabulary))

    def network_config(self) -> dict:
        return {"kind": "ssnet", "rows": [int(c) for c in self._vocabulary], "hidden": 512}

    def build_state(self, observations):
        return ssnet_state(observations, self._similarity, self._vocabulary)
