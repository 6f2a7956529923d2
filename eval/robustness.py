"""`cirn-mj robustness`: how agents degrade when perception and motion stop being perfect.

Two sweeps on a suite's committed episodes, each point one `cirn-mj eval` run:

- perception: `gt` and `noisy:1` .. `noisy:5` under grid motion, every episode (cached);
- motion: `grid`, `noisy` and `physics` under `gt` perception, online, on the first
  `motion_episodes` episodes per room type and group (continuous motion renders every
  view: the full 250 would take the sweep past half an hour on two cores; the grid point is
  run on the same subset, so the three bars compare like with like).

Agents: random, SSNet, CIRN and the (replanning) oracle by default, plus the noise-aware CIRN
(trained under `noisy:3`, `NOISE_TRAINED`) where its checkpoint is shipped. CIRN and the
noise-aware CIRN also run the perception sweep from each extra training seed whose checkpoint
`cirn-mj eval-runs` wrote (`agents/checkpoints/seeds/`, same training config as the shipped
model but the seed: `seed_checkpoints`), so that what noise-aware training buys is read
against the seed spread; the motion sweep stays on the shipped checkpoints. Runs go to
`OUT/robustness/<variant>/...` (`cirn-mj eval`'s layout below that, so an interrupted sweep
continues), the summary to `OUT/robustness/<suite>.json`; `robustness_plot` draws
`eval/robustness.png` and `robustness_section` is the report's section.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write

PERCEPTION_SWEEP = ("gt", "noisy:1", "noisy:2", "noisy:3", "noisy:4", "noisy:5")
MOTION_SWEEP = ("grid", "noisy", "physics")
DEFAULT_AGENTS = ("random", "ssnet", "cirn", "oracle")
MOTION_EPISODES = 100  # per room type and group, for the motion sweep (the suites have 250)
NOISE_TRAINED = "cirn-noisy3"  # the variant name of the noise-aware CIRN
ROBUSTNESS_DIR = "robustness"


@dataclass(frozen=True)
class Variant:
    """An agent as the sweep runs it: its label, registered agent name and checkpoint."""

    label: str
    agent: str
    checkpoint: str | None = None


def noise_trained_checkpoint(suite: str) -> Path | None:
    """The shipped noise-aware CIRN of `suite`, if there is one."""
    from cirn_mj.agents.learned import shipped_checkpoint

    path = shipped_checkpoint("cirn", suite).with_name(f"cirn-{suite}-noisy3.pt")
    return path if path.is_file() else None


def variants(suite: str, agents) -> list[Variant]:
    from cirn_mj.agents import load_agent_class

    out = []
    for name in agents:
        if name == NOISE_TRAINED:
            path = noise_trained_checkpoint(suite)
            if path is None:
                raise CirnError(f"no noise-aware CIRN is shipped for suite {suite!r} (expected "
                                f"agents/checkpoints/cirn-{suite}-noisy3.pt)")
            out.append(Variant(NOISE_TRAINED, "cirn", str(path)))
        else:
            load_agent_class(name)  # a bad name fails before any work
            out.append(Variant(name, name))
    return out


SEEDED = ("cirn", NOISE_TRAINED)  # the variants whose extra training seeds are swept too
_NOT_COMPARED = ("seed", "threads")  # config fields a seed's run may change
SEVERITY_TICKS = ["gt"] + [str(s) for s in range(1, len(PERCEPTION_SWEEP))]


def training_config(path: Path) -> dict:
    """A checkpoint's training config with every setting: a field the run predates at its
    default (`cirn_mj.train.config.defaults`), `episodes` the run's whole budget (a run carried
    on to a larger budget is no seed of the shipped model, whichever part its checkpoint is from)."""
    from cirn_mj.agents.learned import read_checkpoint
    from cirn_mj.train.config import defaults
    from cirn_mj.train.shipping import run_budget

    training = read_checkpoint(path).get("training", {})
    config = {**defaults(training.get("config", {}).get("agent")), **training.get("config", {})}
    return {**config, "episodes": run_budget(training) or config["episodes"]}


def _compared(config: dict) -> dict:
    return {k: v for k, v in config.items() if k not in _NOT_COMPARED}


def seed_checkpoints(variant: Variant, suite: str, folder: Path | None = None) -> list[tuple[int, Path]]:
    """(seed, checkpoint) of the extra training seeds of a `SEEDED` variant, ordered by seed:
    the checkpoints in `folder` (default: `seeds/` beside the shipped ones) trained with the
    shipped checkpoint's config except the seed (and thread count). Two of one seed are one
    clear sentence."""
    from cirn_mj.agents.learned import shipped_checkpoint
    from cirn_mj.train.shipping import ship_folders

    shipped = Path(variant.checkpoint) if variant.checkpoint else shipped_checkpoint(variant.agent, suite)
    if variant.label not in SEEDED or not shipped.is_file():
        return []
    folder = ship_folders()[0] / "seeds" if folder is None else Path(folder)
    reference = training_config(shipped)
    found: dict[int, Path] = {}
    for path in sorted(folder.glob(f"{variant.agent}-{suite}-*.pt")):
        config = training_config(path)
        if _compared(config) != _compared(reference) or config["seed"] == reference["seed"]:
            continue
        seed = int(config["seed"])
        if seed in found:
            raise CirnError(f"{found[seed]} and {path} are both training seed {seed} of "
                            f"{variant.label} on {suite}; remove one of them")
        found[seed] = path
    return sorted(found.items())


def _perception_request(suite: str, variant: Variant, condition: str, checkpoint,
                        episodes: int | None, backend: str, address: str | None):
    """One point of the perception sweep: every episode (or `episodes`), cached, one worker;
    `checkpoint` None for the agent's own (shipped, or none for a heuristic)."""
    from cirn_mj.eval.evaluate import EvalRequest

    checkpoint = None if checkpoint is None else str(checkpoint)
    return EvalRequest(suite=suite, agent=variant.agent, checkpoint=checkpoint, episodes=episodes,
                       mode="cached", backend=backend, address=address, workers=1,
                       perception=condition)


