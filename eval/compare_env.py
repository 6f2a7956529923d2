"""How fast this checkout's environments step against an older commit's, in alternating
processes, and whether both give the same observations bit for bit.

    python -m cirn_mj.eval.compare_env --against COMMIT [--envs 4096] [--steps 500]
        [--cached-steps 100000] [--rounds 10] [--rooms 40] [--check-steps 60] [--seed 0]
        [--memory-rooms N] [--json] [--save DIR]

The older commit is checked out into a temporary git worktree (as `compare_generation`
does) and each version runs in a long-lived process of its own, on the canonical test rooms
(the first `--rooms` of them; `ObjectNavEnv`'s default scenes in each tree). The two take
turns, one version at a time, in `--rounds` rounds (who goes first alternates), so a machine
whose speed drifts slows both alike; ratios within one run are what counts.

- `VectorObjectNavEnv`, `--envs` episodes of 30 steps stepped together with uniform random
  actions (Done included, as `bench env` steps it), `--steps` steps in all: env steps per
  second (envs x steps over the seconds in `step`).
- the cached `ObjectNavEnv`, 30-step episodes of random moves (no Done, as `bench env`),
  reset with seeds counting up: `--cached-steps` steps in all, the resets' time included
  (after 1,000 untimed resets, which compute each room and target's tables).

Before timing, each process steps `--check-steps` steps of both envs from the same seeds and
actions and digests everything they return (sha256 per key of the observations, rewards,
flags and info; arrays by dtype, shape and bytes). Keys present in only one version (a field
added since) are listed, not compared. Prints each version's rates, per-round extremes and
peak RSS, the ratios this / older, and `identical`; exit status 1 when a compared key differs.

With `--memory-rooms N`, each version then builds a `VectorObjectNavEnv` over N room entries
(the 80 canonical train rooms repeated: the tables of N rooms of their size, which is how many
rooms a training over a scene set's train rooms holds) in a fresh process of its own, one
after the other, and reports its peak memory (`memory_ratio`: this / older).

The older version's caches are built (once) in a folder of their own under the cache folder,
`compare-<commit>`: older code deletes caches of other keys beside its own.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import sys
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.provenance import machine
from cirn_mj.eval.compare_generation import older_checkout, worker
from cirn_mj.eval.script_output import add_output_arguments, print_result

EPISODE = 30  # training's episode length (rules.TRAIN_STEPS; not imported, as in the worker)
CANONICAL_TEST_ROOMS = 40
VERSIONS = ("older", "this")
# Untimed resets of the cached env before timing: the env computes a (room, target)'s goal
# distances at its first episode there, which 1,000 random episodes reach in all 40 rooms.
WARM_RESETS = 1000


def digest_step(digests: dict, prefix: str, values: dict) -> None:
    """Fold one step's `values` into `digests` (key -> sha256, one per `prefix.key`): an array
    or numpy scalar by its dtype, shape and bytes (an object array by its items, a dict item
    by its keys and values), anything else by its type and repr."""
    import hashlib

    import numpy as np

    def update(h, value) -> None:
        if isinstance(value, np.ndarray) and value.dtype == object:
            # An object array's bytes are pointers, other in each process (gymnasium's
            # info["final_obs"]: one observation dict or None a slot): digest its items.
            h.update(f"object{value.shape};".encode())
            for item in value.flat:
                for name, part in (item.items() if isinstance(item, dict) else [("", item)]):
                    h.update(f"{name}=".encode())
                    update(h, part)
        elif isinstance(value, (np.ndarray, np.generic)):
            a = np.ascontiguousarray(value)
            h.update(f"{a.dtype.str}{a.shape};".encode())
            h.update(a.tobytes())
        else:
            h.update(f"{type(value).__name__}:{value!r};".encode())

    for key, value in values.items():
        update(digests.setdefault(f"{prefix}.{key}", hashlib.sha256()), value)


def vector_actions(rng, steps: int, envs: int):
    """`steps` x `envs` actions, uniform over the six (Done included)."""
    return rng.integers(0, 6, size=(steps, envs))


def cached_actions(rng, steps: int):
    """`steps` moves, uniform over the five that are not Done."""
    return rng.integers(0, 5, size=steps)


def step_cached(env, actions, episode: int, digests=None) -> int:
    """Step the cached env through `actions`, resetting it (seed `episode`, counting up)
    whenever an episode ends; digest each step when given `digests`. Returns the next seed."""
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(int(action))
        if digests is not None:
            digest_step(digests, "cached.obs", obs)
            digest_step(digests, "cached.step", {"reward": reward, "terminated": terminated,
                                                  "truncated": truncated})
            digest_step(digests, "cached.info", info)
        if terminated or truncated:
            obs, info = env.reset(seed=episode)
            episode += 1
            if digests is not None:
                digest_step(digests, "cached.reset_obs", obs)
                digest_step(digests, "cached.reset_info", info)
    return episode


def check_digests(vector, cached, rng, steps: int, seed: int) -> dict:
    """The digests of `steps` steps of both envs from `seed` (see the module docstring)."""
    digests: dict = {}
    obs, info = vector.reset(seed=seed)
    digest_step(digests, "vector.reset_obs", obs)
    digest_step(digests, "vector.reset_info", info)
    for actions in vector_actions(rng, steps, vector.num_envs):
        obs, reward, terminated, truncated, info = vector.step(actions)
        digest_step(digests, "vector.obs", obs)
        digest_step(digests, "vector.step", {"reward": reward, "terminated": terminated,
                                             "truncated": truncated})
        digest_step(digests, "vector.info", info)
    obs, info = cached.reset(seed=seed)
    digest_step(digests, "cached.reset_obs", obs)
    digest_step(digests, "cached.reset_info", info)
    step_cached(cached, cached_actions(rng, steps), seed + 1, digests)
    return {key: h.hexdigest() for key, h in sorted(digests.items())}


# Both workers import the envs of their own tree, whichever layout it has, asked of the tree's
# folder: an editable install's finder would hand a tree from before the subpackages (before
# 2026-12-24) the installed checkout's modules.
_IMPORT_ENVS = r"""
import os, cirn_mj
if os.path.isdir(os.path.join(os.path.dirname(cirn_mj.__file__), "envs")):
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.envs.vector_env import VectorObjectNavEnv
else:
    from cirn_mj.env import ObjectNavEnv
    from cirn_mj.vector_env import VectorObjectNavEnv
