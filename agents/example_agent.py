"""A minimal third-party agent: copy this file anywhere and run

    cirn-mj eval --suite zs-18-4 --agent path/to/example_agent.py:TurnAndLookAgent

It uses only the observation: it calls Done when an instance of the target class is
detected within reach (`cirn_mj.spec.rules.within_reach`: 1.5 m, the task's success distance),
moves ahead when the target is in view but farther, and otherwise turns on the spot to look
around. The actions and the reach test come from `cirn_mj.spec.rules`, so the agent follows the
task's rules as they are rather than a copy of them.
"""

import numpy as np

from cirn_mj.spec.rules import DONE, MOVE_AHEAD, ROTATE_LEFT, within_reach


class TurnAndLookAgent:
    def reset(self, task):
        self.turns = 0

    def act(self, observation):
        n = observation["count"]
        is_target = observation["class_id"][:n] == observation["target"]
        if np.any(is_target & within_reach(observation["distance"][:n])):
            return DONE
        if np.any(is_target):
            return MOVE_AHEAD
        self.turns += 1
        return ROTATE_LEFT if self.turns % 8 else MOVE_AHEAD
