"""What making scene sets costs: generating and caching rooms, on one worker, on two, on Ray,
and what training on a big set's train rooms costs in memory and speed.

Generation (`bench_generation`) makes the rooms of a throwaway set (seeds 900000 and up, tag
`bench`, declared nowhere) in a temporary data folder (`$CIRN_MJ_CACHE` is pointed there for
the run and restored afterwards; nothing in the user's data folder is touched):

- `N` rooms through `generate_set(workers=1)`, in this process (modules imported first):
  `generate_s_per_scene` and `cache_s_per_scene` (the two steps of a job, as `make_room`
  times them) and `single_rooms_per_s` (wall clock of the whole call: jobs, hashing, writes);
- `2N` other rooms (fresh seeds: no resume skips work) with `backend="local", workers=2`:
  `local_rooms_per_s`, and `local_speedup` over the one-worker rate; the wall clock includes
  spawning the two workers (their imports), as every `cirn-mj generate` run pays it;
- `2N` other rooms with `backend="ray", workers=2` on a local Ray instance of 2 CPUs:
  `ray_rooms_per_s` and `ray_speedup` (the issue's target: >= 1.7 on a 2-core machine). The
  instance is started before the clock starts (`ray_start_s`: a cluster is started once per
  command, or is already running); its workers start, and import, inside the timed call.

Rooms cycle through the room types (bathroom, bedroom, kitchen, living_room), and the 2N rooms
of a two-worker run are the same mix twice over, so that the rates compare like with like.

Training (`bench_train_sets`): a short training run (`Trainer`, CIRN by default, a few warm-up
updates then `updates` timed ones, as `bench train` times them) on the big set's train rooms
and on the suite's 80 canonical train rooms, each in a spawned child process of its own, so
that `train_rss_gib` (the child's peak resident memory: the vector env's tables, the network,
the rollout) is the one case's alone. `train_steps_ratio` is env steps per second on the big
set over the same on the 80 rooms. Nothing is generated or cached here: a set whose train rooms
are not all on disk with their navigation caches gives null fields and a `train_note`.
"""

from __future__ import annotations

import importlib
import math
import os
import resource
import sys
import tempfile
import time
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from pathlib import Path

from cirn_mj.core.provenance import machine
from cirn_mj.world.scene_sets import SceneSet, load_scene_set, parse_scene_set

FIRST_SEED = 900_000  # no declared set uses seeds from here on (tests use 990000+)
BENCH_TAG = "bench"
# The order rooms are drawn in: the cheapest first, so that a short run stays short.
ROOM_ORDER = ("bathroom", "bedroom", "kitchen", "living_room")
WORKERS = 2
RAY_SPEEDUP_TARGET = 1.7
DEFAULT_TRAIN_SET = "procedural-10k"


# --- generation ----------------------------------------------------------------------------------

def bench_set(rooms: int) -> SceneSet:
    """The throwaway set: per room type in play, 5x its share of `rooms` train rooms (one share
    for one worker, two for the local pool, two for Ray), seeds 900000 + 10000 * r + index."""
    from cirn_mj.scenegen.pipeline import GENERATOR_VERSION

    per_type = _per_type(rooms)
    lines = ['name = "bench-scenes"', 'title = "cirn-mj bench scenes (throwaway)"',
             f'tag = "{BENCH_TAG}"', f'generator_version = "{GENERATOR_VERSION}"']
    for r, room_type in enumerate(ROOM_ORDER):
        if per_type[room_type]:
            count, first = 5 * per_type[room_type], FIRST_SEED + 10_000 * r
            lines += [f"[rooms.{room_type}]", f"train = {{ count = {count}, first_seed = {first} }}"]
    return parse_scene_set("\n".join(lines) + "\n", "'bench scenes (inline)'")


def _per_type(rooms: int) -> dict[str, int]:
    return {t: len(range(i, rooms, len(ROOM_ORDER))) for i, t in enumerate(ROOM_ORDER)}


def _phases(scene_set: SceneSet, rooms: int) -> dict[str, list]:
    """Disjoint rooms of the set: `rooms` for one worker, `2 * rooms` each for local and Ray."""
    per_type = _per_type(rooms)
    out = {"single": [], "local": [], "ray": []}
    for room_type in ROOM_ORDER:
        n = per_type[room_type]
        if not n:
            continue
        of_type = scene_set.rooms("train", room_type)
        out["single"] += of_type[:n]
        out["local"] += of_type[n:3 * n]
        out["ray"] += of_type[3 * n:5 * n]
    return out


