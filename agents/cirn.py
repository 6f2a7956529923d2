"""`cirn`: the Class-Independent Relationship Network (docs/design.md §3, after the paper and its code).

State: 20 x 5 similarity-ranked rows `[h, s, xc, yc, area]` (`states.cirn_state`). Network:
five layers `ReLU(Linear(20, 20))` acting along the 20 ranked slots (a learned dense
relation over slots, shared across the 5 features: the paper's "GCN"), flattened to 100,
then the shared recurrent actor-critic (`learned.RecurrentActorCritic`).
"""

from __future__ import annotations

import torch
from torch import nn

from cirn_mj.agents.learned import LearnedAgent, RecurrentActorCritic
from cirn_mj.agents.states import CIRN_ROWS, FEATURES, cirn_state, similarity_table

GCN_LAYERS = 5


class CirnNetwork(RecurrentActorCritic):
    def __init__(self, rows: int = CIRN_ROWS, layers: int = GCN_LAYERS):
        super().__init__(rows * FEATURES)
        self.gcn = nn.ModuleList(nn.Linear(rows, rows) for _ in range(layers))

    def encode(self, state: torch.Tensor) -> torch.Tensor:
        x = state.transpose(1, 2)  # (B, 5, 20): each feature's column over the ranked slots
        for layer in self.gcn:
            x = torch.relu(layer(x))
        return x.transpose(1, 2).flatten(1)


class CirnAgent(LearnedAgent):
    name = "cirn"

    def make_network(self, suite) -> CirnNetwork:
        self._similarity = similarity_table()
        return CirnNetwork()

    def network_config(self) -> dict:
        return {"kind": "cirn", "rows": CIRN_ROWS, "gcn_layers": GCN_LAYERS, "hidden": 512}

    def build_state(self, observations):
        return cirn_state(observations, self._similarity)
