"""How much faster (or slower) this checkout generates and caches rooms than an older commit,
measured so that the machine's drift cannot tell them apart.

    python -m cirn_mj.eval.compare_generation --against COMMIT [--set procedural-10k]
        [--rooms 30] [--every 300] [--start 0] [--mode side-by-side|alternate] [--json]

The development VMs' speed moves by a fifth within minutes, so timing one version after the
other compares the machine with itself as much as the code. Here both versions run at once:
the older commit checked out into a temporary git worktree, each in a long-lived process of
its own (after one warm-up room), on the same rooms (`--rooms` of the set, every `--every`-th
from `--start`):

- `side-by-side` (the default): each process makes all the rooms, both at the same time, one
  core each, as two workers of `cirn-mj generate` share the machine. (The older code's time is
  if anything flattered: once the faster one is done, it runs alone.)
- `alternate`: one room at a time, taking turns, so one process never shares the machine
  (what one worker sees).

Only `set_generation.make_room` and the scene sets' names are used in the older tree, so any
commit since scene sets exist can be compared. Prints each version's seconds a room (and its
generating and caching shares), `ratio`, this checkout's time over the older one's, and
whether the two made the same rooms: `identical`, with the names of any that differ in
`differing` (a room's digest covers its MJCF, manifest, cache key and every cache array; the
cache file's own bytes carry the time it was zipped and its metadata how long it took). Exit status 1 when any differs.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import inspect
import io
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.provenance import machine
from cirn_mj.eval.script_output import add_output_arguments, print_result


def room_digest(room) -> str:
    """sha256 over what `make_room` made of a room: its files, cache key and cache arrays
    (the cache's metadata without its build time)."""
    import json

    import numpy as np

    digest = hashlib.sha256()
    for part in (room.xml, room.manifest, (room.cache_key or "").encode()):
        digest.update(len(part).to_bytes(8, "little") + part)
    if room.cache is not None:
        with np.load(io.BytesIO(room.cache)) as arrays:
            for name in sorted(arrays.files):
                array = arrays[name]
                if name == "meta":
                    meta = json.loads(array.tobytes())
                    meta.pop("build_seconds")
                    array = np.frombuffer(json.dumps(meta, sort_keys=True).encode(), np.uint8)
                digest.update(f"{name} {array.dtype.str} {array.shape}".encode())
                digest.update(np.ascontiguousarray(array).tobytes())
    return digest.hexdigest()


# Runs in each version's own tree: reads room indices, makes the rooms, reports the seconds
# and each room's digest (`room_digest`'s source goes along, so both trees use this one).
_WORKER = "import hashlib, io\n" + inspect.getsource(room_digest) + r"""
import json, sys, time
import os, cirn_mj
# Either layout, asked of this tree's own folder: an editable install's finder would hand a
# tree from before the subpackages (before 2026-12-24) the installed checkout's modules.
if os.path.isdir(os.path.join(os.path.dirname(cirn_mj.__file__), "world")):
    from cirn_mj.scenegen.set_generation import make_room
    from cirn_mj.world.scene_sets import load_scene_set
else:
    from cirn_mj.scene_sets import load_scene_set
    from cirn_mj.set_generation import make_room
rooms = load_scene_set(sys.argv[1]).rooms()
make_room((rooms[int(sys.argv[2])], None, True, 300))  # warm up: imports, compiled kernels
print("ready", flush=True)
for line in sys.stdin:
    start, generate, cache, digests = time.perf_counter(), 0.0, 0.0, []
    for k in line.split():
        room = make_room((rooms[int(k)], None, True, 300))
        generate, cache = generate + room.generate_s, cache + room.cache_s
        digests.append(room_digest(room))
    print(json.dumps([time.perf_counter() - start, generate, cache, digests]), flush=True)
"""
MODES = ("side-by-side", "alternate")


def _repository() -> Path:
    here = Path(__file__).resolve().parent
    try:
        top = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=here, check=True,
                             capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        raise CirnError("the comparison needs a git checkout of cirn-mj (it checks the "
                        "older commit out beside this one)") from None
    return Path(top)


@contextlib.contextmanager
def older_checkout(against: str):
    """(the commit's full hash, a temporary worktree of it, this checkout's root), for the
    `with` block; the worktree is removed after it."""
    repo = _repository()
    resolved = subprocess.run(["git", "rev-parse", "--verify", f"{against}^{{commit}}"], cwd=repo,
                              capture_output=True, text=True)
    if resolved.returncode != 0:
        raise CirnError(f"--against {against!r} is not a commit of {repo}")
    commit = resolved.stdout.strip()
    with tempfile.TemporaryDirectory(prefix="cirn-mj-compare-") as tmp:
        tree = Path(tmp) / "older"
        subprocess.run(["git", "worktree", "add", "--detach", "--quiet", str(tree), commit],
                       cwd=repo, check=True, capture_output=True)
        try:
            yield commit, tree, repo
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=repo,
                           capture_output=True)


