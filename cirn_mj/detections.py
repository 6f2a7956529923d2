"""Ground-truth detections from an instance segmentation: one box per visible instance.

A label image holds, per pixel, the index of the instance seen there (into the scene's
`instances`) or -1 for nothing / the room's shell. An instance is *detected* when at least
`MIN_PIXELS` of its pixels are visible; this is also the "minimum number of pixels" of the
success rule in DESIGN.md (Done succeeds while a target instance is detected and its
distance is at most `SUCCESS_DISTANCE`).

Boxes are in pixels of the image, `x1, y1, x2, y2` with x1/y1 inclusive and x2/y2
*exclusive* (numpy slice style: the instance's pixels lie in `labels[y1:y2, x1:x2]`, the box
is `x2 - x1` pixels wide), rows counted from the top of the image.

Everything is computed with `np.bincount` over the image's runs of equal labels (no
per-instance Python loop, no sorting), so that extraction costs about 0.1 ms at 300x300
and does not dominate the render.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

MIN_PIXELS = 16  # fewest visible pixels for an instance to count as detected (and for success)
SUCCESS_DISTANCE = 1.5  # metres from the camera to the closest point of the instance's AABB


@dataclass(frozen=True)
class Detections:
    """The instances visible in one view, in increasing instance index.

    `instance` (n,) int32 index into the scene's instances; `class_id` (n,) int32 vocabulary
    ids; `boxes` (n, 4) int32 x1, y1, x2, y2 (x2, y2 exclusive, see module docstring);
    `pixels` (n,) int32 visible pixel counts; `distance` (n,) float64 metres from the camera
    to the closest point of the instance's AABB; `height`, `width` of the image.
    """

    instance: np.ndarray
    class_id: np.ndarray
    boxes: np.ndarray
    pixels: np.ndarray
    distance: np.ndarray
    height: int
    width: int

    def __len__(self) -> int:
        return len(self.instance)

    @classmethod
    def empty(cls, height: int, width: int) -> Detections:
        z = np.zeros(0, dtype=np.int32)
        return cls(z, z, np.zeros((0, 4), dtype=np.int32), z, np.zeros(0), height, width)

    def sees(self, class_id: int, max_distance: float = SUCCESS_DISTANCE) -> bool:
        """The success test: an instance of `class_id` is detected within `max_distance`."""
        return bool(np.any((self.class_id == class_id) & (self.distance <= max_distance)))


def aabb_distance(point: np.ndarray, aabbs: np.ndarray) -> np.ndarray:
    """Distance from `point` (3,) to the closest point of each box of `aabbs` (n, 6)."""
    point = np.asarray(point, dtype=np.float64)
    closest = np.clip(point, aabbs[:, :3], aabbs[:, 3:])
    return np.sqrt(((closest - point) ** 2).sum(axis=1))


class DetectionExtractor:
    """Reusable buffers for extracting detections from label images of one size.

    `flip_rows=True` takes label images stored bottom row first (as `glReadPixels` returns
    them) and reports boxes in top-down rows all the same, so the caller need not flip.
    """

    def __init__(self, class_ids: Sequence[int] | np.ndarray, aabbs: np.ndarray,
                 height: int, width: int, min_pixels: int = MIN_PIXELS, flip_rows: bool = False):
        self.class_ids = np.asarray(class_ids, dtype=np.int32)
        self.aabbs = np.asarray(aabbs, dtype=np.float64).reshape(-1, 6)
        if len(self.aabbs) != len(self.class_ids):
            raise ValueError("class_ids and aabbs must have one entry per instance")
        self.height, self.width, self.min_pixels = int(height), int(width), int(min_pixels)
        self._n_labels = len(self.class_ids) + 1  # shifted: 0 is "nothing", i + 1 instance i
        n_pixels = self.height * self.width
        rows = np.arange(self.height, dtype=np.intp)
        if flip_rows:
            rows = rows[::-1].copy()
        self._row_of_pixel = np.repeat(rows, self.width)
        self._col_of_pixel = np.tile(np.arange(self.width, dtype=np.intp), self.height)
        # A run is a horizontal stretch of one label; each row's first pixel starts one.
        self._row_start = np.zeros(n_pixels, dtype=bool)
        self._row_start[:: self.width] = True
        self._starts_run = np.empty(n_pixels, dtype=bool)
        self._shifted = np.empty(n_pixels, dtype=np.intp)

    def __call__(self, labels: np.ndarray, camera_pos: np.ndarray) -> Detections:
        """Detections in `labels` (H, W) ints, -1 = nothing, seen from `camera_pos` (3,)."""
        if labels.shape != (self.height, self.width):
            raise ValueError(f"labels shape {labels.shape} != {(self.height, self.width)}")
        if labels.size and not -1 <= labels.min() <= labels.max() < len(self.class_ids):
            raise ValueError(f"labels must lie in -1..{len(self.class_ids) - 1}, one per "
                             f"instance; got {labels.min()}..{labels.max()}")
        np.add(labels.reshape(-1), 1, out=self._shifted, casting="unsafe")
        return self.from_shifted(self._shifted, camera_pos)

    def from_shifted(self, shifted: np.ndarray, camera_pos: np.ndarray) -> Detections:
        """Like calling the extractor, on flat intp labels shifted by one (0 = nothing).

        The renderer's id lookup writes shifted labels directly, saving a pass.

        The image is cut into runs (horizontal stretches of one label); there are a few
        thousand where there are 90,000 pixels, so that after two cheap passes over the
        pixels (compare neighbours, find run starts) all the work is on runs. Per label, the
        box's rows are the first and last row holding one of its runs, its columns the
        smallest run start and the largest run end; each is read off a bincount of
        `label * size + row (or column)`, whose first and last non-zero bins are the extent.
        """
        H, W = self.height, self.width
        starts_run = self._starts_run
        np.not_equal(shifted[1:], shifted[:-1], out=starts_run[1:])
        starts_run |= self._row_start
        starts = np.flatnonzero(starts_run)
        ends = np.empty_like(starts)  # last pixel of each run (runs never cross rows)
        ends[:-1] = starts[1:] - 1
        ends[-1] = len(shifted) - 1
        label = shifted[starts]
        keep = label != 0
        starts, ends, label = starts[keep], ends[keep], label[keep]

        counts = np.bincount(label, weights=ends - starts + 1, minlength=self._n_labels)
        found = np.flatnonzero(counts >= self.min_pixels)
        if len(found) == 0:
            return Detections.empty(H, W)

        def extent(position: np.ndarray, size: int) -> np.ndarray:
            """Which of `size` positions each found label's runs occupy, (len(found), size)."""
            occupied = np.bincount(label * size + position, minlength=self._n_labels * size)
            return occupied.reshape(-1, size)[found] > 0

        rows = extent(self._row_of_pixel[starts], H)
        first_cols = extent(self._col_of_pixel[starts], W)
        last_cols = extent(self._col_of_pixel[ends], W)
        y1 = rows.argmax(axis=1)
        y2 = H - rows[:, ::-1].argmax(axis=1)
        x1 = first_cols.argmax(axis=1)
        x2 = W - last_cols[:, ::-1].argmax(axis=1)
        instance = (found - 1).astype(np.int32)
        boxes = np.stack([x1, y1, x2, y2], axis=1).astype(np.int32)
        return Detections(instance=instance, class_id=self.class_ids[instance], boxes=boxes,
                          pixels=counts[found].astype(np.int32),
                          distance=aabb_distance(camera_pos, self.aabbs[instance]),
                          height=H, width=W)


def extract_detections(labels: np.ndarray, instances, camera_pos,
                       min_pixels: int = MIN_PIXELS) -> Detections:
    """Detections in a label image (H, W; instance index or -1), seen from `camera_pos`.

    `instances` is the scene's sequence of `cirn_mj.scene.Instance` (anything with
    `class_id` and `aabb`). For many images of one size, build a `DetectionExtractor` once.
    """
    class_ids = [inst.class_id for inst in instances]
    aabbs = np.array([inst.aabb for inst in instances], dtype=np.float64).reshape(-1, 6)
    height, width = np.shape(labels)
    return DetectionExtractor(class_ids, aabbs, height, width, min_pixels)(
        np.asarray(labels), np.asarray(camera_pos, dtype=np.float64))
