"""The compiled per-view work of `cirn_mj.render.sim`'s culling: which geoms lie wholly
outside a view (`hide_outside`), and, in a house, which rooms a view can see into through
its doorways (`visible_rooms`). A module of its own so that numba is imported only when a
renderer is first made."""

from __future__ import annotations

import math

import numba
import numpy as np

# Directions in the plan are sets of bins of 0.5 degrees; every set is rounded outwards.
N_BINS = 720
_BIN = 2.0 * math.pi / N_BINS
# tan units by which the vertical must miss the frustum before a view is not all-round.
_VERTICAL_PAD = 0.05


@numba.njit(cache=True, nogil=True)
def _camera_frame(forward, up):
    """forward, side (= forward x up) and true up (= side x forward), as mjr_lookAt builds
    them, as three unit 3-tuples."""
    n = math.sqrt(forward[0] ** 2 + forward[1] ** 2 + forward[2] ** 2)
    fx, fy, fz = forward[0] / n, forward[1] / n, forward[2] / n
    ux, uy, uz = up[0], up[1], up[2]
    sx, sy, sz = fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux
    n = math.sqrt(sx * sx + sy * sy + sz * sz)
    sx, sy, sz = sx / n, sy / n, sz / n
    vx, vy, vz = sy * fz - sz * fy, sz * fx - sx * fz, sx * fy - sy * fx
    return (fx, fy, fz), (sx, sy, sz), (vx, vy, vz)


@numba.njit(cache=True, nogil=True)
def hide_outside(segid, shown, centers, radii, tangents, pos, forward, up, geom_rooms, reached,
                 faces):
    """Write each geom's segid for the view from `pos` looking along `forward` (`up`): -1
    where its bounding sphere (`centers`, `radii`) lies wholly outside one of the frustum's
    four side planes (`tangents`: tan of the right, left, top and bottom half-angles), or,
    in a house, where no plan direction toward the sphere from the eye is one along which
    the view reaches into a room the geom lies in (`geom_rooms`: a bit mask of rows of
    `reached`, see `visible_rooms`; -1: never left out) and no face of it is edge-on
    (`_edge_on`, `faces`), else its segid as `mjv_updateScene` set it (`shown`)."""
    frames, kinds, halves, plane_start, plane_count, face_planes = faces
    (fx, fy, fz), (sx, sy, sz), (vx, vy, vz) = _camera_frame(forward, up)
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
        rooms = geom_rooms[g]
        if not outside and rooms >= 0:
            outside = True
            for k in range(reached.shape[0]):
                if (rooms >> k) & 1 and _any_toward(cx - pos[0], cy - pos[1], r, reached[k]):
                    outside = False
                    break
            if outside and _edge_on(pos, frames[g], kinds[g], halves[g],
                                    face_planes[plane_start[g]:plane_start[g] + plane_count[g]]):
                outside = False
        segid[g] = -1 if outside else shown[g]


# How close (metres) the eye may come to the plane of a face of a geom left out by room:
# llvmpipe gives a triangle seen exactly edge-on a fragment of arbitrary depth, which can
# show in front of a wall (seen once in a few thousand views, within 1e-5 m of the plane).
EDGE_ON = 1e-3


@numba.njit(cache=True, nogil=True)
def _edge_on(pos, frame, kind, half, planes):
    """Whether the eye lies within `EDGE_ON` of the plane of a face of a geom: a box (kind
    0, half sizes `half`) or a mesh (kind 1, its faces' `planes`: unit normal and offset in
    the geom's frame); `frame` is (12,): the geom's origin, then its rotation, row-major."""
    dx, dy, dz = pos[0] - frame[0], pos[1] - frame[1], pos[2] - frame[2]
    ex = frame[3] * dx + frame[6] * dy + frame[9] * dz  # the eye in the geom's frame
    ey = frame[4] * dx + frame[7] * dy + frame[10] * dz
    ez = frame[5] * dx + frame[8] * dy + frame[11] * dz
    if kind == 0:
        return (abs(abs(ex) - half[0]) < EDGE_ON or abs(abs(ey) - half[1]) < EDGE_ON
                or abs(abs(ez) - half[2]) < EDGE_ON)
    for f in range(len(planes)):
        if abs(planes[f, 0] * ex + planes[f, 1] * ey + planes[f, 2] * ez - planes[f, 3]) < EDGE_ON:
            return True
    return False


@numba.njit(cache=True, nogil=True)
def _any_toward(dx, dy, r, bins):
    """Whether any of `bins` is a plan direction toward the circle of radius `r` at (dx, dy)
    from the eye (True where the circle holds the eye)."""
    d = math.hypot(dx, dy)
    if d <= r * 1.001 + 1e-6:
        return True
    centre, half = math.atan2(dy, dx), math.asin(min(1.0, r / d))
    a = int(math.floor((centre - half) / _BIN)) - 1
    b = int(math.floor((centre + half) / _BIN)) + 1
    if b - a + 1 >= N_BINS:
        return True
    for k in range(a, b + 1):
        if bins[((k % N_BINS) + N_BINS) % N_BINS]:
            return True
    return False


@numba.njit(cache=True, nogil=True)
def _add_arc(start, width, bins):
    """Set the bins of the directions `start` .. `start + width` (radians), one more bin on
    each side than they touch."""
    a = int(math.floor(start / _BIN)) - 1
    b = int(math.floor((start + width) / _BIN)) + 1
    if b - a + 1 >= N_BINS:
        bins[:] = True
        return
    for k in range(a, b + 1):
        bins[((k % N_BINS) + N_BINS) % N_BINS] = True


