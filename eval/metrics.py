"""The paper's metrics, computed as its released code computes them (SAVN's `compute_spl`
and `get_bucketed_metrics`, reused by SSNet and CIRN):

- `L`: states on a shortest path, start included, to the nearest state from which the
  target is visible = moves + 1 = the optimal action count with the final Done (the env's
  `optimal_length`); an episode whose target is visible at the start has L = 1.
- `P`: actions taken, Done included.
- SR = mean success; SPL = mean S * L / max(P, L) (an optimal episode scores 1).
- Buckets: every episode (L >= 1) and those with L >= 5.

Also the mean episode length (P), the mean remaining distance to a goal at the end (in
actions), and bootstrap 95% intervals for SR and SPL from a seeded generator, so that the
same results always print the same interval. SR and SPL are reported in percent.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

BUCKETS = {"L>=1": 1, "L>=5": 5}
BOOTSTRAP_SAMPLES = 2000
BOOTSTRAP_SEED = 0


def episode_spl(success: bool, L: int, P: int) -> float:
    """One episode's SPL, S * L / max(P, L): the one definition (records and metrics use it)."""
    return float(L / max(P, L)) if success else 0.0


def bootstrap_ci(values: np.ndarray, samples: int = BOOTSTRAP_SAMPLES, seed: int = BOOTSTRAP_SEED
                 ) -> list[float]:
    """95% percentile interval of the mean (in the values' units)."""
    values = np.asarray(values, dtype=np.float64)
    if len(values) == 0:
        return [0.0, 0.0]
    rng = np.random.default_rng(seed)
    means = values[rng.integers(0, len(values), size=(samples, len(values)))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return [float(lo), float(hi)]


def bucket_metrics(success: np.ndarray, spl: np.ndarray) -> dict:
    """SR, SPL (percent), their intervals and n, for one bucket of episodes."""
    pct = lambda v: round(100.0 * float(v), 2)  # noqa: E731
    if len(success) == 0:
        return {"SR": 0.0, "SPL": 0.0, "SR_ci": [0.0, 0.0], "SPL_ci": [0.0, 0.0], "n": 0}
    return {"SR": pct(success.mean()), "SPL": pct(spl.mean()),
            "SR_ci": [pct(v) for v in bootstrap_ci(success)],
            "SPL_ci": [pct(v) for v in bootstrap_ci(spl)], "n": int(len(success))}


def compute_metrics(results: Iterable) -> dict:
    """Metrics of episode results (objects or dicts with `success`, `L`, `P`,
    `distance_to_goal`); SPL is recomputed from S, L and P."""
    rows = [r if isinstance(r, dict) else r.to_json() for r in results]
    success = np.array([bool(r["success"]) for r in rows], dtype=np.float64)
    L = np.array([int(r["L"]) for r in rows])
    P = np.array([int(r["P"]) for r in rows])
    spl = np.array([episode_spl(s, l_, p) for s, l_, p in zip(success, L, P)])
    out = {name: bucket_metrics(success[L >= low], spl[L >= low]) for name, low in BUCKETS.items()}
    out["mean_length"] = round(float(P.mean()), 2) if len(P) else 0.0
    dist = np.array([int(r["distance_to_goal"]) for r in rows])
    out["mean_distance_to_goal"] = round(float(dist[dist >= 0].mean()), 2) if (dist >= 0).any() else 0.0
    return out
