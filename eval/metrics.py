"""The paper's metrics, computed as its released code computes them (SAVN's `compute_spl`
and `get_bucketed_metrics`, reused by SSNet and CIRN):

- `L`: states on a shortest path, start included, to the nearest state from which the
  target is visible = moves + 1 = the optimal action count with the final Done (the env's
  `optimal_length`); an episode whose target is visible at the start has L = 1.
- `P`: actions taken, Done included.
- SR = mean success; SPL = mean S * L / max(P, L) (an optimal episode scores 1).
- Buckets: every episode (L >= 1) and those with L >= 5.
- `SPL_geo`: Habitat's SPL on distances in metres, S * G / max(G, W), with G the geodesic
  distance from the start's cell to the nearest goal cell on the navigation graph and W the
  metres walked (1 for a success from a start with G = 0 that walks nowhere); given where
  every record carries `geodesic_m` and `path_m`.

Also the mean episode length (P), the mean remaining distance to a goal at the end (in
actions), bootstrap 95% intervals for SR and SPL from a seeded generator, so that the
same results always print the same interval, and SR and SPL per target class. SR and SPL
are reported in percent.

Two intervals: `SR_ci` resamples episodes, as if every episode were an independent draw;
`SR_ci_rooms` resamples rooms (the record's scene), then episodes within each drawn room.
Episodes in one room share its layout and succeed or fail together more often than
episodes of different rooms, so the room-level interval is the honest one for a claim
about rooms in general; it is the wider one whenever rooms differ.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

BUCKETS = {"L>=1": 1, "L>=5": 5}
BOOTSTRAP_SAMPLES = 2000
BOOTSTRAP_SEED = 0
_DRAWS_PER_CHUNK = 4_000_000  # episode draws held in memory at once by the room bootstrap


def episode_spl(success: bool, L: int, P: int) -> float:
    """One episode's SPL, S * L / max(P, L): the one definition (records and metrics use it)."""
    return float(L / max(P, L)) if success else 0.0


def episode_spl_geo(success: bool, geodesic_m: float, path_m: float) -> float:
    """One episode's SPL on metres, S * G / max(G, W) (Habitat's), the one definition."""
    if not success:
        return 0.0
    longest = max(geodesic_m, path_m)
    return 1.0 if longest <= 0 else float(geodesic_m / longest)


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


