"""Tables in the layout of the paper's Tables 1-5, our numbers beside the paper's, and a plot.

`suite_table` is one suite's table (markdown): per agent a row of ours (SR and SPL at L>=1
and L>=5, for the test classes and the train classes, with bootstrap 95% intervals for SR)
and, where the paper reports that agent, a row of the paper's. `write_report` gathers every
`metrics.json` under a results folder into `REPORT.md` and `results.png`.
"""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.errors import CirnError
from cirn_mj.files import atomic_write

AGENT_ORDER = ("random", "ssnet", "cirn", "oracle")
DISPLAY = {"random": "random", "ssnet": "SSNet", "cirn": "CIRN", "oracle": "oracle (privileged)"}
GROUP_TITLES = {"test_class": "test class", "train_class": "train class"}
BUCKETS = ("L>=1", "L>=5")


def _cell(metrics: dict | None, group: str, bucket: str, ci: bool) -> list[str]:
    if not metrics or group not in metrics:
        return ["–", "–"]
    m = metrics[group][bucket]
    sr = f"{m['SR']:.1f}"
    if ci:
        sr += f" ({m['SR_ci'][0]:.0f}–{m['SR_ci'][1]:.0f})"
    return [sr, f"{m['SPL']:.1f}"]


def _paper_cell(paper: dict | None, group: str, bucket: str) -> list[str]:
    if not paper or group not in paper:
        return ["–", "–"]
    m = paper[group][bucket]
    return [_as_printed(m["SR"]), _as_printed(m["SPL"])]


def _as_printed(value: float) -> str:
    """A paper number with the decimals the paper gave (at least one): 1 -> 1.0, 0.68 -> 0.68."""
    text = f"{value:g}"
    return text if "." in text else f"{value:.1f}"


def _order(labels) -> list[str]:
    known = [a for a in AGENT_ORDER if a in labels]
    return known + sorted(a for a in labels if a not in AGENT_ORDER)


