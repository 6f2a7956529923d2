"""The agent in a scene, and rendering what its ego camera sees: RGB, segmentation, detections.

Agent conventions (AI2-THOR's, which the paper used): a cylinder of radius `AGENT_RADIUS`
for collisions, an ego camera at `CAMERA_HEIGHT` with a vertical field of view of
`CAMERA_FOVY` degrees and square `IMAGE_SIZE` images. A `Pose` is (x, y, heading, horizon):
heading 0 looks along +x and grows counter-clockwise (seen from above); horizon > 0 looks
down. The camera's forward vector is (cos h cos p, sin h cos p, -sin p).

The agent is added to the scene's parsed MJCF (`add_agent`, through `mujoco.MjSpec`, so mesh
paths stay relative to the scene file) as a body with slide joints x, y and a hinge for the
heading, and a head body with a hinge for the horizon that carries the camera; the collision
cylinder is in geom group `AGENT_GEOM_GROUP` (3), which the renderers hide, so the agent
never sees itself. `set_pose` writes a pose into `MjData` for code that uses MuJoCo's own
camera machinery (`mujoco.Renderer`, collision checks).

`SceneRenderer.detect` is the fast path used by the environment. The scene is static, so
`mjv_updateScene` runs once; each view then only overwrites the scene's GL camera, renders
segment ids with `mjr_render`, reads the pixels into a preallocated buffer and maps ids to
instance indices through a lookup table, without `MjData` or kinematics. Three speed-ups
leave every id as it was (`optimise=False` turns them off, for the tests that say so):
geoms wholly outside the view are left out of the render (`_FrustumCull`), in a house so are
those that no line of sight reaches past its walls (`_HouseRooms`; `cull_rooms=False` keeps
the frustum alone), and the pass draws into a framebuffer of its own, sized and formatted for
ids (`_SegmentTarget`).
"""

from __future__ import annotations

import ctypes
import functools
import math
import os
from dataclasses import dataclass

import mujoco
import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.render.detections import MIN_PIXELS, SEGMENT_ID_MASK, DetectionExtractor, Detections
from cirn_mj.render.gl import acquire_context, current_switch, gl_function, release_context
from cirn_mj.world.scene import Scene, load_scene

AGENT_RADIUS = 0.2
AGENT_HALF_HEIGHT = 0.75
AGENT_FLOOR_CLEARANCE = 0.05  # the cylinder floats this high, so it never touches the floor
CAMERA_HEIGHT = 1.5
CAMERA_FOVY = 90.0
IMAGE_SIZE = 300
AGENT_GEOM_GROUP = 3  # hidden by MuJoCo's default MjvOption.geomgroup (groups 3..5 off)

AGENT_BODY = "agent"
AGENT_HEAD = "agent_head"
AGENT_GEOM = "agent_collision"
AGENT_CAMERA = "agent_eye"
AGENT_JOINTS = ("agent_x", "agent_y", "agent_heading", "agent_horizon")


_GL_RGBA, _GL_UNSIGNED_BYTE = 0x1908, 0x1401


def _raw_read_pixels():
    """`glReadPixels` without PyOpenGL's argument conversion (pointer output), or None
    when PyOpenGL cannot provide it (then mjr_readPixels is used)."""
    try:
        from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
    except Exception:  # no PyOpenGL or no GL platform: the slower path still works
        return None
    return glReadPixels


@dataclass(frozen=True)
class Pose:
    """Where the agent stands and looks: metres, and degrees (heading CCW from +x, horizon down)."""

    x: float
    y: float
    heading_deg: float = 0.0
    horizon_deg: float = 0.0

    def astuple(self) -> tuple[float, float, float, float]:
        return (self.x, self.y, self.heading_deg, self.horizon_deg)

    @property
    def camera_pos(self) -> np.ndarray:
        return np.array([self.x, self.y, CAMERA_HEIGHT])

    @property
    def forward(self) -> np.ndarray:
        """The camera's viewing direction (read-only: shared by poses that look alike)."""
        return _camera_axes(self.heading_deg, self.horizon_deg)[0]

    @property
    def up(self) -> np.ndarray:
        """The camera's up vector: forward pitched up by 90 degrees (never ill-defined)."""
        return _camera_axes(self.heading_deg, self.horizon_deg)[1]


