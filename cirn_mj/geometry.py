"""Plane geometry shared by scene generation and scene loading."""

from __future__ import annotations

from collections.abc import Sequence

GRID = 0.25  # metres: the navigation grid, room dimensions and start positions are on it


def point_in_polygon(x: float, y: float, polygon: Sequence[Sequence[float]]) -> bool:
    """Whether (x, y) lies inside `polygon` (even-odd rule). Half-open: a point on an
    edge at the polygon's low x or y side counts as inside, on a high side as outside."""
    inside = False
    for i in range(len(polygon)):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % len(polygon)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside
