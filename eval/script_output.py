"""The ending the measuring scripts under `eval/` share: the result printed as JSON or as a
few lines of text, and a bad input as one sentence on stderr with exit status 2."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable

from cirn_mj.core.errors import CirnError


def print_result(measure: Callable[[], dict], as_json: bool, text: Callable[[dict], str],
                 status: Callable[[dict], int] = lambda result: 0) -> int:
    """Run `measure()` and print its result (`json.dumps`, or `text(result)`); the exit status
    (`status(result)` once printed: a check the result failed)."""
    try:
        result = measure()
    except CirnError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(json.dumps(result) if as_json else text(result))
    return status(result)
