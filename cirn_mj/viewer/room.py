"""The room in the browser: the scene's MJCF put on a viser server as a few meshes, opened from above.

mjviser's conversions (`merge_geoms`) turn each geom of the compiled `MjModel` into a trimesh
with the model's own shape, mesh and colour, so the browser shows what MuJoCo renders. The
room never moves, so its geoms are merged in world coordinates into a few meshes
(`room_meshes`): every opaque untextured geom in one (colours per vertex), the translucent
ones in one per opacity, textured ones per body and texture. mjviser's own scene
(`ViserMujocoScene`) sends one mesh per body (28 in `living_room_test_00`), each a scene node
and a draw call that the browser pays again on every redraw, and viser applies a slider
step's messages only inside a redraw: merged, a slider step in headless Chromium (software
WebGL) took about a fifth less time here (`cirn-mj bench-view`), and the picture is the same.
Nothing in the viewer picks or highlights single objects, which would need them apart.

The exception is what the agent can push under physics motion (`physics.is_pushable`: garbage
cans and laundry hampers standing on the floor, at most a few a room): each such body is kept
out of the merged meshes as its own small mesh under a frame node `/room/objects/<body>` at
the body's pose, and `RoomView.place` moves those frames to where a record's track says the
body was at the step shown (`observed.object_poses_at`); every other record shows them where
they stand.

Two edits are made to a copy of the model first, for looking in from outside:

- the ceiling is hidden (its alpha set to 0, which `room_meshes` skips): the generator names it
  `shell_ceiling`, and with it the room is a closed box;
- the shell walls that face the opening camera are cut down to a skirting
  (`CUTAWAY_HEIGHT`), as in a doll's house: from a three-quarter view above, a 2.5 m wall
  between the camera and the room would otherwise hide most of the floor and the path.
  Objects stay as they are (a painting on a cut wall still shows where it hangs).

`opening_camera` frames the whole room (and so the path, which lies on its floor) from that
three-quarter view; viser's default camera would land inside or behind a wall.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from cirn_mj.world.scene import SHELL_PREFIX, Scene

if TYPE_CHECKING:
    import trimesh

OBJECTS = "/room/objects"  # movable bodies' frames: OBJECTS/<body>
CEILING_PREFIX = "shell_ceiling"  # the generator's name for the ceiling geom
ROOT = "/room"  # the room's meshes on the viser scene
VISIBLE_GROUPS = (0, 1, 2)  # geom groups shown, as mjviser and MuJoCo's viewer show by default
CUTAWAY_HEIGHT = 0.3  # metres left of a wall that faces the opening camera
VIEW_AZIMUTH_DEG = -120.0  # camera direction seen from the room's centre (CCW from +x)
VIEW_ELEVATION_DEG = 52.0
VIEW_FOV_DEG = 50.0
LOOK_HEIGHT = 0.5  # the camera looks at this height above the centre of the floor
PAN_RIGHT = 0.15  # of the camera distance: the room moves left, clear of viser's side panel


@dataclass(frozen=True)
class CameraView:
    position: tuple[float, float, float]
    look_at: tuple[float, float, float]
    fov_rad: float


def view_direction() -> np.ndarray:
    """Horizontal unit vector from the room's centre towards the opening camera."""
    a = math.radians(VIEW_AZIMUTH_DEG)
    return np.array([math.cos(a), math.sin(a)])


def opening_camera(scene: Scene, pan_right: float = PAN_RIGHT) -> CameraView:
    """A three-quarter view from above that keeps the whole floor in sight, panned right
    by `pan_right` of the camera distance (0 for a view without the side panel)."""
    x0, y0, x1, y1 = scene.bounds
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2, LOOK_HEIGHT])
    radius = 0.5 * math.hypot(x1 - x0, y1 - y0) + 0.3
    # The floor's bounding circle fits the vertical field of view with a margin.
    distance = 1.3 * radius / math.sin(math.radians(VIEW_FOV_DEG) / 2)
    e = math.radians(VIEW_ELEVATION_DEG)
    d = view_direction()
    offset = np.array([d[0] * math.cos(e), d[1] * math.cos(e), math.sin(e)]) * distance
    right = np.array([-d[1], d[0], 0.0])  # forward (-d) x up
    look_at = centre + pan_right * distance * right
    return CameraView(tuple(map(float, look_at + offset)), tuple(map(float, look_at)),
                      math.radians(VIEW_FOV_DEG))


