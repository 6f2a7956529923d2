"""Procedural MJCF rooms: a pipeline of named stages from a seed to a settled scene
(`pipeline`), the canonical rooms (`canonical`), scene sets' generation (`set_generation`),
the on-demand step the entry points call before they use scene names (`prepare`), and the rooms
as `dm_control.mjcf` models, the reference for their MJCF and attached into houses (`mjcf_model`).

The generator's modules (trimesh among them) are imported on first use of a name below, so
that `prepare`, which the envs call, costs nothing when every room exists.
"""

_CANONICAL = ("canonical_scenes", "generate_canonical")
_PIPELINE = ("GENERATOR_VERSION", "GeneratedScene", "generate_scene", "write_scene")

__all__ = sorted(_CANONICAL + _PIPELINE)


def __getattr__(name: str):
    if name in _CANONICAL:
        from cirn_mj.scenegen import canonical as module
    elif name in _PIPELINE:
        from cirn_mj.scenegen import pipeline as module
    else:
        raise AttributeError(f"module 'cirn_mj.scenegen' has no attribute {name!r}")
    return getattr(module, name)
