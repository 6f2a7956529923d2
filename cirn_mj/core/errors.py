"""Errors a user can cause. Each carries one sentence naming the bad value and what is allowed.

The CLI turns any `CirnError` into that sentence on stderr and a non-zero exit; library
users can catch it (it is a `ValueError`, so code written against plain Python keeps working).
"""

from __future__ import annotations


class CirnError(ValueError):
    """A bad input: unknown name, missing or malformed file, value out of range."""


def unknown(kind: str, value: object, allowed) -> CirnError:
    """`unknown("room type", "garage", ROOM_TYPES)` -> "unknown room type 'garage'; allowed: ..."."""
    allowed = list(allowed)
    shown = ", ".join(map(str, allowed[:30])) + (" …" if len(allowed) > 30 else "")
    return CirnError(f"unknown {kind} {value!r}; allowed: {shown}")
