"""The compiled core of `cirn_mj.render.detections`: one pass over an image that cuts it into runs
of equal ids and tallies each label's pixels and box edges, then the detections of the
labels with enough pixels. A module of its own so that numba is imported only when
detections are first extracted."""

from __future__ import annotations

import numba
import numpy as np

# A pixel value repeated in every lane of a uint64 word, by pixel size in bytes.
LANES = {1: np.uint64(0x0101_0101_0101_0101), 2: np.uint64(0x0001_0001_0001_0001),
         4: np.uint64(0x0000_0001_0000_0001)}


@numba.njit(cache=True, nogil=True, inline="always")
def _add_run(value, row, col, end_col, lookup, mask, tally):
    """One run of `value` in `row`, columns col..end_col, into its label's tally."""
    segment = numba.int64(value & mask)
    label = lookup[min(segment, len(lookup) - 1)]  # ids past the table read its last entry
    if label == 0:
        return
    if tally[0, label] == 0:
        tally[1, label], tally[2, label], tally[3, label], tally[4, label] = row, row, col, end_col
    else:
        tally[2, label] = row  # rows come in order: the highest so far is this one
        tally[3, label] = min(tally[3, label], col)
        tally[4, label] = max(tally[4, label], end_col)
    tally[0, label] += end_col - col + 1


@numba.njit(cache=True, nogil=True, inline="always")
def _cut_runs(ids, lo, hi, value, start, row, base, lookup, mask, tally):
    """Pixels lo..hi-1 of the row starting at `base`, in the run of `value` that began at
    `start`: each run they end goes into the tally; returns the run still open."""
    for i in range(lo, hi):
        if ids[i] != value:
            _add_run(value, row, start - base, i - 1 - base, lookup, mask, tally)
            value, start = ids[i], i
    return value, start


@numba.njit(cache=True, nogil=True)
def tally_segments(ids, words, lanes, lookup, mask, width, tally):
    """Each label's pixel count, lowest and highest stored row, first and last column into
    the rows of `tally` (5, n_labels) int64 (row 0 zeroed by the caller; the others are
    written from a label's first run on, so only labels with a count are meaningful).

    `ids` (flat, row after row of `width`): a pixel's label is `lookup[ids & mask]` (0 for
    nothing). Runs are cut on the ids themselves, so one id per run is looked up. `words`,
    when not empty, is the whole of `ids` seen as uint64: a word equal to the current run's
    id in every lane (`id * lanes`) is skipped whole, so the pass costs about one comparison
    per word, not per pixel; runs are some 60 pixels long here. A row need not be a whole
    number of words (300 one-byte ids): the pixels before its first whole word and after
    its last are compared one by one.
    """
    height = len(ids) // width
    per_word = len(ids) // len(words) if len(words) else 0
    for row in range(height):
        base = row * width
        end = base + width
        value, start = ids[base], base
        i = base + 1  # the next pixel to compare
        if per_word:
            first, last = (i + per_word - 1) // per_word, end // per_word  # whole words
            if first < last:
                value, start = _cut_runs(ids, i, first * per_word, value, start, row, base,
                                         lookup, mask, tally)
                repeated = numba.uint64(value) * lanes
                for w in range(first, last):
                    if words[w] != repeated:
                        value, start = _cut_runs(ids, w * per_word, (w + 1) * per_word, value,
                                                 start, row, base, lookup, mask, tally)
                        repeated = numba.uint64(value) * lanes
                i = last * per_word
        value, start = _cut_runs(ids, i, end, value, start, row, base, lookup, mask, tally)
        _add_run(value, row, start - base, width - 1, lookup, mask, tally)


@numba.njit(cache=True, nogil=True)
def box_distances(point, aabbs):
    """Distance from `point` (3,) to the closest point of each box of `aabbs` (n, 6):
    per axis how far the point lies outside the box's slab (0 inside), then the root of
    the squares' sum, added in axis order (the order numpy's row sum uses, so that the
    caches of every version agree to the bit; a test holds the two together)."""
    out = np.empty(len(aabbs))
    for k in range(len(aabbs)):
        total = 0.0
        for axis in range(3):
            outside = max(aabbs[k, axis] - point[axis], point[axis] - aabbs[k, 3 + axis], 0.0)
            total = outside * outside if axis == 0 else total + outside * outside
        out[k] = np.sqrt(total)
    return out


@numba.njit(cache=True, nogil=True)
def extract(ids, words, lanes, lookup, mask, width, tally, min_pixels, flip_rows,
            aabbs, camera_pos):
    """`tally_segments`, then the detections of the labels with at least `min_pixels`
    pixels, in increasing label: (instance index, boxes x1 y1 x2 y2 with x2 y2 exclusive,
    rows counted from the top (`flip_rows`: `ids` are stored bottom row first), pixel
    counts, distances from `camera_pos` to the instances' `aabbs`)."""
    tally[0, :] = 0
    tally_segments(ids, words, lanes, lookup, mask, width, tally)
    height = len(ids) // width
    n = 0
    for label in range(1, tally.shape[1]):  # label 0 (nothing, the shell) has no count
        if tally[0, label] >= min_pixels:
            n += 1
    instance = np.empty(n, np.int32)
    boxes = np.empty((n, 4), np.int32)
    pixels = np.empty(n, np.int32)
    k = 0
    for label in range(1, tally.shape[1]):
        if tally[0, label] < min_pixels:
            continue
        instance[k], pixels[k] = label - 1, tally[0, label]
        low, high = tally[1, label], tally[2, label]
        boxes[k, 0], boxes[k, 2] = tally[3, label], tally[4, label] + 1
        if flip_rows:  # stored row r is image row height - 1 - r
            boxes[k, 1], boxes[k, 3] = height - 1 - high, height - low
        else:
            boxes[k, 1], boxes[k, 3] = low, high + 1
        k += 1
    return instance, boxes, pixels, box_distances(camera_pos, aabbs[instance])


__all__ = ["LANES", "box_distances", "extract", "tally_segments"]
