"""gymnasium spaces as dm_env specs, and observations as values those specs accept.

Generic over the spaces an env's `observation_space` is built of, so that observations added
to `ObjectNavEnv` (the images and the pose sensor among them) get their specs without code
here: a `Box` becomes a `BoundedArray` with its dtype, shape and bounds (an `Array` where it
has none), a `Discrete` a `DiscreteArray` (a scalar `BoundedArray` when it does not start at
0), `MultiBinary` and `MultiDiscrete` bounded integer arrays, `Text` a scalar `StringArray`,
and `Dict` and `Tuple` the same structure of specs.
"""

from __future__ import annotations

import numpy as np
from dm_env import specs
from gymnasium import spaces

from cirn_mj.core.errors import CirnError

SUPPORTED = ("Box", "Discrete", "MultiBinary", "MultiDiscrete", "Text", "Dict", "Tuple")


def spec_of(space: spaces.Space, name: str | None = None):
    """The dm_env spec (or structure of specs) of the gymnasium `space`; `name` names it."""
    if isinstance(space, spaces.Dict):
        return {key: spec_of(sub, key) for key, sub in space.spaces.items()}
    if isinstance(space, spaces.Tuple):
        return tuple(spec_of(sub, f"{name}[{i}]" if name else f"[{i}]")
                     for i, sub in enumerate(space.spaces))
    if isinstance(space, spaces.Box):
        return _box_spec(space, name)
    if isinstance(space, spaces.Discrete):
        start, n = int(space.start), int(space.n)
        if start == 0:
            return specs.DiscreteArray(n, dtype=space.dtype, name=name)
        return specs.BoundedArray((), space.dtype, start, start + n - 1, name=name)
    if isinstance(space, spaces.MultiBinary):
        return specs.BoundedArray(space.shape, space.dtype, 0, 1, name=name)
    if isinstance(space, spaces.MultiDiscrete):
        return specs.BoundedArray(space.shape, space.dtype, space.start,
                                  space.start + space.nvec - 1, name=name)
    if isinstance(space, spaces.Text):
        return specs.StringArray((), string_type=str, name=name)
    raise CirnError(f"observation space {name or ''!r} is a {type(space).__name__}, which has no "
                    f"dm_env spec here; supported: {', '.join(SUPPORTED)}")


def _box_spec(space: spaces.Box, name: str | None):
    """A `BoundedArray`, with scalar bounds where a bound is the same everywhere (as most are)."""
    low, high = np.asarray(space.low), np.asarray(space.high)
    if not (np.isfinite(low).any() or np.isfinite(high).any()):
        return specs.Array(space.shape, space.dtype, name=name)
    low = low.flat[0] if low.size and (low == low.flat[0]).all() else low
    high = high.flat[0] if high.size and (high == high.flat[0]).all() else high
    return specs.BoundedArray(space.shape, space.dtype, low, high, name=name)


def as_spec_value(value, spec):
    """`value` (one observation of the space `spec` was made from) in the form `spec`
    validates: numbers and arrays as arrays of the spec's dtype (gymnasium's `Discrete`
    values are Python ints, which numpy would make int64 whatever the spec says), strings
    as `str`."""
    if isinstance(spec, dict):
        return {key: as_spec_value(value[key], sub) for key, sub in spec.items()}
    if isinstance(spec, tuple):
        return tuple(as_spec_value(v, sub) for v, sub in zip(value, spec, strict=True))
    if isinstance(spec, specs.StringArray):
        return str(value)
    return np.asarray(value, dtype=spec.dtype)
