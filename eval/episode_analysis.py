"""What agents did in their episodes, beyond SR and SPL: the numbers behind the report's
"Why SSNet is barely above a spinner".

    cirn-mj analyse results --suite zs-18-4 [--agents spin ssnet cirn approach]

For each agent's `episodes.jsonl` of the suite (and group), every visited state is looked up in
the scene's navigation cache and judged on the view as the agent observed it (the detections
cut to `rules.MAX_DETECTIONS`, as the env packs them: is the target detected? would Done
succeed, by `rules.view_sees_target`?), which says:

- SR by L bucket, and how the episodes ended (success, a failed Done, the step limit);
- how often MoveAhead was blocked, and how many Dones came right after a blocked move;
- failed Dones: the share with the target in view at all;
- on successes, the extra actions P - L and how many of them came after the target was first
  within reach;
- the SR and SPL the same trajectories would have had with Done at the first in-reach view
  (an ideal stop): the cost of the stop decision.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.spec.rules import DONE, MOVE_AHEAD, view_sees_target
from cirn_mj.spec.taxonomy import CLASS_ID

L_BUCKETS = (("L=1", 1, 1), ("L 2-4", 2, 4), ("L 5-9", 5, 9), ("L>=10", 10, 10**9))


class _Views:
    """(target detected, Done would succeed) in a scene's state, on the observation the agent
    had there: the cache's detections packed as the env packs them (`env.pack_detections`,
    which cuts a busy view to its most visible), judged by `rules.view_sees_target`. (Under
    noisy perception the agent saw less or more; the success rule still reads these.)"""

    def __init__(self):
        self._caches: dict = {}

    def __call__(self, scene: str, state: int, target: str) -> tuple[bool, bool]:
        from cirn_mj.envs.env import pack_detections
        from cirn_mj.nav.navcache import load_scene_cache

        if scene not in self._caches:
            self._caches[scene] = load_scene_cache(scene)
        cache = self._caches[scene]
        obs = pack_detections(*cache.detections(state), cache.graph.instance_class)
        n, target_id = obs["count"], CLASS_ID[target]
        classes = obs["class_id"][:n]
        return (bool((classes == target_id).any()),
                view_sees_target(classes, obs["pixels"][:n], obs["distance"][:n], target_id))


def analyse_records(rows: list[dict], views: _Views | None = None) -> dict:
    """The behaviour numbers of one agent's records (dicts as in `episodes.jsonl`), percent."""
    views = views or _Views()
    if not rows:
        raise CirnError("no episodes to analyse")
    success = np.array([r["success"] for r in rows])
    L = np.array([r["L"] for r in rows])
    P = np.array([r["P"] for r in rows])
    ends = Counter(r["end"] for r in rows)
    moves = blocked = dones = dones_after_block = 0
    failed_in_view, extra_after_reach, ideal_success, ideal_spl = [], [], [], []
    first_seen, first_in_reach, done_at_once = [], [], []
    n_actions = sum(len(r["actions"]) for r in rows)
    for r in rows:
        states, actions = r["states"], r["actions"]
        seen = [views(r["scene"], s, r["target"]) for s in states]
        first_reach = next((k for k, (_, reach) in enumerate(seen) if reach), None)
        first = next((k for k, (detected, _) in enumerate(seen) if detected), None)
        if first is not None:
            first_seen.append(first)
        if first_reach is not None:
            first_in_reach.append(first_reach)
        if seen[0][1] and actions:  # the episode starts with the target in reach
            done_at_once.append(actions[0] == DONE)
        for k, a in enumerate(actions):
            if a == MOVE_AHEAD:
                moves += 1
                blocked += states[k + 1] == states[k]
            if a == DONE:
                dones += 1
                dones_after_block += k > 0 and actions[k - 1] == MOVE_AHEAD and states[k] == states[k - 1]
        if r["end"] == "done":
            failed_in_view.append(seen[len(actions) - 1][0])
        if r["success"] and first_reach is not None:
            extra_after_reach.append(len(actions) - 1 - first_reach)
        ideal_success.append(first_reach is not None)
        ideal_spl.append(r["L"] / max(first_reach + 1, r["L"]) if first_reach is not None else 0.0)
    pct = lambda v: round(100.0 * float(np.mean(v)), 1) if len(v) else None  # noqa: E731
    out = {"episodes": len(rows), "SR": pct(success),
           "SPL": pct(np.where(success, L / np.maximum(P, L), 0.0))}
    for name, lo, hi in L_BUCKETS:
        out[f"SR {name}"] = pct(success[(L >= lo) & (L <= hi)])
    out.update({"ended: success": pct([r["end"] == "success" for r in rows]),
                "ended: failed Done": round(100.0 * ends["done"] / len(rows), 1),
                "ended: step limit": round(100.0 * ends["max_steps"] / len(rows), 1),
                "actions that are MoveAhead": round(100.0 * moves / n_actions, 1) if n_actions else None,
                "MoveAheads blocked": round(100.0 * blocked / moves, 1) if moves else None,
                "Dones right after a blocked move": round(100.0 * dones_after_block / dones, 1) if dones else None,
                "failed Dones with the target in view": pct(failed_in_view),
                "first target detection (median step)": float(np.median(first_seen)) if first_seen else None,
                "first view in reach (mean step)": round(float(np.mean(first_in_reach)), 1)
                if first_in_reach else None,
                "starts in reach: Done at once": pct(done_at_once),
                "successes: mean P - L": round(float(np.mean(P[success] - L[success])), 1) if success.any() else None,
                "successes: actions after first in reach": round(float(np.mean(extra_after_reach)), 1)
                if extra_after_reach else None,
                "SR, Done at first in-reach view": pct(ideal_success),
                "SPL, Done at first in-reach view": pct(ideal_spl)})
    return out


def analyse_results(results: str | Path, suite: str, agents, group: str = "train_class") -> dict[str, dict]:
    """agent -> `analyse_records` of its `<results>/<suite>/<agent>/episodes.jsonl`, one group."""
    from cirn_mj.eval.records import read_rows

    views = _Views()
    out = {}
    for agent in agents:
        path = Path(results) / suite / agent / "episodes.jsonl"
        if not path.is_file():
            raise CirnError(f"no records of {agent!r} on {suite!r} in {str(results)!r} ({path} does not "
                            f"exist); run `cirn-mj eval --suite {suite} --agent {agent} --out {results}`")
        rows = [r for r in read_rows(path) if r["id"].startswith(group)]
        out[agent] = analyse_records(rows, views)
    return out


def analysis_table(by_agent: dict[str, dict]) -> str:
    agents = list(by_agent)
    keys = list(next(iter(by_agent.values())))
    lines = ["| | " + " | ".join(agents) + " |", "|---|" + "---|" * len(agents)]
    for key in keys:
        cells = ["–" if by_agent[a][key] is None else f"{by_agent[a][key]:g}" for a in agents]
        lines.append(f"| {key} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
