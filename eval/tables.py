"""The markdown tables of results: one suite's table in the layout of the paper's Tables 1-5
(`suite_table`: per agent a row of ours, SR with bootstrap 95% intervals over episodes and,
where the metrics hold one, over rooms, and SPL, at L>=1 and L>=5 for the test and train
classes, beside the paper's row where it reports that agent) and the README's summary
(`summary_table`), with the agents' order, names and colours every table and plot shares.
`cirn-mj eval` prints a suite's table as soon as its run ends; `cirn_mj.eval.report` gathers
them into REPORT.md."""

from __future__ import annotations

AGENT_ORDER = ("random", "spin", "approach", "frontier", "ssnet", "cirn", "oracle")
DISPLAY = {"random": "random", "spin": "spin (heuristic)", "approach": "approach (heuristic)",
           "frontier": "frontier (mapping, pixels)", "ssnet": "SSNet", "cirn": "CIRN",
           "oracle": "oracle (privileged)"}
GROUP_TITLES = {"test_class": "test class", "train_class": "train class"}
COLORS = {"random": "#9aa5b1", "spin": "#c9b79c", "approach": "#bf8700", "frontier": "#8250df",
          "ssnet": "#e3a008", "cirn": "#1f6feb", "oracle": "#2da44e"}  # one colour per agent in every plot
BUCKETS = ("L>=1", "L>=5")


def interval_text(ci) -> str:
    return f"{ci[0]:.0f}–{ci[1]:.0f}"


def metric_cells(metrics: dict | None, group: str, bucket: str, ci: bool) -> list[str]:
    if not metrics or group not in metrics:
        return ["–", "–"]
    m = metrics[group][bucket]
    sr = f"{m['SR']:.1f}"
    if ci:
        rooms = f"; rooms {interval_text(m['SR_ci_rooms'])}" if "SR_ci_rooms" in m else ""
        sr += f" ({interval_text(m['SR_ci'])}{rooms})"
    return [sr, f"{m['SPL']:.1f}"]


def paper_cells(paper: dict | None, group: str, bucket: str) -> list[str]:
    if not paper or group not in paper:
        return ["–", "–"]
    m = paper[group][bucket]
    return [as_printed(m["SR"]), as_printed(m["SPL"])]


def as_printed(value: float) -> str:
    """A paper number with the decimals the paper gave (at least one): 1 -> 1.0, 0.68 -> 0.68."""
    text = f"{value:g}"
    return text if "." in text else f"{value:.1f}"


def agent_order(labels) -> list[str]:
    known = [a for a in AGENT_ORDER if a in labels]
    return known + sorted(a for a in labels if a not in AGENT_ORDER)


def markdown_table(head: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows])


def suite_table(suite, results: dict[str, dict], ci: bool = True) -> str:
    """Markdown table of one suite: `results` maps agent labels to their metrics records."""
    groups = [g for g in GROUP_TITLES if any(g in m for m in results.values())] or list(GROUP_TITLES)
    head = ["model", "source"]
    for g in groups:
        for b in BUCKETS:
            head += [f"{GROUP_TITLES[g]} {b.replace('>=', '≥')} SR", "SPL"]
    rows = []
    for label in agent_order(set(results) | set(suite.paper)):
        name = DISPLAY.get(label, label)
        if label in results:
            row = [name, "ours"]
            for g in groups:
                for b in BUCKETS:
                    row += metric_cells(results[label], g, b, ci)
            rows.append(row)
        if label in suite.paper:
            row = [name if label not in results else "", "paper"]
            for g in groups:
                for b in BUCKETS:
                    row += paper_cells(suite.paper[label], g, b)
            rows.append(row)
    return markdown_table(head, rows)


def summary_table(results: dict[str, dict[str, dict]], suites: dict) -> str:
    """One row per suite: each agent's test-class SR at L>=1 with the paper's in parentheses,
    and CIRN's train-class SR (the zero-shot gap) -- the README's results table."""
    names = sorted((s for s in suites if s in results), key=lambda n: suites[n].paper_order)
    agents = agent_order({a for s in names for a in results[s]})

    def cell(suite, agent: str, group: str) -> str:
        m = results[suite.name].get(agent, {}).get(group, {}).get("L>=1")
        p = suite.paper.get(agent, {}).get(group, {}).get("L>=1")
        if m is None:
            return "–"
        return f"{m['SR']:.1f}" + (f" ({as_printed(p['SR'])})" if p else "")

    head = ["suite", "paper table"] + [DISPLAY.get(a, a) for a in agents]
    with_train = "cirn" in agents
    if with_train:
        head.append("CIRN, train classes")
    rows = []
    for name in names:
        suite = suites[name]
        row = [f"`{name}`", str(suite.table or "–")] + [cell(suite, a, "test_class") for a in agents]
        if with_train:
            row.append(cell(suite, "cirn", "train_class"))
        rows.append(row)
    return markdown_table(head, rows)