@contextmanager
def temporary_data_folder():
    """`$CIRN_MJ_CACHE` pointed at a fresh temporary folder, removed and restored afterwards."""
    before = os.environ.get("CIRN_MJ_CACHE")
    with tempfile.TemporaryDirectory(prefix="cirn-mj-bench-scenes-") as tmp:
        os.environ["CIRN_MJ_CACHE"] = tmp
        try:
            yield Path(tmp)
        finally:
            if before is None:
                os.environ.pop("CIRN_MJ_CACHE", None)
            else:
                os.environ["CIRN_MJ_CACHE"] = before


def _timed(scene_set: SceneSet, rooms: list, backend: str) -> tuple[float, dict]:
    from cirn_mj.scenegen.set_generation import generate_set

    workers = 1 if backend == "single" else WORKERS
    start = time.perf_counter()
    result = generate_set(scene_set, rooms, backend="ray" if backend == "ray" else "local",
                          workers=workers, build_cache=True, progress=False)
    seconds = time.perf_counter() - start
    if result["generated"] != len(rooms):  # fresh seeds in a fresh folder: every room is made
        raise RuntimeError(f"bench scenes: {backend} made {result['generated']} of {len(rooms)} rooms")
    return seconds, result


def _start_ray() -> tuple[object | None, float | None, str | None]:
    """(ray, seconds to start a local instance of 2 CPUs, None), or (None, None, why not)."""
    try:
        import ray
    except ImportError as error:
        return None, None, f"Ray is not installed ({error}); pip install cirn-mj[ray]"
    if ray.is_initialized():
        return None, None, "Ray is already initialised in this process; not timing it"
    start = time.perf_counter()
    try:  # the arguments RaySession uses for a local instance
        ray.init(num_cpus=WORKERS, include_dashboard=False, log_to_driver=False)
    except Exception as error:  # noqa: BLE001 - any failure to start is reported, not raised
        return None, None, f"Ray did not start: {str(error).splitlines()[0][:200]}"
    return ray, time.perf_counter() - start, None


def bench_generation(rooms: int = 12, ray: bool = True, local: bool = True) -> dict:
    """Generation and caching rates on one worker, two local workers and two Ray workers (see
    the module docstring). `ray=False` skips Ray (reported null with a note); `local=False`
    skips the local pool (its fields null)."""
    if rooms < 1:
        raise ValueError(f"rooms must be at least 1, got {rooms}")
    # Imported before the clock starts, as the pool's and Ray's workers import them inside it.
    for module in ("cirn_mj.nav.navcache", "cirn_mj.world.scene", "cirn_mj.scenegen.meshes",
                   "cirn_mj.scenegen.pipeline"):
        importlib.import_module(module)

    scene_set = bench_set(rooms)
    phases = _phases(scene_set, rooms)
    out: dict = {"rooms": rooms, "room_types": [r.room_type for r in phases["single"]],
                 "workers": WORKERS}
    with temporary_data_folder():
        single_s, single = _timed(scene_set, phases["single"], "single")
        single_rate = rooms / single_s
        out.update({"generate_s_per_scene": single["generate_s_per_room"],
                    "cache_s_per_scene": single["cache_s_per_room"],
                    "single_s": round(single_s, 3), "single_rooms_per_s": single_rate})
        out.update({"local_rooms": len(phases["local"]), "local_s": None,
                    "local_rooms_per_s": None, "local_speedup": None})
        if local:
            local_s, _ = _timed(scene_set, phases["local"], "local")
            local_rate = len(phases["local"]) / local_s
            out.update({"local_s": round(local_s, 3), "local_rooms_per_s": local_rate,
                        "local_speedup": local_rate / single_rate})
        ray_fields = {"ray_rooms": len(phases["ray"]), "ray_start_s": None, "ray_s": None,
                      "ray_rooms_per_s": None, "ray_speedup": None,
                      "ray_speedup_target": RAY_SPEEDUP_TARGET, "ray_note": None}
        if not ray:
            ray_fields["ray_note"] = "skipped (ray=False)"
        else:
            session, start_s, note = _start_ray()
            if session is None:
                ray_fields["ray_note"] = note
            else:
                try:
                    ray_s, _ = _timed(scene_set, phases["ray"], "ray")
                finally:
                    session.shutdown()
                ray_rate = len(phases["ray"]) / ray_s
                ray_fields.update({"ray_start_s": round(start_s, 3), "ray_s": round(ray_s, 3),
                                   "ray_rooms_per_s": ray_rate, "ray_speedup": ray_rate / single_rate})
        out.update(ray_fields)
    return out


# --- training on a big set ----------------------------------------------------------------------

