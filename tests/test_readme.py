"""The README as a newcomer uses it: short, its commands real, its example agent runnable."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def code_blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README.read_text(), flags=re.S)


def plain_commands() -> list[list[str]]:
    """The `cirn-mj` lines of the README's bash blocks that are commands as written (no
    `[optional]` parts, alternatives or placeholders), comments and `&&` tails cut off."""
    commands = []
    for block in code_blocks("bash"):
        for line in block.replace("\\\n", " ").splitlines():
            line = line.split("#", 1)[0].split("&&", 1)[-1].strip()
            if not line.startswith("cirn-mj ") or re.search(r"[\[\]|…]|\.\.\.|\b[A-Z]{3,}\b", line):
                continue
            commands.append(shlex.split(line)[1:])
    return commands


def test_the_readme_is_short_and_keeps_the_quickstart_ci_runs():
    text = README.read_text()
    assert len(text.splitlines()) <= 350
    quickstart = code_blocks("bash")[0].splitlines()
    assert quickstart[1] == 'pip install -e ".[dev]" && pytest'  # what .ci/run calls
    assert 'pip install -e ".[dev]" && pytest' in (README.parent / ".ci" / "run").read_text()
    assert not re.search(r"\b(that night|this morning|was \d[\d.,]* (?:s|min), now)\b", text)


def test_every_plain_command_in_the_readme_parses():
    from cirn_mj.cli import build_parser

    parser = build_parser()
    commands = plain_commands()
    assert len(commands) >= 20
    for argv in commands:
        try:
            parser.parse_args(argv)
        except SystemExit:
            pytest.fail(f"`cirn-mj {shlex.join(argv)}` in the README does not parse")


def test_the_readme_agent_runs_as_written(tmp_path, capsys):
    from conftest import run_cli

    (agent,) = [b for b in code_blocks("python") if "class MyAgent" in b]
    (tmp_path / "my_agent.py").write_text(agent)
    result = run_cli(capsys, "eval", "--suite", "zs-18-4", "--agent", f"{tmp_path}/my_agent.py:MyAgent",
                     "--episodes", "2", "--group", "test", "--out", tmp_path / "results")
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "results" / "zs-18-4" / "MyAgent" / "metrics.json").is_file()