"""

# Runs in each version's tree (the functions above go along as source, so both use these):
# builds both envs, reports the check's digests, then times what each input line asks for.
_WORKER = "\n".join(inspect.getsource(f) for f in (
    digest_step, vector_actions, cached_actions, step_cached, check_digests)) + _IMPORT_ENVS + r"""
import json, resource, sys, time
import numpy as np
config = json.loads(sys.argv[1])
start = time.perf_counter()
cached = ObjectNavEnv(mode="cached", max_steps=config["episode"])
scenes = cached.scenes[:config["rooms"]]
cached.scenes = scenes
vector = VectorObjectNavEnv(scenes, config["envs"], max_steps=config["episode"], seed=config["seed"])
build_s = time.perf_counter() - start
rng = np.random.default_rng(config["seed"])
digests = check_digests(vector, cached, rng, config["check_steps"], config["seed"])
episode = config["seed"] + 10**6  # the timed episodes' reset seeds
for seed in range(episode, episode + config["warm_resets"]):  # each (room, target)'s tables
    cached.reset(seed=seed)
episode += config["warm_resets"]
print(json.dumps({"scenes": scenes, "build_s": build_s, "digests": digests}), flush=True)
for line in sys.stdin:
    kind, n = line.split()
    if kind == "vector":
        todo = vector_actions(rng, int(n), vector.num_envs)
        start = time.perf_counter()
        for actions in todo:
            vector.step(actions)
    else:
        todo = cached_actions(rng, int(n))
        start = time.perf_counter()
        episode = step_cached(cached, todo, episode)
    seconds = time.perf_counter() - start
    rss_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps([seconds, rss_mib]), flush=True)
