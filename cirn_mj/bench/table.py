"""`cirn-mj bench table`: the table of current bench figures in `docs/performance.md`, made from
the benches' saved JSON results.

A bench run with `--save DIR` (`cirn-mj bench env --json --save docs/bench`) writes one record,
`DIR/<bench>.json`, beside printing its result:

    {"bench": "env", "command": "cirn-mj bench env --json", "date": "2026-12-23T23:50:12+00:00",
     "seconds": 95.2, "load_average": {"before": [..], "after": [..]},
     "machine": {...provenance.machine()...}, "result": {...what the bench printed...}}

`bench`, `date`, `machine` and `result` are required; `machine` is `provenance.machine()`'s
object, or a sentence for a figure measured before the benches saved records. A record may
carry `reused` (a sentence: why this figure was not measured again, and where it was stated)
and `note`. `write_table` renders every record of a folder into the part of the document
between `START` and `END` and leaves the rest (the hand-written text and its History section)
as it was; the document is replaced in one rename, so a bad record leaves it untouched.
"""

from __future__ import annotations

import json
import os
from datetime import datetime, timezone
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.provenance import machine

START = "<!-- bench-table:start -->"
END = "<!-- bench-table:end -->"
# The keys a record must have, and the JSON types each may hold.
FIELDS = {"bench": (str,), "date": (str,), "machine": (dict, str), "result": (dict,)}
JSON_NAMES = {str: "a string", dict: "an object"}
# A 1-minute load average above this share of the cores means the bench shared them.
BUSY_LOAD_PER_CORE = 0.5

NEW_DOC = f"""# Performance

The current figures of the speed benchmarks (`cirn-mj bench ...`), made by `cirn-mj bench table`
from the records in `docs/bench/`.

{START}
{END}

## History
"""


