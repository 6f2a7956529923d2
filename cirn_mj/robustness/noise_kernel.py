"""The compiled core of the `noisy` perception model (`cirn_mj.robustness.perception`): one pass per view.

`NoisyPerception.apply` used to be some forty numpy passes over the batch; each pass is cheap
but their overhead made a noisy vector env step about 3.5x a clean one. Here a numba kernel
does a view's misses, flicker, box error, false positives and the width cut in one loop, and
the hash helpers the tests use are compiled from the same scalar functions, so there is one
implementation of every draw.

Every draw is a pure function of integer keys: splitmix64 (wrapping uint64 arithmetic) chains
the keys, `unit32` and `two_uniforms` turn hash bits into uniforms, and Gaussians are
read from a table of 2^16 normal quantiles, four per hash (16 bits each): no transcendental
function is evaluated per detection (the quantiles are computed once, in float64, by
`statistics.NormalDist`; the Gaussians are truncated at +-4.3 sigma, the quantile of
1 - 2^-17), so the noise does not hang on numpy's CPU-specific SIMD log/sin/cos. A false
positive's size still goes through one `exp` (libm), so a 1-ulp libm difference on another
platform could move one such box by a pixel.

The noisy width cut calls the rule's own compiled cut on a view's candidates
(`cirn_mj.spec.cut_kernel.most_visible`, which `rules.keep_most_visible` runs too), so the cut
and its tie rule have one implementation. numba's on-disk cache does not notice a change to a
compiled function in another file that a cached one calls (numba issue #1833): after editing
`cut_kernel.py` or the padding (`gather_kernel.pad_view`, inlined here), delete this folder's
`__pycache__/noise_kernel.*.nb*` (a fresh install has none; `tests/test_detection_cut.py`
compares the two cuts on 10,000 views).
"""

from __future__ import annotations

from functools import cache
from statistics import NormalDist

import numba
import numpy as np

from cirn_mj.robustness.gather_kernel import pad_view
from cirn_mj.spec.cut_kernel import most_visible

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S16, _S27, _S30, _S31, _S32, _S40, _S48 = (np.uint64(s) for s in (16, 27, 30, 31, 32, 40, 48))
_LOW16 = np.uint64(0xFFFF)
_LOW32 = np.uint64(0xFFFFFFFF)
_ONE = np.uint64(1)

# One stream per use, so that no two draws share a key.
PHASE, BOX, FP_COUNT, FP_PICK, FP_PLACE, FP_SIZE = range(1, 7)

GAUSSIAN_BITS = 16


@cache
def gaussian_table() -> np.ndarray:
    """(2^16,) float32: the standard normal's quantiles at (i + 0.5) / 2^16."""
    inv = NormalDist().inv_cdf
    n = 1 << GAUSSIAN_BITS
    return np.array([inv((i + 0.5) / n) for i in range(n)], dtype=np.float32)


# error_model="numpy": a float division by zero would give inf, not raise, so numba checks
# no divisor (none here can be zero: each is clamped away from it); the results are the same
# bits, and the kernel some 10% faster
_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_jit
def mix(x):
    """splitmix64's finaliser of x + golden ratio: a bijective, well-mixing map of uint64."""
    z = np.uint64(x) + _GOLDEN
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@_jit
def as_bits(key):
    """An integer key (signed or not) as its 64-bit two's-complement pattern."""
    return np.uint64(np.int64(key)) if key < 0 else np.uint64(key)


@_jit
def chain(stream, k1, k2, k3):
    """The hash of (stream, k1, k2, k3): each key mixed into the previous hash."""
    h = mix(np.uint64(stream))
    h = mix(h ^ as_bits(k1))
    h = mix(h ^ as_bits(k2))
    return mix(h ^ as_bits(k3))


@_jit
def unit32(h):
    """One uniform in (0, 1) (float32, 24 bits) from a hash's top bits."""
    # through int64: a signed conversion is one instruction, an unsigned one a branchy sequence
    return (np.float32(np.int64(h >> _S40)) + np.float32(0.5)) * np.float32(2.0 ** -24)


@_jit
def two_uniforms(h):
    """Two independent uniforms in (0, 1) (float64, 32 bits each) from one hash."""
    return ((np.float64(np.int64(h >> _S32)) + 0.5) * 2.0 ** -32,
            (np.float64(np.int64(h & _LOW32)) + 0.5) * 2.0 ** -32)