def room_model(scene: Scene) -> mujoco.MjModel:
    """The scene compiled for the browser: no ceiling, the camera-side walls cut away."""
    model = scene.compile()
    toward_camera = view_direction()
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        if model.geom_bodyid[g] != 0 or not name.startswith(SHELL_PREFIX):
            continue
        if name.startswith(CEILING_PREFIX):
            model.geom_rgba[g, 3] = 0.0
        elif model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX and _faces(scene, model, g, toward_camera):
            _cut_down(model, g)
    return model


def _faces(scene: Scene, model: mujoco.MjModel, g: int, direction: np.ndarray) -> bool:
    """Whether box geom `g` is an upright wall piece whose outside faces `direction`."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    rot = rot.reshape(3, 3)
    if abs(rot[2, 2]) < 0.999:  # tilted: not a wall
        return False
    size = model.geom_size[g]
    if size[2] < 0.2:  # the floor (and anything flat)
        return False
    thin = int(np.argmin(size[:2]))
    normal = rot[:2, thin] / max(np.linalg.norm(rot[:2, thin]), 1e-9)
    pos = model.geom_pos[g]
    inward_probe = pos[:2] + 0.3 * normal
    if scene.contains(*inward_probe):
        normal = -normal
    return float(normal @ direction) > 0.25


def _cut_down(model: mujoco.MjModel, g: int) -> None:
    bottom = model.geom_pos[g, 2] - model.geom_size[g, 2]
    if bottom >= CUTAWAY_HEIGHT:  # a lintel or a handle: nothing of it is below the cut
        model.geom_rgba[g, 3] = 0.0
        return
    half = (CUTAWAY_HEIGHT - bottom) / 2
    model.geom_size[g, 2] = half
    model.geom_pos[g, 2] = bottom + half


def pushable_bodies(scene: Scene) -> tuple[str, ...]:
    """The bodies that physics motion lets the agent push (`physics.is_pushable`, the test
    `physics.physics_spec` frees them by)."""
    from cirn_mj.robustness import physics

    return tuple(i.body for i in scene.instances if physics.is_pushable(i))


def _shown_geoms(model: mujoco.MjModel) -> dict[str, list[int]]:
    """The visible geoms (alpha above 0, groups `VISIBLE_GROUPS`, no planes) by mesh name."""
    from mjviser.conversions import get_geom_texture_id

    groups: dict[str, list[int]] = {}
    for g in range(model.ngeom):
        if (model.geom_rgba[g, 3] == 0 or int(model.geom_group[g]) not in VISIBLE_GROUPS
                or model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE):
            continue
        texture = get_geom_texture_id(model, g)
        if texture >= 0:
            key = f"texture_{texture}_{model.geom_bodyid[g]}"
        else:
            matid = model.geom_matid[g]
            alpha = float(model.mat_rgba[matid, 3] if 0 <= matid < model.nmat else model.geom_rgba[g, 3])
            key = "opaque" if alpha >= 1.0 else f"alpha_{round(alpha * 255)}"
        groups.setdefault(key, []).append(g)
    return groups


def _transform(pos, quat) -> np.ndarray:
    import viser.transforms as vtf

    out = np.eye(4)
    out[:3, :3] = vtf.SO3(np.asarray(quat, dtype=np.float64)).as_matrix()
    out[:3, 3] = pos
    return out


def _merged(model: mujoco.MjModel, data: mujoco.MjData, groups: dict[str, list[int]],
            frame: np.ndarray) -> dict[str, trimesh.Trimesh]:
    """Each group's geoms merged into one mesh, in the coordinates of `frame` (a world pose)."""
    import trimesh
    from mjviser.conversions import merge_geoms

    to_frame = np.linalg.inv(frame)
    meshes = {}
    for key, geoms in groups.items():
        parts = []
        for body in dict.fromkeys(int(model.geom_bodyid[g]) for g in geoms):
            mine = [g for g in geoms if model.geom_bodyid[g] == body]
            # One geom at a time when untextured, so that no vertices merge across geoms.
            for part in ([mine] if key.startswith("texture_") else [[g] for g in mine]):
                mesh = merge_geoms(model, part)  # in the body's frame
                mesh.apply_transform(to_frame @ _transform(data.xpos[body], data.xquat[body]))
                parts.append(mesh)
        meshes[key] = parts[0] if len(parts) == 1 else trimesh.util.concatenate(parts)
    return meshes