@numba.njit(cache=True, nogil=True)
def _frustum_bins(frame, tangents, bins):
    """The plan directions of the frustum's rays (all of them when it holds the vertical):
    the arc from the least to the greatest of its four edges' directions, projected."""
    (fx, fy, fz), (sx, sy, sz), (vx, vy, vz) = frame
    pad = _VERTICAL_PAD
    for dz in (1.0, -1.0):  # straight up or down in view: every plan direction is
        z = dz * fz
        if z > 0.0:
            x, y = dz * sz / z, dz * vz / z
            if (x <= tangents[0] + pad and -x <= tangents[1] + pad
                    and y <= tangents[2] + pad and -y <= tangents[3] + pad):
                bins[:] = True
                return
    heading = math.atan2(fy, fx)
    lo, hi = math.inf, -math.inf
    for a in (tangents[0], -tangents[1]):
        for b in (tangents[2], -tangents[3]):
            dx, dy = fx + a * sx + b * vx, fy + a * sy + b * vy
            rel = math.atan2(dy, dx) - heading
            rel = math.atan2(math.sin(rel), math.cos(rel))
            lo, hi = min(lo, rel), max(hi, rel)
    if hi - lo >= math.pi - 0.02:
        bins[:] = True
        return
    _add_arc(heading + lo, hi - lo, bins)


@numba.njit(cache=True, nogil=True)
def _portal_bins(ex, ey, portal, pass_distance, bins):
    """The plan directions from (ex, ey) through a doorway's segment; all of them when the
    eye is within `pass_distance` of it (standing in it: the segment gives no direction)."""
    ax, ay, bx, by = portal[0] - ex, portal[1] - ey, portal[2] - ex, portal[3] - ey
    wx, wy = bx - ax, by - ay
    t = max(0.0, min(1.0, -(ax * wx + ay * wy) / max(wx * wx + wy * wy, 1e-12)))
    if math.hypot(ax + t * wx, ay + t * wy) < pass_distance:
        bins[:] = True
        return
    start = math.atan2(ay, ax)
    turn = math.atan2(ax * by - ay * bx, ax * bx + ay * by)  # signed angle from a to b
    if turn >= 0.0:
        _add_arc(start, turn, bins)
    else:
        _add_arc(start + turn, -turn, bins)


@numba.njit(cache=True, nogil=True)
def visible_rooms(pos, forward, up, tangents, near, cells, portals, portal_rooms,
                  portal_always, reach, pass_distance, reached):
    """Write into `reached[r]` (N_BINS bools) the plan directions along which the view from
    `pos` might reach into room r (`cells`: (R, 4) x0, y0, x1, y1 rectangles up to the walls'
    centre lines; row R of `reached` is the outside), conservatively.

    A ray reaches the rooms holding the eye along the frustum's directions
    (`_frustum_bins`), and from a room it has reached, the room beyond a passage
    (`portals`: (P, 4) segments between `portal_rooms`, (P, 2), R for the outside) along
    those of its directions that pass through it. Doorways (`portal_always`) are always
    passages; a side of a room is one only where the near plane can clip its wall (the
    side comes within `reach` of the plan box of the eye and the near plane's corners):
    MuJoCo draws front faces only, so a ray that starts inside a clipped wall crosses it
    unseen. Walls are taken as floor to ceiling, doorways as the wall's height, and a
    direction is kept whatever the order in which it meets passages: each leaves more in
    view, never less. Directions reach a fixpoint (each room's set only grows). An eye in no
    room reaches every room along every direction (`reached` all True)."""
    n_cells = len(cells)
    frame = _camera_frame(forward, up)
    ex, ey = pos[0], pos[1]
    (fx, fy, _), (sx, sy, _), (vx, vy, _) = frame
    x0, y0, x1, y1 = ex, ey, ex, ey
    for a in (tangents[0], -tangents[1]):
        for b in (tangents[2], -tangents[3]):
            cx, cy = ex + near * (fx + a * sx + b * vx), ey + near * (fy + a * sy + b * vy)
            x0, y0, x1, y1 = min(x0, cx), min(y0, cy), max(x1, cx), max(y1, cy)
    pending = np.zeros((n_cells + 1, N_BINS), dtype=np.bool_)
    inside = False
    for r in range(n_cells):
        c = cells[r]
        if c[0] - 1e-6 <= ex <= c[2] + 1e-6 and c[1] - 1e-6 <= ey <= c[3] + 1e-6:
            inside = True
            _frustum_bins(frame, tangents, pending[r])
    reached[:, :] = not inside
    if not inside:
        return
    # The passages of this view, and the directions through each.
    n_portals = len(portals)
    active = np.zeros(n_portals, dtype=np.bool_)
    through = np.zeros((n_portals, N_BINS), dtype=np.bool_)
    for p in range(n_portals):
        q = portals[p]
        dx = max(0.0, min(q[0], q[2]) - x1, x0 - max(q[0], q[2]))
        dy = max(0.0, min(q[1], q[3]) - y1, y0 - max(q[1], q[3]))
        active[p] = portal_always[p] or math.hypot(dx, dy) <= reach
        if active[p]:
            _portal_bins(ex, ey, q, pass_distance, through[p])
    changed = True
    while changed:
        changed = False
        for r in range(n_cells + 1):
            new = pending[r] & ~reached[r]
            pending[r, :] = False
            if not new.any():
                continue
            changed = True
            reached[r] |= new
            for p in range(n_portals):
                if not active[p] or (portal_rooms[p, 0] != r and portal_rooms[p, 1] != r):
                    continue
                other = portal_rooms[p, 1] if portal_rooms[p, 0] == r else portal_rooms[p, 0]
                pending[other] |= new & through[p] & ~reached[other]


__all__ = ["N_BINS", "hide_outside", "visible_rooms"]
