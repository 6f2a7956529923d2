"""Episodes: where each starts, what it looks for, and how short it could be.

`sample_episodes` draws them as `ObjectNavEnv.reset` does (a scene uniformly, a target
uniformly among the allowed classes present in it, a start uniformly among the states
`NavGraph.start_states` allows under the start rule), from an explicit seed;
`save_episodes` / `load_episodes` keep them as gzipped JSON with a schema version.
"""

from __future__ import annotations

import gzip
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.nav.navcache import load_scene_cache
from cirn_mj.nav.navgraph import DEFAULT_START_RULE, check_start_rule
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS

SCHEMA_VERSION = 1


@dataclass(frozen=True)
class Episode:
    scene: str
    target: str
    start: tuple[float, float, float, float]  # x, y, heading degrees, horizon degrees
    optimal_length: int  # actions on a shortest path, the final Done included
    shortest_path: tuple[int, ...] = field(default=())  # action ids, ending with Done


def sample_episodes(scenes, count: int, seed: int, targets: dict | None = None,
                    cache_directory=None, distinct: bool = True,
                    start_rule: str = DEFAULT_START_RULE) -> list[Episode]:
    """`count` episodes over `scenes`; `targets` maps room type to allowed target classes
    (default: every target of the room type)."""
    if count < 0:
        raise CirnError(f"episode count must be non-negative, got {count}")
    check_start_rule(start_rule)
    targets = TARGETS if targets is None else targets
    rng = np.random.default_rng(seed)
    pools = []  # per scene: (name, graph, [(target, dist, starts)]); the graph, not the whole
    # cache, so that hundreds of val rooms do not hold all their detections at once
    for name in scenes:
        cache = load_scene_cache(name, cache_directory)
        g = cache.graph
        options = []
        for cls in targets.get(cache.scene.room_type, ()):
            if CLASS_ID[cls] not in g.instance_class:
                continue
            dist = g.distances_to(g.goal_states(CLASS_ID[cls]))
            starts = g.start_states(dist, start_rule)
            if len(starts):
                options.append((cls, dist, starts))
        if options:
            pools.append((cache.scene.name, g, options))
    if not pools:
        raise CirnError(f"no episodes possible: none of the scenes holds a reachable target of {targets}")
    episodes, seen = [], set()
    tries = 0
    while len(episodes) < count:
        tries += 1
        if tries > 50 * count + 1000:
            raise CirnError(f"could only draw {len(episodes)} distinct episodes of {count}")
        name, graph, options = pools[int(rng.integers(len(pools)))]
        cls, dist, starts = options[int(rng.integers(len(options)))]
        state = int(starts[int(rng.integers(len(starts)))])
        key = (name, cls, state)
        if distinct and key in seen:
            continue
        seen.add(key)
        path = graph.shortest_path(state, dist)
        episodes.append(Episode(name, cls, graph.pose_of(state), len(path), tuple(path)))
    return episodes


def save_episodes(path: str | Path, episodes: list[Episode], meta: dict | None = None) -> Path:
    record = {"schema_version": SCHEMA_VERSION, "meta": meta or {},
              "episodes": [dict(asdict(e), start=list(e.start), shortest_path=list(e.shortest_path))
                           for e in episodes]}
    data = gzip.compress(json.dumps(record, separators=(",", ":")).encode(), mtime=0)
    return atomic_write(path, data)


def load_episodes(path: str | Path) -> list[Episode]:
    path = Path(path)
    if not path.is_file():
        raise CirnError(f"episode file {str(path)!r} does not exist")
    try:
        record = json.loads(gzip.decompress(path.read_bytes()))
    except (OSError, ValueError) as error:
        raise CirnError(f"episode file {str(path)!r} is not gzipped JSON ({error})") from None
    version = record.get("schema_version") if isinstance(record, dict) else None
    if version != SCHEMA_VERSION:
        raise CirnError(f"episode file {str(path)!r} has schema version {version!r}; this cirn-mj "
                        f"reads version {SCHEMA_VERSION}")
    episodes = []
    for i, e in enumerate(record.get("episodes", [])):
        try:
            if e["target"] not in CLASS_ID:
                raise CirnError(f"episode {i} of {str(path)!r}: unknown target class {e['target']!r}")
            episodes.append(Episode(e["scene"], e["target"], tuple(float(v) for v in e["start"]),
                                    int(e["optimal_length"]), tuple(int(a) for a in e.get("shortest_path", ()))))
        except (KeyError, TypeError, ValueError) as error:
            raise CirnError(f"episode {i} of {str(path)!r} is malformed ({error!r})") from None
    return episodes


def length_histogram(episodes: list[Episode], edges=(1, 5, 10, 15, 20, 30, 1000)) -> dict[str, int]:
    lengths = np.array([e.optimal_length for e in episodes])
    return {f"{a}-{b - 1}" if b < 1000 else f">={a}": int(((lengths >= a) & (lengths < b)).sum())
            for a, b in zip(edges[:-1], edges[1:])}


__all__ = ["Episode", "SCHEMA_VERSION", "length_histogram", "load_episodes", "sample_episodes",
           "save_episodes"]
