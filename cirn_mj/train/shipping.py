"""Shipping a training run's kept checkpoint, and the table of the shipped checkpoints.

`ship(run)` writes a run's `best.pt` as the checkpoint agents load by default: float16 weights
in `agents/checkpoints/<agent>-<suite>.pt` (its val SR measured again from exactly those
weights, under the perception it was trained with) and the run's learning curve in
`eval/curves/<agent>-<suite>.png`. A run trained under noisy perception ships beside it as
`<agent>-<suite>-noisy<S>.pt` (the robustness track's noise-aware model), not loaded by default. Those are the
folders of the source checkout when cirn-mj runs from one (`pip install -e .`: `pyproject.toml`
beside `cirn_mj/` and `agents/checkpoints/`). An installed package has no checkout to write
into, and its `agents/checkpoints/` lies in site-packages, so there the files go to the data
folder instead (`$CIRN_MJ_CACHE`, by default `~/.cache/cirn-mj`: `checkpoints/` and `curves/`),
and `shipped_message` says so.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from cirn_mj.agents.learned import CHECKPOINTS_DIR, half_weights, read_checkpoint, save_checkpoint
from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.core.paths import checkout_root


def ship_folders() -> tuple[Path, Path, bool]:
    """Where `ship` writes by default: (checkpoints, curves, whether that is the data folder
    rather than the checkout)."""
    root = checkout_root()
    if root is not None:
        return CHECKPOINTS_DIR, root / "eval" / "curves", False
    from cirn_mj.core.paths import cache_dir

    return cache_dir() / "checkpoints", cache_dir() / "curves", True


def seeds_folder() -> Path:
    """Where runs' checkpoints go: `seeds/` beside the shipped checkpoints."""
    return ship_folders()[0] / "seeds"


def seed_checkpoint(name: str, folder: Path | None = None) -> Path:
    """Where run `name`'s seed checkpoint is (or goes): `<name>.pt` in `folder` (default:
    `seeds_folder()`)."""
    return (folder or seeds_folder()) / f"{name}.pt"


def trained_perception(record: dict) -> str:
    """The perception model a checkpoint record was trained under ("gt" for the 12 default ones)."""
    return (record["training"].get("config") or {}).get("perception", "gt")


def shipped_name(record: dict) -> str:
    """A checkpoint's shipped file name: `<agent>-<suite>.pt`, `-noisy<S>` before the suffix
    for a model trained under noisy perception."""
    perception = trained_perception(record)
    tag = "" if perception == "gt" else "-" + perception.replace(":", "")
    return f"{record['agent']}-{record['suite']}{tag}.pt"


def _val_sr(record: dict, suite, perception: str = "gt") -> float:
    """Val SR (L>=1) of a checkpoint record, acting with exactly its (float16) weights."""
    from cirn_mj.agents import make_agent
    from cirn_mj.eval.metrics import compute_metrics
    from cirn_mj.eval.runner import run_episodes, specs_for

    with tempfile.TemporaryDirectory() as tmp:
        probe = save_checkpoint(Path(tmp) / "probe.pt", record)
        agent = make_agent(record["agent"], checkpoint=probe, suite=suite)
        results = run_episodes(agent, specs_for(suite.episodes("val"), "val", suite.seed),
                               perception=perception)
    return compute_metrics(results)["L>=1"]["SR"]


def ship(run_dir: str | Path, checkpoints_dir: Path | None = None, curves_dir: Path | None = None) -> dict:
    """Write a run's kept checkpoint (`best.pt`) as the shipped one (see the module docstring);
    returns its training record with `path`, `curve` (None without a curve.png) and
    `data_folder` (True where the defaults fell back to the data folder)."""
    from cirn_mj.tasks import load_suite
    from cirn_mj.train.loop import read_config, read_log

    run_dir = Path(run_dir)
    best = read_checkpoint(run_dir / "best.pt")
    log = read_log(run_dir)
    suite = load_suite(best["suite"])
    default_checkpoints, default_curves, data_folder = ship_folders()
    info = {**best["training"], **run_totals(log, read_config(run_dir))}
    record = {"agent": best["agent"], "suite": suite.name, "network": best["network"],
              "weights": half_weights(best["weights"]), "training": info}
    perception = trained_perception(record)
    info["val_SR_float16"] = _val_sr(record, suite, perception)
    name = shipped_name(record).removesuffix(".pt")
    path = save_checkpoint(Path(checkpoints_dir or default_checkpoints) / f"{name}.pt", record)
    curves = Path(curves_dir or default_curves)
    curves.mkdir(parents=True, exist_ok=True)
    curve = None
    if (run_dir / "curve.png").is_file():
        curve = shutil.copyfile(run_dir / "curve.png", curves / f"{name}.png")
    return {"path": str(path), **info, "curve": str(curve) if curve else None,
            "data_folder": data_folder and checkpoints_dir is None}


