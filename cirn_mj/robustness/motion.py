"""Motion models: how an action moves the agent (the robustness track's second axis).

- `grid` (the default): the navigation graph's transitions, exactly the task as the paper
  plays it (0.25 m moves, 45-degree turns, two horizons; a blocked move is a no-op).
- `noisy[:M]`: each action runs from a continuous pose with truncated-Gaussian errors,
  LoCoBot's actuation noise as habitat-sim models it (`pyrobot_noisy_controls.py`,
  robot "LoCoBot", controller "ILQR", parameters contributed from PyRobot), times a
  multiplier M (default 1). A move is swept with MuJoCo's collision check and stops at the
  first contact; it never slides along the obstacle.
- `physics`: the agent is a MuJoCo body, a LoCoBot-sized base (radius `AGENT_RADIUS`) on
  planar joints driven by velocity actuators through simulated time, the camera on a tilt
  joint under a position servo. MoveAhead holds a forward velocity command, a turn a yaw-rate
  command; a bumper stops the base when it touches anything it cannot push. Light objects
  standing on the floor (`PUSHABLE`) are free bodies it can push, and the views show them
  where they end up.

Continuous poses need online rendering: `noisy` and `physics` run in `mode="online"` only.
An episode still starts on a grid state, and the task's rules (success, reward) judge the
views rendered from the true pose. Noise is a pure function of (episode seed, step), so a
run repeats exactly. Bad specs get one sentence (`load_motion`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.spec.rules import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT
from cirn_mj.world.scene import Scene
from cirn_mj.render.sim import AGENT_GEOM, AGENT_JOINTS, AGENT_RADIUS, Pose, add_agent

MOTIONS = ("grid", "noisy", "physics")
MOVE_STEP = 0.25  # metres of a MoveAhead along an axis (the grid's step)
TURN_STEP = 45.0  # degrees of a RotateLeft/RotateRight
HORIZON_RANGE = (0.0, 30.0)  # degrees down: LookUp/LookDown move between them in 30-degree steps
LOOK_STEP = 30.0
STOP_TOLERANCE = 0.002  # metres: how closely a swept move finds its first contact


def check_motion_mode(motion: str, mode: str) -> None:
    """Continuous motion needs online rendering: one sentence otherwise."""
    if motion != "grid" and mode != "online":
        raise CirnError(f"motion model {motion!r} runs in online mode only (its poses leave the "
                        f"grid, whose views the cache holds); use --mode online or --motion grid")


# --- LoCoBot's actuation noise ---------------------------------------------------------------
@dataclass(frozen=True)
class TruncatedGaussian:
    """Independent normals, each truncated to 3 standard deviations around its mean (and
    optionally below at `low`), as habitat-sim samples them. habitat-sim's second list is the
    diagonal of a covariance: the standard deviation is its square root."""

    mean: tuple[float, ...]
    variance: tuple[float, ...]

    def sample(self, rng: np.random.Generator, low: tuple[float | None, ...] | None = None) -> np.ndarray:
        out = np.empty(len(self.mean))
        for i, (mu, var) in enumerate(zip(self.mean, self.variance)):
            sd = math.sqrt(var)
            lo, hi = mu - 3 * sd, mu + 3 * sd
            if low is not None and low[i] is not None:
                lo = max(lo, low[i])
            # Rejection from the normal: the window always holds most of its mass here.
            for _ in range(1000):
                value = rng.normal(mu, sd) if sd > 0 else mu
                if lo <= value <= hi:
                    break
            else:  # pragma: no cover - a window this far in the tail is never configured
                value = min(max(mu, lo), hi)
            out[i] = value
        return out


@dataclass(frozen=True)
class ActionNoise:
    """The noise of one kind of action: translation (along, across the heading; metres) and
    rotation (radians)."""

    translation: TruncatedGaussian
    rotation: TruncatedGaussian


# habitat-sim `pyrobot_noise_models["LoCoBot"].ILQR` (its default robot and controller).
LOCOBOT_LINEAR = ActionNoise(TruncatedGaussian((0.014, 0.009), (0.006, 0.005)),
                             TruncatedGaussian((0.008,), (0.004,)))
LOCOBOT_ROTATIONAL = ActionNoise(TruncatedGaussian((0.003, 0.003), (0.002, 0.003)),
                                 TruncatedGaussian((0.023,), (0.012,)))


@dataclass(frozen=True)
class MotionSpec:
    """A parsed motion model spec: its name and, for `noisy`, the noise multiplier."""

    name: str
    multiplier: float = 1.0

    @property
    def label(self) -> str:
        if self.name == "noisy" and self.multiplier != 1.0:
            return f"noisy:{self.multiplier:g}"
        return self.name


def load_motion(spec) -> MotionSpec:
    """`grid`, `noisy`, `noisy:M` (M >= 0, a multiplier on LoCoBot's noise) or `physics`."""
    if isinstance(spec, MotionSpec):
        return spec
    if not isinstance(spec, str):
        raise CirnError(f"motion model {spec!r} must be a string; allowed: {', '.join(MOTIONS)}")
    name, sep, arg = spec.strip().partition(":")
    if name not in MOTIONS:
        raise unknown("motion model", spec, MOTIONS)
    if not sep:
        return MotionSpec(name)
    if name != "noisy":
        raise CirnError(f"motion model {spec!r}: only noisy takes a value (its noise multiplier, "
                        f"e.g. 'noisy:0.5'); allowed: {', '.join(MOTIONS)}")
    try:
        multiplier = float(arg)
    except ValueError:
        multiplier = float("nan")
    if not (multiplier >= 0 and math.isfinite(multiplier)):
        raise CirnError(f"noise multiplier {arg!r} in {spec!r} must be a number >= 0 (1 is "
                        f"LoCoBot's noise)")
    return MotionSpec(name, multiplier)


def move_length(heading_deg: float) -> float:
    """A MoveAhead's intended length, as the grid's: one cell along an axis, a diagonal's
    0.354 m at odd multiples of 45 degrees (the nearest one to a continuous heading)."""
    return MOVE_STEP * (math.sqrt(2.0) if int(round(heading_deg / TURN_STEP)) % 2 else 1.0)


def _rng(episode_seed: int, step: int) -> np.random.Generator:
    """The generator of one action's noise: a pure function of the episode seed and step."""
    return np.random.default_rng([int(episode_seed) & 0xFFFFFFFFFFFFFFFF, int(step), 0x6D6F74])


def _advance(pose: Pose, forward: float, right: float, turn_deg: float) -> tuple[float, float, float]:
    """(x, y, heading) after moving `forward` and `right` in the pose's frame, then turning."""
    h = math.radians(pose.heading_deg)
    x = pose.x + forward * math.cos(h) + right * math.sin(h)
    y = pose.y + forward * math.sin(h) - right * math.cos(h)
    return x, y, pose.heading_deg + turn_deg


def _look(horizon: float, action: int) -> float:
    step = -LOOK_STEP if action == LOOK_UP else LOOK_STEP
    return min(max(horizon + step, HORIZON_RANGE[0]), HORIZON_RANGE[1])


class Mover:
    """A continuous motion model in one scene: `reset(pose, episode_seed)`, then `step(action,
    step)` returns the new true pose. `renderer` is the renderer whose views match the
    model's world (None: the env's own, for a world that never changes)."""

    renderer = None
    pushed_objects: tuple[str, ...] = ()

    def reset(self, pose: Pose, episode_seed: int) -> None:
        raise NotImplementedError

    def step(self, action: int, step: int) -> Pose:
        raise NotImplementedError

    def object_poses(self) -> dict[str, list[float]]:
        """Bodies that can move, with their position and quaternion now (physics only)."""
        return {}

    def close(self) -> None:
        pass


class NoisyMover(Mover):
    """`noisy`: LoCoBot's truncated-Gaussian actuation noise, moves swept for collisions."""

    def __init__(self, scene: Scene, multiplier: float = 1.0):
        from cirn_mj.nav.navgraph import CollisionChecker

        self.multiplier = float(multiplier)
        self.checker = CollisionChecker(scene)
        self.pose: Pose | None = None
        self._seed = 0

    def reset(self, pose: Pose, episode_seed: int) -> None:
        self.pose, self._seed = pose, int(episode_seed)

    def step(self, action: int, step: int) -> Pose:
        pose = self.pose
        if action == DONE:
            return pose
        if action in (LOOK_UP, LOOK_DOWN):  # the camera's tilt servo is taken as exact
            self.pose = Pose(pose.x, pose.y, pose.heading_deg, _look(pose.horizon_deg, action))
            return self.pose
        rng, m = _rng(self._seed, step), self.multiplier
        if action == MOVE_AHEAD:
            # habitat-sim: the along-track error is truncated so that a move always goes at
            # least 5% of its length forward; the across error and the rotation are not.
            length = move_length(pose.heading_deg)
            along, across = m * LOCOBOT_LINEAR.translation.sample(rng, (-0.95 * length, None))
            turn = m * LOCOBOT_LINEAR.rotation.sample(rng)[0]
            forward, right, turn_deg = length + along, across, math.degrees(turn)
        else:
            sign = 1.0 if action == ROTATE_LEFT else -1.0
            forward, right = m * LOCOBOT_ROTATIONAL.translation.sample(rng)
            noise = m * LOCOBOT_ROTATIONAL.rotation.sample(rng, (-0.95 * math.radians(TURN_STEP),))[0]
            turn_deg = sign * (TURN_STEP + math.degrees(noise))
        x, y, heading = _advance(pose, forward, right, turn_deg)
        x, y = self._sweep((pose.x, pose.y), (x, y))
        self.pose = Pose(x, y, heading % 360.0, pose.horizon_deg)
        return self.pose

    def _sweep(self, a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
        """The furthest point of the segment a->b the agent reaches before its first contact
        (a itself is free): the sweep checks points `SWEEP_STEP` apart, then bisects the first
        blocked interval to `STOP_TOLERANCE`. The agent stops there: no sliding."""
        from cirn_mj.nav.navgraph import SWEEP_STEP

        touches = self.checker.touches
        length = math.dist(a, b)
        n = max(1, math.ceil(length / SWEEP_STEP))
        free_t = 0.0
        for k in range(1, n + 1):
            t = k / n
            if touches(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t):
                lo, hi = free_t, t
                while (hi - lo) * length > STOP_TOLERANCE:
                    mid = 0.5 * (lo + hi)
                    if touches(a[0] + (b[0] - a[0]) * mid, a[1] + (b[1] - a[1]) * mid):
                        hi = mid
                    else:
                        lo = mid
                free_t = lo
                break
            free_t = t
        return a[0] + (b[0] - a[0]) * free_t, a[1] + (b[1] - a[1]) * free_t


# --- physics ---------------------------------------------------------------------------------
# Light objects that stand on the floor become free bodies (mass in kg); everything else is
# fixed. The rooms' generator puts these on the floor (`Instance.support == "floor"`).
PUSHABLE = {"GarbageCan": 1.5, "LaundryHamper": 2.0, "Box": 1.0, "BasketBall": 0.6,
            "TeddyBear": 0.5}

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
# Contacts of the base are reported from this far (MuJoCo's margin, with an equal gap, so that
# they push only on touch); any reported contact with a fixed obstacle trips the bumper, which
# is more than a simulation step's travel (1 cm) ahead of touching it.
CONTACT_MARGIN = 0.03  # m


def physics_spec(scene: Scene) -> tuple[mujoco.MjSpec, tuple[str, ...]]:
    """The scene with the agent as an actuated body and the pushable objects freed."""
    spec = scene.spec()
    add_agent(spec)
    spec.option.timestep = TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    geom = spec.geom(AGENT_GEOM)
    geom.mass = AGENT_MASS
    geom.margin = geom.gap = CONTACT_MARGIN
    for joint, kv in zip(AGENT_JOINTS[:3], (KV_LINEAR, KV_LINEAR, KV_YAW)):
        actuator = spec.add_actuator(name=f"{joint}_velocity", target=joint,
                                     trntype=mujoco.mjtTrn.mjTRN_JOINT)
        actuator.set_to_velocity(kv=kv)
        if joint != AGENT_JOINTS[2]:
            actuator.forcelimited = True
            actuator.forcerange = [-FORCE_LIMIT, FORCE_LIMIT]
    tilt = spec.add_actuator(name="agent_tilt", target=AGENT_JOINTS[3], trntype=mujoco.mjtTrn.mjTRN_JOINT)
    tilt.set_to_position(kp=TILT_KP, kv=TILT_KV)
    pushable = []
    for inst in scene.instances:
        if inst.cls in PUSHABLE and inst.support == "floor":
            body = spec.body(inst.body)
            body.add_freejoint()
            mass = PUSHABLE[inst.cls]
            lo, hi = inst.lo, inst.hi
            size = hi - lo
            # A box inertia about the object's AABB centre (in the body's frame: the centre
            # expressed relative to its origin, turned by the body's rotation).
            body.explicitinertial = True
            body.mass = mass
            body.inertia = [mass / 12 * (size[1] ** 2 + size[2] ** 2),
                            mass / 12 * (size[0] ** 2 + size[2] ** 2),
                            mass / 12 * (size[0] ** 2 + size[1] ** 2)]
            centre = 0.5 * (lo + hi) - np.asarray(body.pos)
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, np.asarray(body.quat, dtype=np.float64))
            body.ipos = rot.reshape(3, 3).T @ centre
            pushable.append(inst.body)
    return spec, tuple(pushable)


class PhysicsMover(Mover):
    """`physics`: the agent as an actuated MuJoCo body (module docstring)."""

    def __init__(self, scene: Scene, size: int):
        from cirn_mj.render.sim import SceneRenderer

        spec, self.pushed_objects = physics_spec(scene)
        self.model = spec.compile()
        self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, size)
        self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, size)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._q = [m.jnt_qposadr[m.joint(j).id] for j in AGENT_JOINTS]
        self._v = [m.jnt_dofadr[m.joint(j).id] for j in AGENT_JOINTS]
        self._act = [m.actuator(f"{j}_velocity").id for j in AGENT_JOINTS[:3]] + [m.actuator("agent_tilt").id]
        self._agent_geom = m.geom(AGENT_GEOM).id
        self._agent_body = m.body("agent").id
        movable = {m.body(b).id for b in self.pushed_objects} | {self._agent_body, m.body("agent_head").id}
        # A contact with any geom not on these bodies trips the bumper.
        self._fixed_geom = ~np.isin(m.body_rootid[m.geom_bodyid], list(movable)) & \
            ~np.isin(m.geom_bodyid, list(movable))
        self._pushed_ids = [m.body(b).id for b in self.pushed_objects]
        self.renderer = SceneRenderer(scene, size, model=self.model, data=self.data)
        self._instance_of = {inst.body: k for k, inst in enumerate(scene.instances)}
        mujoco.mj_forward(m, self.data)
        # Each pushable object's box corners in its body's frame, as the scene placed it.
        self._corners = {b: body_corners(scene.instances[self._instance_of[b]].aabb,
                                         self.data.xpos[i], self.data.xmat[i].reshape(3, 3))
                         for b, i in zip(self.pushed_objects, self._pushed_ids)}
        self.pose: Pose | None = None
        self.bumped = False  # whether the last action tripped the bumper, and where
        self.bumped_at: tuple[float, float] | None = None

    def reset(self, pose: Pose, episode_seed: int) -> None:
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
        self.bumped = False
        if action in (LOOK_UP, LOOK_DOWN):
            d.ctrl[self._act[3]] = math.radians(_look(self.pose.horizon_deg, action))
            self._run(LOOK_TIME, 0.0, 0.0)
        elif action == MOVE_AHEAD:
            self._run(MOVE_TIME, MOVE_SPEED * move_length(self.pose.heading_deg) / MOVE_STEP, 0.0)
        else:
            self._run(MOVE_TIME, 0.0, TURN_RATE if action == ROTATE_LEFT else -TURN_RATE)
        self._run(SETTLE_TIME, 0.0, 0.0)
        mujoco.mj_forward(self.model, d)
        self.pose = Pose(float(d.qpos[q[0]]), float(d.qpos[q[1]]),
                         math.degrees(float(d.qpos[q[2]])) % 360.0, math.degrees(float(d.qpos[q[3]])))
        self._sync()
        return self.pose

    def _run(self, duration: float, speed: float, yaw_rate: float) -> None:
        """Hold a command (forward speed in the base's frame, yaw rate) for `duration` s. The
        bumper stops the base's translation, before a step, once a fixed obstacle in the
        direction of travel is within `CONTACT_MARGIN`: it stops, it never slides along."""
        m, d, q, v, act = self.model, self.data, self._q, self._v, self._act
        steps = int(round(duration / TIMESTEP))
        if not speed:  # nothing to bump into: one call steps the whole hold
            d.ctrl[act[0]] = d.ctrl[act[1]] = 0.0
            d.ctrl[act[2]] = yaw_rate
            mujoco.mj_step(m, d, nstep=steps)
            return
        for _ in range(steps):
            heading = d.qpos[q[2]]
            direction = (math.cos(heading), math.sin(heading))
            if speed and not self.bumped and self._blocked(direction):
                self.bumped = True
                self.bumped_at = (float(d.qpos[q[0]]), float(d.qpos[q[1]]))
                d.qvel[v[0]] = d.qvel[v[1]] = 0.0  # the bumper brakes the wheels
            forward = 0.0 if self.bumped else speed
            d.ctrl[act[0]] = forward * direction[0]
            d.ctrl[act[1]] = forward * direction[1]
            d.ctrl[act[2]] = yaw_rate
            mujoco.mj_step(m, d)

    def _blocked(self, direction: tuple[float, float]) -> bool:
        """A fixed obstacle is within the contact margin, ahead of the base (the contact's
        normal within 75 degrees of `direction`), as the last simulation step found."""
        d = self.data
        n = d.ncon
        if n == 0:
            return False
        contact = d.contact  # the bindings make a new view of the list at every access
        geom = contact.geom[:n]
        mine = geom == self._agent_geom  # (n, 2): which side of each contact is the agent
        near = mine.any(axis=1)
        if not near.any():  # most steps: only the objects touch what they stand on
            return False
        near &= contact.dist[:n] < CONTACT_MARGIN
        if not near.any():
            return False
        agent_first = mine[near, 0]
        other = np.where(agent_first, geom[near, 1], geom[near, 0])
        # MuJoCo's contact normal points from geom1 to geom2: turn it to point away from the agent.
        normal = contact.frame[:n][near, :2] * np.where(agent_first, 1.0, -1.0)[:, None]
        ahead = normal @ np.asarray(direction) > 0.25 * np.hypot(normal[:, 0], normal[:, 1])
        return bool((self._fixed_geom[other] & ahead).any())

    def _sync(self) -> None:
        """Move the renderer's geoms and the moved objects' boxes to where they are now."""
        aabbs = {}
        for body, i in zip(self.pushed_objects, self._pushed_ids):
            aabbs[self._instance_of[body]] = moved_aabb(self._corners[body], self.data.xpos[i],
                                                        self.data.xmat[i].reshape(3, 3))
        self.renderer.sync(aabbs)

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


def make_mover(spec: MotionSpec, scene: Scene, size: int) -> Mover:
    """The mover of a continuous motion model in `scene`."""
    if spec.name == "noisy":
        return NoisyMover(scene, spec.multiplier)
    if spec.name == "physics":
        return PhysicsMover(scene, size)
    raise CirnError(f"motion model {spec.name!r} moves on the grid: it has no mover")


__all__ = ["AGENT_RADIUS", "LOCOBOT_LINEAR", "LOCOBOT_ROTATIONAL", "MOTIONS", "MotionSpec", "Mover",
           "PUSHABLE", "check_motion_mode", "load_motion", "make_mover"]