@_jit
def flicker(base, step, flicker_steps):
    """A uniform in (0, 1) per (seed, instance) hash `base` that varies slowly with `step`:
    value noise with uniform knots every `flicker_steps` steps (at a phase of its own),
    interpolated linearly and mapped through the exact CDF of `(1 - f) U0 + f U1`, so that
    it is uniform at every step. Steps `2 * flicker_steps` apart are independent."""
    t = step * (1.0 / flicker_steps) + np.float64(np.int64(base >> _S40)) * 2.0 ** -24
    knot = np.floor(t)
    f = np.float32(t - knot)
    k = as_bits(np.int64(knot))
    u0 = unit32(mix(base ^ k))
    u1 = unit32(mix(base ^ (k + _ONE)))
    x = u0 + f * (u1 - u0)
    # the CDF of x: density x / (lo hi) on [0, lo], 1 / hi on [lo, hi], (1 - x) / (lo hi) on
    # [hi, 1], with lo = min(f, 1 - f), hi = 1 - lo; integrated piece by piece
    one, half = np.float32(1.0), np.float32(0.5)
    lo = min(f, one - f)
    hi = one - lo
    inv = half / max(lo * hi, np.float32(1e-30))
    a = min(x, lo)
    c = one - max(x, hi)
    return (a * a + lo * lo - c * c) * inv + (min(max(x, lo), hi) - lo) / hi


@_jit
def hash_array(stream, keys):
    """`chain`-style hash of each column of `keys` ((n_keys, n) int64) for a stream."""
    out = np.empty(keys.shape[1], dtype=np.uint64)
    s = mix(np.uint64(stream))
    for i in range(keys.shape[1]):
        h = s
        for j in range(keys.shape[0]):
            h = mix(h ^ as_bits(keys[j, i]))
        out[i] = h
    return out


@_jit
def flicker_array(seed, instance, step, flicker_steps):
    """`flicker` of each (seed, instance, step) triple (equal-length int64 arrays)."""
    out = np.empty(len(seed), dtype=np.float32)
    phase = mix(np.uint64(PHASE))
    for i in range(len(seed)):
        base = mix(mix(phase ^ as_bits(seed[i])) ^ as_bits(instance[i]))
        out[i] = flicker(base, step[i], flicker_steps)
    return out


@_jit
def _count_at_most(cdf, u):
    """How many entries of the increasing `cdf` are <= u (searchsorted, side right)."""
    lo, hi = 0, len(cdf)
    while lo < hi:
        mid = (lo + hi) // 2
        if cdf[mid] <= u:
            lo = mid + 1
        else:
            hi = mid
    return lo


