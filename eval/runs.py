"""Evaluating finished training runs (extra seeds, the scaling curve) on the test rooms, so that
`cirn-mj report` can give their spread beside the shipped checkpoints' figures.

    cirn-mj eval-runs runs/cirn-zs-18-4-seed1 runs/cirn-zs-18-4-p1k-seed0 [--out results]

Each run folder's kept checkpoint (`best.pt`, chosen on val) is evaluated on its suite's
committed episodes of every `--test-sets` (default: the canonical rooms and test-400) into
`<out>/runs/<run name>/[<test set>/]<suite>/<agent>/`; `metrics.json` records the run's
training seed and scene set, which is how the report groups them. A run still training (no
`done.json`) is refused, so that no half-trained checkpoint enters a table.
"""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.errors import CirnError

DEFAULT_TEST_SETS = ("canonical", "test-400")


def finished_run(run_dir: Path) -> dict:
    """The config of a finished run (one clear sentence otherwise)."""
    run_dir = Path(run_dir)
    if not (run_dir / "config.json").is_file():
        raise CirnError(f"{str(run_dir)!r} is not a training run folder (no config.json)")
    if not (run_dir / "done.json").is_file() or not (run_dir / "best.pt").is_file():
        raise CirnError(f"training run {str(run_dir)!r} has not finished (no done.json or best.pt); "
                        "resume it with its queue or `cirn-mj train --resume`")
    return json.loads((run_dir / "config.json").read_text())


def evaluate_runs(run_dirs, out: str | Path = "results", test_sets=DEFAULT_TEST_SETS,
                  progress: bool = True) -> list[dict]:
    from cirn_mj.eval.evaluate import EvalRequest, evaluate

    configs = [(Path(d), finished_run(Path(d))) for d in run_dirs]  # all checked before any work
    done = []
    for run_dir, config in configs:
        for test_set in test_sets:
            request = EvalRequest(suite=config["suite"], agent=config["agent"],
                                  checkpoint=str(run_dir / "best.pt"), test_set=test_set)
            done.append(evaluate(request, out=Path(out) / "runs" / run_dir.name, progress=progress))
    return done
