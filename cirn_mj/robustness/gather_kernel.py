"""The compiled gather of ground-truth observations from flat detections (`cirn_mj.robustness.perception`'s
identity on a vector env's table). A module of its own so that numba is imported only when a
vector env first observes.

numpy took several passes for it: an index array per slot, a mask for the padding, a `take`
of 20-byte rows (no fast path for that width) and one converting copy per field (the table
is int16; observations are int32 and float32). Here each output slot is written once.
"""

from __future__ import annotations

import numba


@numba.njit(cache=True, nogil=True, inline="always")
def pad_view(out_class, out_instance, out_boxes, out_pixels, out_distance, v, start):
    """Pad view v's slots from `start` on as the envs pad: class and instance -1, zeros."""
    for j in range(start, out_class.shape[1]):
        out_class[v, j] = -1
        out_instance[v, j] = -1
        for e in range(4):
            out_boxes[v, j, e] = 0
        out_pixels[v, j] = 0
        out_distance[v, j] = 0


@numba.njit(cache=True, nogil=True)
def gather_views(class_id, instance, boxes, pixels, distance, offset, count, k_in,
                 out_class, out_instance, out_boxes, out_pixels, out_distance, out_count):
    """Write each of the n views' detections into the `out_*` arrays (n, k), padding
    included (`pad_view`). The input detections are flat (rows; `boxes` (rows, 4)), in any
    layout: view v's are the min(count[v], k_in) rows from offset[v]; k >= k_in."""
    for v in range(out_class.shape[0]):
        c = min(count[v], k_in)
        out_count[v] = c
        a = offset[v]
        for j in range(c):
            r = a + j
            out_class[v, j] = class_id[r]
            out_instance[v, j] = instance[r]
            for e in range(4):
                out_boxes[v, j, e] = boxes[r, e]
            out_pixels[v, j] = pixels[r]
            out_distance[v, j] = distance[r]
        pad_view(out_class, out_instance, out_boxes, out_pixels, out_distance, v, c)
