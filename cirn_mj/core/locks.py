"""A lock between processes on one machine: two `cirn-mj` commands preparing the same files.

`file_lock(path)` holds an exclusive `flock` on `path` (created if missing, never deleted: an
unlinked lock file would let a third process lock a new inode while the second holds the old)
for a `with` block. A process that finds it held says so once, on stderr, and waits; the lock
goes with the process, so a killed holder never leaves a stale one. It is advisory: it
protects the writers that take it (scene set generation takes one per set).
"""

from __future__ import annotations

import fcntl
import os
import sys
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def file_lock(path: str | os.PathLike, waiting: str | None = None):
    """Hold an exclusive lock on `path` for the block; print `waiting` once if another process
    holds it (then wait for it, however long it takes)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if waiting:
                print(waiting, file=sys.stderr, flush=True)
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield path
    finally:
        os.close(fd)  # closing the only descriptor releases the lock


__all__ = ["file_lock"]