def run_robustness(suite: str, agents=None, out: str | Path = "results", backend: str = "local",
                   workers: int = 2, address: str | None = None,
                   motion_episodes: int = MOTION_EPISODES, perception_episodes: int | None = None,
                   progress: bool = True) -> dict:
    """Both sweeps for `agents` on `suite` (see the module docstring); returns the summary."""
    from cirn_mj.eval.evaluate import EvalRequest, evaluate
    from cirn_mj.tasks import load_suite

    suite_name = load_suite(suite).name
    if agents is None:
        agents = list(DEFAULT_AGENTS) + ([NOISE_TRAINED] if noise_trained_checkpoint(suite_name) else [])
    chosen = variants(suite_name, agents)
    # found before any work, so that a bad checkpoint among the seeds fails first
    seeds = {v.label: seed_checkpoints(v, suite_name) for v in chosen}
    root = Path(out) / ROBUSTNESS_DIR
    rows, started = [], time.perf_counter()
    timings = {}
    for axis, conditions in (("perception", PERCEPTION_SWEEP), ("motion", MOTION_SWEEP)):
        t0 = time.perf_counter()
        for condition in conditions:
            for v in chosen:
                online = axis == "motion"
                request = EvalRequest(
                    suite=suite, agent=v.agent, checkpoint=v.checkpoint, episodes=motion_episodes,
                    mode="online", backend=backend, address=address, workers=workers,
                    motion=condition) if online else _perception_request(
                    suite, v, condition, v.checkpoint, perception_episodes, backend, address)
                if progress:
                    print(f"{axis} {condition}: {v.label}", flush=True)
                # The motion sweep's folder names its subset, so that another size starts afresh.
                folder = f"motion-{motion_episodes}-per-room" if online else axis
                metrics = evaluate(request, out=root / v.label / folder, progress=progress)
                rows += _rows(metrics, axis, condition, v.label)
        timings[f"{axis}_minutes"] = round((time.perf_counter() - t0) / 60, 2)
    # The perception sweep again from the extra seeds of CIRN and the noise-aware CIRN.
    t0 = time.perf_counter()
    for v in chosen:
        for seed, path in seeds[v.label]:
            for condition in PERCEPTION_SWEEP:
                if progress:
                    print(f"perception {condition}: {v.label}, training seed {seed}", flush=True)
                request = _perception_request(suite, v, condition, path, perception_episodes,
                                              backend, address)
                metrics = evaluate(request, out=root / f"{v.label}-seed{seed}" / "perception", progress=progress)
                rows += _rows(metrics, "perception", condition, v.label, seed)
    timings["seeds_minutes"] = round((time.perf_counter() - t0) / 60, 2)
    from cirn_mj.core.provenance import machine

    summary = {"suite": suite_name, "agents": [v.label for v in chosen],
               "extra_seeds": {label: [seed for seed, _ in found] for label, found in seeds.items() if found},
               "motion_episodes": motion_episodes,
               "rows": rows, "minutes": round((time.perf_counter() - started) / 60, 2), **timings,
               "backend": backend, "workers": workers, "machine": machine(),
               "command": f"cirn-mj robustness --suite {suite_name} --agents {' '.join(agents)} --out {out}"}
    atomic_write(root / f"{suite_name}.json", (json.dumps(summary, indent=1) + "\n").encode())
    return summary


