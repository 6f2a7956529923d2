"""`cirn-mj eval`: an agent on a suite's committed episodes, written as results a report reads.

`DIR/<suite>/<agent>/` holds
- `run.json`: what was run (suite, agent, checkpoint and its sha256, mode, groups, episodes);
- `episodes.jsonl`: one record per finished episode (`runner.EpisodeResult`), appended and
  flushed as each finishes, so an interrupted run (Ctrl-C, SIGKILL) loses none of them and
  rerunning the same command continues with the rest (a torn last line is dropped);
- `metrics.json` and `table.md`, written (atomically) once every episode has a record.

Episodes run on the local machine (in `workers` processes) or as Ray tasks (`backend="ray"`),
shard by shard; every episode's record is the same whichever ran it.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.parallel import BACKENDS, RaySession
from cirn_mj.core.provenance import machine
from cirn_mj.eval.records import append_rows, read_rows
from cirn_mj.world.scene_sets import CANONICAL

MODES = ("cached", "online")
GROUP_CHOICES = {"test": ("test_class",), "train": ("train_class",), "both": ("test_class", "train_class")}
SHARD = 500  # episodes per task: small enough to spread, large enough to batch


@dataclass(frozen=True)
class EvalRequest:
    """One evaluation, as `cirn-mj eval` asks for it: an agent (a registered name,
    `module:Class` or `path/file.py:Class`) with an optional `checkpoint` on a suite's
    committed episodes of `groups`, the first `episodes` per room type and group, in `mode`
    (cached or online), on `backend` (local, in `workers` processes, or Ray at `address`).

    `evaluate(request, out)` runs it into `out/<suite>/<agent>/` (on another `test_set`:
    `out/<test_set>/<suite>/<agent>/`), continuing an earlier run of the same request there
    unless `fresh`; `batch` is how many episodes step at once.
    """

    suite: str
    agent: str
    checkpoint: str | None = None
    groups: tuple[str, ...] = ("test_class", "train_class")
    episodes: int | None = None  # per room type and group (None: all, 250)
    mode: str = "cached"
    workers: int = 1
    backend: str = "local"
    address: str | None = None
    batch: int = 256
    fresh: bool = False
    test_set: str | None = None  # a scene set's test rooms instead of the suite's own
    perception: str = "gt"  # what the agent observes (`cirn_mj.robustness.perception`)
    motion: str = "grid"  # how actions move it (`cirn_mj.robustness.motion`; noisy and physics: online)


def agent_label(name: str) -> str:
    """A folder name for an agent: its registered name, or its class name for plug-ins."""
    if ":" not in name:
        return name
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name.rpartition(":")[2]) or "agent"


def _sha256(path: str | None) -> str | None:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest() if path else None


def select_specs(suite, groups, per_room: int | None):
    """The episodes to run: per group, the first `per_room` of each room type (all by default)."""
    from cirn_mj.eval.runner import specs_for
    from cirn_mj.world.scene import load_scene

    specs = {}
    for group in groups:
        episodes = suite.episodes(group)
        chosen = specs_for(episodes, group, suite.seed)
        if per_room is not None:
            rooms = {n: load_scene(n).room_type for n in {s.episode.scene for s in chosen}}
            taken: dict[str, int] = {}
            keep = []
            for spec in chosen:
                room = rooms[spec.episode.scene]
                if taken.get(room, 0) < per_room:
                    taken[room] = taken.get(room, 0) + 1
                    keep.append(spec)
            chosen = keep
        specs[group] = chosen
    return specs


def _run_shard(args) -> list[dict]:
    """Run one shard of episodes in a fresh process (local workers and Ray tasks alike). (The
    GL backend is chosen before mujoco is imported: unpickling this function imports its
    module's parent package, `cirn_mj`, first.)"""
    from cirn_mj.agents import make_agent
    from cirn_mj.eval.runner import run_episodes
    from cirn_mj.tasks import load_suite

    suite_name, agent_name, checkpoint, specs, mode, batch, threads, perception, motion = args
    suite = load_suite(suite_name)
    agent = make_agent(agent_name, checkpoint=checkpoint, suite=suite, seed=suite.seed)
    if threads and "torch" in sys.modules:  # an agent that uses torch has imported it by now
        import torch

        torch.set_num_threads(threads)
    results = run_episodes(agent, specs, mode=mode, batch=batch, max_steps=suite.eval_steps,
                           perception=perception, motion=motion)
    return [r.to_json() for r in results]


def evaluate(request: EvalRequest, out: str | Path = "results", progress: bool = True) -> dict:
    """Run (or continue) an evaluation; returns the metrics record."""
    from cirn_mj.agents import is_privileged, load_agent_class, make_agent
    from cirn_mj.eval.runner import agent_sensors
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.tasks import load_suite

    perception, motion = _check_request(request)
    suite = load_suite(request.suite).for_test_set(request.test_set)
    agent_cls = load_agent_class(request.agent)
    # Construct once here: a bad checkpoint or agent fails now, with one sentence.
    agent = make_agent(request.agent, checkpoint=request.checkpoint, suite=suite, seed=suite.seed)
    agent_sensors(agent, request.mode)  # pixels in cached mode, bad names: one sentence now
    checkpoint = request.checkpoint or getattr(agent, "checkpoint_path", None)
    specs = select_specs(suite, request.groups, request.episodes)
    folder = _run_folder(Path(out), request, suite, perception, motion)
    run = {"suite": suite.name, "test_set": suite.test_set, "perception": perception, "agent": request.agent,
           "agent_class": agent_cls.__name__,
           "checkpoint": str(checkpoint) if checkpoint else None,
           "checkpoint_sha256": _sha256(checkpoint), "mode": request.mode,
           "groups": list(request.groups), "episodes_per_room": request.episodes}
    if motion != "grid":  # (grid runs keep the run.json they always had: resumable)
        run["motion"] = motion
    records = _prepare_folder(folder, run, request.fresh)
    done = {r["id"] for r in records}
    todo = [s for group in request.groups for s in specs[group] if s.id not in done]
    # Connect first: an unreachable cluster fails before any work is done.
    ray_session = RaySession(request.address, request.workers) if request.backend == "ray" and todo else None
    scenes = sorted({s.episode.scene for s in todo})
    if scenes:
        prepare_scenes(scenes, progress=progress)
    started = time.perf_counter()
    _run_todo(request, suite, agent, checkpoint, todo, records, folder, ray_session,
              total=sum(len(v) for v in specs.values()), progress=progress)
    seconds = time.perf_counter() - started
    metrics = {"suite": suite.name, "test_set": suite.test_set, "perception": perception,
               "motion": motion, "agent": request.agent,
               "checkpoint": run["checkpoint"], "checkpoint_sha256": run["checkpoint_sha256"],
               "training_seed": _training(agent, "seed"),
               "training_scene_set": _training(agent, "scene_set"),
               "training_budget": training_budget(agent),
               "training_perception": _training(agent, "perception"), "mode": request.mode,
               "privileged": is_privileged(agent), "machine": machine(),
               "command": command_line(request, out)}
    return _write_metrics(metrics, request, suite, specs, records, folder, seconds)


def _check_request(request: EvalRequest) -> tuple[str, str]:
    """One sentence for a bad setting; the perception model's name and the motion's label."""
    from cirn_mj.core.errors import unknown
    from cirn_mj.robustness.motion import check_motion_mode, load_motion
    from cirn_mj.robustness.perception import load_perception

    if request.mode not in MODES:
        raise unknown("mode", request.mode, MODES)
    if request.backend not in BACKENDS:
        raise unknown("backend", request.backend, BACKENDS)
    if request.episodes is not None and request.episodes < 1:
        raise CirnError(f"--episodes must be a positive number of episodes per room type, "
                        f"got {request.episodes}")
    if request.workers < 1:
        raise CirnError(f"--workers must be at least 1, got {request.workers}")
    perception = load_perception(request.perception).name  # a bad spec fails here, in one sentence
    motion = load_motion(request.motion).label
    check_motion_mode(motion, request.mode)
    return perception, motion


def _run_folder(out: Path, request: EvalRequest, suite, perception: str, motion: str) -> Path:
    """`out/[perception-X/][motion-Y/][<test set>/]<suite>/<agent>`: the defaults add nothing."""
    test_set_folder = "" if suite.test_set == CANONICAL else suite.test_set
    perception_folder = "" if perception == "gt" else "perception-" + perception.replace(":", "-")
    motion_folder = "" if motion == "grid" else "motion-" + motion.replace(":", "-")
    return out / perception_folder / motion_folder / test_set_folder / suite.name / \
        agent_label(request.agent)


def _run_todo(request, suite, agent, checkpoint, todo, records: list, folder: Path, ray_session,
              total: int, progress: bool) -> None:
    """Run the episodes still to do, appending each batch's records to `episodes.jsonl` as it
    lands (and to `records`), with a bar showing the steps a second and the SR so far."""
    from tqdm import tqdm

    started = time.perf_counter()
    steps = 0
    with open(folder / "episodes.jsonl", "ab") as sink, \
            tqdm(total=total, initial=total - len(todo), unit="ep", disable=not progress,
                 desc=f"{agent_label(request.agent)} on {suite.name}", dynamic_ncols=True) as bar:
        def keep(batch_records: list[dict]) -> None:
            nonlocal steps
            append_rows(sink, batch_records)
            records.extend(batch_records)
            steps += sum(r["P"] for r in batch_records)
            bar.update(len(batch_records))
            elapsed = max(time.perf_counter() - started, 1e-9)
            bar.set_postfix(steps_s=f"{steps / elapsed:,.0f}", refresh=False,
                            SR=f"{100 * sum(r['success'] for r in records) / len(records):.1f}%")

        try:
            _dispatch(request, suite, agent, checkpoint, todo, keep, ray_session)
        finally:
            if ray_session is not None:
                ray_session.close()


def _write_metrics(metrics: dict, request: EvalRequest, suite, specs, records, folder: Path,
                   seconds: float) -> dict:
    """Each group's metrics into `metrics.json` and the suite's table into `table.md`."""
    from cirn_mj.eval.metrics import compute_metrics
    from cirn_mj.eval.tables import suite_table

    by_id = {r["id"]: r for r in records}
    for group in request.groups:
        metrics[group] = compute_metrics([by_id[s.id] for s in specs[group]])
    metrics["seconds"] = round(seconds, 2)
    atomic_write(folder / "metrics.json", (json.dumps(metrics, indent=1) + "\n").encode())
    table = suite_table(suite, {agent_label(request.agent): metrics})
    atomic_write(folder / "table.md", (table + "\n").encode())
    metrics["table"] = table
    metrics["folder"] = str(folder)
    return metrics


def _training(agent, key: str):
    """A setting of the training run a learned agent's checkpoint comes from (its `seed`, its
    `scene_set`: None for the canonical rooms); None for agents that were not trained."""
    training = getattr(agent, "training_info", None) or {}
    return (training.get("config") or {}).get(key)


def training_budget(agent) -> int | None:
    """The episodes the training run of a learned agent's checkpoint was trained to
    (`shipping.run_budget`); None for agents that were not trained."""
    from cirn_mj.train.shipping import run_budget

    return run_budget(getattr(agent, "training_info", None) or {})


def command_line(request: EvalRequest, out) -> str:
    parts = ["cirn-mj eval", f"--suite {request.suite}", f"--agent {request.agent}"]
    if request.checkpoint:
        parts.append(f"--checkpoint {request.checkpoint}")
    group = next((k for k, v in GROUP_CHOICES.items() if tuple(v) == tuple(request.groups)), "both")
    if group != "both":
        parts.append(f"--group {group}")
    if request.episodes:
        parts.append(f"--episodes {request.episodes}")
    if request.mode != "cached":
        parts.append(f"--mode {request.mode}")
    if request.test_set and request.test_set != CANONICAL:
        parts.append(f"--test-set {request.test_set}")
    if request.perception != "gt":
        parts.append(f"--perception {request.perception}")
    if request.motion != "grid":
        parts.append(f"--motion {request.motion}")
    if request.backend != "local":
        parts.append(f"--backend {request.backend}")
    parts.append(f"--out {out}")
    return " ".join(parts)


def _prepare_folder(folder: Path, run: dict, fresh: bool) -> list[dict]:
    """Records of an earlier run of the same request in `folder` (none if fresh)."""
    folder.mkdir(parents=True, exist_ok=True)
    run_path = folder / "run.json"
    if run_path.is_file() and not fresh:
        try:
            old = json.loads(run_path.read_text())
        except (OSError, json.JSONDecodeError):
            old = None
        if old is not None and old != run:
            diff = [k for k in run if old.get(k) != run[k]]
            raise CirnError(f"results folder {str(folder)!r} holds a run with other settings "
                            f"({', '.join(f'{k}={old.get(k)!r}' for k in diff)}); pass --fresh to "
                            "replace it, or another --out")
        if old is not None:
            return read_rows(folder / "episodes.jsonl", cut_torn=True)
    for name in ("episodes.jsonl", "metrics.json", "table.md"):
        (folder / name).unlink(missing_ok=True)
    atomic_write(run_path, (json.dumps(run, indent=1) + "\n").encode())
    return []


def _dispatch(request: EvalRequest, suite, agent, checkpoint, todo, keep, ray_session=None) -> None:
    """Run `todo` in shards on the chosen backend, handing each shard's records to `keep`;
    in this process with `agent`, elsewhere with agents built from the same name."""
    if not todo:
        return
    # At most SHARD a task and, on several workers, at least four tasks a worker, so that
    # every worker has work (records do not depend on the sharding: each episode has its seed).
    parallel = request.workers > 1 or request.backend == "ray"
    size = max(1, min(SHARD, math.ceil(len(todo) / (4 * request.workers)))) if parallel else SHARD
    if parallel:  # a shard's scenes together: each worker loads a scene's cache (and renderer) once
        todo = sorted(todo, key=lambda spec: spec.episode.scene)
    shards = [todo[i:i + size] for i in range(0, len(todo), size)]
    # One torch thread per worker process or Ray task: they share the cores between them.
    threads = 0 if request.workers == 1 and request.backend == "local" else 1
    # Workers find the suite by its file, so suites outside tasks/ work too.
    jobs = [(str(suite.path), request.agent, checkpoint, shard, request.mode, request.batch, threads,
             request.perception, request.motion) for shard in shards]
    if request.backend == "ray":
        ray_session.run(_run_shard, jobs, keep)
    elif request.workers == 1:
        import cirn_mj.eval.runner as runner

        for job in jobs:
            runner.run_episodes(agent, job[3], mode=request.mode, batch=request.batch,
                                max_steps=suite.eval_steps, on_result=lambda r: keep([r.to_json()]),
                                perception=request.perception, motion=request.motion)
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(request.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            for future in as_completed([pool.submit(_run_shard, job) for job in jobs]):
                keep(future.result())
