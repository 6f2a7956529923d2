"""cirn-mj: zero-shot object-goal navigation on MuJoCo, and the CIRN agent.

The public API, importable from the top (each name is imported on first use, so that
`import cirn_mj` loads neither GL, torch nor the generator):

    from cirn_mj import ObjectNavEnv, VectorObjectNavEnv, load_suite, evaluate, EvalRequest, load_scene

The library's layers, lowest first (`docs/design.md` pictures them): `core` (plumbing),
`spec` (classes, rules, embeddings), `world` (scenes and scene sets as files), `render`
(MuJoCo views and detections), `nav` (graph, caches, episodes), `scenegen` (the generator and
on-demand preparation), `robustness` (perception and motion models), `envs`, `train`; then
the jobs: `bench`, `cli`, `viewer`, `dm_env` (the task as a `dm_env.Environment`:
`cirn_mj.dm_env.make`), and the installed `agents`, `eval` and `tasks`.
"""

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

__all__ = ["EvalRequest", "ObjectNavEnv", "VectorObjectNavEnv", "evaluate", "load_scene",
           "load_suite"]


def __getattr__(name: str):
    if name == "ObjectNavEnv":
        from cirn_mj.envs.env import ObjectNavEnv as value
    elif name == "VectorObjectNavEnv":
        from cirn_mj.envs.vector_env import VectorObjectNavEnv as value
    elif name == "load_suite":
        from cirn_mj.tasks import load_suite as value
    elif name in ("evaluate", "EvalRequest"):
        from cirn_mj.eval import evaluate as module

        value = getattr(module, name)
    elif name == "load_scene":
        from cirn_mj.world.scene import load_scene as value
    else:
        raise AttributeError(f"module 'cirn_mj' has no attribute {name!r}")
    return value