def load_summaries(results_dir: str | Path) -> list[dict]:
    """Every `OUT/robustness/<suite>.json` under a results folder."""
    return [json.loads(p.read_text()) for p in sorted((Path(results_dir) / ROBUSTNESS_DIR).glob("*.json"))]


def _rows(metrics: dict, axis: str, condition: str, label: str, seed: int | None = None) -> list[dict]:
    """The summary's rows of one evaluation: L≥1 figures per group; `seed` for an extra
    training seed's (the shipped checkpoint's rows carry none)."""
    out = []
    for group in ("test_class", "train_class"):
        m = metrics[group]["L>=1"]
        row = {"axis": axis, "condition": condition, "agent": label, "group": group, "SR": m["SR"],
               "SPL": m["SPL"], "SPL_geo": m.get("SPL_geo"), "SR_ci_rooms": m.get("SR_ci_rooms"), "n": m["n"]}
        out.append(row if seed is None else {**row, "seed": seed})
    return out


def _value(rows, axis, condition, agent, group, key="SR", seed=None):
    """The shipped checkpoint's figure (or an extra training seed's, with `seed`)."""
    for r in rows:
        if (r["axis"], r["condition"], r["agent"], r["group"], r.get("seed")) == (axis, condition, agent, group, seed):
            return r.get(key)
    return None


def seed_values(summary: dict, agent: str, condition: str, group: str, key: str = "SR") -> list[float]:
    """`key` under a perception condition from the shipped checkpoint and each extra seed."""
    seeds = [None] + list(summary.get("extra_seeds", {}).get(agent, []))
    values = [_value(summary["rows"], "perception", condition, agent, group, key, s) for s in seeds]
    return [v for v in values if v is not None]


def _mean_std(values: list[float]) -> str:
    import numpy as np

    if len(values) < 2:
        return "–"
    return f"{np.mean(values):.1f} ± {np.std(values, ddof=1):.1f}"


