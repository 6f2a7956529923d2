"""The state builders of CIRN and SSNet, vectorised over a batch of observations (numpy).

Both start from the same per-class view summary (`class_boxes`): the detections of a view
grouped by class, each class's instances merged into one union box, as the released code
does. Coordinates are normalised by the image size: `xc, yc` the box centre, `area` the box
area over the image area.

- CIRN (`cirn_state`): 20 x 5 rows `[h, s, xc, yc, area]`, one per detected class, `h` = 1
  for the target class, `s` the cosine similarity of the class's word embedding to the
  target's; rows sorted by `s` descending (ties: lower class id first), top 20 kept, the
  rest zero.
- SSNet (`ssnet_state`): one row per class of a fixed vocabulary (the full one minus the
  suite's unseen classes), in vocabulary order, `[present, xc, yc, area, cos]`; classes not
  in view keep their `cos` and zeros elsewhere; detections of classes outside the
  vocabulary (the unseen ones) are dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cirn_mj.render.sim import IMAGE_SIZE

CIRN_ROWS = 20
FEATURES = 5


@dataclass(frozen=True)
class ClassBoxes:
    """One record per (view, detected class), grouped by view, classes ascending."""

    row: np.ndarray  # (M,) view index in the batch
    cls: np.ndarray  # (M,) class id
    xc: np.ndarray  # (M,) float32 box centre x / image width
    yc: np.ndarray
    area: np.ndarray  # (M,) float32 union-box area / image area


def class_boxes(class_id: np.ndarray, boxes: np.ndarray, count: np.ndarray,
                n_classes: int, image_size: int = IMAGE_SIZE) -> ClassBoxes:
    """Union box of each detected class of each view of a batch.

    `class_id` (B, K), `boxes` (B, K, 4) x1, y1, x2, y2 (x2, y2 exclusive), `count` (B,).
    """
    class_id = np.asarray(class_id)
    k = class_id.shape[1]
    valid = np.arange(k) < np.asarray(count)[:, None]
    rows, slots = np.nonzero(valid)
    key = rows.astype(np.int64) * n_classes + class_id[rows, slots]
    order = np.argsort(key, kind="stable")
    key = key[order]
    b = np.asarray(boxes)[rows[order], slots[order]].astype(np.float32)
    if len(key) == 0:
        z = np.zeros(0, dtype=np.float32)
        return ClassBoxes(np.zeros(0, np.int64), np.zeros(0, np.int64), z, z, z)
    first = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    x1 = np.minimum.reduceat(b[:, 0], first)
    y1 = np.minimum.reduceat(b[:, 1], first)
    x2 = np.maximum.reduceat(b[:, 2], first)
    y2 = np.maximum.reduceat(b[:, 3], first)
    inv = np.float32(1.0 / image_size)
    group = key[first]
    return ClassBoxes(group // n_classes, group % n_classes, (x1 + x2) * (0.5 * inv),
                      (y1 + y2) * (0.5 * inv), (x2 - x1) * (y2 - y1) * (inv * inv))


def cirn_state(observations: dict, similarity: np.ndarray, rows: int = CIRN_ROWS,
               image_size: int = IMAGE_SIZE) -> np.ndarray:
    """(B, rows, 5) float32 CIRN states. `similarity[t, c]`: cosine of class c to target t
    (a vocabulary x vocabulary table)."""
    target = np.asarray(observations["target"]).reshape(-1)
    g = class_boxes(observations["class_id"], observations["boxes"], observations["count"],
                    similarity.shape[1], image_size)
    out = np.zeros((len(target), rows, FEATURES), dtype=np.float32)
    if len(g.row) == 0:
        return out
    t = target[g.row]
    s = similarity[t, g.cls].astype(np.float32)
    # Rank within each view by similarity, descending; lexsort is stable, so equal
    # similarities keep the ascending class order of the groups.
    order = np.lexsort((-s, g.row))
    row_sorted = g.row[order]
    first = np.r_[0, np.flatnonzero(row_sorted[1:] != row_sorted[:-1]) + 1]
    starts = np.repeat(first, np.diff(np.r_[first, len(order)]))
    rank = np.arange(len(order)) - starts
    keep = rank < rows
    sel = order[keep]
    out[row_sorted[keep], rank[keep]] = np.stack(
        [(g.cls[sel] == t[sel]).astype(np.float32), s[sel], g.xc[sel], g.yc[sel], g.area[sel]],
        axis=1)
    return out


def ssnet_state(observations: dict, similarity: np.ndarray, vocabulary: np.ndarray,
                image_size: int = IMAGE_SIZE) -> np.ndarray:
    """(B, len(vocabulary), 5) float32 SSNet states over the class ids `vocabulary` (in that
    fixed order); detections of other classes are dropped."""
    vocabulary = np.asarray(vocabulary, dtype=np.int64)
    target = np.asarray(observations["target"]).reshape(-1)
    n_classes = similarity.shape[1]
    slot_of = np.full(n_classes, -1, dtype=np.int64)
    slot_of[vocabulary] = np.arange(len(vocabulary))
    out = np.zeros((len(target), len(vocabulary), FEATURES), dtype=np.float32)
    out[:, :, 4] = similarity[target][:, vocabulary]
    g = class_boxes(observations["class_id"], observations["boxes"], observations["count"],
                    n_classes, image_size)
    slot = slot_of[g.cls]
    keep = slot >= 0
    r, sl = g.row[keep], slot[keep]
    out[r, sl, 0] = 1.0
    out[r, sl, 1] = g.xc[keep]
    out[r, sl, 2] = g.yc[keep]
    out[r, sl, 3] = g.area[keep]
    return out


def similarity_table(embeddings=None) -> np.ndarray:
    """Vocabulary x vocabulary cosine similarities (float32), from the shipped embeddings."""
    from cirn_mj.spec.embeddings import load_embeddings
    from cirn_mj.spec.taxonomy import VOCABULARY

    embeddings = embeddings or load_embeddings()
    return np.stack([embeddings.similarities(c, VOCABULARY) for c in VOCABULARY]).astype(np.float32)


def stack_observations(observations: list[dict]) -> dict:
    """One-by-one observations (ObjectNavEnv's) as a batch of B = len(observations)."""
    batch = {key: np.stack([np.asarray(o[key]) for o in observations])
             for key in ("class_id", "instance", "boxes", "pixels", "distance")}
    batch["count"] = np.array([int(o["count"]) for o in observations])
    batch["target"] = np.array([int(o["target"]) for o in observations])
    batch["target_name"] = np.array([o["target_name"] for o in observations])
    return batch
