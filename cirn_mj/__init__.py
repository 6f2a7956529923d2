"""cirn-mj: zero-shot object-goal navigation on MuJoCo, and the CIRN agent."""

import os as _os

# Off-screen rendering needs a GL backend chosen before mujoco is first imported;
# `cirn_mj.render.gl` probes EGL then OSMesa and explains what to install when neither works.
from cirn_mj.render.gl import limit_rasteriser_threads as _limit_rasteriser_threads
from cirn_mj.render.gl import select_backend as _select_backend

_os.environ.setdefault("MUJOCO_GL", _select_backend())
_limit_rasteriser_threads()

__version__ = "0.1.0"

# `gymnasium.make("cirn_mj/ObjectNav-v0")` works after `import cirn_mj` alone; the entry
# point is a string, so neither the env module nor any GL or torch code is imported here.
import gymnasium as _gym

if "cirn_mj/ObjectNav-v0" not in _gym.registry:
    _gym.register(id="cirn_mj/ObjectNav-v0", entry_point="cirn_mj.envs.env:ObjectNavEnv")
