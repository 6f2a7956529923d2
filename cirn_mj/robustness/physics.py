"""`physics` motion: the agent as an actuated MuJoCo base that pushes light objects.

The agent is a MuJoCo body, a LoCoBot-sized base (radius `AGENT_RADIUS`) on planar joints
driven by velocity actuators through simulated time, the camera on a tilt joint under a
position servo. MoveAhead holds a velocity command along the heading, a turn a yaw-rate
command. Garbage cans and laundry hampers standing on the floor (`is_pushable`) are free
bodies the base can push, and the views show them where they end up; at rest they sleep
(MuJoCo's sleeping islands) until something touches them. The bumper (`bumper_trips`) and
what it guarantees are stated in `cirn_mj.robustness.motion`'s docstring, which describes
every motion model; physics has no noise and ignores the episode seed.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from cirn_mj.render.sim import AGENT_GEOM, AGENT_JOINTS, Pose, add_agent
from cirn_mj.robustness.mover import MOVE_STEP, TURN_STEP, Mover, look, move_length
from cirn_mj.spec.rules import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT
from cirn_mj.world.scene import SHELL_PREFIX, Scene

# --- physics ---------------------------------------------------------------------------------
# Light objects that stand on the floor become free bodies (mass in kg); everything else is
# fixed. The generator stands only these two classes on the floor (`scenegen.furnish`); boxes,
# basketballs and teddy bears always go on furniture, where they would stay fixed, so they are
# not listed (a test checks that each class listed stands on a floor in the canonical rooms).
PUSHABLE = {"GarbageCan": 1.5, "LaundryHamper": 2.0}

TIMESTEP = 0.02  # s: implicit integration keeps the base stable at this step; 30 steps an action
AGENT_MASS = 20.0  # kg, a LoCoBot-class base with its payload
MOVE_SPEED = 0.5  # m/s, held for MOVE_TIME: 0.25 m, a grid step (diagonals: times sqrt 2)
MOVE_TIME = 0.5  # s
TURN_RATE = math.radians(TURN_STEP) / MOVE_TIME  # rad/s, held for MOVE_TIME
SETTLE_TIME = 0.1  # s of zero command after each action, for the base to come to rest
LOOK_TIME = 0.5  # s for the tilt servo
KV_LINEAR = 800.0  # N per m/s: the base's velocity loop (time constant m / kv = 0.025 s)
FORCE_LIMIT = 150.0  # N: what the wheels can push with
KV_YAW = 20.0  # N m per rad/s
TILT_KP, TILT_KV = 2.0, 0.3  # the camera tilt servo on its 1 kg head
# The bumper's look-ahead: contacts of the base are reported from this far (MuJoCo's `gap`, a
# detection distance: with no `margin` they push only on touch). A step travels at most 1.4 cm
# and the bumper reads the contacts of the step before, so 3 cm stops the base in time.
CONTACT_MARGIN = 0.03  # m
# The floor and what stands on it collide through a bit of their own: the base floats above the
# floor (`sim.AGENT_FLOOR_CLEARANCE`), and skipping that pair spares MuJoCo a test every step.
FLOOR_BIT = 2
FLOOR_GEOM = SHELL_PREFIX + "floor"
# What each geom belongs to (`PhysicsMover.geom_owner`, for the bumper and the probe):
# pushable object k (of `PhysicsMover.pushed_objects`) is k + 1.
FIXED, FLOOR, AGENT = -1, -2, 0


def is_pushable(instance) -> bool:
    """Whether physics motion frees `instance` for the agent to push: a `PUSHABLE` class
    standing on the floor. The one test of it: `physics_spec` and the viewer both ask here."""
    return instance.cls in PUSHABLE and instance.support == "floor"


def pushed_by_base(contacts) -> set[int]:
    """The objects (owner codes) the base pushes, given the contacts near it as `bumper_trips`
    takes them: those it is closing on within `CONTACT_MARGIN`, and those they close on."""
    pushers, grew = {AGENT}, True
    while grew:
        grew = False
        for a, b, closing, _ in contacts:
            for p, o, c in ((a, b, closing), (b, a, -closing)):
                if p in pushers and o > AGENT and o not in pushers and c > 0:
                    pushers.add(o)
                    grew = True
    return pushers - {AGENT}


def bumper_trips(contacts) -> bool:
    """The bumper's rule (module docstring) on the contacts near the base: (owner1, owner2,
    closing, distance) each, owners as `PhysicsMover.geom_owner` codes them, `closing` the dot
    product of the unit normal from 1 to 2 with the direction of travel. It trips when the
    base or an object it pushes (`pushed_by_base`) would reach a fixed obstacle within
    `CONTACT_MARGIN` of travel along the direction: distance < CONTACT_MARGIN * closing."""
    pushers = pushed_by_base(contacts) | {AGENT}
    return any(p in pushers and o == FIXED and c > 0 and dist < CONTACT_MARGIN * c
               for a, b, closing, dist in contacts
               for p, o, c in ((a, b, closing), (b, a, -closing)))


def _inertia(body, inst, mass: float) -> None:
    """A box inertia of `mass` about the object's AABB centre (in the body's frame: the centre
    expressed relative to its origin, turned by the body's rotation)."""
    lo, hi = inst.lo, inst.hi
    size = hi - lo
    body.explicitinertial = True
    body.mass = mass
    body.inertia = [mass / 12 * (size[1] ** 2 + size[2] ** 2),
                    mass / 12 * (size[0] ** 2 + size[2] ** 2),
                    mass / 12 * (size[0] ** 2 + size[1] ** 2)]
    centre = 0.5 * (lo + hi) - np.asarray(body.pos)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, np.asarray(body.quat, dtype=np.float64))
    body.ipos = rot.reshape(3, 3).T @ centre


