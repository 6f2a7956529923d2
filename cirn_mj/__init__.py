"""cirn-mj: zero-shot object-goal navigation on MuJoCo, and the CIRN agent."""

import os as _os

# Off-screen rendering needs a GL backend chosen before mujoco is first imported;
# `cirn_mj.gl` probes EGL then OSMesa and explains what to install when neither works.
from cirn_mj.gl import limit_rasteriser_threads as _limit_rasteriser_threads
from cirn_mj.gl import select_backend as _select_backend

_os.environ.setdefault("MUJOCO_GL", _select_backend())
_limit_rasteriser_threads()

__version__ = "0.1.0"
