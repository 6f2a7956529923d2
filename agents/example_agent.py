"""A minimal third-party agent: copy this file anywhere and run

    cirn-mj eval --suite zs-18-4 --agent path/to/example_agent.py:TurnAndLookAgent

It uses only the observation: it calls Done when an instance of the target class is
detected within 1.5 m, moves ahead when the target is in view but farther, and otherwise
turns on the spot to look around.
"""

import numpy as np

MOVE_AHEAD, ROTATE_LEFT, DONE = 0, 1, 5


class TurnAndLookAgent:
    def reset(self, task):
        self.turns = 0

    def act(self, observation):
        n = observation["count"]
        is_target = observation["class_id"][:n] == observation["target"]
        if np.any(is_target & (observation["distance"][:n] <= 1.5)):
            return DONE
        if np.any(is_target):
            return MOVE_AHEAD
        self.turns += 1
        return ROTATE_LEFT if self.turns % 8 else MOVE_AHEAD
