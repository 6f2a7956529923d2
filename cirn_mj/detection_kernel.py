"""The compiled core of `cirn_mj.detections.DetectionExtractor`: one pass over an image's
runs that tallies each label's pixels and box edges. A module of its own so that numba is
imported only when detections are first extracted."""

from __future__ import annotations

import numba


@numba.njit(cache=True, nogil=True)
def tally_runs(starts, label, width, n_pixels, counts, low, high, first, last):
    """Over the runs (`starts`: each run's first flat pixel, in order; `label`: its label,
    0 for nothing): each label's pixel count into `counts` (zeroed by the caller), and its
    lowest and highest stored row and first and last column (written from its first run on,
    so only labels with a count are meaningful)."""
    n = len(starts)
    for j in range(n):
        lab = label[j]
        if lab == 0:
            continue
        start = starts[j]
        length = (starts[j + 1] if j + 1 < n else n_pixels) - start
        row = start // width
        col = start - row * width
        end_col = col + length - 1  # a run never crosses a row: every row begins one
        if counts[lab] == 0:
            low[lab], high[lab], first[lab], last[lab] = row, row, col, end_col
        else:
            low[lab] = min(low[lab], row)
            high[lab] = max(high[lab], row)
            first[lab] = min(first[lab], col)
            last[lab] = max(last[lab], end_col)
        counts[lab] += length


__all__ = ["tally_runs"]
