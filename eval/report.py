"""Tables in the layout of the paper's Tables 1-5, our numbers beside the paper's, and a plot.

One suite's table (`cirn_mj.eval.tables.suite_table`) has per agent a row of ours (SR and SPL
at L>=1 and L>=5, for the test classes and the train classes, with bootstrap 95% intervals for
SR, over episodes and, where the metrics hold one, over rooms) and, where the paper reports
that agent, a row of the paper's. `write_report` gathers every `metrics.json` under a results
folder into `REPORT.md` and `results.png`.

A results folder holds runs of the canonical test rooms (`DIR/<suite>/<agent>/`), of other
test sets (`DIR/<test_set>/<suite>/<agent>/`) and of extra training seeds (say
`DIR/seeds/seed1/[<test_set>/]<suite>/<agent>/`). Which test set and seed a run is of comes
from its `metrics.json` (`test_set`, missing = canonical; `training_seed`), not from the
folders; of the runs of one test set, suite and agent the one nearest the top of DIR is the
shipped one, whose numbers the main tables show. The report adds, where such runs exist, a
table per suite of the other test set beside the canonical rooms, SR and SPL per target
class, and the spread over training seeds.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.eval.tables import (BUCKETS, COLORS, DISPLAY, GROUP_TITLES, agent_order, interval_text,
                                 markdown_table, suite_table, summary_table)
from cirn_mj.train.config import PAPER_EPISODES

CANONICAL = "canonical"  # the test set of a metrics.json that names none
PER_CLASS_TEST_SET = "test-400"  # the per-class tables use it where a suite has results on it


def summary_of(results_dir: str | Path, test_set: str = CANONICAL) -> str:
    """`summary_table` of the results under a folder (on the canonical rooms or `test_set`)."""
    results = load_results(results_dir, test_set)
    return summary_table(results, suites_of(results))


# --- reading a results folder ------------------------------------------------------------------------

@dataclass(frozen=True)
class Run:
    """One `metrics.json`: its suite and agent (the two folders above it, as `cirn-mj eval`
    names them), the test set and training seed it says it is of, and how deep under the
    results folder it lies (of several runs of one test set, suite and agent the shallowest
    is the shipped one)."""

    suite: str
    agent: str
    test_set: str
    training_seed: int | None
    depth: int
    metrics: dict
    training_scene_set: str | None = None  # the rooms it was trained on (None: canonical)
    training_budget: int = PAPER_EPISODES  # the episodes its training run was trained to
    where: str = ""  # its metrics.json's path under the results folder

    @property
    def key(self) -> tuple:
        return (self.test_set, self.suite, self.agent, self.training_seed, self.training_scene_set,
                self.training_budget)

    @property
    def trained_as_shipped(self) -> bool:
        """Trained as the shipped models are (the canonical rooms, the paper's budget): one of
        the main tables' or the seed spreads' runs, not the scaling curve's."""
        return self.training_scene_set is None and self.training_budget == PAPER_EPISODES


def _read_run(path: Path, root: Path) -> Run:
    try:
        metrics = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise CirnError(f"cannot read {str(path)!r}: {error}") from None
    if not isinstance(metrics, dict):
        raise CirnError(f"{str(path)!r} holds a JSON {type(metrics).__name__}, not a metrics record object")
    seed = metrics.get("training_seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
        raise CirnError(f"{str(path)!r} has training_seed {seed!r}; expected an integer or null")
    return Run(suite=path.parent.parent.name, agent=path.parent.name,
               test_set=str(metrics.get("test_set") or CANONICAL), training_seed=seed,
               depth=len(path.relative_to(root).parts), metrics=metrics,
               training_scene_set=metrics.get("training_scene_set"),
               # (records from before budgets were recorded are all of the paper's budget)
               training_budget=metrics.get("training_budget") or PAPER_EPISODES,
               where=str(path.relative_to(root)))


def load_runs(results_dir: str | Path) -> list[Run]:
    """Every `metrics.json` under a folder, at `<suite>/<agent>/metrics.json` or deeper,
    shallowest first; of two runs of the same test set, suite, agent and seed the shallower
    is kept. Runs under another perception model than ground truth or another motion model
    than the grid (`cirn-mj eval --perception/--motion`), and those under `robustness/`, are
    the robustness track's, not these tables'."""
    root = Path(results_dir)
    if not root.is_dir():
        raise CirnError(f"results folder {str(root)!r} does not exist; run `cirn-mj eval` or "
                        "`cirn-mj benchmark` first")
    # The robustness sweep's runs (OUT/robustness/) have their own section.
    paths = [p for p in root.rglob("metrics.json") if len(p.relative_to(root).parts) >= 3
             and p.relative_to(root).parts[0] != "robustness"]
    runs: dict[tuple, Run] = {}
    for path in sorted(paths, key=lambda p: (len(p.parts), str(p))):
        run = _read_run(path, root)
        if run.metrics.get("perception", "gt") == "gt" and run.metrics.get("motion", "grid") == "grid":
            runs.setdefault(run.key, run)
    if not runs:
        raise CirnError(f"no results (*/*/metrics.json) in {str(root)!r}")
    return list(runs.values())


REPORT_DATA = Path("eval/report-data")  # the committed copy of what eval/REPORT.md is made of


def keep_report_data(results_dir: str | Path, dest: str | Path = REPORT_DATA) -> int:
    """Copy what a report is made of into `dest`, at the same relative paths: the
    `metrics.json` of every run `load_runs` keeps and the robustness sweep's summaries (not the
    episode records, megabytes per run, which only the viewer reads). `cirn-mj report DEST`
    then rebuilds the same report on a machine that has none of the results, as a fresh clone
    has none. `dest`'s earlier content is replaced; the new one appears whole or not at all.
    Returns the number of files copied."""
    import shutil

    from cirn_mj.eval.robustness import ROBUSTNESS_DIR

    root, dest = Path(results_dir), Path(dest)
    a, b = root.resolve(), dest.resolve()
    if a == b or a in b.parents or b in a.parents:
        raise CirnError(f"report data folder {str(dest)!r} overlaps the results folder {str(root)!r}; "
                        "give a folder of its own (it is replaced), e.g. eval/report-data")
    files = [root / run.where for run in load_runs(root)]
    files += sorted((root / ROBUSTNESS_DIR).glob("*.json"))
    partial, old = dest.with_name(dest.name + ".partial"), dest.with_name(dest.name + ".old")
    for leftover in (partial, old):  # of a copy killed half-way
        shutil.rmtree(leftover, ignore_errors=True)
    for path in files:
        target = partial / path.relative_to(root)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
    if dest.exists():
        dest.rename(old)
    partial.rename(dest)
    shutil.rmtree(old, ignore_errors=True)
    return len(files)


def shipped_results(runs: list[Run], test_set: str = CANONICAL) -> dict[str, dict[str, dict]]:
    """suite -> agent label -> metrics of the shipped run (the shallowest) on `test_set`."""
    out: dict[str, dict[str, dict]] = {}
    for run in sorted(runs, key=lambda r: r.depth):
        if run.test_set == test_set and run.trained_as_shipped:
            out.setdefault(run.suite, {}).setdefault(run.agent, run.metrics)
    return out


def set_names(runs: list[Run]) -> list[str]:
    """The test sets of the runs: canonical first, then the others by name."""
    names = {r.test_set for r in runs}
    return [n for n in (CANONICAL,) if n in names] + sorted(names - {CANONICAL})


def load_results(results_dir: str | Path, test_set: str = CANONICAL) -> dict[str, dict[str, dict]]:
    """suite -> agent label -> metrics of the shipped runs of `test_set` under a folder (the
    canonical rooms' are `<dir>/<suite>/<agent>/metrics.json`)."""
    return shipped_results(load_runs(results_dir), test_set)


def suites_of(results) -> dict:
    """The suite records of a results folder's suite names (folders of no suite are skipped)."""
    from cirn_mj.tasks import load_suite

    suites = {}
    for name in results:
        try:
            suites[name] = load_suite(name)
        except CirnError:
            continue  # a folder that is not a suite's
    return suites


def _suite_order(names, suites: dict) -> list[str]:
    """The registered suites among `names`, in the paper's order."""
    return sorted((n for n in names if n in suites), key=lambda n: suites[n].paper_order)


# --- room-level intervals -------------------------------------------------------------------------------

def interval_ratios(results: dict[str, dict[str, dict]], group: str = "test_class",
                    bucket: str = "L>=1") -> list[float]:
    """Width of the room-level SR interval over that of the episode-level one, per suite and
    agent that has both; an episode interval of zero width (an agent that always or never
    succeeds) gives no ratio."""
    ratios = []
    for agents in results.values():
        for metrics in agents.values():
            m = metrics.get(group, {}).get(bucket, {})
            if "SR_ci_rooms" not in m or "SR_ci" not in m:
                continue
            episode = m["SR_ci"][1] - m["SR_ci"][0]
            if episode > 0:
                ratios.append((m["SR_ci_rooms"][1] - m["SR_ci_rooms"][0]) / episode)
    return ratios


def widening_sentence(results: dict[str, dict[str, dict]]) -> str:
    """How much wider the room-level intervals are (test-class SR, L>=1); "" without any."""
    import numpy as np

    ratios = interval_ratios(results)
    if not ratios:
        return ""
    rows = f"{len(ratios)} suite/agent row{'s' if len(ratios) != 1 else ''}"
    return (f"For test-class SR at L≥1 the room-level interval is a median "
            f"{float(np.median(ratios)):.1f}× as wide as the episode-level one "
            f"({min(ratios):.1f}–{max(ratios):.1f}× over {rows} whose episode interval is not "
            "of zero width).")


def widening_paragraph(results: dict[str, dict[str, dict]]) -> str:
    """Why there are two intervals and how far apart they are; "" without room intervals."""
    sentence = widening_sentence(results)
    if not sentence:
        return ""
    return ("**Two intervals.** The episode-level interval resamples episodes as if each were "
            "an independent draw; the `rooms` one resamples the test rooms, then episodes within "
            "each drawn room. Episodes in one room share its layout and succeed or fail together, "
            "so the room-level interval is the one to read for a claim about rooms in general. "
            + sentence)


# --- other test sets, target classes, seeds ---------------------------------------------------------------

def _value_ci(m: dict | None, key: str) -> str:
    """A value with its room-level interval (the value alone where the metrics hold none)."""
    if not m:
        return "–"
    ci = m.get(f"{key}_ci_rooms")
    return f"{m[key]:.1f}" + (f" ({interval_text(ci)})" if ci else "")


def other_set_table(canonical: dict[str, dict], other: dict[str, dict], test_set: str) -> str:
    """One suite's agents on `test_set` beside the canonical rooms: per agent and class group
    SR and SPL at L>=1 and L>=5, each with its room-level interval."""
    head = ["model", "classes"]
    for b in BUCKETS:
        b = b.replace(">=", "≥")
        head += [f"{b} SR, canonical", f"{b} SR, {test_set}", f"{b} SPL, canonical", f"{b} SPL, {test_set}"]
    rows = []
    for agent in agent_order(other):
        groups = [g for g in GROUP_TITLES if g in other[agent]]
        for k, group in enumerate(groups):
            row = [DISPLAY.get(agent, agent) if k == 0 else "", GROUP_TITLES[group]]
            for b in BUCKETS:
                here = canonical.get(agent, {}).get(group, {}).get(b)
                there = other[agent][group][b]
                row += [_value_ci(here, "SR"), _value_ci(there, "SR"),
                        _value_ci(here, "SPL"), _value_ci(there, "SPL")]
            rows.append(row)
    return markdown_table(head, rows)


def _size(agents: dict[str, dict], group: str = "test_class") -> str:
    """'40 rooms and 1000 episodes' of a suite's test-class group (from its first agent)."""
    for agent in agent_order(agents):
        m = agents[agent].get(group, {}).get("L>=1")
        if m:
            rooms = f"{m['rooms']} rooms and " if "rooms" in m else ""
            return f"{rooms}{m['n']} episodes"
    return "no episodes"


def per_class_table(results: dict[str, dict], group: str = "test_class") -> str:
    """SR / SPL (L>=1) per target class (rows) and agent (columns) of one suite; "" when no
    agent's metrics hold per-class numbers."""
    agents = agent_order([a for a in results if results[a].get(group, {}).get("per_class")])
    if not agents:
        return ""
    tables = {a: results[a][group]["per_class"] for a in agents}
    classes = sorted({c for t in tables.values() for c in t})
    rows = []
    for c in classes:
        n = next(t[c]["n"] for t in tables.values() if c in t)
        rows.append([c, str(n)] + [f"{tables[a][c]['SR']:.1f} / {tables[a][c]['SPL']:.1f}"
                                   if c in tables[a] else "–" for a in agents])
    return markdown_table(["target class", "episodes"] + [DISPLAY.get(a, a) for a in agents], rows)


def seed_groups(runs: list[Run]) -> list[list[Run]]:
    """Runs of one test set, suite and agent from more than one training seed, the shipped
    (shallowest) run first."""
    groups: dict[tuple, list[Run]] = {}
    for run in sorted(runs, key=lambda r: r.depth):
        if run.trained_as_shipped:  # models trained on other rooms or budgets are the scaling curve's
            groups.setdefault((run.test_set, run.suite, run.agent), []).append(run)
    return [g for g in groups.values() if len({r.training_seed for r in g}) > 1]


def _spread(group: list[Run], metrics_group: str, key: str) -> str:
    """`_mean_std` of the seeds' L>=1 values, in the order of the table's seeds column (the
    shipped seed first)."""
    return _mean_std([r.metrics.get(metrics_group, {}).get("L>=1", {}).get(key) for r in group])


def seeds_table(runs: list[Run], suites: dict) -> str:
    """Per test set, suite and agent evaluated from several training seeds: mean ± std over
    the seeds of SR and SPL (L>=1, test and train classes) and each seed's figure; "" when
    no agent has more than one seed."""
    order = {name: k for k, name in enumerate(set_names(runs))}
    suite_rank = {name: k for k, name in enumerate(_suite_order({r.suite for r in runs}, suites))}
    groups = [g for g in seed_groups(runs) if g[0].suite in suite_rank]
    if not groups:
        return ""
    agent_rank = {a: k for k, a in enumerate(agent_order({g[0].agent for g in groups}))}
    groups.sort(key=lambda g: (order[g[0].test_set], suite_rank[g[0].suite], agent_rank[g[0].agent]))
    head = ["test set", "suite", "model", "seeds"]
    head += [f"{GROUP_TITLES[g]} {k}" for g in GROUP_TITLES for k in ("SR", "SPL")]
    rows = []
    for group in groups:
        first = group[0]
        seeds = ", ".join(("?" if r.training_seed is None else str(r.training_seed))
                          + (" (shipped)" if r is first else "") for r in group)
        rows.append([first.test_set, f"`{first.suite}`", DISPLAY.get(first.agent, first.agent), seeds]
                    + [_spread(group, g, k) for g in GROUP_TITLES for k in ("SR", "SPL")])
    return markdown_table(head, rows)


# --- the plot and the report ------------------------------------------------------------------------------

def results_plot(results: dict[str, dict[str, dict]], suites: dict, path: Path) -> Path:
    """SR (L>=1, test classes) with 95% intervals per suite and agent, the paper's beside."""
    import numpy as np

    from cirn_mj.core.plots import figure, save_png

    names = [s for s in suites if s in results]
    agents = agent_order({a for s in names for a in results[s]})
    fig, ax = figure(max(7.0, 1.7 * len(names)), 4.2)
    width = 0.8 / max(1, len(agents))
    x = np.arange(len(names))
    for k, agent in enumerate(agents):
        sr, lo, hi, paper = [], [], [], []
        for s in names:
            m = results[s].get(agent, {}).get("test_class", {}).get("L>=1")
            sr.append(m["SR"] if m else np.nan)
            lo.append(m["SR"] - m["SR_ci"][0] if m else 0)
            hi.append(m["SR_ci"][1] - m["SR"] if m else 0)
            p = suites[s].paper.get(agent, {}).get("test_class", {}).get("L>=1")
            paper.append(p["SR"] if p else np.nan)
        pos = x - 0.4 + width * (k + 0.5)
        colour = COLORS.get(agent, "#8250df")
        ax.bar(pos, sr, width * 0.92, yerr=[lo, hi], capsize=2, color=colour,
               label=DISPLAY.get(agent, agent), error_kw={"elinewidth": 0.8})
        ax.scatter(pos, paper, marker="_", s=260, color="black", linewidths=2, zorder=3,
                   label="paper" if k == 0 else None)
    ax.set_xticks(x, [s.replace("cross-", "cross\n") for s in names], fontsize=8)
    ax.set_ylabel("test-class SR, L≥1 (%)")
    ax.set_ylim(0, 119)  # headroom for the legend above the 100% bars
    ax.set_yticks(range(0, 101, 20))
    ax.set_title("Success rate on unseen (test) classes: ours (bars, 95% CI) and the paper's (black)")
    ax.grid(axis="y", alpha=0.3)
    if names:  # a results folder of no registered suite gives an empty plot
        ax.legend(fontsize=8, ncol=len(agents) + 1, loc="upper left")
    return save_png(fig, path)


def provenance_table(results: dict[str, dict]) -> str:
    """Per agent of one suite: its episodes per group, the command and the machine."""
    rows = []
    for label in agent_order(results):
        m = results[label]
        n = " + ".join(str(m[g]["L>=1"]["n"]) for g in GROUP_TITLES if g in m)
        mach = m.get("machine", {})
        where = f"{mach.get('processor', '?')}, {mach.get('cpu_count', '?')} cores"
        rows.append([DISPLAY.get(label, label), n, f"`{m.get('command', '?')}`", where])
    return markdown_table(["row", "episodes", "command", "machine"], rows)


def other_set_sections(runs: list[Run], suites: dict) -> list[str]:
    """A section per test set other than the canonical one: per suite its table beside the
    canonical rooms and the commands of its rows."""
    canonical = shipped_results(runs)
    parts = []
    for test_set in set_names(runs):
        if test_set == CANONICAL:
            continue
        results = shipped_results(runs, test_set)
        names = _suite_order(results, suites)
        if not names:
            continue
        parts += [f"## Test set `{test_set}`", "",
                  f"The shipped agents on the `{test_set}` rooms beside the canonical test rooms: "
                  "SR and SPL in percent, each with its room-level bootstrap 95% interval (rooms "
                  "resampled, then episodes within them). " + widening_sentence(results), ""]
        for name in names:
            here = canonical.get(name, {})
            parts += [f"### {name} — {suites[name].title}", "",
                      (f"Test-class group: {_size(results[name])} on `{test_set}`, "
                       f"{_size(here) if here else 'none'} on the canonical rooms."), "",
                      other_set_table(here, results[name], test_set), "",
                      provenance_table(results[name]), ""]
    return parts


def per_class_sections(runs: list[Run], suites: dict) -> list[str]:
    """SR / SPL per test-class target and agent, per suite, on `PER_CLASS_TEST_SET` where the
    suite has results there, else on the canonical rooms; [] without per-class numbers."""
    by_set = {t: shipped_results(runs, t) for t in (CANONICAL, PER_CLASS_TEST_SET)}
    parts = []
    for name in _suite_order({r.suite for r in runs}, suites):
        test_set = PER_CLASS_TEST_SET if name in by_set[PER_CLASS_TEST_SET] else CANONICAL
        table = per_class_table(by_set[test_set].get(name, {}))
        if table:
            parts += [f"### {name} (`{test_set}` rooms)", "", table, ""]
    if not parts:
        return []
    return ["## Per target class", "",
            ("SR / SPL in percent (L≥1) of each test-class target, per agent; the episodes "
             "column counts that target's episodes."), ""] + parts


# --- the scaling curve -------------------------------------------------------------------------------

SCALING_SUITE = "zs-18-4"
REFERENCE_AGENTS = ("spin", "approach", "frontier")  # flat lines: they are trained on nothing


def train_rooms_per_type(scene_set: str | None) -> int:
    """Training rooms per room type of a scene set's train split (None: the canonical 20)."""
    from cirn_mj.spec.taxonomy import ROOM_TYPES
    from cirn_mj.world.scene_sets import load_scene_set

    return load_scene_set(scene_set or CANONICAL).count("train", ROOM_TYPES[0])


def scaling_points(runs: list[Run], suite: str = SCALING_SUITE) -> dict[str, dict[tuple[int, int], list[dict]]]:
    """agent -> (training rooms per room type, training budget in episodes) -> the metrics of
    each seed, on the largest test set the runs were evaluated on (`test-400` when there)."""
    sets = set_names([r for r in runs if r.suite == suite])
    test_set = next((n for n in sets if n != CANONICAL), CANONICAL)
    points: dict[str, dict[tuple[int, int], list[dict]]] = {}
    for run in runs:
        if run.suite == suite and run.test_set == test_set and run.agent not in REFERENCE_AGENTS:
            if run.training_seed is None:
                continue
            point = (train_rooms_per_type(run.training_scene_set), run.training_budget)
            points.setdefault(run.agent, {}).setdefault(point, []).append(run.metrics)
    return points


def has_scaling(runs: list[Run]) -> bool:
    """Whether any learned agent was trained on more than one number of rooms or budget."""
    return any(len(by_point) > 1 for by_point in scaling_points(runs).values())


def _episodes(n: int) -> str:
    """900k, 2.7M."""
    return f"{n / 1e6:g}M" if n >= 1_000_000 else f"{n / 1e3:g}k"


def scaling_table(runs: list[Run]) -> str:
    points = scaling_points(runs)
    head = ["model", "train rooms per room type", "budget (episodes)", "seeds"]
    head += [f"{GROUP_TITLES[g]} {k}" for g in GROUP_TITLES for k in ("SR", "SPL")]
    rows = []
    for agent in agent_order(points):
        for rooms, budget in sorted(points[agent], key=lambda p: (p[1], p[0])):
            ms = sorted(points[agent][(rooms, budget)], key=lambda m: m["training_seed"])
            cells = [_mean_std([m.get(g, {}).get("L>=1", {}).get(k) for m in ms])
                     for g in GROUP_TITLES for k in ("SR", "SPL")]
            seeds = ", ".join(str(m["training_seed"]) for m in ms)
            rows.append([DISPLAY.get(agent, agent), f"{rooms:,}", _episodes(budget), seeds] + cells)
    return markdown_table(head, rows)


def _mean_std(each: list) -> str:
    """'mean ± std' (std with n - 1) of the values that are not None, then, where there are
    several, each value in parentheses in the given order ('–' for a missing one)."""
    import numpy as np

    values = [v for v in each if v is not None]
    if not values:
        return "–"
    if len(each) == 1:
        return f"{values[0]:.1f}"
    text = f"{np.mean(values):.1f}" + (f" ± {np.std(values, ddof=1):.1f}" if len(values) > 1 else "")
    return text + " (" + " / ".join("–" if v is None else f"{v:.1f}" for v in each) + ")"


def scaling_plot(runs: list[Run], path: Path) -> Path:
    """SR and SPL (test and train classes, L>=1) against training rooms per room type, log
    axis, the seeds' mean with their min-max at the paper's budget; runs trained longer as
    stars (mean and min-max); the heuristic agents as flat references."""
    import numpy as np

    from cirn_mj.core.plots import figure, save_png, success_axes

    points = scaling_points(runs)
    fig, axes = figure(11, 4, ncols=2)
    xs_all = sorted({rooms for by in points.values() for rooms, _ in by})
    for ax, key in zip(axes, ("SR", "SPL")):
        for agent in agent_order(points):
            for group, style in (("test_class", "-"), ("train_class", "--")):
                by_point = {p: [m[group]["L>=1"][key] for m in ms if group in m] for p, ms in points[agent].items()}
                paper = sorted(p for p in by_point if p[1] == PAPER_EPISODES)
                xs = [rooms for rooms, _ in paper]
                vals = [by_point[p] for p in paper]
                ax.plot(xs, [np.mean(v) for v in vals], style, marker="o", color=COLORS.get(agent),
                        label=f"{DISPLAY.get(agent, agent)}, {GROUP_TITLES[group]}")
                ax.fill_between(xs, [min(v) for v in vals], [max(v) for v in vals],
                                color=COLORS.get(agent), alpha=0.15, linewidth=0)
                labelled = set()  # one legend entry per budget, however many points have it
                for rooms, budget in sorted(p for p in by_point if p[1] != PAPER_EPISODES):
                    v = by_point[(rooms, budget)]
                    ax.errorbar([rooms], [np.mean(v)], yerr=[[np.mean(v) - min(v)], [max(v) - np.mean(v)]],
                                marker="*", markersize=11, linestyle="none", color=COLORS.get(agent),
                                markerfacecolor="white" if group == "train_class" else COLORS.get(agent),
                                label=None if budget in labelled else
                                f"{DISPLAY.get(agent, agent)}, {GROUP_TITLES[group]}, {_episodes(budget)} episodes")
                    labelled.add(budget)
        for agent in REFERENCE_AGENTS:
            m = next((r.metrics for r in runs if r.agent == agent and r.suite == SCALING_SUITE
                      and r.test_set == next((n for n in set_names(runs) if n != CANONICAL), CANONICAL)),
                     None)
            if m is not None:
                ax.axhline(m["test_class"]["L>=1"][key], color=COLORS.get(agent), linestyle=":",
                           label=f"{DISPLAY.get(agent, agent)}, test class")
        ax.set_xscale("log")
        ax.set_xticks(xs_all, [f"{x:,}" for x in xs_all])
        ax.minorticks_off()
        success_axes(ax, f"{SCALING_SUITE}, {key} (seeds' mean; band: min–max)", f"{key} at L≥1 (%)",
                     "training rooms per room type")
    # Below both plots, where it hides no point (inside, it covered SSNet's low test-class SR).
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=4, frameon=False)
    fig.tight_layout(rect=(0, 0.07 + 0.035 * math.ceil(len(labels) / 4), 1, 1))
    return save_png(fig, path, tight=False)


def write_report(results_dir: str | Path, out: str | Path = "eval/REPORT.md",
                 notes: str | Path | None = None) -> tuple[Path, Path]:
    """`REPORT.md` (every suite's table, the command and machine of each row, then the
    notes file's text: where and why the numbers differ from the paper's; then, where the
    results hold them, other test sets, per-class numbers and the spread over training
    seeds) and, beside it, `results.png`."""
    preface = ""
    if notes is not None:
        if not Path(notes).is_file():
            raise CirnError(f"notes file {str(notes)!r} does not exist")
        preface = Path(notes).read_text()

    runs = load_runs(results_dir)
    results = shipped_results(runs)
    suites = suites_of({r.suite for r in runs})
    ordered = _suite_order(results, suites)
    out = Path(out)
    png = out.with_name("results.png")
    parts = ["# cirn-mj results", "",
             f"Written by `cirn-mj report {results_dir}` from the `metrics.json` files there.", "",
             f"![Test-class SR per suite and agent, beside the paper's]({png.name})", ""]
    parts += ["Test-class SR (%) at L≥1, the paper's in parentheses; the last column is CIRN on "
              "the training classes of the same test scenes.", "",
              summary_table(results, suites), ""]
    widening = widening_paragraph({n: results[n] for n in ordered})
    if widening:
        parts += [widening, ""]
    if preface:
        parts += [preface.strip(), ""]
    for name in ordered:
        suite = suites[name]
        table = f"Table {suite.table}" if suite.table else "no paper table"
        rooms = any("SR_ci_rooms" in m.get(g, {}).get("L>=1", {})
                    for m in results[name].values() for g in GROUP_TITLES)
        parts += [f"## {name} — {suite.title} (the paper's {table})", "",
                  "SR and SPL in percent; SR with its bootstrap 95% interval"
                  + (" over episodes and, after `rooms`, over rooms" if rooms else "")
                  + ". `ours` rows come from the committed episodes of this suite.", "",
                  suite_table(suite, results[name]), "",
                  provenance_table(results[name]), ""]
    parts += other_set_sections(runs, suites)
    parts += per_class_sections(runs, suites)
    seeds = seeds_table(runs, suites)
    if seeds:
        parts += ["## Training seeds", "",
                  ("Learned agents evaluated from checkpoints of several training runs: mean ± "
                   "standard deviation (n − 1) over the seeds of SR and SPL in percent at L≥1, "
                   "then each seed's figure in parentheses, in the order of the seeds column: the "
                   "shipped seed (the run the tables above show) first."), "",
                  seeds, ""]
    if has_scaling(runs):
        scaling = scaling_plot(runs, out.with_name("scaling.png"))
        parts += ["## Scaling: more training rooms", "",
                  (f"CIRN and SSNet trained on {SCALING_SUITE} with more training rooms per room type "
                   "(the canonical 20 and the train splits of `procedural-1k` and `procedural-10k`, "
                   "selection on each set's val rooms, the paper's 900k-episode budget, and where "
                   "a budget column says so a longer one), evaluated on the same test rooms: "
                   "mean ± std over seeds at L≥1, then each seed's figure in the order of the "
                   "seeds column."), "",
                  scaling_table(runs), "", f"![SR and SPL against training rooms]({scaling.name})", ""]
    from cirn_mj.eval.robustness import load_summaries, robustness_plot, robustness_section

    summaries = load_summaries(results_dir)
    if summaries:
        robustness = robustness_plot(summaries, out.with_name("robustness.png"))
        parts += robustness_section(summaries, robustness.name)
    atomic_write(out, ("\n".join(parts).rstrip() + "\n").encode())
    results_plot({n: results[n] for n in ordered}, {n: suites[n] for n in ordered}, png)
    return out, png
