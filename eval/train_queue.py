"""Run a queue of training runs one after another, each resumable, so that work longer than a
session (extra seeds, hyper-parameter choices, the scaling curve) survives being killed.

    python -m cirn_mj.eval.train_queue eval/queues/seeds.toml [--runs-dir runs] [--threads N]
    python -m cirn_mj.eval.train_queue eval/queues/seeds.toml --status   # where each run stands

A queue file lists runs as `[[run]]` tables whose keys are `TrainConfig` fields (`agent`,
`suite`, `seed`, `lr`, `entropy_coef`, `episodes`, `train_scenes`, ...) plus `name`, the run
folder's name under `--runs-dir`. A run whose folder holds `done.json` is skipped, one with a
`last.pt` is resumed (`cirn-mj train --resume`: the same weights as an uninterrupted run), any
other is started. `done.json` records the result and the wall time. Kill the queue at any
moment and start it again with the same command.

A tuning run that has plainly lost (its val SR collapsed, its episodes running to the step
limit) can be ended by adding `stopped_early = "why"` to its table: the queue then writes
`done.json` from the run's log so far (best val SR, episodes reached, the reason) instead of
training on. Such a run is a tuning record, never an evaluated model (`eval-runs` refuses it).

A run whose folder is not under `--runs-dir` but whose seed checkpoint (and each twin's) is in
`agents/checkpoints/seeds/` has landed from another checkout, and a run marked `not_in_report`
or `stopped_early` without a folder is a record committed elsewhere: the queue passes over both
("landed"), so a fresh clone trains only what is missing. `--retrain` trains them again.

A run that is no model for the report (a tuning run, or one shipped as the main checkpoint)
says so with `not_in_report = "why"`: `cirn-mj eval-runs --queue` then passes it over.

A run may also select checkpoints for suites that train alike (`cirn_mj.train.loop`, "twins"):
`twins = { "cross-kitchen-living_room" = "cirn-cross-kitchen-living_room-seed1" }` maps each
such suite to its own run folder's name, which then gets its `best.pt`, log, curve and
`done.json` as if it had been trained alone.

A run may carry on a finished one to a larger budget: `continues = "cirn-zs-18-4-seed1"` with
`episodes = 2_700_000` copies that run's folder (all but its `done.json`) into this run's the
first time, then resumes it, so the longer run repeats none of the shorter one's episodes. The
settings must be the finished run's except `episodes`. Training resumes exactly, so the weights
are those of a run trained to the larger budget from the start; its log holds that run's val
evaluations plus the one that closed the shorter run, and `best.pt` is the best of them all
(it may come from the first part).

Several queue processes may work through one queue file at once (one per free core): each
claims a run before training it (a lock on `.claims/<name>.lock` under `--runs-dir`, which
the system releases when the process ends, however it ends) and passes over runs another
process has claimed. A run that continues one still being trained elsewhere is left to the process
training it, which reaches it next.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import sys
import tomllib
from contextlib import contextmanager
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write


def read_queue(path: Path) -> list[dict]:
    """The runs of a queue file, each a dict of TrainConfig fields and `name`."""
    from cirn_mj.train.config import TrainConfig

    if not path.is_file():
        raise CirnError(f"queue file {str(path)!r} does not exist")
    runs = tomllib.loads(path.read_text()).get("run", [])
    if not runs:
        raise CirnError(f"queue file {str(path)!r} lists no [[run]] tables")
    names = [r.get("name") for r in runs]
    if None in names or len(set(names)) != len(names):
        raise CirnError(f"every run in {str(path)!r} needs a unique name; got {names}")
    folders = set(names)
    for run in runs:  # a bad setting fails before any run starts
        TrainConfig(**run_settings(run))
        twins = run.get("twins", {})
        if not isinstance(twins, dict) or not all(isinstance(v, str) for v in twins.values()):
            raise CirnError(f"run {run['name']!r} in {str(path)!r}: twins must be a table of suite "
                            f"= run folder name, got {twins!r}")
        for twin in twins.values():
            if twin in folders:
                raise CirnError(f"run {run['name']!r} in {str(path)!r}: twin folder {twin!r} is "
                                "already another run's; each run folder is trained once")
            folders.add(twin)
        if "continues" in run and (not isinstance(run["continues"], str) or "twins" in run):
            raise CirnError(f"run {run['name']!r} in {str(path)!r}: continues must name one finished "
                            f"run folder, and a continued run has no twins; got {run['continues']!r}")
        if "not_in_report" in run and not isinstance(run["not_in_report"], str):
            raise CirnError(f"run {run['name']!r} in {str(path)!r}: not_in_report must be a "
                            f"string saying why, got {run['not_in_report']!r}")
        if "stopped_early" in run and not isinstance(run["stopped_early"], str):
            raise CirnError(f"run {run['name']!r} in {str(path)!r}: stopped_early must be a "
                            f"string saying why, got {run['stopped_early']!r}")
    return runs


QUEUE_ONLY_KEYS = ("name", "stopped_early", "twins", "continues", "not_in_report")


def run_settings(run: dict) -> dict:
    """A queue run's `TrainConfig` fields (its table without the queue's own keys)."""
    return {k: v for k, v in run.items() if k not in QUEUE_ONLY_KEYS}


def logged_evaluations(out: Path) -> list[dict]:
    """The val evaluations a run folder has logged so far (none without a log)."""
    log = out / "log.jsonl"
    return [json.loads(line) for line in log.read_text().splitlines() if line.strip()] if log.is_file() else []


def stop_early(out: Path, reason: str) -> dict:
    """The result of a run ended by hand: its last logged evaluation and best val SR so far."""
    rows = logged_evaluations(out)
    if not rows:
        raise CirnError(f"run {str(out)!r} is marked stopped_early but has no evaluations in log.jsonl")
    return {"stopped_early": reason, "best_val_SR": max(r["val_SR"] for r in rows), **rows[-1], "out": str(out)}


def landed(run: dict, runs_dir: Path, checkpoints: Path | None = None) -> str | None:
    """Why a run whose folder is not on this machine needs no training here (None if it does):
    its seed checkpoint, and each twin's, is in `checkpoints` (default: `agents/checkpoints/seeds/`),
    so it finished in another checkout and landed; or it is a record whose files are committed
    where its `not_in_report` or `stopped_early` says (a tuning run's curve, a run shipped as the
    main checkpoint). A fresh clone then trains only what has not landed."""
    from cirn_mj.train.shipping import seed_checkpoint

    if (runs_dir / run["name"]).exists():
        return None  # trained (or being trained) here: its folder decides
    names = (run["name"], *run.get("twins", {}).values())
    if all(seed_checkpoint(name, checkpoints).is_file() for name in names):
        return "seed checkpoint in " + str(seed_checkpoint(run["name"], checkpoints).parent)
    for key in ("not_in_report", "stopped_early"):
        if key in run:
            return f"a record: {run[key]}"
    return None


def source_landed(runs_dir: Path, source: str, checkpoints: Path | None = None) -> bool:
    """Whether a continued run's source landed from another checkout: its seed checkpoint is
    here, its folder (whose last.pt a continuation resumes) is not."""
    from cirn_mj.train.shipping import seed_checkpoint

    return not (runs_dir / source).exists() and seed_checkpoint(source, checkpoints).is_file()


def run_queue(path: Path, runs_dir: Path, threads: int = 0, retrain: bool = False,
              checkpoints: Path | None = None) -> None:
    from cirn_mj.train.loop import TrainConfig, train

    runs = read_queue(path)
    for i, run in enumerate(runs, 1):
        out = runs_dir / run["name"]
        twins = {suite: runs_dir / name for suite, name in run.get("twins", {}).items()}
        if (out / "done.json").is_file():
            finish_twins(out, twins)  # (in case the queue was killed between the two)
            print(f"[{i}/{len(runs)}] {run['name']}: done")
            continue
        why = None if retrain else landed(run, runs_dir, checkpoints)
        if why:
            print(f"[{i}/{len(runs)}] {run['name']}: landed ({why}); --retrain trains it again")
            continue
        if "stopped_early" in run:
            try:
                result = stop_early(out, run["stopped_early"])
            except CirnError as error:  # the other runs still go ahead
                print(f"[{i}/{len(runs)}] {run['name']}: not stopped early: {error}", flush=True)
                continue
            atomic_write(out / "done.json", (json.dumps(result, indent=1) + "\n").encode())
            print(f"[{i}/{len(runs)}] {run['name']}: stopped early ({run['stopped_early']})")
            continue
        settings = run_settings(run)
        settings.setdefault("threads", threads)
        cfg = TrainConfig(**settings)
        with claim(runs_dir, run["name"]) as holder:
            if holder is not None:
                print(f"[{i}/{len(runs)}] {run['name']}: being trained by another queue ({holder})")
                continue
            if (out / "done.json").is_file():  # finished by another queue since the check above
                continue
            source = run.get("continues")
            if source and not (out / "last.pt").is_file() and source_landed(runs_dir, source, checkpoints):
                print(f"[{i}/{len(runs)}] {run['name']}: continues {source}, which landed without its "
                      f"folder (its last.pt) under {runs_dir}; train {source} here first (--retrain)")
                continue
            if source and not (out / "last.pt").is_file():
                elsewhere = claim_holder(runs_dir, source)
                if elsewhere is not None and not (runs_dir / source / "done.json").is_file():
                    print(f"[{i}/{len(runs)}] {run['name']}: waits for {source}, being trained by "
                          f"another queue ({elsewhere}), which goes on to this run")
                    continue
                carry_on(runs_dir / source, out, cfg)
            resume = (out / "last.pt").is_file()
            print(f"[{i}/{len(runs)}] {run['name']}: {'resuming' if resume else 'starting'}", flush=True)
            result = train(cfg, out=out, resume=resume, twins=twins)
            atomic_write(out / "done.json", (json.dumps(result, indent=1) + "\n").encode())
            finish_twins(out, twins)


def _claim_path(runs_dir: Path, name: str) -> Path:
    return runs_dir / ".claims" / f"{name}.lock"


@contextmanager
def claim(runs_dir: Path, name: str):
    """Claim run `name` for the duration of the block: yields None when the claim is ours,
    else who holds it ("pid N on host"). The claim is an exclusive `flock` on a file under
    `runs_dir/.claims`, so the system releases it when its process ends, killed or not: no
    claim outlives its holder."""
    import fcntl
    import time

    path = _claim_path(runs_dir, name)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+") as f:
        for attempt in range(5):  # a `claim_holder` look holds it for microseconds: try again
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                time.sleep(0.05)
        else:
            f.seek(0)
            yield f.read().strip() or "another queue"
            return
        f.truncate(0)
        f.write(f"pid {os.getpid()} on {socket.gethostname()}")
        f.flush()
        try:
            yield None
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def claim_holder(runs_dir: Path, name: str) -> str | None:
    """Who is training run `name` now, or None; looks without creating anything."""
    import fcntl

    try:
        f = open(_claim_path(runs_dir, name))
    except FileNotFoundError:
        return None
    with f:
        try:
            fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return f.read().strip() or "another queue"
        fcntl.flock(f, fcntl.LOCK_UN)
        return None


def queue_status(path: Path, runs_dir: Path, checkpoints: Path | None = None) -> list[dict]:
    """Where each run of a queue stands: `state` is done, stopped early, landed (`landed`),
    training (by whom), resumable, waiting (a continuation whose source has not finished), needing
    its source here (a continuation whose source landed without its folder) or not started, with the
    episodes reached, the budget and the best val SR so far where the run has a log."""
    from cirn_mj.train.config import TrainConfig

    runs = read_queue(path)
    rows = []
    for run in runs:
        out = runs_dir / run["name"]
        evals = logged_evaluations(out)
        budget = TrainConfig(**run_settings(run)).episodes
        holder = claim_holder(runs_dir, run["name"])
        if (out / "done.json").is_file():
            state = "stopped early" if "stopped_early" in run else "done"
        elif landed(run, runs_dir, checkpoints):
            state = "landed"
            evals = landed_evaluation(run["name"], checkpoints)
        elif holder is not None:
            state = f"training ({holder})"
        elif (out / "last.pt").is_file():
            state = "resumable"
        elif "continues" in run and source_landed(runs_dir, run["continues"], checkpoints):
            state = f"needs {run['continues']} here"
        elif "continues" in run and not (runs_dir / run["continues"] / "done.json").is_file():
            state = f"waits for {run['continues']}"
        else:
            state = "not started"
        rows.append({"name": run["name"], "state": state, "budget": budget,
                     "episodes": evals[-1]["episodes"] if evals else 0,
                     "best_val_SR": max((r["val_SR"] for r in evals), default=None)})
    return rows


def landed_evaluation(name: str, checkpoints: Path | None = None) -> list[dict]:
    """What a landed seed checkpoint records of its run, as a one-row log: the run's episodes
    (older checkpoints: the kept one's) and the kept checkpoint's val SR; none for a record
    without a seed checkpoint."""
    from cirn_mj.agents.learned import read_checkpoint
    from cirn_mj.train.shipping import seed_checkpoint

    path = seed_checkpoint(name, checkpoints)
    if not path.is_file():
        return []
    training = read_checkpoint(path).get("training") or {}
    return [{"episodes": training.get("run_episodes", training.get("episodes", 0)),
             "val_SR": training.get("val_SR", 0.0)}]


FINISHED_STATES = ("done", "stopped early", "landed")


def print_status(rows: list[dict]) -> None:
    width = max(len(r["name"]) for r in rows)
    for r in rows:
        best = "" if r["best_val_SR"] is None else f"  best val SR {r['best_val_SR']:.1f}%"
        print(f"{r['name']:<{width}}  {r['state']:<28}  {r['episodes']:>9,} / {r['budget']:,} episodes{best}")
    left = sum(r["state"] not in FINISHED_STATES for r in rows)
    print(f"{len(rows) - left} of {len(rows)} runs finished, {left} to go")


def carry_on(source: Path, out: Path, cfg) -> None:
    """Make `out` a copy of the finished run in `source` (without its `done.json`), to be
    resumed to `cfg`'s larger budget; refused unless `source` finished with `cfg`'s other
    settings and fewer episodes. The copy appears whole or not at all."""
    import shutil

    from cirn_mj.train.loop import read_config, read_log

    if not (source / "done.json").is_file() or not (source / "last.pt").is_file():
        raise CirnError(f"run {out.name!r} continues {str(source)!r}, which has not finished "
                        "(no done.json or last.pt); run it first")
    changed = cfg.changed(read_config(source), may_differ=("episodes",))
    if changed:
        raise CirnError(f"run {out.name!r} continues {str(source)!r} with other settings "
                        f"({', '.join(changed)}); only episodes may differ")
    reached = read_log(source)[-1]["episodes"]
    if cfg.episodes <= reached:
        raise CirnError(f"run {out.name!r} continues {str(source)!r} to {cfg.episodes:,} episodes, "
                        f"but that run already trained {reached:,}; give a larger budget")
    if out.exists() and any(out.iterdir()):
        raise CirnError(f"run {out.name!r} continues {str(source)!r}, but {str(out)!r} already holds "
                        "files and no last.pt; empty it or choose another name")
    partial = out.with_name(out.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)  # a copy killed half-way
    shutil.copytree(source, partial, ignore=shutil.ignore_patterns("done.json"))
    partial.rename(out)


def finish_twins(out: Path, twins: dict) -> None:
    """`done.json` in each twin folder of the finished run in `out`: the twin's best val SR and
    last log row, and which run trained it."""
    from cirn_mj.train.loop import read_log

    for twin in twins.values():
        if (twin / "done.json").is_file():
            continue
        rows = read_log(twin)
        result = {"best_val_SR": max(r["val_SR"] for r in rows), **rows[-1], "out": str(twin),
                  "trained_with": str(out)}
        atomic_write(twin / "done.json", (json.dumps(result, indent=1) + "\n").encode())


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("queue", type=Path)
    p.add_argument("--runs-dir", type=Path, default=Path("runs"))
    p.add_argument("--threads", type=int, default=0, help="torch threads per run (0: every core)")
    p.add_argument("--status", action="store_true",
                   help="print where each run stands (done, landed, training, resumable, ...) and exit")
    p.add_argument("--retrain", action="store_true",
                   help="train the runs that landed from another checkout too (to reproduce them)")
    args = p.parse_args(argv)
    try:
        if args.status:
            print_status(queue_status(args.queue, args.runs_dir))
        else:
            run_queue(args.queue, args.runs_dir, args.threads, retrain=args.retrain)
    except CirnError as error:
        print(f"error: {error}", file=sys.stderr)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
