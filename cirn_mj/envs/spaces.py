"""The detection observation's gymnasium space, one definition for `ObjectNavEnv` and
`VectorObjectNavEnv` (whose `single_observation_space` it is).

A view's detections are fixed-size arrays `width` wide (`MAX_DETECTIONS`, 48, in
`ObjectNavEnv`; a vector env's are as wide as its busiest view needs, see
`cirn_mj.envs.vector_env`), of which the first `count` are real and the rest padding (class
and instance -1, zeros elsewhere), plus the target class's id and name.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from cirn_mj.robustness.perception import FALSE_POSITIVE
from cirn_mj.spec.rules import MAX_DETECTIONS
from cirn_mj.spec.taxonomy import VOCABULARY

# A room is under 15 m across; no detection is farther than this (metres).
MAX_DISTANCE = 100.0
# Target names are vocabulary names (letters only); 64 leaves room.
MAX_NAME_LENGTH = 64


def detection_spaces(size: int, width: int = MAX_DETECTIONS) -> dict[str, spaces.Space]:
    """The detection observation's spaces by key, for views `size` pixels square holding
    `width` detection slots: `count`, `class_id`, `instance`, `boxes`, `pixels`, `distance`,
    `target`, `target_name`. A dict, so that an env can add its own keys (images) before
    making the `spaces.Dict`."""
    if not 1 <= width <= MAX_DETECTIONS:
        raise ValueError(f"width must be 1..{MAX_DETECTIONS}, got {width}")
    k, v = int(width), len(VOCABULARY)
    return {
        "count": spaces.Discrete(k + 1),
        "class_id": spaces.Box(-1, v - 1, (k,), np.int32),
        # -1: padding; a noisy perception's false positives are FALSE_POSITIVE (-2)
        "instance": spaces.Box(min(-1, FALSE_POSITIVE), np.iinfo(np.int32).max, (k,), np.int32),
        "boxes": spaces.Box(0, size, (k, 4), np.int32),
        "pixels": spaces.Box(0, size * size, (k,), np.int32),
        "distance": spaces.Box(0.0, MAX_DISTANCE, (k,), np.float32),
        "target": spaces.Discrete(v),
        "target_name": spaces.Text(max_length=MAX_NAME_LENGTH),
    }


def detection_space(size: int, width: int = MAX_DETECTIONS) -> spaces.Dict:
    """`detection_spaces` as one `spaces.Dict` (an env observing detections only)."""
    return spaces.Dict(detection_spaces(size, width))