def physics_spec(scene: Scene, sleep: bool = True) -> tuple[mujoco.MjSpec, tuple[str, ...]]:
    """The scene with the agent as an actuated body and the pushable objects freed; `sleep`:
    objects at rest sleep (MuJoCo's sleeping islands) until something touches them, which
    spares the steps their floor contacts (the base, driven, never sleeps)."""
    spec = scene.spec()
    add_agent(spec)
    spec.option.timestep = TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    if sleep:
        spec.option.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    geom = spec.geom(AGENT_GEOM)
    geom.mass = AGENT_MASS
    geom.gap = CONTACT_MARGIN
    for joint, kv in zip(AGENT_JOINTS[:3], (KV_LINEAR, KV_LINEAR, KV_YAW)):
        actuator = spec.add_actuator(name=f"{joint}_velocity", target=joint,
                                     trntype=mujoco.mjtTrn.mjTRN_JOINT)
        actuator.set_to_velocity(kv=kv)
        if joint != AGENT_JOINTS[2]:
            actuator.forcelimited = True
            actuator.forcerange = [-FORCE_LIMIT, FORCE_LIMIT]
    tilt = spec.add_actuator(name="agent_tilt", target=AGENT_JOINTS[3], trntype=mujoco.mjtTrn.mjTRN_JOINT)
    tilt.set_to_position(kp=TILT_KP, kv=TILT_KV)
    floor = spec.geom(FLOOR_GEOM)
    if floor is not None and (floor.contype or floor.conaffinity):
        floor.contype = floor.conaffinity = FLOOR_BIT
    pushable = []
    for inst in scene.instances:
        if is_pushable(inst):
            body = spec.body(inst.body)
            body.add_freejoint()
            _inertia(body, inst, PUSHABLE[inst.cls])
            for g in body.geoms:
                if g.contype or g.conaffinity:
                    g.contype |= FLOOR_BIT
                    g.conaffinity |= FLOOR_BIT
            pushable.append(inst.body)
    return spec, tuple(pushable)


def geom_boxes(model: mujoco.MjModel, data: mujoco.MjData, geoms) -> np.ndarray:
    """World AABBs (xmin, ymin, zmin, xmax, ymax, zmax) of `geoms` where `data` has them now
    (each geom's own box, `geom_aabb`, turned into the world)."""
    geoms = np.asarray(geoms, dtype=int)
    local = model.geom_aabb[geoms]
    rot = data.geom_xmat[geoms].reshape(-1, 3, 3)
    centre = data.geom_xpos[geoms] + np.einsum("gij,gj->gi", rot, local[:, :3])
    half = np.einsum("gij,gj->gi", np.abs(rot), local[:, 3:])
    return np.concatenate([centre - half, centre + half], axis=1)


