"""`cirn-mj reproduce`: every number of the report from nothing but the code.

Stages: generate the canonical scenes (byte-identical to the committed ones) → build every
navigation cache → train CIRN and SSNet on each suite (8 runs for the 12 models, each
resumable; a finished run is not redone: suites that train alike share one run, which keeps
each one's checkpoint, `cirn_mj.train.loop`) → evaluate random, SSNet, CIRN and the oracle on each suite with the new
checkpoints → write the report. With `backend="ray"` the trainings and the evaluations are
Ray tasks spread over the cluster (one per run, each with `threads` CPUs).
"""

from __future__ import annotations

import time
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.train.config import LEARNED_AGENTS as LEARNED
from cirn_mj.train.config import defaults

TRAINING = defaults()
EVALUATED = ("random", "ssnet", "cirn", "oracle")
STAGES = ("scenes", "caches", "train", "eval", "report")


def _train_one(args) -> dict:
    import cirn_mj  # noqa: F401  (GL backend choice before mujoco is imported)
    from cirn_mj.train.loop import TrainConfig, train

    agent, suite, episodes, out, threads, ship, twins = args
    cfg = TrainConfig(agent=agent, suite=suite, episodes=episodes, threads=threads)
    out, twins = Path(out), {name: Path(folder) for name, folder in twins.items()}
    if (out / "last.pt").is_file():
        from cirn_mj.agents.learned import read_checkpoint

        done = read_checkpoint(out / "last.pt")["stats"]["episodes"]
        result = train(cfg, out=out, resume=True, progress=True, twins=twins) if done < episodes else {"done": True}
    else:
        result = train(cfg, out=out, progress=True, twins=twins)
    if ship:
        from cirn_mj.train.shipping import ship as ship_run
        from cirn_mj.train.shipping import shipped_message

        for folder in [out, *twins.values()]:
            shipped = ship_run(folder)
            if shipped["data_folder"]:  # in a checkout it goes where the shipped ones are, silently
                print(shipped_message(shipped))
    return {"agent": agent, "suite": suite, "out": str(out), **{k: v for k, v in result.items() if k != "out"}}


def training_jobs(runs: dict, suites: list[str], episodes: int, threads: int, ship: bool) -> list:
    """One job per training run: suites that train alike share one (`shared_trainings`),
    except where a run was started alone (before runs were shared): a twin whose folder holds
    a run of its own, or any twin of a run started without it, trains alone."""
    from cirn_mj.train.loop import TrainConfig, shared_trainings

    jobs = []
    for agent in LEARNED:
        cfg = TrainConfig(agent=agent, suite=suites[0], episodes=episodes, threads=threads)
        for first, twins in shared_trainings(cfg, suites):
            started = (runs[(agent, first)] / "last.pt").is_file()
            alone = [t for t in twins if (runs[(agent, t)] / "last.pt").is_file()
                     or (started and not (runs[(agent, t)] / "config.json").is_file())]
            shared = {t: str(runs[(agent, t)]) for t in twins if t not in alone}
            jobs.append((agent, first, episodes, str(runs[(agent, first)]), threads, ship, shared))
            jobs += [(agent, t, episodes, str(runs[(agent, t)]), threads, ship, {}) for t in alone]
    return jobs


def reproduce(out: str | Path = "reproduce", backend: str = "local", address: str | None = None,
              episodes: int = TRAINING["episodes"], eval_episodes: int | None = None, suites=None,
              threads: int = TRAINING["threads"], ship: bool = False, stages=STAGES) -> dict:
    from cirn_mj.core.parallel import RaySession
    from cirn_mj.eval.evaluate import EvalRequest, evaluate
    from cirn_mj.eval.report import write_report
    from cirn_mj.scenegen import canonical_scenes, generate_canonical
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.tasks import all_suites, load_suite
    from cirn_mj.world.scene import scenes_dir

    if episodes < 1:
        raise CirnError(f"--episodes must be a positive number of training episodes, got {episodes}")
    out = Path(out)
    chosen = [load_suite(s) for s in suites] if suites else all_suites()
    timings = {}
    ray_session = RaySession(address, 0) if backend == "ray" else None
    try:
        if "scenes" in stages:
            start = time.perf_counter()
            generate_canonical(scenes_dir())
            timings["scenes_s"] = time.perf_counter() - start
        if "caches" in stages:
            start = time.perf_counter()
            prepare_scenes([c.name for c in canonical_scenes()])
            timings["caches_s"] = time.perf_counter() - start
        runs = {(a, s.name): out / "runs" / f"{a}-{s.name}" for s in chosen for a in LEARNED}
        if "train" in stages:
            start = time.perf_counter()
            jobs = training_jobs(runs, [s.name for s in chosen], episodes, threads, ship)
            if ray_session is not None:
                task = ray_session.ray.remote(num_cpus=max(1, threads or 2))(_train_one)
                ray_session.ray.get([task.remote(job) for job in jobs])
            else:
                for job in jobs:
                    _train_one(job)
            timings["train_s"] = time.perf_counter() - start
        if "eval" in stages:
            start = time.perf_counter()
            for suite in chosen:
                for agent in EVALUATED:
                    checkpoint = str(runs[(agent, suite.name)] / "best.pt") if agent in LEARNED else None
                    evaluate(EvalRequest(suite=suite.name, agent=agent, checkpoint=checkpoint,
                                         episodes=eval_episodes, backend=backend, address=address),
                             out=out / "results")
            timings["eval_s"] = time.perf_counter() - start
        if "report" in stages:
            md, png = write_report(out / "results", out / "REPORT.md")
            timings["report"] = str(md)
    finally:
        if ray_session is not None:
            ray_session.close()
    return timings
