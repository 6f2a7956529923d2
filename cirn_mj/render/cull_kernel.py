"""The compiled per-view work of `cirn_mj.render.sim`'s frustum culling: which geoms lie wholly
outside a view. A module of its own so that numba is imported only when a renderer is
first made."""

from __future__ import annotations

import math

import numba


@numba.njit(cache=True, nogil=True)
def hide_outside(segid, shown, centers, radii, tangents, pos, forward, up):
    """Write each geom's segid for the view from `pos` looking along `forward` (`up`): -1
    where its bounding sphere (`centers`, `radii`) lies wholly outside one of the frustum's
    four side planes (`tangents`: tan of the right, left, top and bottom half-angles), else
    its segid as `mjv_updateScene` set it (`shown`)."""
    # The camera frame as mjr_lookAt builds it: forward, side = forward x up, then the
    # true up = side x forward.
    n = math.sqrt(forward[0] ** 2 + forward[1] ** 2 + forward[2] ** 2)
    fx, fy, fz = forward[0] / n, forward[1] / n, forward[2] / n
    ux, uy, uz = up[0], up[1], up[2]
    sx, sy, sz = fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux
    n = math.sqrt(sx * sx + sy * sy + sz * sz)
    sx, sy, sz = sx / n, sy / n, sz / n
    vx, vy, vz = sy * fz - sz * fy, sz * fx - sx * fz, sx * fy - sy * fx
    # Inward unit normals of the right, left, top and bottom planes (tan * forward -+ side
    # or up), with the offsets that make n.x + d a signed distance.
    planes = []
    for t, ax, ay, az in ((tangents[0], -sx, -sy, -sz), (tangents[1], sx, sy, sz),
                          (tangents[2], -vx, -vy, -vz), (tangents[3], vx, vy, vz)):
        nx, ny, nz = t * fx + ax, t * fy + ay, t * fz + az
        n = math.sqrt(nx * nx + ny * ny + nz * nz)
        nx, ny, nz = nx / n, ny / n, nz / n
        planes.append((nx, ny, nz, -(nx * pos[0] + ny * pos[1] + nz * pos[2])))
    for g in range(len(shown)):
        cx, cy, cz, r = centers[g, 0], centers[g, 1], centers[g, 2], radii[g]
        outside = False
        for nx, ny, nz, d in planes:
            if nx * cx + ny * cy + nz * cz + d < -r:
                outside = True
                break
        segid[g] = -1 if outside else shown[g]


__all__ = ["hide_outside"]