def worker(tree: Path, source: str, *args: str, env: dict | None = None) -> subprocess.Popen:
    """A long-lived Python process running `source` with `tree`'s cirn_mj (put before the
    installed one), talking through pipes of text lines."""
    env = dict(os.environ if env is None else env, PYTHONPATH=str(tree))
    return subprocess.Popen([sys.executable, "-c", source, *args], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, env=env, cwd=tree)


def compare(against: str, scene_set: str = "procedural-10k", rooms: int = 30, every: int = 300,
            start: int = 0, mode: str = "side-by-side") -> dict:
    """Time this checkout against commit `against` on the same rooms (see module doc)."""
    from cirn_mj.world.scene_sets import load_scene_set

    if mode not in MODES:
        raise CirnError(f"--mode {mode!r} is not one of {', '.join(MODES)}")
    if rooms < 1 or every < 1 or start < 0:
        raise CirnError(f"--rooms {rooms} and --every {every} must be at least 1, --start "
                        f"{start} at least 0")
    available = load_scene_set(scene_set).count()
    indices = list(range(start, start + every * rooms, every))
    if indices[-1] >= available:
        raise CirnError(f"--start {start} + --every {every} x --rooms {rooms} passes the "
                        f"{available} rooms of scene set {scene_set!r}")
    with older_checkout(against) as (commit, tree, repo):
        return {"against": commit, "set": scene_set, "rooms": rooms, "every": every,
                "start": start, "mode": mode, **_run(tree, repo, scene_set, indices, mode),
                "machine": machine()}


def _run(older: Path, newer: Path, scene_set: str, indices: list[int], mode: str) -> dict:
    warm = str(indices[0] + 1)
    procs = {}
    for name, tree in (("older", older), ("this", newer)):
        procs[name] = worker(tree, _WORKER, scene_set, warm)
    try:
        for name, proc in procs.items():
            if proc.stdout.readline().strip() != "ready":
                raise RuntimeError(f"the {name} version's worker did not start")
        totals = {name: [0.0, 0.0, 0.0, []] for name in procs}
        if mode == "side-by-side":
            for proc in procs.values():
                proc.stdin.write(" ".join(map(str, indices)) + "\n")
                proc.stdin.flush()
            for name, proc in procs.items():
                totals[name] = json.loads(proc.stdout.readline())
        else:
            for n, k in enumerate(indices):  # who goes first alternates too
                for name in (("older", "this") if n % 2 == 0 else ("this", "older")):
                    procs[name].stdin.write(f"{k}\n")
                    procs[name].stdin.flush()
                    row = json.loads(procs[name].stdout.readline())
                    totals[name] = [a + b for a, b in zip(totals[name], row)]
    finally:
        for proc in procs.values():
            proc.stdin.close()
            proc.wait(timeout=60)
    out = {}
    for name, (wall, generate, cache, _) in totals.items():
        out[name] = {"s_per_room": wall / len(indices), "generate_s_per_room": generate / len(indices),
                     "cache_s_per_room": cache / len(indices)}
    out["ratio"] = totals["this"][0] / totals["older"][0]
    from cirn_mj.world.scene_sets import load_scene_set

    rooms = load_scene_set(scene_set).rooms()
    out["differing"] = [rooms[k].name for k, a, b in
                        zip(indices, totals["older"][3], totals["this"][3]) if a != b]
    out["identical"] = not out["differing"]
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", required=True, help="the older commit (any git revision)")
    parser.add_argument("--set", default="procedural-10k", help="scene set whose rooms are made")
    parser.add_argument("--rooms", type=int, default=30)
    parser.add_argument("--every", type=int, default=300, help="every k-th room of the set")
    parser.add_argument("--start", type=int, default=0, help="index of the first room")
    parser.add_argument("--mode", default="side-by-side", help=" or ".join(MODES))
    add_output_arguments(parser)
    args = parser.parse_args(argv)
    return print_result(lambda: compare(args.against, args.set, args.rooms, args.every,
                                        args.start, args.mode), args.json, _text,
                        status=lambda result: 0 if result["identical"] else 1,
                        save=args.save, name="compare-generation")


def _text(result: dict) -> str:
    lines = [f"{name:>5}: {r['s_per_room']:.3f} s a room (generate "
             f"{r['generate_s_per_room']:.3f}, cache {r['cache_s_per_room']:.3f})"
             for name, r in ((n, result[n]) for n in ("older", "this"))]
    lines.append(f"ratio (this / older): {result['ratio']:.3f} over {result['rooms']} rooms, "
                 f"{result['mode']}")
    lines.append("outputs: the same rooms, files and caches" if result["identical"] else
                 f"outputs DIFFER in {len(result['differing'])} of {result['rooms']} rooms: "
                 + ", ".join(result["differing"]))
    return "\n".join(lines)

if __name__ == "__main__":
    sys.exit(main())