@_jit
def apply_noise(class_id, instance, boxes, pixels, distance, offset, count, k_in, seed, step,
                state, detect_table, gauss, flicker_steps, center_std, size_std, poisson_cdf,
                confusion_cdf, fp_size_std, size, min_pixels, false_positive,
                out_class, out_instance, out_boxes, out_pixels, out_distance, out_count):
    """The noisy observation of each of the n views (see `cirn_mj.robustness.perception` for the model),
    written into the `out_*` arrays (n, k), padding included.

    The input detections are flat (rows; `boxes` (rows, 4)), in any layout: view v's are the
    min(count[v], k_in) rows from offset[v]. So a vector env's table of every state's
    detections is read where it lies, with no gathered copy per step, and stacked (n, k_in)
    arrays are the same with offset[v] = v * k_in.

    One loop, longer than the project's functions: split into four inlined numba parts (the
    seen detections, the false positives, the cut, the padding) it made the same bytes but a
    noisy `VectorObjectNavEnv` step about 9% slower (4,096 envs, alternating runs, 2026-12-24)."""
    n = len(count)
    k = out_class.shape[1]
    n_table = len(detect_table)
    phase = mix(np.uint64(PHASE))
    g_mask = np.uint64((1 << GAUSSIAN_BITS) - 1)
    cap = k_in + len(poisson_cdf)
    # When a view's candidates (its detections still seen, then its false positives) cannot
    # outnumber the output's slots, they are written in place; otherwise into these, and the
    # width cut picks the ones that go out.
    direct = cap <= k
    c_class = np.empty(cap, dtype=out_class.dtype)
    c_inst = np.empty(cap, dtype=out_instance.dtype)
    c_box = np.empty((cap, 4), dtype=out_boxes.dtype)
    c_pix = np.empty(cap, dtype=out_pixels.dtype)
    c_dist = np.empty(cap, dtype=out_distance.dtype)
    c_keep = np.empty(cap, dtype=np.bool_)
    half = np.float32(0.5)
    c_std, s_std = np.float32(center_std), np.float32(size_std)
    top = np.float32(size - 1)
    for v in range(n):
        if direct:
            d_class, d_inst, d_box = out_class[v], out_instance[v], out_boxes[v]
            d_pix, d_dist = out_pixels[v], out_distance[v]
        else:
            d_class, d_inst, d_box, d_pix, d_dist = c_class, c_inst, c_box, c_pix, c_dist
        m = 0
        first = offset[v]
        real = min(count[v], k_in)
        seed_phase = mix(phase ^ as_bits(seed[v]))
        box_key = chain(BOX, seed[v], step[v], state[v])
        for i in range(real):
            r = first + i
            inst = instance[r]
            p = detect_table[min(max(pixels[r], 0), n_table - 1)]
            if not flicker(mix(seed_phase ^ as_bits(inst)), step[v], flicker_steps) < p:
                continue  # missed at this step
            x1, y1 = np.float32(boxes[r, 0]), np.float32(boxes[r, 1])
            x2, y2 = np.float32(boxes[r, 2]), np.float32(boxes[r, 3])
            h = mix(box_key ^ as_bits(inst))
            w, ht = x2 - x1, y2 - y1
            cx = half * (x1 + x2) + c_std * w * gauss[h >> _S48]
            cy = half * (y1 + y2) + c_std * ht * gauss[(h >> _S32) & g_mask]
            hw = max(w * (np.float32(1.0) + s_std * gauss[(h >> _S16) & g_mask]), np.float32(1.0)) * half
            hh = max(ht * (np.float32(1.0) + s_std * gauss[h & g_mask]), np.float32(1.0)) * half
            lx = min(max(np.rint(cx - hw), np.float32(0.0)), top)
            ly = min(max(np.rint(cy - hh), np.float32(0.0)), top)
            d_box[m, 0], d_box[m, 1] = lx, ly
            d_box[m, 2] = min(max(np.rint(cx + hw), lx + 1), np.float32(size))
            d_box[m, 3] = min(max(np.rint(cy + hh), ly + 1), np.float32(size))
            d_class[m], d_inst[m] = class_id[r], inst
            d_pix[m], d_dist[m] = pixels[r], distance[r]
            m += 1
        if len(poisson_cdf) and real > 0:
            view_key = chain(FP_COUNT, seed[v], step[v], state[v])
            u, _ = two_uniforms(view_key)
            for j in range(_count_at_most(poisson_cdf, u)):
                key = mix(view_key ^ np.uint64(j))
                u_src, u_cls = two_uniforms(mix(key ^ np.uint64(FP_PICK)))
                u_x, u_y = two_uniforms(mix(key ^ np.uint64(FP_PLACE)))
                g = mix(key ^ np.uint64(FP_SIZE))
                src = first + min(int(u_src * real), real - 1)
                sw = max(np.float64(boxes[src, 2] - boxes[src, 0]), 1.0)
                sh = max(np.float64(boxes[src, 3] - boxes[src, 1]), 1.0)
                fw = min(max(np.rint(sw * np.exp(fp_size_std * gauss[g >> _S48])), 4.0), size)
                fh = min(max(np.rint(sh * np.exp(fp_size_std * gauss[(g >> _S32) & g_mask])), 4.0), size)
                fx = np.floor(u_x * (size - fw + 1))
                fy = np.floor(u_y * (size - fh + 1))
                d_box[m, 0], d_box[m, 1], d_box[m, 2], d_box[m, 3] = fx, fy, fx + fw, fy + fh
                d_class[m] = _count_at_most(confusion_cdf[class_id[src]], u_cls)
                d_inst[m] = false_positive
                pix = np.rint(pixels[src] * (fw * fh) / (sw * sh))
                d_pix[m] = min(max(pix, min_pixels), fw * fh)
                d_dist[m] = distance[src]
                m += 1
        if direct:
            out = m
        else:
            # too many for the width: the rule's cut (`most_visible`) picks the ones that
            # go out, in their order
            most_visible(c_pix, 0, m, k, c_keep)
            out = 0
            for a in range(m):
                if not c_keep[a]:
                    continue
                out_class[v, out], out_instance[v, out] = c_class[a], c_inst[a]
                for d in range(4):
                    out_boxes[v, out, d] = c_box[a, d]
                out_pixels[v, out], out_distance[v, out] = c_pix[a], c_dist[a]
                out += 1
        out_count[v] = out
        pad_view(out_class, out_instance, out_boxes, out_pixels, out_distance, v, out)


__all__ = ["apply_noise", "flicker_array", "gaussian_table", "hash_array"]