def _peak_rss_gib() -> float:
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux, bytes on macOS
    return peak / (2 ** 30 if sys.platform == "darwin" else 2 ** 20)


def _train_case(scenes: list[str], suite: str, agent: str, num_envs: int, rollout: int,
                updates: int, warmup: int) -> dict:
    """In a spawned child: a `Trainer` on `scenes`, `warmup` then `updates` timed updates;
    env steps per second and the child's peak resident memory."""
    from cirn_mj.train.loop import TrainConfig, Trainer

    cfg = TrainConfig(agent=agent, suite=suite, episodes=10 ** 12, num_envs=num_envs,
                      rollout=rollout, eval_every=10 ** 9, train_scenes=list(scenes))
    with tempfile.TemporaryDirectory(prefix="cirn-mj-bench-train-") as tmp:
        start = time.perf_counter()
        trainer = Trainer(cfg, tmp, progress=False)
        trainer.start()
        build_s = time.perf_counter() - start
        for _ in range(warmup):
            trainer.update()
        start = time.perf_counter()
        for _ in range(updates):
            trainer.update()
        seconds = time.perf_counter() - start
    return {"rooms": len(scenes), "steps_per_s": updates * num_envs * rollout / seconds,
            "rss_gib": _peak_rss_gib(), "build_s": build_s}


def _in_child(*args) -> dict:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as pool:
        return pool.submit(_train_case, *args).result()


def _cached_names() -> set[str]:
    """Room names with a navigation cache file in the data folder (by name, as `set_status`
    counts them; the key is not checked)."""
    from cirn_mj.core.paths import cache_dir

    directory = cache_dir()
    return {p.name.rsplit("-", 1)[0] for p in directory.glob("*.npz")} if directory.is_dir() else set()


def rooms_note(scene_set: SceneSet, names: list[str], what: str | None = None) -> str | None:
    """None when every room of `names` (of `scene_set`) is on disk with its navigation cache;
    else one sentence saying what is missing and the command that makes it. Only the rooms
    are checked (`set_status`'s test: recorded and present, a cache file by name), not the
    whole set, so that a set whose train split is made counts as ready for training."""
    from cirn_mj.scenegen.set_generation import read_record

    what = what or f"{scene_set.name}'s {len(names):,} train rooms"
    folder = scene_set.folder
    if scene_set.is_canonical:
        present = [n for n in names if (folder / f"{n}.xml").is_file()]
        make = "cirn-mj build-cache --split train"
    else:
        record = read_record(folder) if folder.is_dir() else {}
        present = [n for n in names if n in record and (folder / f"{n}.xml").is_file()]
        make = f"cirn-mj generate --set {scene_set.name}"
    if len(present) < len(names):
        if not present and not scene_set.is_canonical:
            return f"{scene_set.name} is not generated; run {make}"
        return f"{len(names) - len(present):,} of {what} are not on disk; run {make}"
    cached = _cached_names()
    missing = sum(n not in cached for n in names)
    if missing:
        return f"{missing:,} of {what} lack navigation caches; run {make}"
    return None


def bench_train_sets(train_set: SceneSet | str = DEFAULT_TRAIN_SET, suite: str = "zs-18-4",
                     baseline: list[str] | None = None, agent: str = "cirn", num_envs: int = 256,
                     rollout: int = 20, updates: int = 20, warmup: int = 3) -> dict:
    """Peak memory and training speed on `train_set`'s train rooms (of the suite's training
    room types) against `baseline` (default: the suite's canonical train rooms), each in a
    child process; null fields and a `train_note` when either's rooms are not all ready."""
    from cirn_mj.tasks import load_suite

    s = load_suite(suite)
    scene_set = load_scene_set(train_set) if isinstance(train_set, str) else train_set
    names = scene_set.names("train", s.train_room_types)
    baseline = list(s.scenes("train") if baseline is None else baseline)
    out = {"train_set": scene_set.name, "train_rooms": len(names),
           "train_baseline_rooms": len(baseline), "train_agent": agent,
           "train_num_envs": num_envs, "train_rollout": rollout, "train_updates": updates,
           "train_rss_gib": None, "train_baseline_rss_gib": None, "train_steps_per_s": None,
           "train_baseline_steps_per_s": None, "train_steps_ratio": None,
           "train_build_s": None, "train_baseline_build_s": None, "train_note": None}
    if not names:
        out["train_note"] = (f"{scene_set.name} has no train rooms of "
                             f"{', '.join(s.train_room_types)}")
        return out
    note = rooms_note(scene_set, names)
    if note is None:
        canonical = load_scene_set("canonical")
        note = rooms_note(canonical, [n for n in baseline if canonical.room(n)],
                          f"the {len(baseline)} baseline train rooms")
    if note is not None:
        out["train_note"] = note
        return out
    paths = [str(scene_set.folder / f"{n}.xml") for n in names]  # no lookup by set name needed
    args = (suite, agent, num_envs, rollout, updates, warmup)
    try:
        base = _in_child(baseline, *args)
    except BrokenProcessPool as error:
        out["train_note"] = f"the training process on the baseline rooms died ({error})"
        return out
    try:
        big = _in_child(paths, *args)
    except BrokenProcessPool as error:  # e.g. killed for memory
        out["train_note"] = (f"the training process on {scene_set.name}'s {len(names):,} train "
                             f"rooms died ({error}); out of memory?")
        out.update({"train_baseline_rss_gib": base["rss_gib"],
                    "train_baseline_steps_per_s": base["steps_per_s"]})
        return out
    out.update({"train_rss_gib": big["rss_gib"], "train_baseline_rss_gib": base["rss_gib"],
                "train_steps_per_s": big["steps_per_s"],
                "train_baseline_steps_per_s": base["steps_per_s"],
                "train_steps_ratio": big["steps_per_s"] / base["steps_per_s"],
                "train_build_s": round(big["build_s"], 2),
                "train_baseline_build_s": round(base["build_s"], 2)})
    return out


