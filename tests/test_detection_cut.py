"""The detection cut (`rules.MAX_DETECTIONS`): one rule, one implementation, everywhere.

A view with more than `k` detections keeps the `k` with most pixels, ties to the earlier,
in their order. `rules.keep_most_visible` (what the envs, the cache's visibility table and
the success test cut with) and the noisy perception model's width cut (inside its compiled
kernel) both run `cut_kernel.most_visible`; these tests hold that code to the rule as
stated, by brute force, over tens of thousands of random views full of ties, and hold the
noisy model's cut to `rules.keep_most_visible` on the candidates it had before cutting."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.spec import rules
from cirn_mj.robustness.perception import load_perception
from cirn_mj.spec.rules import MAX_DETECTIONS, MIN_PIXELS
from test_perception import KEYS, make_obs, with_values


def brute_force_keep(pixels: np.ndarray, k: int) -> np.ndarray:
    """The rule as the docs state it, for one view: a detection stays when fewer than `k`
    others beat it (more pixels, or as many and earlier)."""
    p = np.asarray(pixels)
    n = len(p)
    earlier = np.arange(n)[:, None] > np.arange(n)[None, :]  # [i, j]: j comes before i
    beaten_by = (p[None, :] > p[:, None]) | ((p[None, :] == p[:, None]) & earlier)
    return beaten_by.sum(axis=1) < k


def random_views(rng, n_views: int, most: int, pixel_range: tuple[int, int]):
    counts = rng.integers(0, most + 1, n_views)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    pixels = rng.integers(*pixel_range, offsets[-1]).astype(np.int32)
    return offsets, pixels


@pytest.mark.parametrize("pixel_range", [(MIN_PIXELS, MIN_PIXELS + 4), (MIN_PIXELS, 90_000)],
                         ids=["mostly ties", "few ties"])
def test_keep_most_visible_is_the_stated_rule_over_many_views(pixel_range):
    rng = np.random.default_rng(7)
    for k in (MAX_DETECTIONS, 5, 1, 0):
        offsets, pixels = random_views(rng, 12_000, 2 * max(k, 30), pixel_range)
        keep = rules.keep_most_visible(pixels, offsets, k)
        busy = np.diff(offsets) > k
        assert busy.any() and keep is not None
        for v in range(len(offsets) - 1):
            a, b = offsets[v], offsets[v + 1]
            expected = brute_force_keep(pixels[a:b], k) if busy[v] else np.ones(b - a, bool)
            np.testing.assert_array_equal(keep[a:b], expected, err_msg=f"k={k}, view {v}")
        if pixel_range[1] - pixel_range[0] <= 4:  # the tie rule was exercised
            cut = [v for v in np.flatnonzero(busy)
                   if len(np.unique(pixels[offsets[v]:offsets[v + 1]])) < offsets[v + 1] - offsets[v]]
            assert len(cut) > 1000


def test_keep_most_visible_one_view_and_quiet_views():
    assert rules.keep_most_visible([5, 5, 5], [0, 3], 3) is None  # not busy: no mask
    assert rules.keep_most_visible([1, 2, 3, 4], [0, 2, 4], 2) is None
    np.testing.assert_array_equal(rules.keep_most_visible([3, 9, 3, 9, 3], [0, 5], 3),
                                  [True, True, False, True, False])
    # any integer dtype and a plain list give the same mask
    pixels = [20, 16, 16, 40, 16, 16]
    masks = [rules.keep_most_visible(np.array(pixels, dtype=t), [0, 6], 3)
             for t in (np.int16, np.int32, np.int64)]
    masks.append(rules.keep_most_visible(pixels, [0, 6], 3))
    for mask in masks:
        np.testing.assert_array_equal(mask, [True, True, False, True, False, False])


def test_the_noisy_width_cut_is_the_rule_on_its_candidates(tmp_path):
    """Views of up to 60 detections with many equal pixel counts, and false positives (whose
    pixels tie with real ones too), observed 48 wide: each view's output is its uncut
    candidates (the same model observed wide enough for all) cut by `keep_most_visible`."""
    model = load_perception("noisy:5", parameters=with_values(
        tmp_path, severity=5, fp_rate=3, detect_a=30, detect_max=1.0))
    n, k_in, width = 10_000, 60, MAX_DETECTIONS
    obs = make_obs(n=n, k=k_in, seed=3)
    rng = np.random.default_rng(5)
    real = np.arange(k_in)[None, :] < obs["count"][:, None]
    obs["pixels"][real] = rng.choice([MIN_PIXELS, MIN_PIXELS + 1, 30, 64], real.sum())
    keys = (np.arange(n), np.full(n, 4), np.arange(n) * 3 + 1)
    wide = model.apply(obs, *keys, width=k_in + model.max_false_positives)
    cut = model.apply(obs, *keys, width=width)
    over = wide["count"] > width
    assert over.sum() > 1000  # the cut ran on many views
    ties = sum(len(np.unique(wide["pixels"][v, :wide["count"][v]])) < wide["count"][v]
               for v in np.flatnonzero(over))
    assert ties == over.sum()
    offsets = np.concatenate([[0], np.cumsum(wide["count"])]).astype(np.int64)
    flat_pixels = np.concatenate([wide["pixels"][v, :c] for v, c in enumerate(wide["count"])])
    keep = rules.keep_most_visible(flat_pixels, offsets, width)
    for v in range(n):
        mask = keep[offsets[v]:offsets[v + 1]]
        assert cut["count"][v] == mask.sum()
        for key in KEYS:
            np.testing.assert_array_equal(cut[key][v, :cut["count"][v]],
                                          wide[key][v, :wide["count"][v]][mask], err_msg=f"{key}, view {v}")
