"""The detection cut, compiled: a view with more than `rules.MAX_DETECTIONS` detections keeps
the ones with most pixels, ties to the earlier. `rules.keep_most_visible` runs it over flat
detections (`cut_views`), and the noisy perception kernel (`cirn_mj.robustness.noise_kernel`)
on a view's candidates (`most_visible`): one implementation of the cut and its tie rule.
numba is imported only by a caller that has a busy view to cut.
"""

from __future__ import annotations

import numba
import numpy as np

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def most_visible(pixels, first, end, k, keep):
    """The detection cut on one view, rows first..end-1 of `pixels`: sets `keep` there to
    whether each row is among the `k` with most pixels, ties to the earlier row (all kept when
    the view has at most `k`). The one implementation of `rules.keep_most_visible`'s rule."""
    m = end - first
    if m <= k:
        keep[first:end] = True
        return
    if k <= 0:
        keep[first:end] = False
        return
    # the k-th largest pixel count: rows above it are kept, and of the rows equal to it the
    # earliest, as many as the k slots leave
    threshold = np.sort(pixels[first:end])[m - k]
    room = k
    for i in range(first, end):
        if pixels[i] > threshold:
            room -= 1
    for i in range(first, end):
        if pixels[i] > threshold:
            keep[i] = True
        elif pixels[i] == threshold and room > 0:
            keep[i] = True
            room -= 1
        else:
            keep[i] = False


@_jit
def cut_views(pixels, offsets, k, keep):
    """`most_visible` on every view of flat detections (view v's rows offsets[v]:offsets[v+1])
    with more than `k`; `keep` (bool, one per row) is left as it is for the other views."""
    for v in range(len(offsets) - 1):
        if offsets[v + 1] - offsets[v] > k:
            most_visible(pixels, offsets[v], offsets[v + 1], k, keep)


__all__ = ["cut_views", "most_visible"]
