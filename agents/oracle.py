"""`oracle` (privileged): follows a shortest path to the nearest state from which the target
is visible, then calls Done. Its SR is 100% and its SPL 100% on every suite; anything less
means the benchmark, not the agent, is broken. Under noisy or physics motion it replans at
every step from the graph state nearest its true pose (`task.plan`): the ceiling of what a
perfect planner achieves under that noise."""

from __future__ import annotations

from cirn_mj.core.errors import CirnError
from cirn_mj.spec.rules import DONE


class OracleAgent:
    privileged = True  # the runner gives it `task.shortest_path`

    def reset(self, task) -> None:
        if task.shortest_path is None:
            raise CirnError("the oracle needs task.shortest_path (it is a privileged agent)")
        self._actions = list(task.shortest_path)
        self._plan = task.plan

    def act(self, observation) -> int:
        if self._plan is not None:
            return self._plan()
        return self._actions.pop(0) if self._actions else DONE
