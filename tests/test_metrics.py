"""Room-level (two-level) bootstrap intervals and per-class metrics on hand-made records, and
the report's additions (room intervals, another test set, per-class tables, training seeds)
on small fake `metrics.json` trees."""

from __future__ import annotations

import json
import re
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
from cirn_mj.core.errors import CirnError
from cirn_mj.eval.metrics import (
    bootstrap_ci,
    compute_metrics,
    per_class_metrics,
    room_bootstrap_ci,
    room_bootstrap_cis,
)
from cirn_mj.eval.report import load_results, load_runs, write_report
from cirn_mj.eval.tables import DISPLAY, agent_order

OLD_BUCKET_KEYS = {"SR", "SPL", "SR_ci", "SPL_ci", "n"}
NEW_BUCKET_KEYS = {"SR_ci_rooms", "SPL_ci_rooms", "rooms"}


def rec(scene, success, L=3, P=5, target="Toaster", d=0):
    return {"scene": scene, "target": target, "success": success, "L": L, "P": P, "distance_to_goal": d}


def rooms_of(successes_per_room: list[int], size: int, prefix: str = "room") -> list[dict]:
    """`size` episodes per room, the first `k` of room k's successes (L = 1..8 in turn)."""
    out = []
    for r, k in enumerate(successes_per_room):
        for i in range(size):
            L = 1 + (i % 8)
            out.append(rec(f"{prefix}_{r:02d}", i < k, L=L, P=L + i % 3 if i < k else 100,
                           target=("Toaster", "Laptop", "Pillow", "ToiletPaper")[i % 4], d=0 if i < k else 3))
    return out


def width(ci) -> float:
    return ci[1] - ci[0]


def span(ci) -> str:
    """An interval as the report prints it."""
    return f"{ci[0]:.0f}–{ci[1]:.0f}"


def arrays(rows):
    success = np.array([r["success"] for r in rows], dtype=float)
    return success, np.array([r["scene"] for r in rows])


# --- room-level intervals ---------------------------------------------------------------------------

def test_rooms_that_differ_give_a_much_wider_room_interval():
    success, rooms = arrays(rooms_of([20] * 10 + [0] * 10, size=20))
    episode, room = bootstrap_ci(success), room_bootstrap_ci(success, rooms)
    assert room[0] < 0.5 < room[1] and episode[0] < 0.5 < episode[1]
    # 20 rooms of SR 0 or 1: the room mean's sd is 0.5 / sqrt(20) = 0.11, the episode mean's 0.025
    assert width(room) > 3 * width(episode) and 0.3 < width(room) < 0.6


def test_rooms_alike_give_about_the_episode_interval():
    success, rooms = arrays(rooms_of([10] * 20, size=20))
    episode, room = bootstrap_ci(success), room_bootstrap_ci(success, rooms)
    assert 0.8 < width(room) / width(episode) < 1.25


def test_room_interval_is_seeded():
    rows = rooms_of([3, 15, 8, 20, 0, 11], size=20)
    success, rooms = arrays(rows)
    assert room_bootstrap_ci(success, rooms) == room_bootstrap_ci(success, rooms)
    assert compute_metrics(rows) == compute_metrics(rows)
    # the columns share their draws, and each gets what it would alone
    spl = success * 0.5
    both = room_bootstrap_cis([success, spl], rooms)
    assert both == [room_bootstrap_ci(success, rooms), room_bootstrap_ci(spl, rooms)]
    assert both[1] == pytest.approx([v * 0.5 for v in both[0]])


def test_a_single_room_resamples_its_episodes():
    success, rooms = arrays(rooms_of([6], size=20))
    ci = room_bootstrap_ci(success, rooms)
    episode = width(bootstrap_ci(success))
    assert ci[0] < 0.3 < ci[1] and 0.5 * episode < width(ci) < 2 * episode
    m = compute_metrics(rooms_of([6], size=20))
    assert m["L>=1"]["rooms"] == 1 and m["L>=1"]["SR_ci_rooms"][0] < 30.0 < m["L>=1"]["SR_ci_rooms"][1]
    assert room_bootstrap_ci(np.ones(5), ["a"] * 5) == [1.0, 1.0]
    assert room_bootstrap_ci(np.array([]), []) == [0.0, 0.0]