def seeds_table(summary: dict, group: str = "test_class") -> str:
    """Mean ± std over training seeds (the shipped one and the extra ones) of SR and SPL per
    perception condition, for the agents swept from several seeds; '' when none was."""
    agents = [a for a in summary["agents"] if summary.get("extra_seeds", {}).get(a)]
    if not agents:
        return ""
    head = ["agent", "seeds"] + [f"{c}: SR / SPL" for c in PERCEPTION_SWEEP]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for agent in agents:
        n = len(seed_values(summary, agent, "gt", group))
        cells = [agent, str(n)] + [f"{_mean_std(seed_values(summary, agent, c, group))} / "
                                   f"{_mean_std(seed_values(summary, agent, c, group, 'SPL'))}"
                                   for c in PERCEPTION_SWEEP]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def robustness_table(summary: dict, group: str = "test_class") -> str:
    """Agents by conditions: SR / SPL (and SPL on metres under motion) in percent at L≥1."""
    rows, agents = summary["rows"], summary["agents"]
    head = ["agent"] + [f"perception {c}" for c in PERCEPTION_SWEEP] + [f"motion {c}" for c in MOTION_SWEEP]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for agent in agents:
        cells = [agent]
        for axis, conditions in (("perception", PERCEPTION_SWEEP), ("motion", MOTION_SWEEP)):
            for c in conditions:
                sr, spl = _value(rows, axis, c, agent, group), _value(rows, axis, c, agent, group, "SPL")
                geo = _value(rows, axis, c, agent, group, "SPL_geo")
                cell = "–" if sr is None else f"{sr:.1f} / {spl:.1f}"
                if axis == "motion" and geo is not None:
                    cell += f" ({geo:.1f})"
                cells.append(cell)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def robustness_plot(summaries: list[dict], path: str | Path, group: str = "test_class") -> Path:
    """SR and SPL against perception severity (a line per agent) and per motion model (grouped
    bars), one row per suite."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from cirn_mj.core.plots import save_png, success_axes

    seeded = any(summary.get("extra_seeds") for summary in summaries)
    cols = 5 if seeded else 4
    fig, axes = plt.subplots(len(summaries), cols, figsize=(3.75 * cols, 3.6 * len(summaries)), dpi=100,
                             squeeze=False)
    for row, summary in zip(axes, summaries):
        rows, agents = summary["rows"], summary["agents"]
        if seeded:  # the seeded agents' SR, mean and std over training seeds, on its own scale
            ax, row = row[2], [row[0], row[1], *row[3:]]
            for agent in agents:
                spread = [seed_values(summary, agent, c, group) for c in PERCEPTION_SWEEP]
                if all(len(v) > 1 for v in spread):
                    ax.errorbar(range(len(spread)), [np.mean(v) for v in spread],
                                yerr=[np.std(v, ddof=1) for v in spread], marker="o", capsize=3,
                                color=f"C{agents.index(agent)}", label=f"{agent} ({len(spread[0])} seeds)")
            ax.set_xticks(range(len(PERCEPTION_SWEEP)), SEVERITY_TICKS)
            ax.set_title(f"{summary['suite']}: SR over training seeds")
            ax.set_xlabel("severity")
            ax.set_ylabel("SR (%), mean ± std")
            ax.grid(alpha=0.3)
            if ax.get_legend_handles_labels()[0]:  # this suite's sweep may have no seeds
                ax.legend(fontsize=7)
        for k, key in enumerate(("SR", "SPL")):
            ax = row[k]
            for agent in agents:
                ys = [_value(rows, "perception", c, agent, group, key) for c in PERCEPTION_SWEEP]
                line, = ax.plot(range(len(ys)), [np.nan if y is None else y for y in ys], marker="o",
                                label=agent, color=f"C{agents.index(agent)}")
                spread = [seed_values(summary, agent, c, group, key) for c in PERCEPTION_SWEEP]
                if all(len(v) > 1 for v in spread):  # the range over training seeds
                    ax.fill_between(range(len(ys)), [min(v) for v in spread], [max(v) for v in spread],
                                    color=line.get_color(), alpha=0.25, linewidth=0,
                                    label=f"{agent}: range over {len(spread[0])} seeds")
            ax.set_xticks(range(len(PERCEPTION_SWEEP)), SEVERITY_TICKS)
            success_axes(ax, f"{summary['suite']}: {key} vs perception noise", f"{key} (%)", "severity")
            ax = row[2 + k]
            width = 0.8 / max(1, len(agents))
            for j, agent in enumerate(agents):
                ys = [_value(rows, "motion", c, agent, group, key) or 0.0 for c in MOTION_SWEEP]
                ax.bar(np.arange(len(MOTION_SWEEP)) + (j - (len(agents) - 1) / 2) * width, ys, width,
                       label=agent, color=f"C{j}")
            ax.set_xticks(range(len(MOTION_SWEEP)), MOTION_SWEEP)
            success_axes(ax, f"{summary['suite']}: {key} per motion model", f"{key} (%)", "motion model")
        row[0].legend(fontsize=7)
    fig.suptitle(f"Robustness, {group.replace('_', ' ')} episodes at L≥1", fontsize=10)
    return save_png(fig, path)


def robustness_section(summaries: list[dict], png_name: str = "robustness.png") -> list[str]:
    """The report's robustness section (empty when no sweep has run)."""
    if not summaries:
        return []
    parts = ["## Robustness: noisy perception and physical motion", "",
             ("`cirn-mj robustness --suite S` (issue 14): perception severities 0–5 (`tasks/perception/noisy.toml`) "
              "under grid motion on every episode, and the motion models under ground-truth perception, online, "
              "on a subset per room type and group. SR / SPL in percent at L≥1; under motion, Habitat's SPL "
              "on metres in parentheses. The oracle replans from its true pose under noisy and physics motion."),
             "", f"![SR and SPL against perception noise and per motion model]({png_name})", ""]
    for s in summaries:
        parts += [f"### {s['suite']}", "",
                  f"Motion sweep on {s['motion_episodes']} episodes per room type and group. The "
                  f"command's last run took {s['minutes']:.1f} min ({s.get('backend', 'local')}, "
                  f"{s.get('workers', 1)} workers; points already in the folder are not run again; "
                  f"`{s['command']}`).", "",
                  "Test classes:", "", robustness_table(s, "test_class"), "",
                  "Train classes:", "", robustness_table(s, "train_class"), ""]
        for group, name in (("test_class", "Test"), ("train_class", "Train")):
            table = seeds_table(s, group)
            if table:
                band = "; the plot's band is their range" if group == "test_class" else ""
                parts += [f"{name} classes, the perception sweep over training seeds (the shipped "
                          "checkpoint and the extra seeds' from `cirn-mj eval-runs`; mean ± std, "
                          f"n − 1{band}):", "", table, ""]
    return parts
