"""Regenerate the shipped class-embedding table, cirn_mj/data/embeddings_minilm.npz.

Run it after changing the vocabulary (cirn_mj/spec/taxonomy.py); it needs the `embed` extra
(`pip install -e '.[embed]'`). The table holds `names` (VOCABULARY order), `phrases` (the
words that were encoded) and `vectors` (N x 384 float32, unnormalised MiniLM output).
Encoding is deterministic on the CPU, so a rerun that changes nothing leaves the file as
it is (rewriting it would change its bytes through the zip timestamps).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

# The model is packaged; never let the hub client reach for the network.
os.environ.setdefault("HF_HUB_OFFLINE", "1")

from cirn_mj.spec.embeddings import class_phrase, encode_phrases  # noqa: E402
from cirn_mj.spec.taxonomy import VOCABULARY  # noqa: E402

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "cirn_mj" / "data" / "embeddings_minilm.npz"


def build() -> dict[str, np.ndarray]:
    phrases = [class_phrase(name) for name in VOCABULARY]
    return {"names": np.array(VOCABULARY, dtype=np.str_),
            "phrases": np.array(phrases, dtype=np.str_),
            "vectors": encode_phrases(phrases)}


def unchanged(path: Path, table: dict[str, np.ndarray]) -> bool:
    try:
        with np.load(path, allow_pickle=False) as old:
            return (set(old.files) == set(table)
                    and all(np.array_equal(old[k], v) for k, v in table.items()))
    except (OSError, ValueError):
        return False


def write_atomically(path: Path, table: dict[str, np.ndarray]) -> None:
    """Write next to the target and rename, so a crash never leaves a half-written table."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    umask = os.umask(0)
    os.umask(umask)
    try:
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would make package data unreadable
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **table)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="default: %(default)s")
    args = parser.parse_args(argv)
    table = build()
    if unchanged(args.out, table):
        print(f"{args.out} is up to date ({len(VOCABULARY)} classes)")
        return 0
    write_atomically(args.out, table)
    print(f"wrote {args.out}: {table['vectors'].shape[0]} classes x {table['vectors'].shape[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
