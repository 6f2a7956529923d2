"""The registry from object class to the builder of its `ObjectModel`."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from cirn_mj.core.errors import unknown
from cirn_mj.scenegen.spec import ObjectModel

Builder = Callable[..., ObjectModel]
REGISTRY: dict[str, Builder] = {}


def register(*classes: str):
    def wrap(builder: Builder) -> Builder:
        for cls in classes:
            REGISTRY[cls] = builder
        return builder
    return wrap


def build_model(cls: str, rng: np.random.Generator, **hints) -> ObjectModel:
    """The model of one instance of `cls` (hints such as `width` are used where they apply)."""
    try:
        builder = REGISTRY[cls]
    except KeyError:
        raise unknown("object class with a model", cls, sorted(REGISTRY)) from None
    return builder(cls, rng, **hints)
