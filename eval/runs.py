"""Evaluating finished training runs (extra seeds, the scaling curve) on the test rooms, so that
`cirn-mj report` can give their spread beside the shipped checkpoints' figures.

    cirn-mj eval-runs runs/cirn-zs-18-4-seed1 runs/cirn-zs-18-4-p1k-seed0 [--out results]
    cirn-mj eval-runs --queue eval/queues/seeds.toml [--runs-dir runs] [--watch 60]
    cirn-mj eval-runs agents/checkpoints/seeds/cirn-zs-18-4-seed1.pt   # a run landed elsewhere

Each run folder's kept checkpoint (`best.pt`, chosen on val) is first written as float16
weights to `agents/checkpoints/seeds/<run name>.pt` (in a checkout; elsewhere to
`$CIRN_MJ_CACHE/checkpoints/seeds/`), as shipped checkpoints are, so that the numbers come
from a file that can be committed; its learning curve and val log go to `eval/curves/seeds/`
(`<run name>.png`, `<run name>.log.jsonl`; elsewhere `$CIRN_MJ_CACHE/curves/seeds/`). That
file is evaluated on its suite's committed episodes of every `--test-sets` (default: the
canonical rooms and test-400) into `<out>/runs/<run name>/[<test set>/]<suite>/<agent>/`; `metrics.json` records the run's
training seed and scene set, which is how the report groups them. A run still training (no
`done.json`) is refused, so that no half-trained checkpoint enters a table. A run trained under
noisy perception (a noise-aware model's extra seed) gets its checkpoint only: it is compared
with the others under the noise, by `cirn-mj robustness`, which sweeps the extra seeds it finds
beside the shipped checkpoints, not in the clean tables where it would stand for a clean seed.

With `--queue`, the runs are those of a training queue file (`cirn_mj.eval.train_queue`) and
their twins that have finished and are not yet evaluated on every test set (or, trained under
noise, have no seed checkpoint yet); runs marked `stopped_early` or `not_in_report` are passed
over. A run whose folder is not on this machine but whose seed checkpoint is (it landed from
another checkout: a fresh clone has `agents/checkpoints/seeds/` and no `runs/`) is evaluated from
that checkpoint, which records its suite, agent and seed, so the report's seed tables can be
rebuilt anywhere; `cirn-mj eval-runs agents/checkpoints/seeds/<run>.pt` does the same for one.
`--watch S` keeps looking every S seconds until every such run of the queue is evaluated, so that
one command beside a queue evaluates each run as it lands.
"""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.train.shipping import seed_checkpoint

DEFAULT_TEST_SETS = ("canonical", "test-400")


def finished_run(run_dir: Path) -> dict:
    """The config of a finished run (one clear sentence otherwise)."""
    run_dir = Path(run_dir)
    if not (run_dir / "config.json").is_file():
        raise CirnError(f"{str(run_dir)!r} is not a training run folder (no config.json)")
    done = json.loads((run_dir / "done.json").read_text()) if (run_dir / "done.json").is_file() else None
    if done is not None and "stopped_early" in done:
        raise CirnError(f"training run {str(run_dir)!r} was stopped early ({done['stopped_early']}); "
                        "it is a tuning record, not a model to evaluate")
    if done is None or not (run_dir / "best.pt").is_file():
        raise CirnError(f"training run {str(run_dir)!r} has not finished (no done.json or best.pt); "
                        "resume it with its queue or `cirn-mj train --resume`")
    from cirn_mj.train.loop import read_config

    return read_config(run_dir)


def noise_trained(config: dict) -> bool:
    """Whether a run's config trained it under noisy perception."""
    return config.get("perception") not in (None, "gt")


def noise_trained_message(name: str, config: dict, checkpoint: Path) -> str:
    """What becomes of a noise-trained run's checkpoint: swept by `cirn-mj robustness` when it
    is another seed of the shipped noise-aware model, else how to evaluate it."""
    from cirn_mj.eval.robustness import (NOISE_TRAINED, Variant, noise_trained_checkpoint,
                                         seed_checkpoints)

    suite = config["suite"]
    shipped = noise_trained_checkpoint(suite)
    variant = Variant(NOISE_TRAINED, config["agent"], str(shipped)) if shipped else None
    if variant is not None and checkpoint in [p for _, p in seed_checkpoints(variant, suite, checkpoint.parent)]:
        return (f"{name}: trained under {config['perception']} perception; its checkpoint is {checkpoint}, "
                f"which `cirn-mj robustness --suite {suite}` sweeps beside the shipped noise-aware model")
    return (f"{name}: trained under {config['perception']} perception; its checkpoint is {checkpoint}, but it "
            "is no extra seed of a shipped noise-aware model, so `cirn-mj robustness` will not sweep it: "
            f"evaluate it with `cirn-mj eval --suite {suite} --agent {config['agent']} --checkpoint "
            f"{checkpoint} --perception {config['perception']}`")


