"""`random`: uniformly one of the six actions, from a generator seeded per episode."""

from __future__ import annotations

import numpy as np

from cirn_mj.spec.rules import N_ACTIONS


class RandomAgent:
    def __init__(self, seed: int = 0):
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)

    def reset(self, task) -> None:
        # Per episode, so that a result does not depend on which episodes ran before it.
        self.rng = np.random.default_rng([self.seed, task.seed])

    def act(self, observation) -> int:
        return int(self.rng.integers(N_ACTIONS))
