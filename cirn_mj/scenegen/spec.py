"""Typed records that flow between the generation stages.

Layout (where things are) is kept apart from style (what they look like): an `ObjectModel`
is the look of one instance in its own frame, a `Placement` puts it in the room.
Object frames have their origin at the centre of the bottom face; a fixture's back is its
local -y side, the side that stands against a wall.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from cirn_mj.core.geometry import point_in_polygon

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]  # (w, x, y, z), MuJoCo's order


@dataclass(frozen=True)
class Geom:
    """One MuJoCo geom in its object's frame (sizes as MJCF has them: half-sizes, radii)."""

    type: str
    size: tuple[float, ...]
    pos: Vec3 = (0.0, 0.0, 0.0)
    euler: Vec3 = (0.0, 0.0, 0.0)  # radians, MJCF's default xyz sequence
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    mesh: str | None = None
    material: str | None = None


@dataclass(frozen=True)
class Surface:
    """A horizontal rectangle in an object's frame on which small objects may rest."""

    xmin: float
    xmax: float
    ymin: float
    ymax: float
    z: float
    clearance: float = 1.0  # free height above the surface (a shelf under the next one)


@dataclass(frozen=True)
class ObjectModel:
    """The look of one instance: its geoms, their bounding box in its frame, its surfaces."""

    cls: str
    geoms: tuple[Geom, ...]
    bounds: tuple[float, float, float, float, float, float]  # xmin, ymin, zmin, xmax, ymax, zmax
    surfaces: tuple[Surface, ...] = ()

    @property
    def height(self) -> float:
        return self.bounds[5]


def yaw_quat(yaw: float) -> Quat:
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


@dataclass(frozen=True)
class Placement:
    """An instance in the room: its model, pose, how it is held and what supports it."""

    name: str  # body name, "<Class>_<index>"
    model: ObjectModel
    pos: Vec3
    quat: Quat
    kind: str  # "fixture" (stands on the floor), "wall" (hangs on a wall), "small" (dropped)
    support: str  # "floor", "wall" or the name of the supporting instance

    @property
    def cls(self) -> str:
        return self.model.cls

    @property
    def yaw(self) -> float:
        """The rotation about z (placements only ever turn about z before settling)."""
        return 2 * math.atan2(self.quat[3], self.quat[0])

    def moved(self, pos: Vec3, quat: Quat) -> Placement:
        return replace(self, pos=pos, quat=quat)


@dataclass(frozen=True)
class Footprint:
    """The floor polygon (counter-clockwise, axis-aligned edges) of a room, in metres."""

    polygon: tuple[tuple[float, float], ...]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        xs = [p[0] for p in self.polygon]
        ys = [p[1] for p in self.polygon]
        return min(xs), min(ys), max(xs), max(ys)

    @property
    def area(self) -> float:
        pts = self.polygon
        return 0.5 * abs(sum(pts[i][0] * pts[(i + 1) % len(pts)][1]
                             - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts))))

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) lies inside the footprint polygon (see `point_in_polygon`)."""
        return point_in_polygon(x, y, self.polygon)


@dataclass(frozen=True)
class WallEdge:
    """The inner face of one wall: from `start` to `end`, the room on its left."""

    start: tuple[float, float]
    end: tuple[float, float]

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    @property
    def direction(self) -> tuple[float, float]:
        return ((self.end[0] - self.start[0]) / self.length,
                (self.end[1] - self.start[1]) / self.length)

    @property
    def inward(self) -> tuple[float, float]:
        dx, dy = self.direction
        return (-dy, dx)

    @property
    def yaw(self) -> float:
        """The yaw that turns an object's front (+y) to face into the room."""
        nx, ny = self.inward
        return math.atan2(ny, nx) - math.pi / 2

    def point(self, u: float, offset: float = 0.0) -> tuple[float, float]:
        """The point `u` metres along the edge and `offset` metres into the room."""
        dx, dy = self.direction
        nx, ny = self.inward
        return (self.start[0] + u * dx + offset * nx, self.start[1] + u * dy + offset * ny)


@dataclass(frozen=True)
class Opening:
    """A span of a wall taken by a door or a window: `u0..u1` along the edge, `z0..z1` up."""

    kind: str  # "door" | "window"
    edge: int
    u0: float
    u1: float
    z0: float
    z1: float


@dataclass(frozen=True)
class Style:
    """Colours and textures of the shell of the room."""

    floor_rgb1: tuple[float, float, float]
    floor_rgb2: tuple[float, float, float]
    floor_checker: bool
    wall_rgb: tuple[float, float, float]
    door_rgb: tuple[float, float, float]


@dataclass(frozen=True)
class SceneLayout:
    """Everything a scene is, before it becomes MJCF."""

    room_type: str
    seed: int
    split: str
    footprint: Footprint
    walls: tuple[WallEdge, ...]
    openings: tuple[Opening, ...]
    style: Style
    placements: tuple[Placement, ...] = field(default=())

    def with_placements(self, placements) -> SceneLayout:
        return replace(self, placements=tuple(placements))