def half_checkpoint(run_dir: Path, folder: Path | None = None) -> Path:
    """A run's `best.pt` as float16 weights in `folder` (default: `seeds_folder()`), named
    after the run."""
    from cirn_mj.agents.learned import half_weights, read_checkpoint, save_checkpoint
    from cirn_mj.train.loop import read_config, read_log
    from cirn_mj.train.shipping import run_totals

    best = read_checkpoint(run_dir / "best.pt")
    record = {**best, "weights": half_weights(best["weights"])}
    record["training"] = {**best.get("training", {}), "run": run_dir.name,
                          **run_totals(read_log(run_dir), read_config(run_dir))}
    path = seed_checkpoint(run_dir.name, folder)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_checkpoint(path, record)
    return path


def keep_curve(run_dir: Path, folder: Path | None = None) -> list[Path]:
    """Copy a run's learning curve (`curve.png`) and its val log (`log.jsonl`) to `folder`
    (default: `seeds/` beside the shipped curves), as `<run>.png` and `<run>.log.jsonl`, so
    that they can be committed beside its checkpoint. Returns the files written."""
    import shutil

    from cirn_mj.train.shipping import ship_folders

    folder = Path(folder) if folder is not None else ship_folders()[1] / "seeds"
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, suffix in (("curve.png", ".png"), ("log.jsonl", ".log.jsonl")):
        if (run_dir / name).is_file():
            written.append(Path(shutil.copyfile(run_dir / name, folder / f"{run_dir.name}{suffix}")))
    return written


def run_name(item: Path) -> str:
    """The run a run folder or a seed checkpoint (`<run>.pt`) stands for."""
    return item.name.removesuffix(".pt") if item.suffix == ".pt" else item.name


def checkpoint_config(path: Path) -> dict:
    """The training config that a seed checkpoint records (its agent, suite, seed, perception)."""
    from cirn_mj.agents.learned import read_checkpoint

    config = (read_checkpoint(path).get("training") or {}).get("config")
    if not config:
        raise CirnError(f"checkpoint {str(path)!r} records no training config; eval-runs takes run "
                        "folders and the seed checkpoints written from them")
    return config


def run_config(item: Path) -> dict:
    """The config of a finished run folder, or the one a landed seed checkpoint records."""
    return checkpoint_config(item) if item.suffix == ".pt" else finished_run(item)


def evaluate_runs(run_dirs, out: str | Path = "results", test_sets=DEFAULT_TEST_SETS,
                  progress: bool = True, checkpoints: Path | None = None,
                  curves: Path | None = None) -> list[dict]:
    """Evaluate finished run folders (their `best.pt` first written as a seed checkpoint, with
    their curve) or seed checkpoints already written (a run that landed in an earlier checkout,
    whose folder this machine does not have) on `test_sets`."""
    from cirn_mj.eval.evaluate import EvalRequest, evaluate

    configs = [(Path(d), run_config(Path(d))) for d in run_dirs]  # all checked before any work
    done = []
    for item, config in configs:
        if item.suffix == ".pt":
            checkpoint = item
        else:
            checkpoint = half_checkpoint(item, checkpoints)
            keep_curve(item, curves)
        if noise_trained(config):
            if progress:
                print(noise_trained_message(run_name(item), config, checkpoint), flush=True)
            continue
        for test_set in test_sets:
            request = EvalRequest(suite=config["suite"], agent=config["agent"],
                                  checkpoint=str(checkpoint), test_set=test_set)
            done.append(evaluate(request, out=Path(out) / "runs" / run_name(item), progress=progress))
    return done


def evaluated(item: Path, out: str | Path = "results", test_sets=DEFAULT_TEST_SETS,
              checkpoints: Path | None = None) -> bool:
    """Whether `evaluate_runs` has done a finished run folder or a landed seed checkpoint: the
    seed checkpoint is written and, unless the run was trained under noise (checkpoint only),
    every test set has its metrics."""
    item = Path(item)
    name = run_name(item)
    if not seed_checkpoint(name, checkpoints).is_file():
        return False
    if noise_trained(run_config(item)):
        return True
    return len(list((Path(out) / "runs" / name).rglob("metrics.json"))) >= len(test_sets)


def queue_runs_to_evaluate(queue: str | Path, runs_dir: str | Path = "runs", out: str | Path = "results",
                           test_sets=DEFAULT_TEST_SETS, checkpoints: Path | None = None
                           ) -> tuple[list[Path], list[str]]:
    """(what of a queue, twins included, has finished and is not yet `evaluated`: run folders
    with `done.json`, and the seed checkpoints of runs that landed without a folder here (a fresh
    checkout); the names of runs still training or not started). Runs marked `stopped_early` or
    `not_in_report` count as neither."""
    from cirn_mj.eval.train_queue import read_queue

    pending, unfinished = [], []
    for run in read_queue(Path(queue)):
        if "stopped_early" in run or "not_in_report" in run:
            continue
        for name in (run["name"], *run.get("twins", {}).values()):
            folder = Path(runs_dir) / name
            landed = seed_checkpoint(name, checkpoints)
            item = folder if (folder / "done.json").is_file() else landed if landed.is_file() else None
            if item is None:
                unfinished.append(name)
            elif not evaluated(item, out, test_sets, checkpoints):
                pending.append(item)
    return pending, unfinished
