"""Subcommands of the viewer (`cirn-mj view`, `cirn-mj video`), added to the main parser."""

from __future__ import annotations


def add_commands(sub) -> None:
    """Register the viewer's subcommands on the `cirn-mj` subparsers `sub`."""