def test_room_bootstrap_is_fast_on_a_test_set_sized_case():
    rng = np.random.default_rng(3)
    sizes = rng.integers(5, 16, size=400)  # ~4,000 episodes in 400 rooms
    rooms = np.repeat([f"r{i}" for i in range(400)], sizes)
    success = (rng.random(len(rooms)) < 0.5).astype(float)
    started = time.process_time()  # CPU time: other processes on the machine do not count
    room_bootstrap_cis([success, success * rng.random(len(rooms))], rooms)
    assert time.process_time() - started < 2.5, "2,000 samples of SR and SPL take about 0.3 s"


# --- compute_metrics -----------------------------------------------------------------------------------

def test_metrics_keep_every_old_key_and_value():
    rows = rooms_of([3, 15, 8, 20, 0, 11], size=20)
    m = compute_metrics(rows)
    success = np.array([r["success"] for r in rows], dtype=float)
    L = np.array([r["L"] for r in rows])
    P = np.array([r["P"] for r in rows])
    spl = np.where(success > 0, L / np.maximum(P, L), 0.0)
    pct = lambda v: round(100.0 * float(v), 2)
    for bucket, low in (("L>=1", 1), ("L>=5", 5)):
        keep = L >= low
        assert set(m[bucket]) == OLD_BUCKET_KEYS | NEW_BUCKET_KEYS
        assert {k: m[bucket][k] for k in OLD_BUCKET_KEYS} == {
            "SR": pct(success[keep].mean()), "SPL": pct(spl[keep].mean()),
            "SR_ci": [pct(v) for v in bootstrap_ci(success[keep])],
            "SPL_ci": [pct(v) for v in bootstrap_ci(spl[keep])], "n": int(keep.sum())}
        assert m[bucket]["rooms"] == 6
        assert width(m[bucket]["SR_ci_rooms"]) > width(m[bucket]["SR_ci"])
    assert m["mean_length"] == round(float(P.mean()), 2)
    assert set(m) == {"L>=1", "L>=5", "mean_length", "mean_distance_to_goal", "per_class"}


def test_an_empty_bucket_has_empty_room_intervals():
    m = compute_metrics([rec("a", True, L=2, P=2), rec("b", False, L=3, P=9)])
    assert m["L>=5"] == {"SR": 0.0, "SPL": 0.0, "SR_ci": [0.0, 0.0], "SPL_ci": [0.0, 0.0], "n": 0,
                         "SR_ci_rooms": [0.0, 0.0], "SPL_ci_rooms": [0.0, 0.0], "rooms": 0}
    assert m["L>=1"]["rooms"] == 2


def test_per_class_metrics_by_hand():
    rows = [rec("a", True, L=5, P=10, target="Toaster"), rec("a", False, L=4, P=50, target="Toaster"),
            rec("b", True, L=3, P=3, target="Laptop"), rec("b", True, L=6, P=4, target="Laptop"),
            rec("b", False, L=2, P=9, target="Pillow")]
    assert per_class_metrics(rows) == {
        "Laptop": {"SR": 100.0, "SPL": 100.0, "n": 2},  # 3/3 and 6/max(4, 6)
        "Pillow": {"SR": 0.0, "SPL": 0.0, "n": 1},
        "Toaster": {"SR": 50.0, "SPL": 25.0, "n": 2},  # (5/10 + 0) / 2
    }
    assert compute_metrics(rows)["per_class"] == per_class_metrics(rows)
    assert list(per_class_metrics(rows)) == ["Laptop", "Pillow", "Toaster"]


# --- the report ------------------------------------------------------------------------------------------

def fake_metrics(test_rates: list[int], train_rates: list[int], agent: str, test_set: str | None = None,
                 training_seed: int | None = None, legacy: bool = False) -> dict:
    """A metrics record as `cirn-mj eval` writes it, of made-up episodes (20 per room, the
    rates in successes per room); `legacy` drops every key this change added."""
    m = {"suite": "zs-18-4", "agent": agent, "checkpoint": None, "checkpoint_sha256": None,
         "mode": "cached", "privileged": agent == "oracle",
         "machine": {"processor": "x86_64", "cpu_count": 2},
         "command": f"cirn-mj eval --suite zs-18-4 --agent {agent} --out results",
         "test_class": compute_metrics(rooms_of(test_rates, 20, "test")),
         "train_class": compute_metrics(rooms_of(train_rates, 20, "train")), "seconds": 1.0}
    if legacy:
        for group in ("test_class", "train_class"):
            m[group].pop("per_class")
            for bucket in ("L>=1", "L>=5"):
                for key in NEW_BUCKET_KEYS:
                    m[group][bucket].pop(key)
    else:
        m["test_set"] = test_set or "canonical"
        m["training_seed"] = training_seed
    return m