@functools.lru_cache(maxsize=4096)
def _camera_axes(heading_deg: float, horizon_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """forward and up of a camera at `heading_deg`, `horizon_deg`, made once per direction:
    a room's cache renders each of its 16 directions a hundred times and more."""
    h, p = math.radians(heading_deg), math.radians(horizon_deg)
    forward = np.array([math.cos(h) * math.cos(p), math.sin(h) * math.cos(p), -math.sin(p)])
    up = np.array([math.cos(h) * math.sin(p), math.sin(h) * math.sin(p), math.cos(p)])
    forward.flags.writeable = up.flags.writeable = False
    return forward, up


def add_agent(spec: mujoco.MjSpec) -> None:
    """Add the agent body, its collision cylinder and its ego camera to a parsed scene."""
    agent = spec.worldbody.add_body(name=AGENT_BODY)
    agent.add_joint(name=AGENT_JOINTS[0], type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    agent.add_joint(name=AGENT_JOINTS[1], type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0])
    agent.add_joint(name=AGENT_JOINTS[2], type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    agent.add_geom(name=AGENT_GEOM, type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                   size=[AGENT_RADIUS, AGENT_HALF_HEIGHT, 0],
                   pos=[0, 0, AGENT_FLOOR_CLEARANCE + AGENT_HALF_HEIGHT],
                   group=AGENT_GEOM_GROUP, rgba=[0.2, 0.6, 1.0, 0.3])
    head = agent.add_body(name=AGENT_HEAD, pos=[0, 0, CAMERA_HEIGHT])
    # A joint needs a body with mass; the head has no geom, so give it one explicitly.
    head.explicitinertial = True
    head.mass = 1.0
    head.inertia = [1e-2, 1e-2, 1e-2]
    head.ipos = [0, 0, 0]  # on the tilt axis (left unset, MuJoCo puts it 1.5 m above it)
    head.add_joint(name=AGENT_JOINTS[3], type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
    # MuJoCo cameras look along their -z with +y up: at heading 0 and horizon 0 that is
    # camera x = world -y, camera y = world +z (looking along world +x).
    head.add_camera(name=AGENT_CAMERA, pos=[0, 0, 0], xyaxes=[0, -1, 0, 0, 0, 1],
                    fovy=CAMERA_FOVY)


def compile_with_agent(scene: Scene, size: int = IMAGE_SIZE) -> mujoco.MjModel:
    """The scene's model with the agent added and an offscreen buffer of at least `size`."""
    model = scene.compile(add_agent)
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, size)
    model.vis.global_.offheight = max(model.vis.global_.offheight, size)
    return model


def set_pose(model: mujoco.MjModel, data: mujoco.MjData, pose: Pose) -> None:
    """Write `pose` into the agent's joints and update positions of bodies and cameras."""
    values = (pose.x, pose.y, math.radians(pose.heading_deg), math.radians(pose.horizon_deg))
    for name, value in zip(AGENT_JOINTS, values):
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)


def _render_option() -> mujoco.MjvOption:
    """What the agent sees: visual geoms in groups 0..2, no sites or other decorations."""
    option = mujoco.MjvOption()
    option.geomgroup[:] = [1, 1, 1, 0, 0, 0]
    option.sitegroup[:] = 0
    return option


class _FrustumCull:
    """Leaves the scene geoms that lie wholly outside a view's frustum out of mjr_render.

    The segmentation pass draws every geom whose segid is >= 0; each costs a few
    microseconds of GL calls and vertex work on llvmpipe's calling thread, though from one
    pose only about a third of a room's geoms are in view. A geom whose bounding sphere lies
    wholly outside one of the frustum's four side planes (they meet at the eye, so they
    also bound what is behind it) has no fragment in the image: setting its segid to -1 for
    that render changes no pixel. The geoms drawn keep their order, so depth ties resolve
    as before, and their segids (the id colours) are untouched. The spheres are padded so
    that float32 rounding in GL cannot matter.

    It writes the `segid` field of the scene's mjvGeom structs in place, through a strided
    view, in one compiled pass per view (`cull_kernel.hide_outside`): a Python loop over
    geoms would cost more than culling saves. `of` checks that layout against the bindings
    and returns None (no culling) if it does not hold. In a house, `cull_rooms` adds the
    walls' culling (`_HouseRooms`) to the same pass.
    """

    PAD_RELATIVE, PAD_METRES = 1e-3, 1e-2

    def __init__(self, segid: np.ndarray, pos: np.ndarray, radii: np.ndarray,
                 tangents: np.ndarray, near: float = 0.0):
        from cirn_mj.render.cull_kernel import hide_outside  # numba, with the first renderer

        self._hide_outside = hide_outside
        self._segid, self._pos = segid, pos  # views of the geoms' segid and pos fields
        self._radii = radii
        # tan of the right, left, top and bottom half-angles
        self._tangents = np.asarray(tangents, dtype=np.float64)
        self.near = float(near)
        # In a house, `rooms` (`_HouseRooms`) also leaves out the geoms the view cannot see
        # past the walls; `_geom_rooms` holds each geom's rooms (a bit mask; -1: never left
        # out) and `_reached` the plan directions along which the view reaches into each
        # room, written per view.
        self.rooms: _HouseRooms | None = None
        self._geom_rooms = np.full(len(segid), -1, dtype=np.int64)
        self._reached = np.ones((1, 1), dtype=np.bool_)  # read only for geoms in rooms
        self._faces = _no_faces()
        self.refresh()

    def refresh(self) -> None:
        """Read the geoms' positions and segids again (after mjv_updateScene), and the rooms
        they lie in (an object the agent pushed may have changed rooms)."""
        self._shown = self._segid.copy()
        self._centers = self._pos.astype(np.float64)
        if self.rooms is not None:
            self._geom_rooms = self.rooms.geom_rooms()
            self._reached = self.rooms.directions()
            self._faces = self.rooms.faces()

    def cull_rooms(self, rooms: _HouseRooms | None) -> None:
        """Leave out the geoms of the rooms a view cannot see into (None: no longer)."""
        self.rooms = rooms
        self._geom_rooms = np.full(len(self._shown), -1, dtype=np.int64)
        self._reached = np.ones((1, 1), dtype=np.bool_)  # read only for geoms in rooms
        self._faces = _no_faces()
        self.refresh()

    @classmethod
    def of(cls, model: mujoco.MjModel, scn: mujoco.MjvScene) -> _FrustumCull | None:
        n = scn.ngeom
        cam = scn.camera[0]
        if n < 2 or cam.orthographic or cam.frustum_near <= 0:
            return None
        geoms = [scn.geoms[i] for i in range(n)]
        # mjvisualize.h: `int segid; float size[3]; float pos[3];`: segid is the 4 bytes
        # before size, pos the 12 after it. Checked here, value by value, write included.
        first = geoms[0].size.ctypes.data
        stride = geoms[1].size.ctypes.data - first
        if stride <= 0 or any(g.size.ctypes.data != first + i * stride
                              for i, g in enumerate(geoms)):
            return None
        raw = (ctypes.c_char * (stride * (n - 1) + 28)).from_address(first - 4)
        segid = np.ndarray((n,), dtype=np.int32, buffer=raw, strides=(stride,))
        pos = np.ndarray((n, 3), dtype=np.float32, buffer=raw, offset=16, strides=(stride, 4))
        if any(int(segid[i]) != g.segid or not np.array_equal(pos[i], g.pos)
               for i, g in enumerate(geoms)):
            return None
        probe = int(segid[0])
        segid[0] = -7
        reached = geoms[0].segid == -7
        segid[0] = probe
        if not reached:
            return None
        radii = np.array([cls._radius(model, g) for g in geoms])
        radii = radii * (1 + cls.PAD_RELATIVE) + cls.PAD_METRES
        # The frustum as mjr_render sets it (render_gl3.c setView) for a square viewport.
        half = cam.frustum_width or 0.5 * (cam.frustum_top - cam.frustum_bottom)
        tangents = np.array([cam.frustum_center + half, half - cam.frustum_center,
                             cam.frustum_top, -cam.frustum_bottom]) / cam.frustum_near
        return cls(segid, pos, radii, tangents, cam.frustum_near)

    @staticmethod
    def _radius(model: mujoco.MjModel, geom) -> float:
        """A sphere about the geom's position holding everything renderGeom draws for it;
        inf (never culled) for kinds not listed (planes, height fields, flex, skins...)."""
        g, s = mujoco.mjtGeom, np.asarray(geom.size, dtype=np.float64)
        kind = geom.type
        if kind == g.mjGEOM_BOX:
            r = float(np.linalg.norm(s))
        elif kind in (g.mjGEOM_SPHERE, g.mjGEOM_ELLIPSOID):
            r = float(s.max())
        elif kind == g.mjGEOM_CYLINDER:
            r = math.hypot(max(s[0], s[1]), s[2])
        elif kind == g.mjGEOM_CAPSULE:
            r = math.hypot(max(s[0], s[1]), s[2] + max(s[0], s[1]))
        elif kind == g.mjGEOM_MESH and geom.dataid >= 0:  # dataid: 2 * mesh id (+1: hull)
            mesh = geom.dataid // 2
            adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            r = float(np.linalg.norm(model.mesh_vert[adr:adr + num], axis=1).max(initial=0.0))
        else:
            return math.inf
        return max(r, float(geom.modelrbound))

    def hide_outside(self, pos: np.ndarray, forward: np.ndarray, up: np.ndarray) -> None:
        """Set segid -1 on the geoms outside the view from `pos`, and on those of the rooms
        it cannot see into (the rest as they were)."""
        if self.rooms is not None:
            self.rooms.see(pos, forward, up, self._tangents, self.near, self._reached)
        self._hide_outside(self._segid, self._shown, self._centers, self._radii,
                           self._tangents, pos, forward, up, self._geom_rooms, self._reached,
                           self._faces)

    def restore(self) -> None:
        """Every segid as mjv_updateScene set it (for anyone reading the scene later)."""
        self._segid[:] = self._shown


class _HouseRooms:
    """Visibility through a house's walls (portal culling): from a view, the geoms that no
    line of sight can reach past the walls are left out of the segmentation pass, as those
    outside the frustum are.

    A house's rooms are rectangles (cells up to the walls' centre lines) that tile its
    outline; walls run from floor to ceiling and meet without gaps, the outer walls are closed
    (the front door fills its opening, windows are not cut), so a line of sight passes from a
    room into another only through a doorway (an open-plan side is one as long as the side),
    or through a wall whose near face the near plane clips (MuJoCo draws front faces only).
    `cull_kernel.visible_rooms` follows the frustum's plan directions from the eye's room
    through those passages into each room and the outside; a geom is left out when no
    direction toward its bounding sphere reaches any of the rooms (or the outside) that its
    bounding box overlaps (or, for a box reaching out of the rooms, into the outer walls,
    comes within `OUTER_PAD` of). Any doubt (a room that is no rectangle, a doorway between rooms
    that share no side) means no room culling at all: `of` returns None.
    """

    # Interior walls are 0.08 m thick (`house_plan.INTERIOR_WALL`): the near plane can clip
    # one once it comes within half of that of the wall's centre line. Twice that here.
    WALL_REACH = 0.08
    PASS_DISTANCE = 0.1  # an eye this close to a passage sees through it in every direction
    PORTAL_PAD = 0.02  # metres added to a doorway at both ends
    BOX_PAD = 0.01  # metres added to a geom's bounding box
    OUTER_PAD = 0.15  # a geom in the outer walls (0.1 m) belongs to the rooms this close
    # The kinds whose drawn faces are known here (`cull_kernel._edge_on` must see them all):
    # a box's six, a mesh's own. MuJoCo's tessellation of the round kinds is its own, so
    # those are left to the frustum.
    _KINDS = {int(mujoco.mjtGeom.mjGEOM_BOX): 0, int(mujoco.mjtGeom.mjGEOM_MESH): 1}

    def __init__(self, cells: np.ndarray, portals: list[tuple], model: mujoco.MjModel,
                 data: mujoco.MjData, objids: np.ndarray):
        from cirn_mj.render.cull_kernel import N_BINS, visible_rooms  # numba, with a renderer

        self._visible_rooms, self._n_bins = visible_rooms, N_BINS
        self.cells, self.n_rooms = cells, len(cells)
        # (segment, room a, room b, always): doorways, then every room's sides (passages only
        # where the near plane may clip them), to each room sharing them and to the outside.
        portals = portals + [(seg, a, b, False) for seg, a, b in _sides(cells)]
        self.portals = np.array([p[0] for p in portals], dtype=np.float64).reshape(-1, 4)
        self.portal_rooms = np.array([p[1:3] for p in portals], dtype=np.int64).reshape(-1, 2)
        self.portal_always = np.array([p[3] for p in portals], dtype=np.bool_)
        self._model, self._data = model, data
        # scene geom -> model geom id, or -1 (not a geom, or of a kind never left out here)
        self._objids = np.array([i if i >= 0 and int(model.geom_type[i]) in self._KINDS else -1
                                 for i in objids], dtype=np.intp)
        self._kinds = np.array([self._KINDS[int(model.geom_type[i])] if i >= 0 else -1
                                for i in self._objids], dtype=np.int64)
        self._planes = _face_planes(model, self._objids)
        self._objids[self._planes[0] < 0] = -1  # a mesh with a face of no area: never left out

    @classmethod
    def of(cls, scene: Scene, model: mujoco.MjModel, data: mujoco.MjData,
           scn: mujoco.MjvScene) -> _HouseRooms | None:
        if not scene.is_house or not scene.rooms or len(scene.rooms) > 60:
            return None
        cells = []
        for room in scene.rooms:
            poly = np.asarray(room.polygon, dtype=np.float64)
            x0, y0 = poly.min(axis=0)
            x1, y1 = poly.max(axis=0)
            corners = {(x0, y0), (x1, y0), (x1, y1), (x0, y1)}
            if len(poly) != 4 or {tuple(p) for p in poly} != corners:
                return None
            cells.append((x0, y0, x1, y1))
        cells = np.array(cells, dtype=np.float64)
        index = {room.name: k for k, room in enumerate(scene.rooms)}
        portals = []
        for door in scene.doorways:
            a, b = index[door.rooms[0]], index[door.rooms[1]]
            segment = _doorway_segment(cells[a], cells[b], door, cls.PORTAL_PAD)
            if segment is None:
                return None
            portals.append((segment, a, b, True))
        objids = np.array([scn.geoms[i].objid if scn.geoms[i].objtype == mujoco.mjtObj.mjOBJ_GEOM
                           else -1 for i in range(scn.ngeom)], dtype=np.intp)
        return cls(cells, portals, model, data, objids)

    def geom_rooms(self) -> np.ndarray:
        """(scene geoms,) int64 bit masks: the rooms whose cells each geom's world bounding
        box (from `MjData` as it is now) overlaps, and bit `n_rooms`, the outside, where it
        is not wholly inside the cells; -1 for geoms without a box (never left out)."""
        out = np.full(len(self._objids), -1, dtype=np.int64)
        drawn = np.flatnonzero(self._objids >= 0)
        ids = self._objids[drawn]
        mat = self._data.geom_xmat[ids].reshape(-1, 3, 3)
        box = self._model.geom_aabb[ids]  # centre and half sizes in the geom's frame
        centre = self._data.geom_xpos[ids] + np.einsum("nij,nj->ni", mat, box[:, :3])
        half = np.einsum("nij,nj->ni", np.abs(mat), box[:, 3:]) + self.BOX_PAD
        common = self._overlaps(centre[:, :2], half[:, :2])  # (n, R, 2)
        # The cells tile the house without overlapping: the box is inside them when its
        # overlaps add up to its own area.
        covered = common.prod(axis=2).sum(axis=1) >= (2 * half[:, :2]).prod(axis=1) * (1 - 1e-9)
        # What is not inside lies in the outer walls (the front door, set back in its
        # opening): a line of sight reaches it from the rooms beside them, or from outside.
        near = np.all(self._overlaps(centre[:, :2], half[:, :2] + self.OUTER_PAD) > 0, axis=2)
        overlap = np.all(common > 0, axis=2) | (near & ~covered[:, None])
        masks = (overlap.astype(np.int64) << np.arange(self.n_rooms, dtype=np.int64)).sum(axis=1)
        out[drawn] = masks | (~covered).astype(np.int64) << self.n_rooms
        return out

    def _overlaps(self, centre: np.ndarray, half: np.ndarray) -> np.ndarray:
        """(n, R, 2): how far each box (plan centre and half sizes) and each cell overlap
        along x and y (0 where they do not)."""
        lo, hi = (centre - half)[:, None], (centre + half)[:, None]
        return np.clip(np.minimum(hi, self.cells[None, :, 2:]) -
                       np.maximum(lo, self.cells[None, :, :2]), 0.0, None)

    def faces(self) -> tuple:
        """`cull_kernel.hide_outside`'s `faces`: each scene geom's frame (origin, rotation;
        from `MjData` as it is now), kind, box half sizes and its mesh's face planes."""
        ids = np.maximum(self._objids, 0)
        frames = np.concatenate([self._data.geom_xpos[ids], self._data.geom_xmat[ids]], axis=1)
        start, count, planes = self._planes
        return (np.ascontiguousarray(frames), self._kinds, self._model.geom_size[ids].copy(),
                np.maximum(start, 0), count, planes)

    def directions(self) -> np.ndarray:
        """A (rooms + the outside, `cull_kernel.N_BINS`) array for `see` to write."""
        return np.ones((self.n_rooms + 1, self._n_bins), dtype=np.bool_)

    def see(self, pos, forward, up, tangents, near: float, reached: np.ndarray) -> None:
        """Write into `reached` the plan directions along which the view might reach into
        each room and the outside (`cull_kernel.visible_rooms`)."""
        self._visible_rooms(pos, forward, up, tangents, near, self.cells, self.portals,
                            self.portal_rooms, self.portal_always, self.WALL_REACH,
                            self.PASS_DISTANCE, reached)


def _no_faces() -> tuple:
    """`cull_kernel.hide_outside`'s `faces` where no geom is left out by room (never read)."""
    return (np.zeros((1, 12)), np.full(1, -1, dtype=np.int64), np.zeros((1, 3)),
            np.zeros(1, dtype=np.int64), np.zeros(1, dtype=np.int64), np.zeros((1, 4)))


def _face_planes(model: mujoco.MjModel, objids: np.ndarray) -> tuple:
    """(start, count, planes): per scene geom, the rows of `planes` ((F, 4): unit normal and
    offset in the geom's frame) holding its mesh's faces (count 0 for other geoms; start -1
    for a mesh with a face of no area, which is edge-on from everywhere)."""
    start = np.zeros(len(objids), dtype=np.int64)
    count = np.zeros(len(objids), dtype=np.int64)
    rows, by_mesh = [], {}
    for g, i in enumerate(objids):
        if i < 0 or model.geom_type[i] != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        mesh = int(model.geom_dataid[i])
        if mesh not in by_mesh:
            adr, num = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
            vert = model.mesh_vert[model.mesh_vertadr[mesh]:][model.mesh_face[adr:adr + num]]
            normal = np.cross(vert[:, 1] - vert[:, 0], vert[:, 2] - vert[:, 0]).astype(np.float64)
            length = np.linalg.norm(normal, axis=1)
            if np.any(length < 1e-12):
                by_mesh[mesh] = None
            else:
                normal /= length[:, None]
                offset = np.einsum("fi,fi->f", normal, vert[:, 0])
                by_mesh[mesh] = (sum(len(r) for r in rows), num)
                rows.append(np.concatenate([normal, offset[:, None]], axis=1))
        found = by_mesh[mesh]
        start[g], count[g] = (-1, 0) if found is None else found
    planes = np.concatenate(rows) if rows else np.zeros((1, 4))
    return start, count, np.ascontiguousarray(planes, dtype=np.float64)


def _sides(cells: np.ndarray) -> list[tuple]:
    """(segment, room, other) for every side of every cell (R, 4: x0, y0, x1, y1): to the
    outside (index R) whole, and to each other cell along the part of it they share."""
    out = []
    n = len(cells)
    for r, (x0, y0, x1, y1) in enumerate(cells):
        for seg in ((x0, y0, x1, y0), (x1, y0, x1, y1), (x0, y1, x1, y1), (x0, y0, x0, y1)):
            out.append((seg, r, n))
        for s in range(r + 1, n):
            shared = _shared_side(cells[r], cells[s])
            if shared is not None:
                out.append((shared, r, s))
    return out


def _shared_side(a: np.ndarray, b: np.ndarray) -> tuple | None:
    """The segment (x0, y0, x1, y1) along which cells `a` and `b` touch, or None."""
    for k in (0, 1):  # k = 0: on a line x = const, running along y; 1: y = const, along x
        if abs(a[2 + k] - b[k]) < 1e-6 or abs(b[2 + k] - a[k]) < 1e-6:
            line = a[2 + k] if abs(a[2 + k] - b[k]) < 1e-6 else a[k]
            lo, hi = max(a[1 - k], b[1 - k]), min(a[3 - k], b[3 - k])
            if hi - lo <= 1e-6:
                return None
            return (line, lo, line, hi) if k == 0 else (lo, line, hi, line)
    return None


def _doorway_segment(a: np.ndarray, b: np.ndarray, door, pad: float) -> tuple | None:
    """A doorway as a segment on the side rooms `a` and `b` (cells) share, `pad` longer at
    both ends (an open-plan one: the whole shared part), or None when they share no side or
    the doorway is not on it."""
    shared = _shared_side(a, b)
    if shared is None:
        return None
    k = 0 if shared[0] == shared[2] else 1  # as in `_shared_side`
    line, lo, hi = shared[k], shared[1 - k], shared[3 - k]
    if abs(door.position[k] - line) > 1e-3:
        return None
    if not door.open_plan:
        centre = door.position[1 - k]
        lo, hi = centre - door.width / 2, centre + door.width / 2
    lo, hi = lo - pad, hi + pad
    return (line, lo, line, hi) if k == 0 else (lo, line, hi, line)


class _SegmentTarget:
    """The segmentation pass's own framebuffer: colour GL_R8 or GL_RG8 (below), depth
    GL_DEPTH_COMPONENT32F, exactly the image's size. mjr_render draws into whatever
    framebuffer is bound (and binds MuJoCo's offscreen one again when done, which the RGB
    path keeps using).

    MuJoCo's offscreen buffer (RGBA8, 32-bit float depth with 8-bit stencil, the model's
    offwidth x offheight, 640 x 640 for 300-pixel views) costs llvmpipe more than the ids
    need, for the same coverage and depths:

    - its scissored glClear covers only part of a larger buffer, so llvmpipe clears by
      drawing a full-screen quad; over the whole buffer it clears its tiles directly
      (about 0.3 ms a view);
    - the same float32 depths without the stencil the segmentation pass never uses halve
      the depth buffer's memory traffic (about 0.1 ms a view);
    - ids are r | g << 8 (b is 0: `_segment_lookup` checks there are < 2**16; alpha is
      never read), so two channels, read back as one little-endian uint16 per pixel;
    - where every id is below 256 (a scene of at most 255 geoms: ids are segid + 1), g is
      always 0 and the red channel alone holds them, one byte a pixel: llvmpipe draws and
      reads that about 12% faster a view (same ids).

    `ids` is the buffer read into, uint8 (GL_R8) or uint16 (GL_RG8).
    """

    # id itemsize: (read format, colour format): (GL_RED, GL_R8), (GL_RG, GL_RG8)
    _FORMATS = {1: (0x1903, 0x8229), 2: (0x8227, 0x822B)}
    _DEPTH32F = 0x8CAC
    _FRAMEBUFFER, _READ_FRAMEBUFFER, _RENDERBUFFER = 0x8D40, 0x8CA8, 0x8D41
    _COLOR0, _DEPTH, _COMPLETE, _PACK_ALIGNMENT = 0x8CE0, 0x8D00, 0x8CD5, 0x0D05

    def __init__(self, gl, size: int, mujoco_fbo: int, ids: np.ndarray):
        self._gl, self._size, self._mujoco_fbo = gl, size, mujoco_fbo
        self._ids, self._pointer = ids, ctypes.c_void_p(ids.ctypes.data)
        self._read_format, colour_format = self._FORMATS[ids.itemsize]
        self._fbo = int(gl.glGenFramebuffers(1))
        self._buffers = [int(b) for b in gl.glGenRenderbuffers(2)]
        gl.glBindFramebuffer(self._FRAMEBUFFER, self._fbo)
        complete = False
        try:  # a context without these formats raises here: MuJoCo's buffer must come back
            for buffer, fmt, attachment in zip(self._buffers, (colour_format, self._DEPTH32F),
                                               (self._COLOR0, self._DEPTH)):
                gl.glBindRenderbuffer(self._RENDERBUFFER, buffer)
                gl.glRenderbufferStorage(self._RENDERBUFFER, fmt, size, size)
                gl.glFramebufferRenderbuffer(self._FRAMEBUFFER, attachment, self._RENDERBUFFER, buffer)
            complete = gl.glCheckFramebufferStatus(self._FRAMEBUFFER) == self._COMPLETE
        finally:
            gl.glBindFramebuffer(self._FRAMEBUFFER, mujoco_fbo)
            if not complete:
                self.free()
        if not complete:
            raise RuntimeError("segmentation framebuffer incomplete")
        # Rows of size ids, unpadded (MuJoCo's context sets the same for its RGB rows).
        gl.glPixelStorei(self._PACK_ALIGNMENT, 1)
        # Per view: the plain entry points where the backend hands them out, else PyOpenGL's
        # raw ones (without its argument conversion, with its error check).
        uint, int_ = ctypes.c_uint, ctypes.c_int
        self._bind_fbo = gl_function("glBindFramebuffer", uint, uint)
        self._read_pixels = gl_function("glReadPixels", int_, int_, int_, int_, uint, uint,
                                        ctypes.c_void_p)
        if self._bind_fbo is None or self._read_pixels is None:
            from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels
            from OpenGL.raw.GL.VERSION.GL_3_0 import glBindFramebuffer
            self._bind_fbo, self._read_pixels = glBindFramebuffer, glReadPixels

    @classmethod
    def make(cls, size: int, mujoco_fbo: int, ids: np.ndarray) -> _SegmentTarget | None:
        """The target in the current GL context, or None where PyOpenGL or the formats are
        missing (then MuJoCo's own buffer is used)."""
        try:
            from OpenGL import GL
            return cls(GL, size, mujoco_fbo, ids)
        except Exception:  # no PyOpenGL, no GL platform, or an incomplete framebuffer
            return None

    def bind(self) -> None:
        self._bind_fbo(self._FRAMEBUFFER, self._fbo)

    def unbind(self) -> None:
        """MuJoCo's offscreen framebuffer bound again (after a failed render)."""
        self._bind_fbo(self._FRAMEBUFFER, self._mujoco_fbo)

    def read(self) -> np.ndarray:
        """The ids of the last render (flat, bottom row first); MuJoCo's offscreen
        framebuffer bound again afterwards, as mjr_render leaves it, for any GL call after."""
        self._bind_fbo(self._READ_FRAMEBUFFER, self._fbo)
        self._read_pixels(0, 0, self._size, self._size, self._read_format, _GL_UNSIGNED_BYTE,
                          self._pointer)
        self._bind_fbo(self._FRAMEBUFFER, self._mujoco_fbo)
        return self._ids

    def free(self) -> None:
        self._gl.glDeleteRenderbuffers(2, self._buffers)
        self._gl.glDeleteFramebuffers(1, [self._fbo])


class _ColourView:
    """The colour pass: an `MjvScene` with lights and textures, built once (the world only
    changes on `update`), drawn from a pose by overwriting its cameras and headlight, as the
    segmentation pass does, so a view costs no `MjData` kinematics or scene rebuild; read
    back with its depth buffer when asked.

    `mjv_updateScene` puts the eyes at the model camera and the headlight (a directional
    light, when the model's is active) at their average position, looking along it; writing
    the same from the pose gives the image `set_pose` + `mjv_updateScene` gives, to float
    rounding in the camera's axes (tests/test_pixels.py compares the two).
    """

    def __init__(self, model, data, option, camera, maxgeom: int, size: int, con):
        self._model, self._option, self._camera, self._con = model, option, camera, con
        self.scene = mujoco.MjvScene(model, maxgeom)
        self._rect = mujoco.MjrRect(0, 0, size, size)
        self._rgb = np.empty((size, size, 3), dtype=np.uint8)  # bottom row first
        self._depth = np.empty((size, size), dtype=np.float32)
        extent = float(model.stat.extent)
        self.near = float(model.vis.map.znear) * extent
        self.far = float(model.vis.map.zfar) * extent
        self.update(data)

    def update(self, data) -> None:
        """The world as `data` holds it now."""
        mujoco.mjv_updateScene(self._model, data, self._option, None, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self.scene)
        self._eyes = tuple((eye.pos, eye.forward, eye.up)
                           for eye in (self.scene.camera[0], self.scene.camera[1]))
        head = self.scene.lights[0] if self.scene.nlight and self.scene.lights[0].headlight else None
        self._headlight = (head.pos, head.dir) if head is not None else None

    def render(self, pose: Pose, depth: bool) -> tuple[np.ndarray, np.ndarray | None]:
        pos, forward, up = pose.camera_pos, pose.forward, pose.up
        for eye_pos, eye_forward, eye_up in self._eyes:
            eye_pos[:] = pos
            eye_forward[:] = forward
            eye_up[:] = up
        if self._headlight is not None:
            self._headlight[0][:] = pos
            self._headlight[1][:] = forward
        mujoco.mjr_render(self._rect, self.scene, self._con)
        mujoco.mjr_readPixels(self._rgb, self._depth if depth else None, self._rect, self._con)
        rgb = self._rgb[::-1].copy()
        return rgb, (self.depth_metres(self._depth[::-1]) if depth else None)

    def depth_metres(self, buffer: np.ndarray) -> np.ndarray:
        """Depth-buffer values (MuJoCo's default `mjDEPTH_ZERONEAR` map: 0 at the near plane,
        1 at the far one, hyperbolic between) as metres along the optical axis (the camera's
        z, not the ray's length); 0 where nothing was drawn closer than the far plane."""
        e = 1.0 - buffer.astype(np.float64)
        near, far = self.near, self.far
        metres = near * far / (near + e * (far - near))
        metres[buffer >= 1.0] = 0.0
        return metres.astype(np.float32)


class SceneRenderer:
    """Off-screen renderer of a scene's ego views: RGB, instance segmentation, detections.

    Holds an OpenGL context (made current before every call, so several renderers and
    `mujoco.Renderer`s can live in one process), taken from and given back to this thread's
    idle ones (`gl.acquire_context`). Use as a context manager or call `close`.
    """

    def __init__(self, scene: Scene | str | os.PathLike, size: int = IMAGE_SIZE,
                 min_pixels: int = MIN_PIXELS, model: mujoco.MjModel | None = None,
                 data: mujoco.MjData | None = None, optimise: bool = True,
                 image_size: int | None = None, cull_rooms: bool = True):
        if int(size) < 1 or (image_size is not None and int(image_size) < 1):
            raise CirnError(f"image size {size!r} must be a positive number of pixels")
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        # `size`: the segmentation views (detections); `image_size`: the RGB and depth images
        # (default the same). Detections are the task's rules and stay at their own size
        # whatever size of picture an agent asks for.
        self.size = int(size)
        self.image_size = int(image_size) if image_size is not None else self.size
        # `model`/`data`: a world whose objects move (the physics motion model's), shown as
        # they are after each `sync`; by default the scene with the agent, static.
        self.model = model if model is not None else \
            compile_with_agent(self.scene, max(self.size, self.image_size))
        # No scene casts shadows, and MuJoCo's default 4096^2 shadow map costs about 64 MiB of
        # memory per context: one renderer per scene of an online run would add up.
        self.model.vis.quality.shadowsize = 0
        self.data = data if data is not None else mujoco.MjData(self.model)
        self.instances = self.scene.instances

        self._gl = acquire_context(self.size, self.size)
        self._make_current = current_switch(self._gl)
        self._con = mujoco.MjrContext(self.model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._rect = mujoco.MjrRect(0, 0, self.size, self.size)
        self._option = _render_option()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = self.model.camera(AGENT_CAMERA).id
        maxgeom = self.model.ngeom + 64

        # The segmentation scene is built once: geoms never move, only the camera does.
        self._seg_scene = mujoco.MjvScene(self.model, maxgeom)
        if data is None:
            set_pose(self.model, self.data, Pose(*self.scene.bounds[:2]))
        mujoco.mjv_updateScene(self.model, self.data, self._option, None, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._seg_scene)
        flags = self._seg_scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION,
                     mujoco.mjtRndFlag.mjRND_SKYBOX, mujoco.mjtRndFlag.mjRND_FOG,
                     mujoco.mjtRndFlag.mjRND_HAZE):
            flags[flag] = 0
        # mjr_render renders from the average of the two eye cameras; overwriting both with
        # the same pose gives a mono view. The frustum (fovy, near, far) stays as computed.
        self._eyes = tuple((eye.pos, eye.forward, eye.up)  # views of the structs' fields
                           for eye in (self._seg_scene.camera[0], self._seg_scene.camera[1]))
        self._segid_to_shifted = self._segment_lookup()
        # `optimise` (the default) turns on the speed-ups that leave every id as it was:
        # frustum culling, in a house room culling as well (`cull_rooms`, `_HouseRooms`),
        # and a framebuffer of the segmentation pass's own (`_FrustumCull`,
        # `_SegmentTarget`). False renders as before them; the tests compare the two.
        self.optimise = bool(optimise)
        self._cull = _FrustumCull.of(self.model, self._seg_scene) if self.optimise else None
        if self._cull is not None and cull_rooms:  # a house: rooms behind walls too
            self._cull.cull_rooms(_HouseRooms.of(self.scene, self.model, self.data,
                                                 self._seg_scene))
        self._colour = _ColourView(self.model, self.data, self._option, self._camera, maxgeom,
                                   self.image_size, self._con)

        n_pixels = self.size * self.size
        self._pixels = np.empty((self.size, self.size, 3), dtype=np.uint8)  # bottom row first
        self._ids16 = np.ndarray((n_pixels,), dtype="<u2", buffer=self._pixels, strides=(3,))
        self._ids = np.empty(n_pixels, dtype=np.uint16)  # bottom row first
        # Read-back as RGBA straight into a uint32 per pixel: Mesa copies RGBA framebuffers
        # without repacking (about 0.09 ms a view faster than mjr_readPixels' RGB here),
        # and the pixels need no copy before the extractor compares neighbours. A
        # multisampled offscreen buffer must be resolved first, which mjr_readPixels does.
        self._rgba = np.empty((self.size, self.size, 4), dtype=np.uint8)
        self._ids32 = self._rgba.reshape(-1).view("<u4")
        self._read_rgba = _raw_read_pixels() if self.model.vis.quality.offsamples == 0 else None
        self._rgba_pointer = ctypes.c_void_p(self._rgba.ctypes.data)
        # One byte an id where every id fits (see `_SegmentTarget`); ids are segid + 1.
        one_byte = self._seg_scene.ngeom < 256
        target_ids = np.empty(n_pixels, dtype=np.uint8 if one_byte else np.uint16)
        self._target = (_SegmentTarget.make(self.size, self._con.offFBO, target_ids)
                        if self.optimise and self._read_rgba is not None else None)
        self._extract = DetectionExtractor(self.scene.class_ids, self.scene.aabbs, self.size,
                                           self.size, min_pixels, flip_rows=True)

    def _segment_lookup(self) -> np.ndarray:
        """Segment colour id (segid + 1; 0 = background) -> instance index + 1 (0: none).

        The extractor looks up one id per run (not per pixel). The table is as small as the
        scene (so it stays in cache); it is read with `np.take(..., mode="clip")`, and its
        last entry is 0, so an id past the scene's geoms can only ever mean "nothing".
        """
        body_to_instance = np.full(self.model.nbody, -1, dtype=np.intp)
        for index, inst in enumerate(self.instances):
            body_to_instance[self.model.body(inst.body).id] = index
        # rootid: the body under worldbody that a geom belongs to, even in nested bodies.
        geom_to_instance = body_to_instance[self.model.body_rootid[self.model.geom_bodyid]]
        scn = self._seg_scene
        if scn.ngeom + 1 >= 2 ** 16:
            raise CirnError(f"scene {self.scene.name!r} has {scn.ngeom} visible geoms; at most "
                            f"{2 ** 16 - 2} can be told apart in a segmentation image")
        lookup = np.zeros(scn.ngeom + 2, dtype=np.intp)
        for i in range(scn.ngeom):
            geom = scn.geoms[i]
            if geom.segid >= 0 and geom.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lookup[geom.segid + 1] = geom_to_instance[geom.objid] + 1
        return lookup

    @property
    def instance_aabbs(self) -> np.ndarray:
        """(n, 6) world AABB of each instance, as the detections' distances use them now."""
        return self._extract.aabbs

    def sync(self, aabbs: dict[int, np.ndarray] | None = None) -> None:
        """Show the world as `data` holds it now (objects that moved), with the boxes of the
        instances in `aabbs` (index -> world AABB) replaced, for the detections' distances."""
        self._make_current()
        ngeom = self._seg_scene.ngeom
        mujoco.mjv_updateScene(self.model, self.data, self._option, None, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._seg_scene)
        if self._seg_scene.ngeom != ngeom:  # the segment lookup is by position in the scene
            raise CirnError(f"scene {self.scene.name!r} changed its number of visible geoms")
        if self._cull is not None:  # geoms moved (the update wrote every segid as well)
            self._cull.refresh()
        self._colour.update(self.data)
        for index, box in (aabbs or {}).items():
            self._extract.aabbs[index] = box

    # --- rendering -----------------------------------------------------------------------

    def _render_ids(self, pos: np.ndarray, forward: np.ndarray, up: np.ndarray) -> np.ndarray:
        """Flat segment colour ids of the view from a camera at `pos` looking along `forward`
        (a pose's `camera_pos`, `forward`, `up`), bottom row first as GL reads; 0: nothing."""
        self._make_current()
        for eye_pos, eye_forward, eye_up in self._eyes:
            eye_pos[:] = pos
            eye_forward[:] = forward
            eye_up[:] = up
        if self._target is not None:
            self._target.bind()
        try:
            if self._cull is not None:
                self._cull.hide_outside(pos, forward, up)
            mujoco.mjr_render(self._rect, self._seg_scene, self._con)
        except BaseException:  # a failed render leaves MuJoCo's buffer bound, as it found it
            if self._target is not None:
                self._target.unbind()
            raise
        finally:  # and every culled geom back
            if self._cull is not None:
                self._cull.restore()
        if self._target is not None:
            return self._target.read()  # into self._ids
        # IDCOLOR writes id = r | g << 8 | b << 16 (alpha above it: consumers mask with
        # SEGMENT_ID_MASK). Ids are < 2**16 (checked in __init__).
        if self._read_rgba is not None:
            self._read_rgba(0, 0, self.size, self.size, _GL_RGBA, _GL_UNSIGNED_BYTE,
                            self._rgba_pointer)
            return self._ids32
        mujoco.mjr_readPixels(self._pixels, None, self._rect, self._con)
        # b is 0, so the little-endian uint16 at each pixel's first byte is the id; a
        # contiguous copy makes the extractor's neighbour comparison several times faster.
        np.copyto(self._ids, self._ids16)
        return self._ids

    def detect(self, pose: Pose) -> Detections:
        """The instances visible from `pose`, with boxes, pixel counts and distances."""
        pos = pose.camera_pos
        return self._extract.from_segment_ids(self._render_ids(pos, pose.forward, pose.up),
                                              self._segid_to_shifted, pos)

    def render_segmentation(self, pose: Pose) -> np.ndarray:
        """(H, W) int32 instance index per pixel, top row first; -1 for nothing or the shell."""
        return self._labels(self._render_ids(pose.camera_pos, pose.forward, pose.up))

    def detect_and_segment(self, pose: Pose) -> tuple[Detections, np.ndarray]:
        """`detect` and `render_segmentation` of one view from a single render."""
        pos = pose.camera_pos
        ids = self._render_ids(pos, pose.forward, pose.up)
        det = self._extract.from_segment_ids(ids, self._segid_to_shifted, pos)
        return det, self._labels(ids)

    def _labels(self, ids: np.ndarray) -> np.ndarray:
        if ids.dtype.itemsize > 3:  # whole RGBA pixels: alpha above the id bits
            ids = ids & SEGMENT_ID_MASK
        shifted = np.take(self._segid_to_shifted, ids, mode="clip")
        shifted = shifted.reshape(self.size, self.size)
        return (shifted[::-1] - 1).astype(np.int32)

    def render_rgb(self, pose: Pose) -> np.ndarray:
        """(N, N, 3) uint8 colour image (N = `image_size`), top row first, lit as MuJoCo
        lights the scene."""
        self._make_current()
        return self._colour.render(pose, depth=False)[0]

    def render_rgbd(self, pose: Pose) -> tuple[np.ndarray, np.ndarray]:
        """The colour image and its depth from one render: (N, N, 3) uint8 and (N, N) float32
        metres along the optical axis (`_ColourView.depth_metres`), top row first."""
        self._make_current()
        return self._colour.render(pose, depth=True)

    # --- lifetime ------------------------------------------------------------------------

    def close(self) -> None:
        if self._con is not None:
            self._make_current()
            if self._target is not None:
                self._target.free()
                self._target = None
            self._con.free()
            self._con = None
            release_context(self._gl, self.size, self.size)

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown may have torn GL down already
            pass