def room_meshes(model: mujoco.MjModel, apart: tuple[str, ...] = ()) -> dict[str, trimesh.Trimesh]:
    """The visible geoms of `model` (alpha above 0, groups `VISIBLE_GROUPS`, no planes) merged
    in world coordinates, by name: `opaque` (every untextured geom drawn opaque), `alpha_<a>`
    (the untextured geoms of opacity a), `texture_<t>_<body>` (a body's geoms of texture t,
    whose images cannot share one mesh). The geoms of the bodies named in `apart` (and of
    bodies under them) are left out: `body_meshes` makes those."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    roots = {model.body(b).id for b in apart}
    groups = {key: [g for g in geoms if model.body_rootid[model.geom_bodyid[g]] not in roots]
              for key, geoms in _shown_geoms(model).items()}
    return _merged(model, data, {k: g for k, g in groups.items() if g}, np.eye(4))


def body_meshes(model: mujoco.MjModel,
                body: str) -> tuple[np.ndarray, np.ndarray, dict[str, trimesh.Trimesh]]:
    """The world position and quaternion (w, x, y, z) of `body`, and its visible geoms (with
    the bodies under it) merged by name as `room_meshes` merges them, in the body's frame."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    root = model.body(body).id
    groups = {key: [g for g in geoms if model.body_rootid[model.geom_bodyid[g]] == root]
              for key, geoms in _shown_geoms(model).items()}
    pos, quat = data.xpos[root].copy(), data.xquat[root].copy()
    meshes = _merged(model, data, {k: g for k, g in groups.items() if g}, _transform(pos, quat))
    return pos, quat, meshes


@dataclass
class _Movable:
    """A body of the room drawn on its own: its frame node, its home pose and the pose shown."""

    handle: object  # viser FrameHandle
    home: tuple[np.ndarray, np.ndarray]
    shown: tuple[np.ndarray, np.ndarray]


class RoomView:
    """The room shown on a viser server; `show(scene)` swaps it when the scene changes, and
    `place(poses)` moves the pushable bodies."""

    def __init__(self, server):
        self.server = server
        self.scene_name: str | None = None
        self.movable: dict[str, _Movable] = {}  # body -> its frame on the server

    def show(self, scene: Scene) -> bool:
        """Put `scene`'s room on the server; False when it is already there."""
        if scene.name == self.scene_name:
            return False
        model = room_model(scene)
        apart = pushable_bodies(scene)
        meshes = room_meshes(model, apart)
        bodies = {body: body_meshes(model, body) for body in apart}
        s = self.server.scene
        with self.server.atomic():
            s.remove_by_name(ROOT)
            s.add_frame(ROOT, show_axes=False)
            for key, mesh in meshes.items():
                s.add_mesh_trimesh(f"{ROOT}/{key}", mesh, cast_shadow=False, receive_shadow=False)
            self.movable = {}
            for body, (pos, quat, parts) in bodies.items():
                handle = s.add_frame(f"{OBJECTS}/{body}", show_axes=False, position=tuple(pos),
                                     wxyz=tuple(quat))
                for key, mesh in parts.items():
                    s.add_mesh_trimesh(f"{OBJECTS}/{body}/{key}", mesh, cast_shadow=False,
                                       receive_shadow=False)
                self.movable[body] = _Movable(handle, (pos, quat), (pos, quat))
            light_without_environment_map(self.server)
        self.scene_name = scene.name
        return True

    def place(self, poses: dict) -> None:
        """Show each movable body at its pose in `poses` (body -> world position, quaternion
        w, x, y, z), the others at home. Only the frames that move are sent."""
        for body, movable in self.movable.items():
            pos, quat = poses.get(body, movable.home)
            pos, quat = np.asarray(pos, dtype=np.float64), np.asarray(quat, dtype=np.float64)
            if np.array_equal(pos, movable.shown[0]) and np.array_equal(quat, movable.shown[1]):
                continue
            movable.handle.position = tuple(float(v) for v in pos)
            movable.handle.wxyz = tuple(float(v) for v in quat)
            movable.shown = (pos, quat)


def light_without_environment_map(server) -> None:
    """Cheap light for software WebGL (SwiftShader, where headless Chromium runs without a
    GPU): a sky light and a sun without shadows, instead of an environment map (mjviser's
    scene sets one; prefiltering it took about 8 s of the first view here) and viser's default lights
    (their cascaded shadow maps are three more passes over the scene every frame: about
    half of each update's time here)."""
    server.scene.configure_environment_map(hdri=None)
    server.scene.configure_default_lights(enabled=False)
    server.scene.add_light_hemisphere("/lights/sky", sky_color=(255, 255, 255),
                                      ground_color=(150, 140, 130), intensity=3.2)
    server.scene.add_light_directional("/lights/sun", color=(255, 255, 255), intensity=2.2,
                                       position=(-3.0, -5.0, 8.0), cast_shadow=False)