def write(root: Path, where: str, metrics: dict) -> None:
    folder = root / where
    folder.mkdir(parents=True)
    (folder / "metrics.json").write_text(json.dumps(metrics, indent=1))


SPREAD = [20, 20, 0, 0, 10, 15, 5, 20]  # rooms that differ: room intervals well wider


def test_report_of_old_metrics_has_none_of_the_new_sections(tmp_path):
    write(tmp_path / "res", "zs-18-4/random", fake_metrics([2] * 8, [3] * 8, "random", legacy=True))
    write(tmp_path / "res", "zs-18-4/cirn", fake_metrics(SPREAD, SPREAD, "cirn", legacy=True))
    text = write_report(tmp_path / "res", tmp_path / "REPORT.md")[0].read_text()
    assert "## zs-18-4" in text and "| CIRN | ours |" in text and "|  | paper | 66.9 |" in text
    for new in ("rooms", "Two intervals", "## Test set", "## Per target class", "## Training seeds"):
        assert new not in text
    assert re.search(r"\| random \| ours \| \d+\.\d \(\d+–\d+\) \| \d+\.\d \|", text)


def test_report_shows_room_intervals_and_how_much_wider_they_are(tmp_path):
    res = tmp_path / "res"
    write(res, "zs-18-4/random", fake_metrics([2] * 8, [3] * 8, "random"))
    write(res, "zs-18-4/cirn", fake_metrics(SPREAD, [12] * 8, "cirn"))
    write(res, "zs-18-4/oracle", fake_metrics([20] * 8, [20] * 8, "oracle"))
    text = write_report(res, tmp_path / "REPORT.md")[0].read_text()
    cirn = load_results(res)["zs-18-4"]["cirn"]["test_class"]["L>=1"]
    ours = next(line for line in text.splitlines() if line.startswith("| CIRN | ours |"))
    assert f"{cirn['SR']:.1f} ({span(cirn['SR_ci'])}; rooms {span(cirn['SR_ci_rooms'])})" in ours
    # the median ratio over random and CIRN (the oracle's episode interval has zero width)
    ratios = []
    for agent in ("random", "cirn"):
        m = load_results(res)["zs-18-4"][agent]["test_class"]["L>=1"]
        ratios.append(width(m["SR_ci_rooms"]) / width(m["SR_ci"]))
    assert "**Two intervals.**" in text and f"a median {np.median(ratios):.1f}× as wide" in text
    assert "over 2 suite/agent rows" in text
    # no other test set and no seeds: those sections are left out; per-class tables are not
    assert "## Test set" not in text and "## Training seeds" not in text
    assert "## Per target class" in text and "### zs-18-4 (`canonical` rooms)" in text