def run_totals(log: list[dict], config: dict | None = None) -> dict:
    """The whole run's episodes and wall time from its val log (the kept checkpoint is
    earlier), as a checkpoint's training record holds them; with the run's final `config`
    (its `config.json`), also the budget it was trained to (`run_budget`: a run carried on
    to a larger budget keeps a checkpoint whose own config may state the smaller one)."""
    totals = {"run_episodes": log[-1]["episodes"], "run_wall_s": log[-1]["wall_s"]}
    if config is not None:
        totals["run_budget"] = config["episodes"]
    return totals



def shipped_message(shipped: dict) -> str:
    """What `cirn-mj train --ship` prints about a `ship` result: where the files went."""
    line = f"shipped {shipped['path']} (val SR {shipped['val_SR_float16']:.1f}% with float16 weights)"
    if not shipped.get("data_folder"):
        return line
    curve = f", its curve {shipped['curve']}" if shipped.get("curve") else ""
    return (f"{line}\ncirn-mj is not running from a source checkout, so nothing was written into "
            f"the installed package: the checkpoint is in the data folder ($CIRN_MJ_CACHE), "
            f"{shipped['path']}{curve}; agents do not load it by default, pass "
            f"--checkpoint {shipped['path']}")


def checkpoint_table(checkpoints_dir: Path | None = None, seeds: bool = False) -> str:
    """The shipped checkpoints as a markdown table (what the README shows); with `seeds`, the
    extra seeds' and scaling runs' checkpoints (`seeds/` beside them, written by `cirn-mj
    eval-runs`), one row per run, the run's totals read from its val log beside its curve
    where the checkpoint does not hold them."""
    import json

    from cirn_mj.tasks import all_suites

    folder = Path(checkpoints_dir or CHECKPOINTS_DIR) / ("seeds" if seeds else "")
    logs = ship_folders()[1] / "seeds"
    rows = [("| run " if seeds else "") + "| suite | agent | episodes trained (kept / run) | env steps (kept) | "
            "wall time (run) | machine | val SR at the kept checkpoint" + ("" if seeds else " (float16 as shipped)") + " |",
            "|---" * (8 if seeds else 7) + "|"]
    order = {s.name: k for k, s in enumerate(all_suites())}
    records = [read_checkpoint(p) for p in folder.glob("*.pt")]
    for r in sorted(records, key=lambda r: (order.get(r["suite"], len(order)), r["suite"], r["agent"],
                                            trained_perception(r),
                                            (r["training"].get("config") or {}).get("scene_set") or "",
                                            r["training"].get("run", ""))):
        t = r["training"]
        if "run_wall_s" not in t and (logs / f"{t.get('run')}.log.jsonl").is_file():
            log = [json.loads(x) for x in (logs / f"{t['run']}.log.jsonl").read_text().splitlines()]
            t = {**t, **run_totals(log)}
        perception = trained_perception(r)
        agent = r["agent"] if perception == "gt" else f"{r['agent']} (trained under {perception})"
        m = t.get("machine", {})
        threads = t.get("torch_threads", "?")
        threads = f"{threads} torch thread{'' if threads == 1 else 's'}"
        run = ""
        if seeds:
            rooms = (t.get("config") or {}).get("scene_set") or "canonical"
            shared = f", one run with {t['trained_with']}" if "trained_with" in t else ""
            run = f"| {t.get('run', '?')} ({rooms} rooms{shared}) "
        float16 = "" if seeds else f" ({t.get('val_SR_float16', float('nan')):.1f}%)"
        rows.append(f"{run}| {r['suite']} | {agent} | {t['episodes']:,} / {t.get('run_episodes', t['episodes']):,} "
                    f"| {t['env_steps'] / 1e6:.1f}M | {t.get('run_wall_s', t['wall_s']) / 60:.0f} min "
                    f"| {m.get('cpu_count', '?')}-core {m.get('processor', '?')}, {threads} "
                    f"| {t['val_SR']:.1f}%{float16} |")
    return "\n".join(rows)


def run_budget(training: dict) -> int | None:
    """The episodes a checkpoint's run was trained to, from its training record: `run_budget`
    where recorded (a run carried on to a larger budget may keep a checkpoint whose own config
    states the smaller one), else its config's `episodes`."""
    return training.get("run_budget", (training.get("config") or {}).get("episodes"))


def replace_table(path: Path, table: str) -> None:
    """Replace, in the markdown file `path`, the table whose header row is `table`'s (the
    lines from that row to the first line not starting with "|") by `table`."""
    if not path.is_file():
        raise CirnError(f"file {str(path)!r} does not exist")
    lines = path.read_text().split("\n")
    header = table.split("\n", 1)[0]
    if header not in lines:
        raise CirnError(f"{str(path)!r} holds no table with the header {header!r}; paste the table "
                        "there once, then it can be replaced")
    start = lines.index(header)
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    atomic_write(path, "\n".join(lines[:start] + table.split("\n") + lines[end:]).encode())
