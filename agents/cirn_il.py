"""`cirn-il`: the paper's CIRN network, unchanged (`agents/cirn.py`), trained by imitation of
the navigation graph's optimal actions (`cirn-mj train --agent cirn-il --method dagger`, then
optionally `--method finetune` with the A2C; `cirn_mj.train.imitation`) instead of by A2C
from scratch. Same state, same weights layout, same greedy acting; only the name differs, so
its checkpoints (`agents/checkpoints/cirn-il-<suite>.pt`) are never taken for the paper's.
"""

from __future__ import annotations

from cirn_mj.agents.cirn import CirnAgent


class CirnILAgent(CirnAgent):
    name = "cirn-il"