class PhysicsMover(Mover):
    """`physics`: the agent as an actuated MuJoCo body (module docstring). `monitor(mover)`,
    when set, is called after every simulation step (holds then run step by step too: the same
    trajectory), for checks such as `cirn_mj.eval.probe_physics`."""

    def __init__(self, scene: Scene, size: int, sleep: bool = True, image_size: int | None = None):
        from cirn_mj.render.sim import SceneRenderer

        spec, self.pushed_objects = physics_spec(scene, sleep)
        self.model = m = spec.compile()
        largest = max(size, image_size or size)
        m.vis.global_.offwidth = max(m.vis.global_.offwidth, largest)
        m.vis.global_.offheight = max(m.vis.global_.offheight, largest)
        self.data = d = mujoco.MjData(m)
        self._q = [m.jnt_qposadr[m.joint(j).id] for j in AGENT_JOINTS]
        self._v = [m.jnt_dofadr[m.joint(j).id] for j in AGENT_JOINTS]
        self._act = [m.actuator(f"{j}_velocity").id for j in AGENT_JOINTS[:3]] + [m.actuator("agent_tilt").id]
        self._agent_geom = m.geom(AGENT_GEOM).id
        self._pushed_ids = [m.body(b).id for b in self.pushed_objects]
        self.geom_owner = self._geom_owners()  # per geom: AGENT, object k + 1, FLOOR or FIXED
        self._object_geoms = [np.flatnonzero(self.geom_owner == k + 1) for k in range(len(self._pushed_ids))]
        self.renderer = SceneRenderer(scene, size, model=m, data=d, image_size=image_size)
        self._instance_of = {inst.body: k for k, inst in enumerate(scene.instances)}
        mujoco.mj_forward(m, d)
        # Each pushable object's box corners in its body's frame, as the scene placed it.
        self._corners = {b: body_corners(scene.instances[self._instance_of[b]].aabb,
                                         d.xpos[i], d.xmat[i].reshape(3, 3))
                         for b, i in zip(self.pushed_objects, self._pushed_ids)}
        # The fixed geoms the base or an object can touch (not the floor, nothing above the
        # base's top: it is the tallest thing that moves) and their world boxes, which never move.
        from cirn_mj.render.sim import AGENT_FLOOR_CLEARANCE, AGENT_HALF_HEIGHT

        fixed = np.flatnonzero((self.geom_owner == FIXED) & ((m.geom_contype | m.geom_conaffinity) != 0))
        boxes = geom_boxes(m, d, fixed)
        low = boxes[:, 2] < AGENT_FLOOR_CLEARANCE + 2 * AGENT_HALF_HEIGHT + CONTACT_MARGIN
        self._fixed_ids, self._fixed_boxes = fixed[low], boxes[low][:, [0, 1, 3, 4]]
        self._boxes = self._object_boxes()
        self.pose: Pose | None = None
        self.bumped = False  # whether the last action tripped the bumper, and where
        self.bumped_at: tuple[float, float] | None = None
        self.monitor = None

    def _geom_owners(self) -> np.ndarray:
        """Each geom's owner for the bumper: AGENT, pushable object k + 1, FLOOR or FIXED (the
        agent's head has no geom)."""
        m = self.model
        owner = np.full(m.ngeom, FIXED, dtype=np.int64)
        for k, body in enumerate(self._pushed_ids):
            owner[m.body_rootid[m.geom_bodyid] == body] = k + 1
        owner[self._agent_geom] = AGENT
        if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, FLOOR_GEOM) >= 0:
            owner[m.geom(FLOOR_GEOM).id] = FLOOR
        return owner

    def reset(self, pose: Pose, episode_seed: int) -> None:
        """Start the base at `pose` (the seed is unused: physics has no noise)."""
        d = self.data
        mujoco.mj_resetData(self.model, d)
        for adr, value in zip(self._q, (pose.x, pose.y, math.radians(pose.heading_deg),
                                        math.radians(pose.horizon_deg))):
            d.qpos[adr] = value
        d.ctrl[self._act[3]] = math.radians(pose.horizon_deg)
        mujoco.mj_forward(self.model, d)
        self.pose = pose
        self._sync()

    def step(self, action: int, step: int) -> Pose:
        if action == DONE:
            return self.pose
        d, q = self.data, self._q
        self.bumped, self.bumped_at = False, None
        if action in (LOOK_UP, LOOK_DOWN):
            d.ctrl[self._act[3]] = math.radians(look(self.pose.horizon_deg, action))
            self._hold(LOOK_TIME, 0.0)
        elif action == MOVE_AHEAD:
            self._move(MOVE_SPEED * move_length(self.pose.heading_deg) / MOVE_STEP)
        else:
            self._hold(MOVE_TIME, TURN_RATE if action == ROTATE_LEFT else -TURN_RATE)
        if action != MOVE_AHEAD:
            self._hold(SETTLE_TIME, 0.0)
        mujoco.mj_kinematics(self.model, d)  # where the bodies are now, for the views
        self.pose = Pose(float(d.qpos[q[0]]), float(d.qpos[q[1]]),
                         math.degrees(float(d.qpos[q[2]])) % 360.0, math.degrees(float(d.qpos[q[3]])))
        self._sync()
        return self.pose

    def _hold(self, duration: float, yaw_rate: float) -> None:
        """Hold the base still (zero velocity command) at `yaw_rate` for `duration` s: it does
        not travel, so the steps run without the bumper."""
        d, act = self.data, self._act
        d.ctrl[act[0]] = d.ctrl[act[1]] = 0.0
        d.ctrl[act[2]] = yaw_rate
        self._steps(int(round(duration / TIMESTEP)))

    def _move(self, speed: float) -> None:
        """MoveAhead: `speed` along the heading for MOVE_TIME, then SETTLE_TIME at zero command
        while the base coasts to rest, the bumper checked before every step of both (it brakes
        the wheels: the base's velocity and that of the objects it pushes are zeroed, and the
        command stays zero)."""
        d, q, v, act = self.data, self._q, self._v, self._act
        mujoco.mj_collision(self.model, d)  # the contacts where the base starts, for the first check
        hold = int(round(MOVE_TIME / TIMESTEP))
        d.ctrl[act[2]] = 0.0
        for k in range(int(round((MOVE_TIME + SETTLE_TIME) / TIMESTEP))):
            heading = d.qpos[q[2]]
            direction = (math.cos(heading), math.sin(heading))
            stopped = None if self.bumped else self._blocked(direction)
            if stopped is not None:  # the base and what it pushes stop where they are
                self.bumped = True
                self.bumped_at = (float(d.qpos[q[0]]), float(d.qpos[q[1]]))
                d.qvel[v[0]] = d.qvel[v[1]] = 0.0
                for k in stopped:
                    adr = self.model.body_dofadr[self._pushed_ids[k - 1]]
                    d.qvel[adr:adr + 6] = 0.0
            forward = speed if k < hold and not self.bumped else 0.0
            d.ctrl[act[0]], d.ctrl[act[1]] = forward * direction[0], forward * direction[1]
            self._steps(1)

    def _steps(self, n: int) -> None:
        m, d = self.model, self.data
        if self.monitor is None:
            mujoco.mj_step(m, d, nstep=n)
            return
        for _ in range(n):
            mujoco.mj_step(m, d)
            self.monitor(self)

    def _blocked(self, direction: tuple[float, float]) -> set[int] | None:
        """The objects the base pushes if the bumper trips (`bumper_trips`), else None: on the
        base's contacts the last simulation step found, and on the distances of the objects
        it pushes to what is near them."""
        d = self.data
        n = d.ncon
        if n == 0:
            return None
        contact = d.contact  # the bindings make a new view of the list at every access
        geom = contact.geom[:n]
        mine = geom == self._agent_geom
        near = mine.any(axis=1)
        if not near.any():  # most steps: only the objects touch the floor they stand on
            return None
        first = mine[near, 0]
        other = np.where(first, geom[near, 1], geom[near, 0])
        # MuJoCo's contact normal points from geom1 to geom2: turn it to point away from the base.
        closing = (contact.frame[:n][near, :2] @ np.asarray(direction)) * np.where(first, 1.0, -1.0)
        found = [(AGENT, int(self.geom_owner[g]), float(c), float(s))
                 for g, c, s in zip(other, closing, contact.dist[:n][near])]
        pushed = {o for _, o, c, _ in found if o > AGENT and c > 0}
        done: set[int] = set()
        while pushed - done:  # the objects it pushes, and those they push
            k = min(pushed - done)
            done.add(k)
            near_k = self._object_contacts(k, direction)
            found += near_k
            pushed |= {o for _, o, c, _ in near_k if o > AGENT and c > 0}
        return pushed_by_base(found) if bumper_trips(found) else None

    def _object_contacts(self, k: int, direction: tuple[float, float]) -> list[tuple]:
        """What is within `CONTACT_MARGIN` of pushable object k (owner code k): fixed geoms and
        other objects, as `bumper_trips` takes them (MuJoCo's distance between geoms; the
        objects carry no look-ahead of their own, so that resting ones cost nothing)."""
        m, d = self.model, self.data
        i = self._pushed_ids[k - 1]  # its box now: it may have moved since the action began
        box = moved_aabb(self._corners[self.pushed_objects[k - 1]], d.xpos[i], d.xmat[i].reshape(3, 3))
        box = box[[0, 1, 3, 4]] + np.array([-1, -1, 1, 1]) * CONTACT_MARGIN
        fixed = self._fixed_ids[(self._fixed_boxes[:, 0] <= box[2]) & (self._fixed_boxes[:, 2] >= box[0])
                                & (self._fixed_boxes[:, 1] <= box[3]) & (self._fixed_boxes[:, 3] >= box[1])]
        others = [g for j, geoms in enumerate(self._object_geoms) if j + 1 != k for g in geoms]
        fromto = np.empty(6)
        out = []
        for g1 in self._object_geoms[k - 1]:
            for g2 in (*fixed, *others):
                dist = mujoco.mj_geomDistance(m, d, int(g1), int(g2), CONTACT_MARGIN, fromto)
                if dist >= CONTACT_MARGIN:
                    continue
                gap = fromto[3:5] - fromto[0:2]  # from object k to the other, if apart
                if abs(dist) > 1e-9:
                    normal = gap / dist
                else:  # touching: the direction between the two geoms' centres
                    normal = d.geom_xpos[g2][:2] - d.geom_xpos[g1][:2]
                    normal = normal / max(float(np.linalg.norm(normal)), 1e-12)
                out.append((k, int(self.geom_owner[g2]), float(normal @ np.asarray(direction)), float(dist)))
        return out

    def _object_boxes(self) -> dict[int, np.ndarray]:
        """Each pushable object's world AABB now (its scene box carried along)."""
        d = self.data
        return {k: moved_aabb(self._corners[b], d.xpos[i], d.xmat[i].reshape(3, 3))
                for k, (b, i) in enumerate(zip(self.pushed_objects, self._pushed_ids))}

    def _sync(self) -> None:
        """Move the renderer's geoms and the moved objects' boxes to where they are now."""
        self._boxes = self._object_boxes()
        self.renderer.sync({self._instance_of[b]: self._boxes[k] for k, b in enumerate(self.pushed_objects)})

    def object_poses(self) -> dict[str, list[float]]:
        return {b: [float(v) for v in (*self.data.xpos[i], *self.data.xquat[i])]
                for b, i in zip(self.pushed_objects, self._pushed_ids)}

    def penetration(self) -> float:
        """The deepest overlap (metres, >= 0) of the agent with anything, now."""
        d = self.data
        mujoco.mj_collision(self.model, d)
        contacts = d.contact[: d.ncon]
        mine = (contacts.geom1 == self._agent_geom) | (contacts.geom2 == self._agent_geom)
        return float(max(0.0, -contacts.dist[mine].min())) if mine.any() else 0.0

    def close(self) -> None:
        self.renderer.close()


def body_corners(aabb, pos, rot) -> np.ndarray:
    """The 8 corners of a world AABB in the frame of a body at (pos, rot), for `moved_aabb`
    (computed once per body: the physics mover boxes its pushed objects every step)."""
    lo, hi = np.asarray(aabb[:3]), np.asarray(aabb[3:])
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    return (corners - pos) @ rot


def moved_aabb(corners, pos, rot) -> np.ndarray:
    """The world AABB of a body's box (`body_corners`) with the body now at (pos, rot): its
    corners carried along, boxed again."""
    moved = corners @ rot.T + pos
    return np.concatenate([moved.min(axis=0), moved.max(axis=0)])
