"""The ending the measuring scripts under `eval/` share: the result printed as JSON or as a
few lines of text, optionally saved as a bench record (`--save DIR`, the record
`cirn-mj bench table` puts in `docs/performance.md`), and a bad input as one sentence on
stderr with exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from datetime import datetime, timezone
from pathlib import Path

from cirn_mj.core.errors import CirnError


def add_output_arguments(parser: argparse.ArgumentParser) -> None:
    """`--json` and `--save DIR`, as every measuring script takes them."""
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--save", metavar="DIR", help="also write the result as a bench record "
                        "DIR/<script>.json (docs/bench: `cirn-mj bench table` shows it)")


def print_result(measure: Callable[[], dict], as_json: bool, text: Callable[[dict], str],
                 status: Callable[[dict], int] = lambda result: 0, save: str | None = None,
                 name: str | None = None) -> int:
    """Run `measure()` and print its result (`json.dumps`, or `text(result)`), saved as the
    bench record `save/<name>.json` if `save`; the exit status (`status(result)` once printed:
    a check the result failed)."""
    from cirn_mj.bench.table import load_average, make_record, save_record

    started, load_before, clock = datetime.now(timezone.utc), load_average(), time.perf_counter()
    try:
        result = measure()
    except CirnError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(json.dumps(result) if as_json else text(result))
    if save:
        script = Path(sys.argv[0]).stem
        command = " ".join([f"python -m cirn_mj.eval.{script}", *sys.argv[1:]])
        save_record(save, make_record(name or script, command, result, started,
                                      time.perf_counter() - clock, load_before, load_average()))
    return status(result)
