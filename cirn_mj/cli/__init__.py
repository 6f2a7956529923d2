"""`cirn-mj`: generate scenes, list suites, train and evaluate agents, and benchmark.

Every user error (`CirnError`) becomes one sentence on stderr and exit status 2.

Each command group registers its own subcommands (`add_commands(sub)`), in this order:
`scenes` (generate, render, contact-sheet), `bench`, `navigation` (build-cache, episodes,
suites), `training` (train, curves, checkpoints), `evaluation` (eval, report, benchmark,
reproduce) and the viewer's (`cirn_mj.viewer.cli`: view, video, bench-view). A command's
heavy imports are inside the command, so `cirn-mj --help` stays fast.
"""

from __future__ import annotations

import argparse
import sys

from cirn_mj.core.errors import CirnError


def build_parser() -> argparse.ArgumentParser:
    from cirn_mj.cli import bench, evaluation, navigation, scenes, training
    from cirn_mj.viewer import cli as viewer

    parser = argparse.ArgumentParser(prog="cirn-mj", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for group in (scenes, bench, navigation, training, evaluation, viewer):
        group.add_commands(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        args.run(args)
    except CirnError as error:
        print(f"cirn-mj: error: {error}", file=sys.stderr)
        return 2
    return 0
