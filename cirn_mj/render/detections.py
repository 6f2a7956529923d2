"""Ground-truth detections from an instance segmentation: one box per visible instance.

A label image holds, per pixel, the index of the instance seen there (into the scene's
`instances`) or -1 for nothing / the room's shell. An instance is *detected* when at least
`rules.MIN_PIXELS` of its pixels are visible; this is also the "minimum number of pixels" of
the success rule (`cirn_mj.spec.rules`: Done succeeds while a target instance is detected and
within reach).

Boxes are in pixels of the image, `x1, y1, x2, y2` with x1/y1 inclusive and x2/y2
*exclusive* (numpy slice style: the instance's pixels lie in `labels[y1:y2, x1:x2]`, the box
is `x2 - x1` pixels wide), rows counted from the top of the image.

One compiled pass over the image (`cirn_mj.render.detection_kernel`, numba) cuts it into runs of
equal labels and tallies every label's pixels and box edges: about 0.05 ms at 300x300, a
small fraction of the render.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cirn_mj.spec.rules import MIN_PIXELS, view_sees_target

SEGMENT_ID_MASK = 0xFFFFFF  # the id bits of a read-back pixel: r | g << 8 | b << 16, alpha above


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

    def sees(self, class_id: int) -> bool:
        """The success test on this view (`rules.view_sees_target`)."""
        return view_sees_target(self.class_id, self.pixels, self.distance, class_id)


def aabb_distance(point: np.ndarray, aabbs: np.ndarray) -> np.ndarray:
    """Distance from `point` (3,) to the closest point of each box of `aabbs` (n, 6)."""
    from cirn_mj.render.detection_kernel import box_distances  # numba, on first use

    return box_distances(np.asarray(point, dtype=np.float64),
                         np.ascontiguousarray(aabbs, dtype=np.float64).reshape(-1, 6))


class DetectionExtractor:
    """Reusable buffers for extracting detections from label images of one size.

    The image is cut into runs (horizontal stretches of one value); there are a couple of
    thousand where there are 90,000 pixels. One compiled pass over the pixels
    (`detection_kernel.extract`, which compares whole words where it can) finds the runs,
    tallies each label's pixel count and box edges and returns the detections. Nothing is
    sorted.

    `flip_rows=True` takes images stored bottom row first (as `glReadPixels` returns them)
    and reports boxes in top-down rows all the same, so the caller need not flip.
    """

    def __init__(self, class_ids: Sequence[int] | np.ndarray, aabbs: np.ndarray,
                 height: int, width: int, min_pixels: int = MIN_PIXELS, flip_rows: bool = False):
        self.class_ids = np.asarray(class_ids, dtype=np.int32)
        self.aabbs = np.ascontiguousarray(aabbs, dtype=np.float64).reshape(-1, 6)
        if len(self.aabbs) != len(self.class_ids):
            raise ValueError("class_ids and aabbs must have one entry per instance")
        if len(self.class_ids) >= 2 ** 16 - 1:
            raise ValueError(f"at most {2 ** 16 - 2} instances; got {len(self.class_ids)}")
        self.height, self.width, self.min_pixels = int(height), int(width), int(min_pixels)
        self.flip_rows = bool(flip_rows)
        self._shifted = np.empty(self.height * self.width, dtype=np.uint16)
        # numba is imported here, with the first extractor, not by whoever imports this module
        # (the CLI's start-up, `--help` included)
        from cirn_mj.render.detection_kernel import LANES, extract

        self._extract, self._lanes = extract, LANES
        self._no_words = np.zeros(0, dtype=np.uint64)
        self._words_of, self._words = None, self._no_words  # the last image and its words
        self._n_labels = len(self.class_ids) + 1
        self._identity = np.arange(self._n_labels, dtype=np.intp)  # label + 1 -> itself
        self._checked_lookup = None  # the last segment lookup found in range (the renderer's)
        # per label: pixel count, lowest and highest stored row, first and last column
        self._tally = np.zeros((5, self._n_labels), dtype=np.int64)

    def __call__(self, labels: np.ndarray, camera_pos: np.ndarray) -> Detections:
        """Detections in `labels` (H, W) ints, -1 = nothing, seen from `camera_pos` (3,)."""
        if labels.shape != (self.height, self.width):
            raise ValueError(f"labels shape {labels.shape} != {(self.height, self.width)}")
        if labels.size and not -1 <= labels.min() <= labels.max() < len(self.class_ids):
            raise ValueError(f"labels must lie in -1..{len(self.class_ids) - 1}, one per "
                             f"instance; got {labels.min()}..{labels.max()}")
        np.add(labels.reshape(-1), 1, out=self._shifted, casting="unsafe")  # -1 -> 0
        return self._detections(self._shifted, self._identity, 0xFFFF, camera_pos)

    def from_segment_ids(self, ids: np.ndarray, lookup: np.ndarray,
                         camera_pos: np.ndarray) -> Detections:
        """Detections in a flat image of segment ids (uint8, uint16, or uint32 RGBA pixels whose
        alpha lies above `SEGMENT_ID_MASK`), `lookup[id]` = instance index + 1 (0: nothing;
        ids past its end read its last entry). `ids` should be contiguous.
        """
        if lookup is not self._checked_lookup:  # the compiled pass writes where it points
            if (lookup.ndim != 1 or len(lookup) == 0
                    or not 0 <= lookup.min() <= lookup.max() < self._n_labels):
                raise ValueError("a segment lookup holds instance index + 1, "
                                 f"0..{self._n_labels - 1}")
            self._checked_lookup = lookup
        return self._detections(ids, lookup, SEGMENT_ID_MASK, camera_pos)

    def _detections(self, ids: np.ndarray, lookup: np.ndarray, mask: int,
                    camera_pos: np.ndarray) -> Detections:
        lanes = self._lanes.get(ids.itemsize)
        if ids is not self._words_of:  # a renderer hands in the same buffer every view
            # Words where the whole image is a whole number of aligned words.
            self._words = (ids.view(np.uint64) if lanes is not None and ids.flags.c_contiguous
                           and ids.nbytes % 8 == 0 and ids.ctypes.data % 8 == 0
                           else self._no_words)
            self._words_of = ids
        words = self._words
        instance, boxes, pixels, distance = self._extract(
            ids, words, lanes if lanes is not None else np.uint64(0), lookup, mask, self.width,
            self._tally, self.min_pixels, self.flip_rows, self.aabbs,
            np.asarray(camera_pos, dtype=np.float64))
        return Detections(instance=instance, class_id=self.class_ids[instance], boxes=boxes,
                          pixels=pixels, distance=distance, height=self.height, width=self.width)


def extract_detections(labels: np.ndarray, instances, camera_pos,
                       min_pixels: int = MIN_PIXELS) -> Detections:
    """Detections in a label image (H, W; instance index or -1), seen from `camera_pos`.

    `instances` is the scene's sequence of `cirn_mj.world.scene.Instance` (anything with
    `class_id` and `aabb`). For many images of one size, build a `DetectionExtractor` once.
    """
    class_ids = [inst.class_id for inst in instances]
    aabbs = np.array([inst.aabb for inst in instances], dtype=np.float64).reshape(-1, 6)
    height, width = np.shape(labels)
    return DetectionExtractor(class_ids, aabbs, height, width, min_pixels)(
        np.asarray(labels), np.asarray(camera_pos, dtype=np.float64))