def load_average() -> list[float] | None:
    """The machine's 1, 5 and 15-minute load averages, where the system reports them."""
    return [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None


def make_record(bench: str, command: str, result: dict, started: datetime, seconds: float,
                load_before: list[float] | None, load_after: list[float] | None) -> dict:
    """The record of one bench run: its result, with when, how long, on what and under what load."""
    return {"bench": bench, "command": command, "date": started.astimezone(timezone.utc).isoformat(timespec="seconds"),
            "seconds": round(seconds, 1), "load_average": {"before": load_before, "after": load_after},
            "machine": result.get("machine") or machine(), "result": result}


def save_record(folder: str | Path, record: dict) -> Path:
    """Write `record` to `folder/<bench>.json` (replacing the bench's earlier record)."""
    return atomic_write(Path(folder) / f"{record['bench']}.json",
                        (json.dumps(record, indent=1) + "\n").encode())


def _check(path: Path, record) -> dict:
    """`record` read from `path`, or one sentence saying what is wrong with it."""
    if not isinstance(record, dict):
        raise CirnError(f"{path}: a bench record must be a JSON object, got {type(record).__name__}")
    for key, types in FIELDS.items():
        if not isinstance(record.get(key), types):
            got = type(record[key]).__name__ if key in record else "nothing"
            raise CirnError(f"{path}: a bench record needs {key!r} as "
                            f"{' or '.join(JSON_NAMES[t] for t in types)}, got {got}")
    try:
        datetime.fromisoformat(record["date"])
    except ValueError:
        raise CirnError(f"{path}: 'date' must be an ISO date such as 2026-12-23 or "
                        f"2026-12-23T23:50:00+00:00, got {record['date']!r}") from None
    return record


def load_records(folder: str | Path) -> list[tuple[Path, dict]]:
    """Every record in `folder` (`*.json`), each checked, ordered by bench."""
    folder = Path(folder)
    paths = sorted(folder.glob("*.json")) if folder.is_dir() else []
    if not paths:
        raise CirnError(f"no bench records (*.json) in {folder}; make one with "
                        f"`cirn-mj bench WHAT --json --save {folder}`")
    records = []
    for path in paths:
        try:
            record = json.loads(path.read_text())
        except (UnicodeDecodeError, json.JSONDecodeError) as error:
            raise CirnError(f"{path} is not valid JSON ({error})") from None
        records.append((path, _check(path, record)))
    # By bench, the figures measured now before those reused from earlier notes.
    return sorted(records, key=lambda pr: (pr[1]["bench"], bool(pr[1].get("reused")), pr[0].name))


def _when(date: str) -> str:
    moment = datetime.fromisoformat(date)
    if "T" not in date:
        return moment.strftime("%Y-%m-%d")
    return moment.astimezone(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def describe_machine(m: dict | str) -> str:
    """A short line for `provenance.machine()`'s object (or the sentence given instead)."""
    if isinstance(m, str):
        return m
    parts = [f"{m.get('cpu_count', '?')}-core {m.get('processor') or '?'}"]
    if m.get("gl_renderer") or m.get("gl_backend"):
        parts.append(str(m.get("gl_renderer") or f"MUJOCO_GL={m['gl_backend']}"))
    parts += [f"{name} {m[name]}" for name in ("mujoco", "numpy", "torch") if m.get(name)]
    return ", ".join(parts)


def _load(record: dict, cores) -> str:
    """The load the bench ran under, as the caveat column says it."""
    load = record.get("load_average") or {}
    before, after = load.get("before"), load.get("after")
    if not before:
        return "not recorded"
    text = f"{before[0]:.1f}" + (f" → {after[0]:.1f}" if after else "")
    busy = isinstance(cores, int) and max(before[0], (after or before)[0]) > BUSY_LOAD_PER_CORE * cores
    return text + (" (shared)" if busy else " (idle)")


def _value(value) -> str:
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        return f"{value:,.0f}" if abs(value) >= 100 else f"{value:.3g}"
    return str(value).replace("|", "\\|").replace("\n", " ")


def figures(result: dict, prefix: str = "") -> list[tuple[str, str]]:
    """The result's scalar fields, nested objects flattened as `outer.inner`; lists (per-scene
    rows) and the machine are left out: they are in the record, not the table."""
    rows = []
    for key, value in result.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            if name != "machine":
                rows += figures(value, f"{name}.")
        elif not isinstance(value, list):
            rows.append((name, _value(value)))
    return rows


def render_block(records: list[tuple[Path, dict]], folder: str | Path) -> str:
    """The generated part of the document, markers included."""
    lines = [START, "",
             f"Made by `cirn-mj bench table` from the records in `{Path(folder).as_posix()}/` "
             "(one a bench, written by `cirn-mj bench WHAT --json --save "
             f"{Path(folder).as_posix()}`); edit those, not this part.", "",
             "Caveat: load is the machine's 1-minute load average before → after the run (a "
             "moving average: it carries the minute before, and the bench's own processes); "
             "'shared' means it was above half a load per core, so other work may have run on "
             "the cores beside the bench and its rates may be lower than on an idle machine. "
             "Figures marked 'reused' were not measured again; the record says why and when "
             "they were.", "",
             "| bench | measured | machine | load | command |", "|---|---|---|---|---|"]
    for _, r in records:
        when = _when(str(r["date"])) + (" (reused)" if r.get("reused") else "")
        cores = r["machine"].get("cpu_count") if isinstance(r["machine"], dict) else None
        lines.append(f"| {r['bench']} | {when} | {_value(describe_machine(r['machine']))} | "
                     f"{_load(r, cores)} | `{r.get('command', 'n/a')}` |")
    for path, r in records:
        lines += ["", f"### {r['bench']} (`{path.name}`)", ""]
        for key in ("reused", "note"):
            if r.get(key):
                lines += [f"{key.capitalize()}: {r[key]}", ""]
        lines += ["| figure | value |", "|---|---|"]
        lines += [f"| `{name}` | {value} |" for name, value in figures(r["result"])]
    return "\n".join(lines + ["", END])


def splice(text: str, block: str, doc: str | Path) -> str:
    """`text` with its part between the markers replaced by `block` (markers included)."""
    starts, ends = text.count(START), text.count(END)
    if starts != 1 or ends != 1 or text.index(START) > text.index(END):
        raise CirnError(f"{doc} needs exactly one {START} line followed by one {END} line "
                        f"around the generated table; found {starts} start and {ends} end markers")
    head, rest = text.split(START, 1)
    return head + block + rest.split(END, 1)[1]


def write_table(folder: str | Path = "docs/bench", doc: str | Path = "docs/performance.md") -> Path:
    """Rewrite the generated part of `doc` from the records in `folder` (a new `doc` gets a
    title and an empty History section); every record is checked before anything is written."""
    doc = Path(doc)
    block = render_block(load_records(folder), folder)
    text = doc.read_text() if doc.exists() else NEW_DOC
    return atomic_write(doc, splice(text, block, doc).encode())
