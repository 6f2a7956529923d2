"""Perception models: what the agent observes of a view's ground-truth detections.

A model sits between the detector (or the navigation cache) and the agent: it takes the
observation arrays the envs build (`class_id`, `instance`, `boxes`, `pixels`, `distance`,
`count`; see `env.pack_detections` and `VectorObjectNavEnv._observe`) and returns arrays of
the same keys, dtypes and width. The task's success rule keeps reading ground truth; a model
changes only what the agent is shown.

- `gt`: the ground truth, unchanged (the input dict itself is returned).
- `noisy:S`, severity S in 0..5 (0 is `gt`, bit for bit), parameters per severity in
  `tasks/perception/noisy.toml`. In the manner of RobustNav's graded corruptions:

  * **misses**: an instance is detected with probability
    `p = detect_max * sigmoid(detect_a + detect_b * log(pixels))`, so small and far (few
    visible pixels) objects go missing first.
  * **flicker**: whether it is detected is `v < p`, with `v` a slowly varying uniform per
    (episode seed, instance): value noise with uniform knots every `flicker_steps` steps
    (at a phase of its own per instance), interpolated linearly and mapped through the exact
    CDF of that interpolation, so `v` is uniform at every step while consecutive steps are
    strongly correlated and steps `2 * flicker_steps` apart are independent. The same object at the same step is seen or missed whatever the view.
  * **box error**: the centre moves by Gaussians of std `center_std` x the box's width /
    height, the width and height change by Gaussians of std `size_std` x themselves (at
    least 1 px); the box is rounded to ints and clipped to the image, x2 > x1, y2 > y1.
    Pixels and distance are unchanged.
  * **false positives**: a Poisson number (rate `fp_rate` per view and step, truncated
    where the tail falls below 1e-9) of spurious boxes. Each copies a *source* detection
    of the view, drawn uniformly among its ground-truth detections: its class is drawn
    over the whole vocabulary with weight `exp(similarity(source, class) / fp_temperature)`
    (the source's own class excluded; the target class included at its weight, which is
    what misleads a similarity-driven agent); its box is the source's width and height
    scaled by `exp(fp_size_std * N(0, 1))` each (4 px at least), placed uniformly inside the
    image; its pixels the source's scaled by the area ratio (at least `MIN_PIXELS`, at most
    the box's area); its distance the source's. A view without ground-truth detections
    gets none. A false positive's instance id is `FALSE_POSITIVE` (-2): negative, so the
    env can exclude it (`is_false_positive`), and distinct from padding's -1.

  Output rows: the detections still seen in instance order (as the envs give them), then
  the false positives; padding after `count` as the envs pad (class and instance -1, zero
  boxes, pixels and distance). Where false positives overflow the width K, the detections
  with fewest pixels go (ties: the later), as `rules.keep_most_visible` cuts.

All noise is a pure function of (episode seed, step, view state id, instance id, false
positive index): a counter-based hash (splitmix64 in wrapping uint64 arithmetic) turns the
integer keys into uniforms, Box-Muller into Gaussians. No generator is built or carried, so
the single env (one view) and the vector env (N views) observe the same thing given the same
keys, and a replay is exact. Callers must pass the same state id in both (e.g. the scene's
own state id, not the vector env's global one) and count steps alike (0 at reset).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields
from functools import cached_property
from pathlib import Path

import numpy as np

from cirn_mj.errors import CirnError, unknown
from cirn_mj.rules import MIN_PIXELS
from cirn_mj.taxonomy import VOCABULARY

IMAGE_SIZE = 300  # as cirn_mj.sim.IMAGE_SIZE (not imported: that would load MuJoCo)
FALSE_POSITIVE = -2  # instance id of a false positive (padding is -1)
SEVERITIES = range(6)
MODELS = ("gt", "noisy:0..5")
DETECTION_KEYS = ("class_id", "instance", "boxes", "pixels", "distance")


def is_false_positive(instance) -> np.ndarray:
    """Per detection slot: a false positive (instance id `FALSE_POSITIVE`)."""
    return np.asarray(instance) == FALSE_POSITIVE


# --- counter-based noise -----------------------------------------------------------------------
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S32, _S40 = (np.uint64(s) for s in (30, 27, 31, 32, 40))
_LOW32 = np.uint64(0xFFFFFFFF)
_LOW24 = np.uint64(0xFFFFFF)
_TWO_M32 = 2.0 ** -32

# One stream per use, so that no two draws share a key.
_PHASE, _KNOT, _BOX_CENTRE, _BOX_SIZE, _FP_COUNT, _FP_PICK, _FP_PLACE, _FP_SIZE = range(1, 9)


def _u64(key) -> np.ndarray:
    """An integer key (any signed or unsigned integer array or scalar) as uint64 bits."""
    a = np.asarray(key)
    if a.dtype == np.uint64:
        return a
    return a.astype(np.int64).view(np.uint64) if a.ndim else np.uint64(int(a) % 2 ** 64)


def _mix(x: np.ndarray) -> np.ndarray:
    """splitmix64: a bijective, well-mixing map of uint64 (wraps, as uint64 arithmetic does)."""
    if not isinstance(x, np.ndarray) or x.ndim == 0:  # scalars warn on wrapping; arrays do not
        with np.errstate(over="ignore"):
            return _mix(np.atleast_1d(np.uint64(x)))[0]
    z = x + _GOLDEN
    z ^= z >> _S30
    z *= _M1
    z ^= z >> _S27
    z *= _M2
    z ^= z >> _S31
    return z


def hash_keys(stream: int, *keys) -> np.ndarray:
    """uint64 hash of integer keys (broadcast together), one per element: pure, vectorised."""
    h = _STREAM[stream] if stream in _STREAM else _mix(np.uint64(stream))
    for key in keys:
        h = _mix(h ^ _u64(key))
    return h


def _unit(h: np.ndarray) -> np.ndarray:
    """One uniform in (0, 1) (float64, 2^-53 resolution) from each hash."""
    return ((h >> _S11).astype(np.float64) + 0.5) * 2.0 ** -53


def _unit32(h: np.ndarray) -> np.ndarray:
    """One uniform in (0, 1) (float32, 2^-24 resolution) from each hash."""
    return ((h >> _S40).astype(np.float32) + np.float32(0.5)) * np.float32(2.0 ** -24)


_ONE = np.uint64(1)
_BOX_STREAMS = np.array([0, _BOX_SIZE], dtype=np.uint64)
_S11 = np.uint64(11)
_STREAM = {s: _mix(np.uint64(s)) for s in range(1, 9)}


def uniforms(h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two independent uniforms in (0, 1) (float64, 2^-32 resolution) from each hash."""
    hi = (h >> _S32).astype(np.float64)
    lo = (h & _LOW32).astype(np.float64)
    return (hi + 0.5) * _TWO_M32, (lo + 0.5) * _TWO_M32


