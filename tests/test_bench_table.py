"""`cirn-mj bench table`: the generated part of docs/performance.md is made from the bench
records in a folder, the hand-written text and History around it are kept, and a bad record
is refused with one sentence (exit status 2) before anything is written."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cirn_mj.bench import table
from cirn_mj.core.errors import CirnError
from conftest import run_cli

HEAD = "# Performance\n\nHand-written intro.\n\n"
HISTORY = "\n\n## History\n\n**2026-12-17.** 1,134 s on the development VM (0.88 rooms/s).\n"
MACHINE = {"platform": "Linux", "cpu_count": 2, "processor": "x86_64", "mujoco": "4.0.1",
           "numpy": "2.4.6", "torch": "2.13.0", "gl_renderer": "llvmpipe"}


def _record(bench: str, result: dict, **extra) -> dict:
    return {"bench": bench, "command": f"cirn-mj bench {bench} --json", "date": "2026-12-23T23:50:00+00:00",
            "seconds": 12.0, "load_average": {"before": [3.1, 2.0, 1.0], "after": [3.4, 2.2, 1.1]},
            "machine": MACHINE, "result": result, **extra}


@pytest.fixture
def folder(tmp_path) -> Path:
    records = tmp_path / "bench"
    records.mkdir()
    (records / "env.json").write_text(json.dumps(_record("env", {
        "online_steps_per_s": 837.4, "vector_steps_per_s": 1343000.0, "vector_noise_ns_per_step": -60.2,
        "vector_envs": 4096, "per_scene": [{"scene": "a"}], "machine": MACHINE})))
    (records / "train.json").write_text(json.dumps(_record(
        "train", {"cirn": {"ratio": 0.871}, "torch_threads": 2},
        date="2026-12-17", machine="the development VM (2-core x86_64), idle",
        reused="the README's figure of 2026-12-17; not rerun here", load_average=None)))
    return records


def _doc(tmp_path, body: str = "old generated text") -> Path:
    doc = tmp_path / "performance.md"
    doc.write_text(HEAD + f"{table.START}\n{body}\n{table.END}" + HISTORY)
    return doc


def test_the_table_is_written_between_the_markers_and_the_history_is_kept(tmp_path, folder):
    doc = _doc(tmp_path)
    table.write_table(folder, doc)
    text = doc.read_text()
    assert text.startswith(HEAD + table.START) and text.endswith(table.END + HISTORY)
    assert "old generated text" not in text
    block = text[text.index(table.START):text.index(table.END)]
    assert "| `online_steps_per_s` | 837 |" in block
    assert "| `vector_steps_per_s` | 1,343,000 |" in block
    assert "| `vector_noise_ns_per_step` | -60.2 |" in block
    assert "| `vector_envs` | 4,096 |" in block
    assert "| `cirn.ratio` | 0.871 |" in block  # nested objects are flattened
    assert "per_scene" not in block and "`platform`" not in block  # lists and the machine stay out
    # the provenance table: date, machine, load (2 cores at load 3.4: shared), the reused figure
    assert "| env | 2026-12-23 23:50 UTC | 2-core x86_64, llvmpipe, mujoco 4.0.1" in block
    assert "3.1 → 3.4 (shared)" in block
    assert "| train | 2026-12-17 (reused) | the development VM (2-core x86_64), idle | not recorded |" in block
    assert "Reused: the README's figure of 2026-12-17; not rerun here" in block
    first = text
    # a bench's figures measured now come before its reused ones, whatever the file names
    (folder / "a-old-env.json").write_text(json.dumps(_record(
        "env", {"online_steps_per_s": 463.0}, date="2026-12-13", reused="the README's figure of 2026-12-13")))
    table.write_table(folder, doc)
    text = doc.read_text()
    assert text.index("### env (`env.json`)") < text.index("### env (`a-old-env.json`)") < text.index("### train")
    (folder / "a-old-env.json").unlink()
    table.write_table(folder, doc)
    assert doc.read_text() == first
    table.write_table(folder, doc)  # again: the same file, not a second table
    assert doc.read_text() == first and first.count(table.START) == 1


def test_the_cli_writes_a_new_document_with_a_history_section(tmp_path, folder, capsys):
    doc = tmp_path / "docs" / "performance.md"
    result = run_cli(capsys, "bench", "table", "--records", folder, "--doc", doc)
    assert result.returncode == 0, result.stderr
    text = doc.read_text()
    assert text.count(table.START) == text.count(table.END) == 1 and text.rstrip().endswith("## History")
    assert "| `online_steps_per_s` | 837 |" in text


@pytest.mark.parametrize("content, says", [
    ('{"bench": "env", "date": ', "is not valid JSON"),
    ('[1, 2]', "must be a JSON object, got list"),
    ('{"bench": "env", "date": "2026-12-23", "result": {}}', "needs 'machine' as an object or a string, got nothing"),
    ('{"bench": "env", "date": "yesterday", "machine": "vm", "result": {}}', "'date' must be an ISO date"),
    ('{"bench": "env", "date": "2026-12-23", "machine": "vm", "result": [1]}', "needs 'result' as an object, got list"),
])
def test_a_malformed_record_is_refused_and_nothing_is_written(tmp_path, folder, capsys, content, says):
    (folder / "bad.json").write_text(content)
    doc = _doc(tmp_path)
    before = doc.read_bytes()
    result = run_cli(capsys, "bench", "table", "--records", folder, "--doc", doc)
    assert result.returncode == 2
    assert says in result.stderr and "bad.json" in result.stderr and result.stderr.count("\n") == 1
    assert doc.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bench", "performance.md"]  # no temp file left


def test_a_document_without_its_markers_is_not_overwritten(tmp_path, folder, capsys):
    doc = tmp_path / "performance.md"
    doc.write_text(f"# Notes\n\n{table.END}\nonly an end marker\n")
    before = doc.read_bytes()
    result = run_cli(capsys, "bench", "table", "--records", folder, "--doc", doc)
    assert result.returncode == 2 and "found 0 start and 1 end markers" in result.stderr
    assert doc.read_bytes() == before


def test_an_empty_folder_says_how_to_make_a_record(tmp_path, capsys):
    result = run_cli(capsys, "bench", "table", "--records", tmp_path / "none", "--doc", tmp_path / "p.md")
    assert result.returncode == 2 and "--save" in result.stderr
    assert not (tmp_path / "p.md").exists()


def test_save_records_the_run_with_its_command_date_machine_and_load(tmp_path, capsys, monkeypatch):
    from datetime import datetime

    from cirn_mj.cli import bench as cli_bench

    def fake(args) -> dict:
        return {"views_per_s": 1000.0 + args.views}  # no machine: the record adds one

    monkeypatch.setitem(cli_bench.BENCHMARKS, "render", (fake, lambda args, result: "summary"))
    result = run_cli(capsys, "bench", "render", "--views", "7", "--json", "--save", tmp_path)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout) == {"views_per_s": 1007.0}
    record = json.loads((tmp_path / "render.json").read_text())
    assert record["command"] == "cirn-mj bench render --views 7 --json"
    assert record["result"] == {"views_per_s": 1007.0}
    assert record["machine"]["cpu_count"] and record["machine"]["mujoco"]
    assert datetime.fromisoformat(record["date"]).tzinfo is not None
    assert set(record["load_average"]) == {"before", "after"}
    doc = tmp_path / "performance.md"
    table.write_table(tmp_path, doc)
    assert "| `views_per_s` | 1,007 |" in doc.read_text()


def test_a_measuring_script_saves_its_result_as_a_record_the_table_reads(tmp_path, capsys):
    from cirn_mj.bench.table import load_records
    from cirn_mj.eval.script_output import print_result

    code = print_result(lambda: {"ratio": 1.25, "identical": True}, True, str,
                        save=str(tmp_path), name="compare-env")
    assert code == 0 and '"ratio": 1.25' in capsys.readouterr().out
    ((path, record),) = load_records(tmp_path)
    assert path.name == "compare-env.json" and record["result"]["ratio"] == 1.25
    assert record["command"].startswith("python -m cirn_mj.eval.")
    assert print_result(lambda: (_ for _ in ()).throw(CirnError("bad")), True, str,
                        save=str(tmp_path / "none")) == 2
    assert not (tmp_path / "none").exists()  # nothing saved for a refused input