# --- both -----------------------------------------------------------------------------------------

def bench_scenes(rooms: int = 12, train_set: SceneSet | str = DEFAULT_TRAIN_SET,
                 suite: str = "zs-18-4", ray: bool = True, **train) -> dict:
    """`bench_generation` and `bench_train_sets` in one result, with the machine and its load
    average (1, 5, 15 minutes) read before the run: other jobs on the cores bend every rate."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else None
    # rooms=0: the training part alone (measuring a big set need not generate throwaway rooms)
    out = bench_generation(rooms, ray=ray) if rooms else {"rooms": 0}
    out.update(bench_train_sets(train_set, suite=suite, **train))
    out["machine"] = {**machine(), "load_average": [round(x, 2) for x in load] if load else None}
    return out


def summary(result: dict) -> str:
    """The readable form of a `bench_scenes` result."""
    def num(value, fmt: str = ",.3f", none: str = "n/a") -> str:
        return none if value is None or (isinstance(value, float) and math.isnan(value)) else format(value, fmt)

    r = result
    lines = [] if not r["rooms"] else _generation_lines(r, num)
    if r["train_steps_ratio"] is None:
        lines.append(f"training on {r['train_set']}: n/a ({r['train_note']})")
    else:
        lines.append(f"training {r['train_agent']} on {r['train_set']} ({r['train_rooms']:,} train "
                     f"rooms) vs the {r['train_baseline_rooms']} baseline rooms:")
        lines.append(f"  peak RSS {num(r['train_rss_gib'], '.2f')} GiB vs "
                     f"{num(r['train_baseline_rss_gib'], '.2f')} GiB; "
                     f"{num(r['train_steps_per_s'], ',.0f')} vs "
                     f"{num(r['train_baseline_steps_per_s'], ',.0f')} env-steps/s, ratio "
                     f"{num(r['train_steps_ratio'], '.2f')}")
    m = r.get("machine", {})
    lines.append(f"machine: {m.get('cpu_count')} cores, load average before the run "
                 f"{m.get('load_average')}")
    return "\n".join(lines)


def _generation_lines(r: dict, num) -> list[str]:
    lines = [f"generation, {r['rooms']} room(s) ({', '.join(r['room_types'])}) on one worker:"]
    lines.append(f"  generate {num(r['generate_s_per_scene'])} s + cache {num(r['cache_s_per_scene'])} "
                 f"s per room; {num(r['single_rooms_per_s'])} rooms/s")
    lines.append(f"  {r['workers']} local workers, {r['local_rooms']} rooms: "
                 f"{num(r['local_rooms_per_s'])} rooms/s, speedup {num(r['local_speedup'], '.2f')}")
    if r["ray_speedup"] is None:
        lines.append(f"  Ray: n/a ({r['ray_note']})")
    else:
        lines.append(f"  Ray, {r['workers']} CPUs, {r['ray_rooms']} rooms: {num(r['ray_rooms_per_s'])} "
                     f"rooms/s, speedup {num(r['ray_speedup'], '.2f')} (target >= "
                     f"{r['ray_speedup_target']}; Ray started in {num(r['ray_start_s'], '.1f')} s)")
    return lines
