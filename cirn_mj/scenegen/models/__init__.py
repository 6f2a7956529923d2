"""The look of every object class: a registry from class name to a builder of `ObjectModel`.

Builders take the scene's random generator (sizes and colours vary within what is typical
for the class) and return geoms in the object's frame (origin at the bottom centre, back at
-y). They use few geoms per object, since the number of geoms sets the render cost, but
enough that a person knows the object: a mug has a handle, a laptop a screen and keyboard,
a lamp a shade, a painting a frame.

The registry is `registry` and the geoms and palettes `parts`; the builders are grouped by
where the objects belong (`kitchen`, `living_room`, `walls`, `bedroom`, `bathroom`, `small`).
Each registers its classes when imported, which importing this package does.
"""

from cirn_mj.scenegen.models import bathroom, bedroom, kitchen, living_room, small, walls  # noqa: F401
from cirn_mj.scenegen.models.parts import geom_corners, model
from cirn_mj.scenegen.models.registry import REGISTRY, build_model, register

__all__ = ["REGISTRY", "build_model", "geom_corners", "model", "register"]