def room_bootstrap_cis(columns: list[np.ndarray], rooms, samples: int = BOOTSTRAP_SAMPLES,
                       seed: int = BOOTSTRAP_SEED) -> list[list[float]]:
    """Two-level bootstrap 95% percentile intervals of the mean of each of `columns` (arrays
    of one value per episode) whose episodes lie in `rooms` (one name per episode).

    Each sample draws as many rooms as there are, with replacement, then in each drawn room
    as many of its episodes as it has, with replacement, and takes the mean over all drawn
    episodes. The columns share the draws (one interval each, as if computed alone: the
    generator is seeded the same way for every call)."""
    columns = [np.asarray(c, dtype=np.float64) for c in columns]
    n = len(rooms)
    if n == 0:
        return [[0.0, 0.0] for _ in columns]
    _, room_of = np.unique(np.asarray(rooms, dtype=str), return_inverse=True)
    order = np.argsort(room_of, kind="stable")  # each room's episodes side by side
    grouped = np.stack([c[order] for c in columns])
    sizes = np.bincount(room_of)
    offsets = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    rng = np.random.default_rng(seed)
    means = np.empty((len(columns), samples))
    chunk = max(1, _DRAWS_PER_CHUNK // n)  # samples per chunk: memory stays bounded
    for start in range(0, samples, chunk):
        k = min(chunk, samples - start)
        drawn = rng.integers(0, len(sizes), size=(k, len(sizes)))  # rooms of each sample
        per_room = sizes[drawn]
        flat = np.repeat(drawn.ravel(), per_room.ravel())  # one entry per episode to draw
        picks = offsets[flat] + rng.integers(0, sizes[flat])  # an episode of that room
        totals = per_room.sum(axis=1)
        ends = np.cumsum(totals)
        for j, values in enumerate(grouped):
            sums = np.add.reduceat(values[picks], ends - totals)
            means[j, start:start + k] = sums / totals
    return [[float(v) for v in np.percentile(m, [2.5, 97.5])] for m in means]


def room_bootstrap_ci(values: np.ndarray, rooms, samples: int = BOOTSTRAP_SAMPLES,
                      seed: int = BOOTSTRAP_SEED) -> list[float]:
    """95% two-level (rooms, then episodes within them) interval of the mean of `values`."""
    return room_bootstrap_cis([values], rooms, samples, seed)[0]


def _pct(value) -> float:
    return round(100.0 * float(value), 2)


def bucket_metrics(success: np.ndarray, spl: np.ndarray, rooms=None) -> dict:
    """SR, SPL (percent), their intervals and n, for one bucket of episodes; with `rooms`
    (each episode's scene) also the room-level intervals and the number of rooms."""
    if len(success) == 0:
        out = {"SR": 0.0, "SPL": 0.0, "SR_ci": [0.0, 0.0], "SPL_ci": [0.0, 0.0], "n": 0}
    else:
        out = {"SR": _pct(success.mean()), "SPL": _pct(spl.mean()),
               "SR_ci": [_pct(v) for v in bootstrap_ci(success)],
               "SPL_ci": [_pct(v) for v in bootstrap_ci(spl)], "n": int(len(success))}
    if rooms is not None:
        sr_ci, spl_ci = room_bootstrap_cis([success, spl], rooms)
        out["SR_ci_rooms"] = [_pct(v) for v in sr_ci]
        out["SPL_ci_rooms"] = [_pct(v) for v in spl_ci]
        out["rooms"] = len(set(rooms))
    return out


def per_class_metrics(results: Iterable) -> dict[str, dict]:
    """SR, SPL (percent, L >= 1) and n per target class, classes in name order. Records
    without a `target` are left out."""
    rows = [r if isinstance(r, dict) else r.to_json() for r in results]
    by_class: dict[str, list[dict]] = {}
    for r in rows:
        if r.get("target") is not None:
            by_class.setdefault(str(r["target"]), []).append(r)
    out = {}
    for target in sorted(by_class):
        group = by_class[target]
        success = np.array([bool(r["success"]) for r in group], dtype=np.float64)
        spl = np.array([episode_spl(bool(r["success"]), int(r["L"]), int(r["P"])) for r in group])
        out[target] = {"SR": _pct(success.mean()), "SPL": _pct(spl.mean()), "n": len(group)}
    return out


def compute_metrics(results: Iterable) -> dict:
    """Metrics of episode results (objects or dicts with `success`, `L`, `P`,
    `distance_to_goal`, `scene` and `target`); SPL is recomputed from S, L and P. (Records
    without a `scene` count as one room between them, without a `target` as no class.)"""
    rows = [r if isinstance(r, dict) else r.to_json() for r in results]
    success = np.array([bool(r["success"]) for r in rows], dtype=np.float64)
    L = np.array([int(r["L"]) for r in rows])
    P = np.array([int(r["P"]) for r in rows])
    rooms = np.array([str(r.get("scene", "")) for r in rows], dtype=str)
    spl = np.array([episode_spl(s, l_, p) for s, l_, p in zip(success, L, P)])
    out = {name: bucket_metrics(success[L >= low], spl[L >= low], rooms[L >= low])
           for name, low in BUCKETS.items()}
    if rows and all(r.get("geodesic_m") is not None and r.get("path_m") is not None for r in rows):
        geo = np.array([episode_spl_geo(bool(r["success"]), float(r["geodesic_m"]), float(r["path_m"]))
                        for r in rows])
        for name, low in BUCKETS.items():
            chosen = geo[L >= low]
            out[name]["SPL_geo"] = _pct(chosen.mean()) if len(chosen) else 0.0
    out["mean_length"] = round(float(P.mean()), 2) if len(P) else 0.0
    dist = np.array([int(r["distance_to_goal"]) for r in rows])
    out["mean_distance_to_goal"] = round(float(dist[dist >= 0].mean()), 2) if (dist >= 0).any() else 0.0
    out["per_class"] = per_class_metrics(rows)
    return out
