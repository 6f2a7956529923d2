"""Plane geometry shared by scene generation and scene loading."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

GRID = 0.25  # metres: the navigation grid, room dimensions and start positions are on it


def point_in_polygon(x: float, y: float, polygon: Sequence[Sequence[float]]) -> bool:
    """Whether (x, y) lies inside `polygon` (even-odd rule). Half-open: a point on an
    edge at the polygon's low x or y side counts as inside, on a high side as outside."""
    return bool(points_in_polygon(np.array([x], dtype=np.float64),
                                  np.array([y], dtype=np.float64), polygon)[0])


def points_in_polygon(x: np.ndarray, y: np.ndarray, polygon: Sequence[Sequence[float]]
                      ) -> np.ndarray:
    """`point_in_polygon` of every point (x[k], y[k]) (arrays of one shape), at once: the
    same crossing test in the same float64 operations, edge by edge."""
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    inside = np.zeros(np.broadcast(x, y).shape, dtype=bool)
    for i in range(len(polygon)):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % len(polygon)]
        crosses = (y1 > y) != (y2 > y)
        if y1 == y2:  # a horizontal edge crosses no horizontal ray
            continue
        inside ^= crosses & (x < x1 + (y - y1) * (x2 - x1) / (y2 - y1))
    return inside