def gaussians(h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two independent standard normals (float32) from each hash (Box-Muller on two 24-bit
    uniforms: float32 is plenty for box errors and twice as fast)."""
    u1 = ((h >> _S40).astype(np.float32) + np.float32(0.5)) * np.float32(2.0 ** -24)
    angle = (h & _LOW24).astype(np.float32) * np.float32(2.0 * np.pi * 2.0 ** -24)
    r = np.sqrt(np.float32(-2.0) * np.log(u1))
    return r * np.cos(angle), r * np.sin(angle)


def flicker_uniform(seed, instance, step, flicker_steps: float) -> np.ndarray:
    """A uniform in (0, 1) per (seed, instance) that varies slowly with `step`: value noise
    with uniform knots every `flicker_steps` steps (at a phase of the instance's own),
    interpolated linearly and mapped through the exact CDF of the interpolation
    `(1 - f) U0 + f U1`, so that it is uniform at every step. Steps `2 * flicker_steps` or
    more apart are independent. Arguments broadcast together."""
    return _flicker(hash_keys(_PHASE, seed, instance), np.asarray(step), flicker_steps)


def _flicker(base: np.ndarray, step: np.ndarray, flicker_steps: float) -> np.ndarray:
    """`flicker_uniform` from the hash of (seed, instance) (float32, 24-bit resolution)."""
    t = step * (1.0 / flicker_steps) + (base >> _S40).astype(np.float64) * 2.0 ** -24
    knot = np.floor(t)
    f = (t - knot).astype(np.float32)
    knot = _u64(knot.astype(np.int64))
    u0 = _unit32(_mix(base ^ knot))
    u1 = _unit32(_mix(base ^ (knot + _ONE)))
    x = u0 + f * (u1 - u0)
    # the CDF of x = (1 - f) U0 + f U1: density x / (lo hi) on [0, lo], 1 / hi on [lo, hi],
    # (1 - x) / (lo hi) on [hi, 1], with lo = min(f, 1 - f), hi = 1 - lo; integrated piece
    # by piece
    lo = np.minimum(f, 1 - f)
    hi = 1 - lo
    inv = np.float32(0.5) / np.maximum(lo * hi, np.float32(1e-30))
    a = np.minimum(x, lo)
    c = 1 - np.maximum(x, hi)
    return (a * a + lo * lo - c * c) * inv + (np.clip(x, lo, hi) - lo) / hi


# --- parameters --------------------------------------------------------------------------------
@dataclass(frozen=True)
class NoiseParameters:
    """One severity's parameters (see the module docstring for what each does)."""

    detect_a: float
    detect_b: float
    detect_max: float
    center_std: float
    size_std: float
    fp_rate: float
    fp_temperature: float
    fp_size_std: float
    flicker_steps: float

    def detection_probability(self, pixels) -> np.ndarray:
        """Probability of detecting an instance with `pixels` visible pixels."""
        logp = np.log(np.maximum(np.asarray(pixels, dtype=np.float64), 1.0))
        return self.detect_max / (1.0 + np.exp(-(self.detect_a + self.detect_b * logp)))


# key: (what it must be, check)
_RULES = {
    "detect_a": ("a finite number", lambda v: True),
    "detect_b": ("a number >= 0 (detection must not fall as objects grow)", lambda v: v >= 0),
    "detect_max": ("a probability in [0, 1]", lambda v: 0 <= v <= 1),
    "center_std": ("a std >= 0 (a fraction of the box's width / height)", lambda v: v >= 0),
    "size_std": ("a std >= 0 (a fraction of the box's width / height)", lambda v: v >= 0),
    "fp_rate": ("a rate in [0, 20] false positives per view", lambda v: 0 <= v <= 20),
    "fp_temperature": ("a temperature > 0", lambda v: v > 0),
    "fp_size_std": ("a std >= 0 (of the log of the size)", lambda v: v >= 0),
    "flicker_steps": ("a number of steps >= 1", lambda v: v >= 1),
}
assert tuple(_RULES) == tuple(f.name for f in fields(NoiseParameters))


def default_parameters_file() -> Path:
    """`tasks/perception/noisy.toml` (in a wheel, `cirn_mj/tasks/perception/noisy.toml`)."""
    from cirn_mj.paths import suites_dir

    return suites_dir() / "perception" / "noisy.toml"


def parse_noise_parameters(text: str, source: str) -> dict[int, NoiseParameters]:
    """Severity -> parameters from a noise file's text (tables `[1]` .. `[5]`), every value
    checked; `source` names the file in errors."""
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise CirnError(f"perception file {source} is not valid TOML ({error})") from None
    wanted = [str(s) for s in SEVERITIES if s]
    extra = sorted(set(raw) - set(wanted))
    if extra:
        raise CirnError(f"perception file {source} has unknown table [{extra[0]}]; allowed: "
                        f"severities {', '.join(f'[{s}]' for s in wanted)}")
    out = {}
    for name in wanted:
        table = raw.get(name)
        if not isinstance(table, dict):
            raise CirnError(f"perception file {source} lacks the table [{name}] (severity {name})")
        bad_keys = sorted(set(table) - set(_RULES))
        if bad_keys:
            raise CirnError(f"perception file {source}, [{name}]: unknown key {bad_keys[0]!r}; "
                            f"allowed: {', '.join(_RULES)}")
        missing = [k for k in _RULES if k not in table]
        if missing:
            raise CirnError(f"perception file {source}, [{name}] lacks {', '.join(missing)}")
        values = {}
        for key, (what, ok) in _RULES.items():
            v = table[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                    or not ok(v):
                raise CirnError(f"perception file {source}, [{name}] {key} = {v!r} is not "
                                f"allowed; it must be {what}")
            values[key] = float(v)
        out[int(name)] = NoiseParameters(**values)
    return out


# --- models ------------------------------------------------------------------------------------
class PerceptionModel:
    """Turns ground-truth detections into what the agent observes."""

    name = "gt"

    @property
    def identity(self) -> bool:
        """True when the agent observes the ground truth unchanged."""
        return True

    @property
    def max_false_positives(self) -> int:
        """The most false positives a view can get: a batch of views whose real detections
        number at most n needs only n + this many slots (never more than MAX_DETECTIONS)."""
        return 0

    def apply(self, obs: dict, episode_seed, step, state) -> dict:
        """Observations stacked over N views (detection arrays (N, K), `count` (N,)), with
        per-view `episode_seed`, `step` and `state` (each (N,) integers). Returns a dict of
        the same keys; keys other than the detections' pass through."""
        return obs

    def apply_one(self, obs: dict, episode_seed: int, step: int, state: int) -> dict:
        """`apply` for one view's unstacked arrays (as `ObjectNavEnv` gives them; `count` an
        int): the same result as row of a batch with the same keys."""
        return obs

    def __repr__(self) -> str:
        return f"<perception {self.name}>"


class GroundTruth(PerceptionModel):
    """The detections as they are."""


class NoisyPerception(PerceptionModel):
    """Misses, flicker, box error and false positives (module docstring); severity 0 is gt."""

    def __init__(self, severity: int, parameters: NoiseParameters | None, embeddings=None,
                 size: int = IMAGE_SIZE):
        self.severity, self.parameters, self.size = severity, parameters, int(size)
        self.name = f"noisy:{severity}"
        self._embeddings = embeddings

    @property
    def identity(self) -> bool:
        return self.severity == 0

    @property
    def max_false_positives(self) -> int:
        if self.severity == 0 or self.parameters.fp_rate == 0:
            return 0
        return len(self._poisson_cdf)  # the count is drawn by searchsorted over this CDF

    # confusion of classes: row s is the CDF of the class a false positive from s shows
    @cached_property
    def confusion(self) -> np.ndarray:
        """(V, V) probabilities: row s, the class a false positive copied from class s shows."""
        from cirn_mj.embeddings import load_embeddings

        emb = self._embeddings or load_embeddings()
        sim = np.stack([emb.similarities(name, VOCABULARY) for name in VOCABULARY]) \
            if tuple(getattr(emb, "names", ())) != VOCABULARY else np.asarray(emb.matrix())
        logits = sim / self.parameters.fp_temperature
        logits = logits - logits.max(axis=1, keepdims=True)
        weights = np.exp(logits)
        np.fill_diagonal(weights, 0.0)
        return weights / weights.sum(axis=1, keepdims=True)

    @cached_property
    def _confusion_cdf(self) -> np.ndarray:
        cdf = np.cumsum(self.confusion, axis=1)
        cdf[:, -1] = np.inf  # u < 1 always lands inside
        return cdf

    @cached_property
    def _detect_table(self) -> np.ndarray:
        """Detection probability by pixel count, 0 .. the image's area."""
        table = self.parameters.detection_probability(np.arange(self.size * self.size + 1))
        return table.astype(np.float32)

    @cached_property
    def _poisson_cdf(self) -> np.ndarray:
        """P(N <= k) for k = 0 .. cap - 1 where P(N > cap) < 1e-9; N <= cap."""
        lam = self.parameters.fp_rate
        cdf, term, k = [], math.exp(-lam), 0
        total = term
        while 1.0 - total > 1e-9 and k < 200:
            cdf.append(total)
            k += 1
            term *= lam / k
            total += term
        return np.array(cdf, dtype=np.float64)

    def apply_one(self, obs, episode_seed, step, state):
        if self.severity == 0:
            return obs
        stacked = {k: np.asarray(obs[k])[None] for k in DETECTION_KEYS}
        stacked["count"] = np.array([obs["count"]], dtype=np.int64)
        seen = self.apply(stacked, np.array([episode_seed]), np.array([step]), np.array([state]))
        out = dict(obs)
        out.update({k: seen[k][0] for k in DETECTION_KEYS})
        out["count"] = int(seen["count"][0])
        return out

    def apply(self, obs, episode_seed, step, state):
        if self.severity == 0:
            return obs
        P = self.parameters
        class_id, instance = np.asarray(obs["class_id"]), np.asarray(obs["instance"])
        boxes, pixels = np.asarray(obs["boxes"]), np.asarray(obs["pixels"])
        distance, count = np.asarray(obs["distance"]), np.asarray(obs["count"])
        n, k = class_id.shape
        seed = _u64(np.broadcast_to(np.asarray(episode_seed, dtype=np.int64), (n,)))
        step = np.broadcast_to(np.asarray(step, dtype=np.int64), (n,))
        state = np.broadcast_to(np.asarray(state, dtype=np.int64), (n,))
        valid = np.arange(k) < count[:, None]
        flat = np.flatnonzero(valid)
        rows = flat // k
        inst, pix = instance.reshape(-1)[flat], pixels.reshape(-1)[flat]

        # misses and flicker: v(seed, instance, step) < p(pixels)
        p = self._detect_table[np.minimum(pix, len(self._detect_table) - 1)]
        base = _mix(hash_keys(_PHASE, seed)[rows] ^ _u64(inst))
        seen = _flicker(base, step[rows], P.flicker_steps) < p
        flat, rows, inst, pix = flat[seen], rows[seen], inst[seen], pix[seen]
        box = boxes.reshape(-1, 4)[flat]
        cls, dist = class_id.reshape(-1)[flat], distance.reshape(-1)[flat]

        # box error on the detections still seen
        if P.center_std or P.size_std:
            key = hash_keys(_BOX_CENTRE, seed, step, state)  # per view
            key = _mix(key[rows, None] ^ _u64(inst)[:, None] ^ _BOX_STREAMS)  # (M, 2)
            g_centre, g_size = gaussians(key)  # (M, 2) each: x and y, width and height
            box = box.astype(np.float32)
            lo, hi = box[:, :2], box[:, 2:]
            wh = hi - lo
            centre = 0.5 * (lo + hi) + np.float32(P.center_std) * wh * g_centre
            half = np.maximum(wh * (1 + np.float32(P.size_std) * g_size), 1) * np.float32(0.5)
            lo = np.clip(np.rint(centre - half), 0, self.size - 1)
            hi = np.clip(np.rint(centre + half), lo + 1, self.size)
            box = np.concatenate([lo, hi], axis=1)
        real = (rows, None, cls, inst, box.astype(np.int32, copy=False), pix, dist)

        fps = self._false_positives(seed, step, state, class_id, boxes, pixels, distance, count)
        return self._assemble(obs, n, k, real, fps)

    def _false_positives(self, seed, step, state, class_id, boxes, pixels, distance, count):
        """(view, index within the view's false positives, class, box, pixels, distance)."""
        P, s = self.parameters, self.size
        if P.fp_rate == 0:
            return None
        view_key = hash_keys(_FP_COUNT, seed, step, state)
        u, _ = uniforms(view_key)
        n_fp = np.searchsorted(self._poisson_cdf, u, side="right")
        n_fp[count <= 0] = 0
        total = int(n_fp.sum())
        if total == 0:
            return None
        rows = np.repeat(np.arange(len(n_fp)), n_fp)
        j = np.arange(total) - np.repeat(np.cumsum(n_fp) - n_fp, n_fp)
        key = _mix(view_key[rows] ^ _u64(j))
        u_src, u_cls = uniforms(_mix(key ^ np.uint64(_FP_PICK)))
        u_x, u_y = uniforms(_mix(key ^ np.uint64(_FP_PLACE)))
        g_w, g_h = gaussians(_mix(key ^ np.uint64(_FP_SIZE)))
        src = np.minimum((u_src * count[rows]).astype(np.int64), count[rows] - 1)
        src_class = class_id[rows, src]
        cls = (self._confusion_cdf[src_class] <= u_cls[:, None]).sum(axis=1)
        src_box = boxes[rows, src].astype(np.float64)
        sw = np.maximum(src_box[:, 2] - src_box[:, 0], 1.0)
        sh = np.maximum(src_box[:, 3] - src_box[:, 1], 1.0)
        w = np.clip(np.rint(sw * np.exp(P.fp_size_std * g_w)), 4, s)
        h = np.clip(np.rint(sh * np.exp(P.fp_size_std * g_h)), 4, s)
        x1 = np.floor(u_x * (s - w + 1))
        y1 = np.floor(u_y * (s - h + 1))
        box = np.stack([x1, y1, x1 + w, y1 + h], axis=-1).astype(np.int32)
        pix = np.rint(pixels[rows, src] * (w * h) / (sw * sh))
        pix = np.clip(pix, MIN_PIXELS, w * h).astype(pixels.dtype)
        return rows, j, cls.astype(class_id.dtype), box, pix, distance[rows, src]

    def _assemble(self, obs, n, k, real, fps) -> dict:
        """Output arrays: per view its detections still seen (in their order, which is
        instance order), then its false positives; cut to `k` by fewest pixels."""
        rows, _, cls, inst, box, pix, dist = real
        n_real = np.bincount(rows, minlength=n)
        pos = np.arange(len(rows)) - (np.cumsum(n_real) - n_real)[rows]
        if fps is not None:
            f_rows, f_j, f_cls, f_box, f_pix, f_dist = fps
            rows = np.concatenate([rows, f_rows])
            pos = np.concatenate([pos, n_real[f_rows] + f_j])
            cls = np.concatenate([cls, f_cls])
            inst = np.concatenate([inst, np.full(len(f_rows), FALSE_POSITIVE, inst.dtype)])
            box = np.concatenate([box, f_box])
            pix = np.concatenate([pix, f_pix])
            dist = np.concatenate([dist, f_dist])
            over = pos >= k
            if over.any():  # rare: false positives overflow the width
                keep = np.ones(len(rows), dtype=bool)
                for view in np.unique(rows[over]):
                    mine = np.flatnonzero(rows == view)
                    mine = mine[np.argsort(pos[mine], kind="stable")]  # the view's order
                    drop = mine[np.argsort(-pix[mine].astype(np.int64), kind="stable")[k:]]
                    keep[drop] = False
                    kept = mine[keep[mine]]
                    pos[kept] = np.arange(len(kept))
                rows, pos, cls, inst, box, pix, dist = (
                    a[keep] for a in (rows, pos, cls, inst, box, pix, dist))
        out = dict(obs)
        src = {key: np.asarray(obs[key]) for key in DETECTION_KEYS}
        out["class_id"] = np.full((n, k), -1, src["class_id"].dtype)
        out["instance"] = np.full((n, k), -1, src["instance"].dtype)
        out["boxes"] = np.zeros((n, k, 4), src["boxes"].dtype)
        out["pixels"] = np.zeros((n, k), src["pixels"].dtype)
        out["distance"] = np.zeros((n, k), src["distance"].dtype)
        at = rows * k + pos
        out["class_id"].reshape(-1)[at] = cls
        out["instance"].reshape(-1)[at] = inst
        out["boxes"].reshape(-1, 4)[at] = box
        out["pixels"].reshape(-1)[at] = pix
        out["distance"].reshape(-1)[at] = dist
        out["count"] = np.bincount(rows, minlength=n).astype(np.asarray(obs["count"]).dtype)
        return out


def as_perception(model) -> PerceptionModel:
    """A `PerceptionModel` given as one or by its spec ("gt", "noisy:3")."""
    return model if isinstance(model, PerceptionModel) else load_perception(str(model))


def load_perception(spec: str, parameters: str | Path | None = None, embeddings=None,
                    size: int = IMAGE_SIZE) -> PerceptionModel:
    """A perception model from its spec: "gt", or "noisy:S" with severity S in 0..5.
    `parameters`: the noise file (default `tasks/perception/noisy.toml`)."""
    if not isinstance(spec, str):
        raise CirnError(f"perception model {spec!r} must be a string; allowed: {', '.join(MODELS)}")
    name, sep, arg = spec.strip().partition(":")
    if name == "gt":
        if sep:
            raise CirnError(f"perception model {spec!r}: gt takes no severity; allowed: "
                            f"{', '.join(MODELS)}")
        return GroundTruth()
    if name != "noisy":
        raise unknown("perception model", spec, MODELS)
    try:
        severity = int(arg.strip())
    except ValueError:
        raise CirnError(f"perception model {spec!r} needs a severity 0..5, e.g. 'noisy:3'") from None
    if severity not in SEVERITIES:
        raise CirnError(f"perception severity {severity} in {spec!r} is out of range; allowed: "
                        f"0..5 (0 is ground truth)")
    if severity == 0:
        return NoisyPerception(0, None, embeddings, size)
    path = Path(parameters) if parameters is not None else default_parameters_file()
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise CirnError(f"cannot read perception file {path} ({error.strerror})") from None
    table = parse_noise_parameters(text, str(path))
    return NoisyPerception(severity, table[severity], embeddings, size)


__all__ = [
    "FALSE_POSITIVE",
    "GroundTruth",
    "NoiseParameters",
    "NoisyPerception",
    "PerceptionModel",
    "default_parameters_file",
    "flicker_uniform",
    "gaussians",
    "hash_keys",
    "is_false_positive",
    "load_perception",
    "parse_noise_parameters",
    "uniforms",
]
