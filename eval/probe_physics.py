"""Random physics actions in canonical rooms, checked for what `physics` motion promises
(`cirn_mj.robustness.motion`): no pushed object overlaps a wall or fixture, none leaves the room.

    python -m cirn_mj.eval.probe_physics [--actions 1200] [--rooms ROOM ...] [--seed 0] [--json]

Episodes of `EPISODE_ACTIONS` actions start on a grid state with a pushable object ahead, in
the base's way 0.3-1.5 m on (so that many actions push one), then walk at random (MoveAhead
three times in five). After every simulation step (`PhysicsMover.monitor`) the probe reads MuJoCo's contacts:

- `max_object_overlap_m`: the deepest overlap of a pushable object with a fixed geom other
  than the floor (walls, doors, fixtures, furniture); it must stay under `MAX_OVERLAP`;
- `objects_left_room`: actions after which an object's centre was outside the room's
  footprint or below its floor; it must be 0;
- `max_base_overlap_m`: the deepest overlap of the base with a fixed geom (the bumper's
  promise is none);

and counts `pushes` (actions that moved an object by more than a millimetre) and `bumps`
(actions the bumper stopped). Exit status 1 when a check fails.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from cirn_mj.eval.script_output import add_output_arguments, print_result

MAX_OVERLAP = 0.01  # m
DEFAULT_ROOMS = ("kitchen_test_00", "kitchen_test_07", "bedroom_test_00", "bedroom_test_05",
                 "bedroom_test_09", "bathroom_test_00", "bathroom_test_03", "living_room_test_01")
EPISODE_ACTIONS = 20
MOVED = 0.001  # m: an object that moved further in an action was pushed


class _Watch:
    """The monitor: the deepest overlaps seen so far, from the contacts after each step."""

    def __init__(self):
        from cirn_mj.robustness.physics import AGENT, FIXED

        self.agent, self.fixed = AGENT, FIXED
        self.object_overlap, self.base_overlap, self.worst = 0.0, 0.0, None

    def __call__(self, mover) -> None:
        d = mover.data
        n = d.ncon
        if n == 0:
            return
        contact = d.contact
        dist = contact.dist[:n]
        if dist.min() >= 0:
            return
        owner = mover.geom_owner[contact.geom[:n]]
        for (a, b), depth, geoms in zip(owner, -dist, contact.geom[:n]):
            if depth <= 0 or self.fixed not in (a, b):
                continue
            other = b if a == self.fixed else a
            if other == self.agent:
                self.base_overlap = max(self.base_overlap, float(depth))
            elif other > self.agent and depth > self.object_overlap:
                self.object_overlap = float(depth)
                m = mover.model
                self.worst = [m.geom(int(g)).name for g in geoms]


def _starts(cache, rng, count: int) -> list[tuple]:
    """`count` grid poses with a pushable object ahead, 0.3-1.5 m along the heading and within
    the base's swept width of its line (so that moving ahead meets it); random states where the
    room has none."""
    from cirn_mj.render.sim import AGENT_RADIUS
    from cirn_mj.robustness.physics import is_pushable

    graph = cache.graph
    states = np.arange(0, graph.n_states, 2)  # horizon 0
    poses = np.array([graph.pose_of(int(s))[:3] for s in states])
    heading = np.radians(poses[:, 2])
    good = []
    for inst in filter(is_pushable, cache.scene.instances):  # where each episode starts them
        centre, half = 0.5 * (inst.lo + inst.hi), 0.5 * (inst.hi - inst.lo)
        dx, dy = centre[0] - poses[:, 0], centre[1] - poses[:, 1]
        along = dx * np.cos(heading) + dy * np.sin(heading)
        across = -dx * np.sin(heading) + dy * np.cos(heading)
        ok = (along > 0.3) & (along < 1.5) & (np.abs(across) < AGENT_RADIUS + half[:2].max())
        good.extend(states[ok].tolist())
    pool = good or states.tolist()
    return [graph.pose_of(int(s)) for s in rng.choice(pool, size=count)]


def _room(name: str, actions: int, rng: np.random.Generator) -> dict:
    """Probe one room with `actions` random actions (`EPISODE_ACTIONS` an episode)."""
    from cirn_mj.nav.navcache import load_scene_cache
    from cirn_mj.render.sim import Pose
    from cirn_mj.robustness.physics import PhysicsMover
    from cirn_mj.spec.rules import LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT

    cache = load_scene_cache(name)
    mover = PhysicsMover(cache.scene, 16)
    watch = _Watch()
    mover.monitor = watch
    choices = [MOVE_AHEAD] * 6 + [ROTATE_LEFT, ROTATE_RIGHT] * 2 + [LOOK_UP, LOOK_DOWN]
    pushes = bumps = left = done = 0
    try:
        for start in _starts(cache, rng, math.ceil(actions / EPISODE_ACTIONS)):
            mover.reset(Pose(*start), 0)
            for step in range(1, min(EPISODE_ACTIONS, actions - done) + 1):
                before = mover.object_poses()
                mover.step(int(rng.choice(choices)), step)
                watch(mover)  # the contacts of the action's last state
                after = mover.object_poses()
                pushes += any(math.dist(before[b][:3], after[b][:3]) > MOVED for b in after)
                bumps += mover.bumped
                left += any(not cache.scene.contains(p[0], p[1]) or p[2] < -0.05 for p in after.values())
                done += 1
            if done >= actions:
                break
    finally:
        mover.close()
    return {"room": name, "actions": done, "pushable": len(mover.pushed_objects), "pushes": pushes,
            "bumps": bumps, "objects_left_room": left, "max_object_overlap_m": watch.object_overlap,
            "worst_overlap": watch.worst, "max_base_overlap_m": watch.base_overlap}


def probe(rooms=DEFAULT_ROOMS, actions: int = 1200, seed: int = 0) -> dict:
    """`actions` random physics actions spread over `rooms`; the tallies (module docstring)."""
    from cirn_mj.core.errors import CirnError

    rooms = list(rooms)
    if not rooms or actions < len(rooms):
        raise CirnError(f"--actions {actions} must be at least the number of rooms ({len(rooms)})")
    rng = np.random.default_rng(seed)
    started = time.perf_counter()
    share = [actions // len(rooms) + (k < actions % len(rooms)) for k in range(len(rooms))]
    per_room = [_room(name, n, rng) for name, n in zip(rooms, share)]
    worst = max(per_room, key=lambda r: r["max_object_overlap_m"])
    out = {"actions": sum(r["actions"] for r in per_room), "rooms": rooms, "seed": seed,
           "pushes": sum(r["pushes"] for r in per_room), "bumps": sum(r["bumps"] for r in per_room),
           "objects_left_room": sum(r["objects_left_room"] for r in per_room),
           "max_object_overlap_m": worst["max_object_overlap_m"],
           "worst_overlap": [worst["room"], *(worst["worst_overlap"] or [])],
           "max_base_overlap_m": max(r["max_base_overlap_m"] for r in per_room),
           "max_overlap_allowed_m": MAX_OVERLAP, "seconds": round(time.perf_counter() - started, 1),
           "per_room": per_room}
    out["ok"] = out["objects_left_room"] == 0 and out["max_object_overlap_m"] <= MAX_OVERLAP
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m cirn_mj.eval.probe_physics", description=__doc__.split("\n")[0])
    parser.add_argument("--actions", type=int, default=1200, help="random physics actions in all")
    parser.add_argument("--rooms", nargs="+", default=list(DEFAULT_ROOMS), help="canonical rooms to probe")
    parser.add_argument("--seed", type=int, default=0)
    add_output_arguments(parser)
    args = parser.parse_args(argv)
    return print_result(lambda: probe(args.rooms, args.actions, args.seed), args.json, _summary,
                        status=lambda out: 0 if out["ok"] else 1, save=args.save,
                        name="probe-physics")


def _summary(out: dict) -> str:
    """The tallies without the per-room rows (`--json` prints those too)."""
    return json.dumps({k: v for k, v in out.items() if k != "per_room"})

if __name__ == "__main__":
    sys.exit(main())