"""


# A fresh process per version: the peak memory of a VectorObjectNavEnv over N room entries
# (the canonical train rooms, repeated to N: the tables of N rooms of their size).
_MEMORY_WORKER = _IMPORT_ENVS + r"""
import json, resource, sys, time
import numpy as np
from pathlib import Path
n = int(sys.argv[1])
train = sorted(p.stem for p in Path("scenes_xml").glob("*_train_*.xml"))  # (the tree's own)
start = time.perf_counter()
env = VectorObjectNavEnv((train * (n // len(train) + 1))[:n], 256, max_steps=30, seed=0)
env.reset(seed=0)
rng = np.random.default_rng(0)
for _ in range(20):
    env.step(rng.integers(0, 6, 256))
print(json.dumps({"build_s": time.perf_counter() - start,
                  "peak_rss_gib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20}))
"""


def memory(tree: Path, repo: Path, older_env: dict, rooms: int) -> dict:
    """Each version's peak memory over `rooms` room entries, one process after the other."""
    out = {}
    for name, (where, env) in (("older", (tree, older_env)), ("this", (repo, None))):
        proc = worker(where, _MEMORY_WORKER, str(rooms), env=env)
        line, _ = proc.communicate(timeout=3600)
        if proc.returncode != 0 or not line:
            raise RuntimeError(f"the {name} version's memory worker failed")
        out[name] = json.loads(line)
    return {"memory_rooms": rooms, **{f"{name}_memory": out[name] for name in out},
            "memory_ratio": out["this"]["peak_rss_gib"] / out["older"]["peak_rss_gib"]}


def compare(against: str, envs: int = 4096, steps: int = 500, cached_steps: int = 100000,
            rounds: int = 10, rooms: int = CANONICAL_TEST_ROOMS, check_steps: int = 60,
            seed: int = 0, memory_rooms: int = 0) -> dict:
    """Step this checkout's envs against commit `against`'s (see the module docstring)."""
    from cirn_mj.core.paths import cache_dir

    for name, value, least in (("--envs", envs, 1), ("--rounds", rounds, 1),
                               ("--rooms", rooms, 1), ("--check-steps", check_steps, 1),
                               ("--steps", steps, rounds), ("--cached-steps", cached_steps, rounds),
                               ("--memory-rooms", memory_rooms, 0)):
        if value < least:
            raise CirnError(f"{name} {value} must be at least {least}"
                            + (" (one step a round)" if least == rounds > 1 else ""))
    if rooms > CANONICAL_TEST_ROOMS:
        raise CirnError(f"--rooms {rooms} passes the {CANONICAL_TEST_ROOMS} canonical test rooms")
    config = {"envs": envs, "episode": EPISODE, "rooms": rooms, "check_steps": check_steps,
              "seed": seed, "warm_resets": WARM_RESETS}
    with older_checkout(against) as (commit, tree, repo):
        older_env = dict(os.environ, CIRN_MJ_CACHE=str(cache_dir() / f"compare-{commit[:12]}"))
        procs = {"older": worker(tree, _WORKER, json.dumps(config), env=older_env),
                 "this": worker(repo, _WORKER, json.dumps(config))}
        try:
            result = _alternate(procs, envs, steps, cached_steps, rounds)
        finally:
            for proc in procs.values():
                proc.stdin.close()
                proc.wait(timeout=120)
        if memory_rooms:
            result.update(memory(tree, repo, older_env, memory_rooms))
    return {"against": commit, "envs": envs, "steps": steps, "cached_steps": cached_steps,
            "rounds": rounds, "episode_steps": EPISODE, "check_steps": check_steps,
            "seed": seed, **result, "machine": machine()}


def _alternate(procs: dict, envs: int, steps: int, cached_steps: int, rounds: int) -> dict:
    """Read both workers' checks, time the rounds in turn, and sum up."""
    started = {}
    for name, proc in procs.items():
        line = proc.stdout.readline()
        if not line:
            raise RuntimeError(f"the {name} version's worker did not start")
        started[name] = json.loads(line)
    if started["older"]["scenes"] != started["this"]["scenes"]:
        raise RuntimeError("the two versions' canonical test rooms differ")
    counts = {"vector": _split(steps, rounds), "cached": _split(cached_steps, rounds)}
    seconds = {name: {"vector": [], "cached": []} for name in procs}
    rss = dict.fromkeys(procs, 0.0)
    for r in range(rounds):
        for kind in counts:
            for name in (VERSIONS if r % 2 == 0 else VERSIONS[::-1]):
                procs[name].stdin.write(f"{kind} {counts[kind][r]}\n")
                procs[name].stdin.flush()
                took, rss[name] = json.loads(procs[name].stdout.readline())
                seconds[name][kind].append(took)
    out = {"rooms": len(started["this"]["scenes"])}
    for name in procs:
        out[name] = {"build_s": started[name]["build_s"], "peak_rss_mib": rss[name],
                     "vector": _rates([envs * c for c in counts["vector"]], seconds[name]["vector"]),
                     "cached": _rates(counts["cached"], seconds[name]["cached"])}
    for kind in counts:
        out[f"{kind}_ratio"] = out["this"][kind]["steps_per_s"] / out["older"][kind]["steps_per_s"]
    return {**out, **digest_verdict(started["older"]["digests"], started["this"]["digests"])}


def _split(total: int, rounds: int) -> list[int]:
    """`total` steps in `rounds` near-equal shares."""
    return [total // rounds + (r < total % rounds) for r in range(rounds)]


def _rates(steps: list[int], seconds: list[float]) -> dict:
    per_round = [n / s for n, s in zip(steps, seconds)]
    return {"steps_per_s": sum(steps) / sum(seconds), "slowest_round": min(per_round),
            "fastest_round": max(per_round), "per_round": per_round}


def digest_verdict(older: dict, this: dict) -> dict:
    """Which digested keys both versions have (`compared`), which only one has, and which
    of the compared ones differ; `identical` when none does."""
    compared = sorted(older.keys() & this.keys())
    differing = [key for key in compared if older[key] != this[key]]
    return {"compared": compared, "only_older": sorted(older.keys() - this.keys()),
            "only_this": sorted(this.keys() - older.keys()), "differing": differing,
            "identical": not differing}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", required=True, help="the older commit (any git revision)")
    parser.add_argument("--envs", type=int, default=4096, help="vector env episodes at once")
    parser.add_argument("--steps", type=int, default=500, help="vector env steps in all")
    parser.add_argument("--cached-steps", type=int, default=100000, help="cached env steps in all")
    parser.add_argument("--rounds", type=int, default=10, help="turns each version takes")
    parser.add_argument("--rooms", type=int, default=CANONICAL_TEST_ROOMS,
                        help="the first ROOMS canonical test rooms")
    parser.add_argument("--check-steps", type=int, default=60, help="steps digested of each env")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--memory-rooms", type=int, default=0, metavar="N",
                        help="also each version's peak memory over N room entries (9600: the "
                             "procedural-10k train set's size; the canonical train rooms repeated)")
    add_output_arguments(parser)
    args = parser.parse_args(argv)
    return print_result(lambda: compare(args.against, args.envs, args.steps, args.cached_steps,
                                        args.rounds, args.rooms, args.check_steps, args.seed,
                                        args.memory_rooms),
                        args.json, _text, status=lambda result: 0 if result["identical"] else 1,
                        save=args.save, name="compare-env")


def _text(result: dict) -> str:
    lines = []
    for kind, what in (("vector", f"VectorObjectNavEnv ({result['envs']} envs)"),
                       ("cached", "cached ObjectNavEnv")):
        lines.append(f"{what}, {result['rooms']} rooms:")
        for name in VERSIONS:
            r = result[name][kind]
            lines.append(f"  {name:>5}: {r['steps_per_s']:,.0f} steps/s (rounds "
                         f"{r['slowest_round']:,.0f}..{r['fastest_round']:,.0f})")
        lines.append(f"  ratio (this / older): {result[f'{kind}_ratio']:.3f}")
    lines.append("peak RSS: " + ", ".join(f"{name} {result[name]['peak_rss_mib']:.0f} MiB"
                                          for name in VERSIONS))
    if result["only_this"] or result["only_older"]:
        lines.append("not compared (one version only): "
                     + ", ".join(result["only_this"] + result["only_older"]))
    if "memory_rooms" in result:
        lines.append(f"peak memory over {result['memory_rooms']:,} room entries: "
                     + ", ".join(f"{name} {result[name + '_memory']['peak_rss_gib']:.2f} GiB"
                                 for name in VERSIONS)
                     + f" (ratio {result['memory_ratio']:.3f})")
    lines.append(f"outputs: the same bit for bit ({len(result['compared'])} keys over "
                 f"{result['check_steps']} steps)" if result["identical"] else
                 "outputs DIFFER in " + ", ".join(result["differing"]))
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
