"""The benchmark's task as a `dm_env.Environment` (dm_control's environment interface).

    from cirn_mj import dm_env
    env = dm_env.make(suite="zs-18-4", perception="gt", motion="grid")   # the suite's episodes
    env = dm_env.make(scene="kitchen_test_03", mode="online")              # drawn episodes
    timestep = env.reset()
    while not timestep.last():
        timestep = env.step(agent(timestep.observation))

`make` and `ObjectNavDmEnv` are in `adapter` (what the TimeSteps mean, which episodes are
played), the spaces-to-specs conversion in `convert`. Inside this package `import dm_env` is
DeepMind's package (imports are absolute), which this one wraps.
"""

from cirn_mj.dm_env.adapter import ObjectNavDmEnv, make, suite_episodes
from cirn_mj.dm_env.convert import as_spec_value, spec_of

__all__ = ["ObjectNavDmEnv", "as_spec_value", "make", "spec_of", "suite_episodes"]