def test_report_puts_another_test_set_beside_the_canonical_rooms(tmp_path):
    res = tmp_path / "res"
    write(res, "zs-18-4/random", fake_metrics([2] * 8, [3] * 8, "random"))
    write(res, "zs-18-4/cirn", fake_metrics(SPREAD, [12] * 8, "cirn"))
    # the test set is read from the file, whatever the folder is called
    write(res, "t400/zs-18-4/cirn", fake_metrics([4, 18, 9, 13] * 10, [11] * 40, "cirn", test_set="test-400"))
    text = write_report(res, tmp_path / "REPORT.md")[0].read_text()
    canonical, other = load_results(res)["zs-18-4"]["cirn"], load_results(res, "test-400")["zs-18-4"]["cirn"]
    assert "## Test set `test-400`" in text and "L≥1 SR, test-400" in text
    assert ("Test-class group: 40 rooms and 800 episodes on `test-400`, 8 rooms and 160 episodes "
            "on the canonical rooms.") in text
    row = next(line for line in text.splitlines() if line.startswith("| CIRN | test class |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    here, there = canonical["test_class"]["L>=1"], other["test_class"]["L>=1"]
    assert cells[2] == f"{here['SR']:.1f} ({span(here['SR_ci_rooms'])})"
    assert cells[3] == f"{there['SR']:.1f} ({span(there['SR_ci_rooms'])})"
    assert cells[5] == f"{there['SPL']:.1f} ({span(there['SPL_ci_rooms'])})"
    assert f"| CIRN | ours | {here['SR']:.1f} (" in text, "the main tables show the canonical rooms"
    # per-class numbers come from test-400 where the suite has them there
    section = text.split("## Per target class")[1]
    toaster = other["test_class"]["per_class"]["Toaster"]
    assert "### zs-18-4 (`test-400` rooms)" in section
    assert f"| Toaster | {toaster['n']} | {toaster['SR']:.1f} / {toaster['SPL']:.1f} |" in section


def test_report_gives_the_spread_over_training_seeds(tmp_path):
    res = tmp_path / "res"
    write(res, "zs-18-4/random", fake_metrics([2] * 8, [3] * 8, "random"))
    write(res, "zs-18-4/cirn", fake_metrics(SPREAD, [12] * 8, "cirn", training_seed=0))
    write(res, "seeds/seed1/zs-18-4/cirn", fake_metrics([10] * 8, [8] * 8, "cirn", training_seed=1))
    write(res, "seeds/seed2/zs-18-4/cirn", fake_metrics([4] * 8, [16] * 8, "cirn", training_seed=2))
    write(res, "test-400/zs-18-4/cirn", fake_metrics([9] * 40, [9] * 40, "cirn", "test-400", 0))
    write(res, "seeds/seed1/test-400/zs-18-4/cirn", fake_metrics([11] * 40, [9] * 40, "cirn", "test-400", 1))
    runs = load_runs(res)
    assert len(runs) == 6 and {(r.test_set, r.training_seed) for r in runs if r.agent == "cirn"} == {
        ("canonical", 0), ("canonical", 1), ("canonical", 2), ("test-400", 0), ("test-400", 1)}
    text = write_report(res, tmp_path / "REPORT.md")[0].read_text()
    seeds = text.split("## Training seeds")[1]
    srs = [fake_metrics(r, [1], "cirn")["test_class"]["L>=1"]["SR"] for r in (SPREAD, [10] * 8, [4] * 8)]
    expected = f"{np.mean(srs):.1f} ± {np.std(srs, ddof=1):.1f} ({srs[0]:.1f} / {srs[1]:.1f} / {srs[2]:.1f})"
    assert f"| canonical | `zs-18-4` | CIRN | 0 (shipped), 1, 2 | {expected} |" in seeds
    assert "| test-400 | `zs-18-4` | CIRN | 0 (shipped), 1 | " in seeds
    assert "random" not in seeds, "one seed only: no row"
    # the main tables show the shipped seed (the top-level folder), not a seed run
    assert load_results(res)["zs-18-4"]["cirn"]["training_seed"] == 0
    assert f"| CIRN | ours | {srs[0]:.1f} (" in text


def test_heuristic_agents_are_labelled_and_ordered_after_random(tmp_path):
    assert agent_order({"oracle", "cirn", "approach", "ssnet", "spin", "random", "mine"}) == [
        "random", "spin", "approach", "ssnet", "cirn", "oracle", "mine"]
    assert DISPLAY["spin"] == "spin (heuristic)" and DISPLAY["approach"] == "approach (heuristic)"
    res = tmp_path / "res"
    for agent in ("approach", "spin", "random"):
        write(res, f"zs-18-4/{agent}", fake_metrics([3] * 8, [3] * 8, agent))
    text = write_report(res, tmp_path / "REPORT.md")[0].read_text()
    assert "| suite | paper table | random | spin (heuristic) | approach (heuristic) |" in text
    assert text.index("| spin (heuristic) | ours |") < text.index("| approach (heuristic) | ours |")


def test_report_draws_the_scaling_curve_and_keeps_scaled_runs_out_of_the_seeds(tmp_path):
    root = tmp_path / "res"
    write(root, "zs-18-4/cirn", fake_metrics([10] * 8, [12] * 8, "cirn", training_seed=0))
    write(root, "test-400/zs-18-4/cirn", fake_metrics([10] * 8, [12] * 8, "cirn", "test-400", training_seed=0))
    write(root, "test-400/zs-18-4/spin", fake_metrics([6] * 8, [8] * 8, "spin", "test-400"))
    for seed, rate in ((0, 14), (1, 16)):
        m = fake_metrics([rate] * 8, [rate + 1] * 8, "cirn", "test-400", training_seed=seed)
        m["training_scene_set"] = "procedural-1k"
        write(root, f"runs/p1k-{seed}/test-400/zs-18-4/cirn", m)
    # a canonical-room run of seed 0 carried on to three times the budget: its own point
    longer = fake_metrics([18] * 8, [18] * 8, "cirn", "test-400", training_seed=0)
    longer["training_budget"] = 2_700_000
    write(root, "runs/long-0/test-400/zs-18-4/cirn", longer)
    canonical_long = fake_metrics([2] * 8, [2] * 8, "cirn", training_seed=0)
    canonical_long["training_budget"] = 2_700_000
    write(root, "runs/long-0/zs-18-4/cirn", canonical_long)
    md, _ = write_report(root, tmp_path / "REPORT.md")
    text = md.read_text()
    assert "## Scaling: more training rooms" in text and (tmp_path / "scaling.png").stat().st_size > 10_000
    row = next(line for line in text.splitlines() if line.startswith("| CIRN | 200 |"))
    # 14 and 16 of 20 per room: 70% and 80%, each seed's after the mean
    assert "| 900k | 0, 1 |" in row and "| 75.0 ± 7.1 (70.0 / 80.0) |" in row
    assert "| CIRN | 20 | 900k | 0 | 50.0 |" in text
    assert "| CIRN | 20 | 2.7M | 0 | 90.0 |" in text  # the same seed, not merged with it
    assert "## Training seeds" not in text  # neither the procedural-1k seeds nor a longer run
    assert "| CIRN | ours | 50.0" in text  # and the shipped canonical figure stays the tables'


def test_a_report_rebuilds_from_its_kept_data_alone(tmp_path):
    """`cirn-mj report results --data DIR` copies the metrics the report is made of (not the
    episode records) and writes the report from that copy, so that the same command on DIR
    alone, on a machine without the results, gives the same report."""
    from cirn_mj.eval.report import keep_report_data

    res, data = tmp_path / "res", tmp_path / "data"
    write(res, "zs-18-4/random", fake_metrics([2] * 8, [3] * 8, "random"))
    write(res, "zs-18-4/cirn", fake_metrics(SPREAD, [12] * 8, "cirn", training_seed=0))
    write(res, "runs/cirn-zs-18-4-seed1/zs-18-4/cirn", fake_metrics([10] * 8, [8] * 8, "cirn", training_seed=1))
    write(res, "test-400/zs-18-4/cirn", fake_metrics([9] * 40, [9] * 40, "cirn", "test-400", 0))
    write(res, "old/zs-18-4/cirn", fake_metrics([1] * 8, [1] * 8, "cirn", training_seed=0))
    (res / "zs-18-4" / "cirn" / "episodes.jsonl").write_text("{}\n")
    (data / "stale").mkdir(parents=True)
    assert keep_report_data(res, data) == 4  # the deeper copy of a kept run is not the report's
    kept = sorted(str(p.relative_to(data)) for p in data.rglob("*") if p.is_file())
    assert kept == ["runs/cirn-zs-18-4-seed1/zs-18-4/cirn/metrics.json", "test-400/zs-18-4/cirn/metrics.json",
                    "zs-18-4/cirn/metrics.json", "zs-18-4/random/metrics.json"]
    first = write_report(data, tmp_path / "a" / "REPORT.md")[0].read_text()
    shutil.rmtree(res)
    assert write_report(data, tmp_path / "b" / "REPORT.md")[0].read_text() == first
    assert "## Training seeds" in first and "## Test set `test-400`" in first
    with pytest.raises(CirnError, match="overlaps the results folder"):
        keep_report_data(data, data / "inside")
    assert (data / "zs-18-4" / "cirn" / "metrics.json").is_file()  # nothing removed


def test_the_committed_report_is_what_its_committed_data_gives(tmp_path, monkeypatch):
    """eval/REPORT.md is `cirn-mj report eval/report-data` of the committed copy of its
    metrics and eval/REPORT_NOTES.md: a number edited by hand in the report, or data (or
    notes) committed without the report written from them, fails here."""
    from cirn_mj.eval.report import REPORT_DATA

    repo = Path(__file__).resolve().parents[1]
    monkeypatch.chdir(repo)  # the report names its data folder as given: relative, as committed
    out = tmp_path / "REPORT.md"
    write_report(REPORT_DATA, out, notes=repo / "eval" / "REPORT_NOTES.md")
    assert out.read_text() == (repo / "eval" / "REPORT.md").read_text()