def suite_table(suite, results: dict[str, dict], ci: bool = True) -> str:
    """Markdown table of one suite: `results` maps agent labels to their metrics records."""
    groups = [g for g in GROUP_TITLES if any(g in m for m in results.values())] or list(GROUP_TITLES)
    head = ["model", "source"]
    sub = ["", ""]
    for g in groups:
        for b in BUCKETS:
            head += [f"{GROUP_TITLES[g]} {b.replace('>=', '≥')} SR", "SPL"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    del sub
    labels = _order(set(results) | set(suite.paper))
    for label in labels:
        name = DISPLAY.get(label, label)
        if label in results:
            row = [name, "ours"]
            for g in groups:
                for b in BUCKETS:
                    row += _cell(results[label], g, b, ci)
            lines.append("| " + " | ".join(row) + " |")
        if label in suite.paper:
            row = [name if label not in results else "", "paper"]
            for g in groups:
                for b in BUCKETS:
                    row += _paper_cell(suite.paper[label], g, b)
            lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def summary_table(results: dict[str, dict[str, dict]], suites: dict) -> str:
    """One row per suite: each agent's test-class SR at L>=1 with the paper's in parentheses,
    and CIRN's train-class SR (the zero-shot gap) -- the README's results table."""
    names = sorted((s for s in suites if s in results), key=lambda n: suites[n].paper_order)
    agents = _order({a for s in names for a in results[s]})

    def cell(suite, agent: str, group: str) -> str:
        m = results[suite.name].get(agent, {}).get(group, {}).get("L>=1")
        p = suite.paper.get(agent, {}).get(group, {}).get("L>=1")
        if m is None:
            return "–"
        return f"{m['SR']:.1f}" + (f" ({_as_printed(p['SR'])})" if p else "")

    head = ["suite", "paper table"] + [DISPLAY.get(a, a) for a in agents]
    with_train = "cirn" in agents
    if with_train:
        head.append("CIRN, train classes")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name in names:
        suite = suites[name]
        row = [f"`{name}`", str(suite.table or "–")] + [cell(suite, a, "test_class") for a in agents]
        if with_train:
            row.append(cell(suite, "cirn", "train_class"))
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def summary_of(results_dir: str | Path) -> str:
    """`summary_table` of the results under a folder."""
    results = load_results(results_dir)
    return summary_table(results, suites_of(results))


def load_results(results_dir: str | Path) -> dict[str, dict[str, dict]]:
    """suite -> agent label -> metrics, from `<dir>/<suite>/<agent>/metrics.json`."""
    root = Path(results_dir)
    if not root.is_dir():
        raise CirnError(f"results folder {str(root)!r} does not exist; run `cirn-mj eval` or "
                        "`cirn-mj benchmark` first")
    out: dict[str, dict[str, dict]] = {}
    for path in sorted(root.glob("*/*/metrics.json")):
        try:
            metrics = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as error:
            raise CirnError(f"cannot read {str(path)!r}: {error}") from None
        out.setdefault(path.parent.parent.name, {})[path.parent.name] = metrics
    if not out:
        raise CirnError(f"no results (*/*/metrics.json) in {str(root)!r}")
    return out


def suites_of(results: dict[str, dict[str, dict]]) -> dict:
    """The suite records of a results folder's suite names (folders of no suite are skipped)."""
    from cirn_mj.tasks import load_suite

    suites = {}
    for name in results:
        try:
            suites[name] = load_suite(name)
        except CirnError:
            continue  # a folder that is not a suite's
    return suites


def results_plot(results: dict[str, dict[str, dict]], suites: dict, path: Path) -> Path:
    """SR (L>=1, test classes) with 95% intervals per suite and agent, the paper's beside."""
    import numpy as np

    from cirn_mj.plots import figure, save_png

    names = [s for s in suites if s in results]
    agents = _order({a for s in names for a in results[s]})
    colours = {"random": "#9aa5b1", "ssnet": "#e3a008", "cirn": "#1f6feb", "oracle": "#2da44e"}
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
        colour = colours.get(agent, "#8250df")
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


def write_report(results_dir: str | Path, out: str | Path = "eval/REPORT.md",
                 notes: str | Path | None = None) -> tuple[Path, Path]:
    """`REPORT.md` (every suite's table, the command and machine of each row, then the
    notes file's text: where and why the numbers differ from the paper's) and, beside it,
    `results.png`."""
    preface = ""
    if notes is not None:
        if not Path(notes).is_file():
            raise CirnError(f"notes file {str(notes)!r} does not exist")
        preface = Path(notes).read_text()

    results = load_results(results_dir)
    suites = suites_of(results)
    ordered = sorted(suites, key=lambda n: suites[n].paper_order)
    out = Path(out)
    png = out.with_name("results.png")
    parts = ["# cirn-mj results", "",
             f"Written by `cirn-mj report {results_dir}` from the `metrics.json` files there.", "",
             f"![Test-class SR per suite and agent, beside the paper's]({png.name})", ""]
    parts += ["Test-class SR (%) at L≥1, the paper's in parentheses; the last column is CIRN on "
              "the training classes of the same test scenes.", "",
              summary_table(results, suites), ""]
    if preface:
        parts += [preface.strip(), ""]
    for name in ordered:
        suite = suites[name]
        table = f"Table {suite.table}" if suite.table else "no paper table"
        parts += [f"## {name} — {suite.title} (the paper's {table})", "",
                  "SR and SPL in percent; SR with its bootstrap 95% interval. `ours` rows come "
                  "from the committed episodes of this suite.", "",
                  suite_table(suite, results[name]), ""]
        parts += ["| row | episodes | command | machine |", "|---|---|---|---|"]
        for label in _order(results[name]):
            m = results[name][label]
            n = " + ".join(str(m[g]["L>=1"]["n"]) for g in GROUP_TITLES if g in m)
            mach = m.get("machine", {})
            where = f"{mach.get('processor', '?')}, {mach.get('cpu_count', '?')} cores"
            parts.append(f"| {DISPLAY.get(label, label)} | {n} | `{m.get('command', '?')}` | {where} |")
        parts.append("")
    atomic_write(out, ("\n".join(parts).rstrip() + "\n").encode())
    results_plot({n: results[n] for n in ordered}, {n: suites[n] for n in ordered}, png)
    return out, png
