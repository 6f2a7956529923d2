"""A minimal third-party agent that sees pixels: copy this file anywhere and run

    cirn-mj eval --suite zs-18-4 --agent path/to/example_pixel_agent.py:DepthWanderer --mode online

Declaring `observations` makes the runner render them for it (online only: caches hold no
images), at `image_size` pixels square. Each observation then also carries

- `rgb`: (N, N, 3) uint8, the ego camera's colour image;
- `depth`: (N, N) float32 metres along the optical axis (0: nothing drawn);
- `pose`: (x, y, heading radians) relative to the episode's start (GPS+compass).

It wanders by depth: Done when the target class is detected within reach (the detections
give its class and distance), towards the target while it is in view, else ahead while the
floor in front is clear for half a metre and otherwise a turn toward the side whose view is
deeper. It uses the colour image only to break ties: where both sides are as deep, it turns
toward the busier one (more colour variation: furniture rather than bare wall), where
objects, the target among them, are more likely. It is an example of the interface, not a
strong agent: see `frontier` (agents/frontier.py) for a mapping one.
"""

import numpy as np

from cirn_mj.envs.sensors import IMAGE_SIZE as DETECTION_VIEW
from cirn_mj.spec.rules import DONE, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT, within_reach

CLEAR_METRES = 0.5  # free depth needed straight ahead to move (a move is 0.25 m, radius 0.2)


class DepthWanderer:
    observations = ("rgb", "depth")
    image_size = 64

    def reset(self, task):
        pass

    def act(self, observation):
        n = observation["count"]
        is_target = observation["class_id"][:n] == observation["target"]
        if np.any(is_target & within_reach(observation["distance"][:n])):
            return DONE
        depth, rgb = observation["depth"], observation["rgb"]
        size = depth.shape[0]
        # the middle third of the image, below the horizon line: what the next moves walk into
        ahead = depth[size // 2:, size // 3: 2 * size // 3]
        clear = ahead[ahead > 0].min(initial=np.inf) > CLEAR_METRES
        if np.any(is_target):  # turn to face it (boxes are in the detection view's pixels)
            x1, _, x2, _ = observation["boxes"][:n][is_target][0]
            off = (x1 + x2) / 2 / DETECTION_VIEW - 0.5
            if abs(off) > 0.2:
                return ROTATE_LEFT if off < 0 else ROTATE_RIGHT
        if clear:
            return MOVE_AHEAD
        left, right = depth[:, : size // 2], depth[:, size // 2:]
        if abs(left.mean() - right.mean()) > 0.1:
            return ROTATE_LEFT if left.mean() > right.mean() else ROTATE_RIGHT
        busy_left = rgb[:, : size // 2].std()
        busy_right = rgb[:, size // 2:].std()
        return ROTATE_LEFT if busy_left >= busy_right else ROTATE_RIGHT
