"""Perception models: what the agent observes of a view's ground-truth detections.

A model sits between the detector (or the navigation cache) and the agent: it takes the
observation arrays the envs build (`class_id`, `instance`, `boxes`, `pixels`, `distance`,
`count`; see `env.pack_detections` and `VectorObjectNavEnv._observe`) and returns arrays of
the same keys, dtypes and width. The task's success rule keeps reading ground truth; a model
changes only what the agent is shown.

- `gt`: the ground truth, unchanged (the input dict itself is returned; from flat
  detections, `apply_flat`, the views gathered and padded).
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
integer keys into uniforms, and a table of 2^16 normal quantiles into Gaussians (truncated at
+-4.3 sigma; four from each hash). No generator is built or carried, so the single env (one
view) and the vector env (N views) observe the same thing given the same keys, and a replay
is exact. Callers must pass the same state id in both (e.g. the scene's own state id, not the
vector env's global one) and count steps alike (0 at reset). The per-view work is one compiled
loop, `cirn_mj.robustness.noise_kernel.apply_noise`.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields
from functools import cached_property
from pathlib import Path

import numpy as np

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.spec.rules import MIN_PIXELS
from cirn_mj.spec.taxonomy import VOCABULARY

IMAGE_SIZE = 300  # as cirn_mj.render.sim.IMAGE_SIZE (not imported: that would load MuJoCo)
FALSE_POSITIVE = -2  # instance id of a false positive (padding is -1)
SEVERITIES = range(6)
MODELS = ("gt", "noisy:0..5")
DETECTION_KEYS = ("class_id", "instance", "boxes", "pixels", "distance")
# what the envs observe (`env.pack_detections`), whatever the detections were stored as
OBSERVED_DTYPES = {"class_id": np.int32, "instance": np.int32, "boxes": np.int32,
                   "pixels": np.int32, "distance": np.float32}


def is_false_positive(instance) -> np.ndarray:
    """Per detection slot: a false positive (instance id `FALSE_POSITIVE`)."""
    return np.asarray(instance) == FALSE_POSITIVE


# --- counter-based noise (compiled in cirn_mj.robustness.noise_kernel) ------------------------------------
def hash_keys(stream: int, *keys) -> np.ndarray:
    """uint64 hash of integer keys (broadcast together), one per element: pure, vectorised."""
    from cirn_mj.robustness.noise_kernel import hash_array

    if not keys:  # the stream's own hash
        return hash_array(int(stream), np.zeros((0, 1), np.int64))[0]
    arrays = np.broadcast_arrays(*(np.asarray(k) for k in keys))
    shape = arrays[0].shape
    out = hash_array(int(stream), np.stack([_int64_bits(a).reshape(-1) for a in arrays]))
    return out.reshape(shape) if shape else out[0]


def _int64_bits(a: np.ndarray) -> np.ndarray:
    """Integer keys as int64 with the same 64 bits (uint64 keys past 2^63 wrap)."""
    if a.dtype == np.uint64:
        return a.view(np.int64)
    if a.dtype == object or (a.size and (a.max() >= 2 ** 63 or a.min() < -2 ** 63)):
        return np.array([int(x) % 2 ** 64 for x in a.reshape(-1)], dtype=np.uint64).reshape(a.shape).view(np.int64)
    return a.astype(np.int64)


def flicker_uniform(seed, instance, step, flicker_steps: float) -> np.ndarray:
    """A uniform in (0, 1) per (seed, instance) that varies slowly with `step`: value noise
    with uniform knots every `flicker_steps` steps (at a phase of the instance's own),
    interpolated linearly and mapped through the exact CDF of the interpolation
    `(1 - f) U0 + f U1`, so that it is uniform at every step. Steps `2 * flicker_steps` or
    more apart are independent. Arguments broadcast together."""
    from cirn_mj.robustness.noise_kernel import flicker_array

    seed, instance, step = (np.ascontiguousarray(a, dtype=np.int64) for a in np.broadcast_arrays(seed, instance, step))
    out = flicker_array(seed.reshape(-1), instance.reshape(-1), step.reshape(-1), float(flicker_steps))
    return out.reshape(seed.shape)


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
    from cirn_mj.core.paths import suites_dir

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

    def apply(self, obs: dict, episode_seed, step, state, width: int | None = None) -> dict:
        """Observations stacked over N views (detection arrays (N, K), `count` (N,)), with
        per-view `episode_seed`, `step` and `state` (each (N,) integers). Returns a dict of
        the same keys; keys other than the detections' pass through. `width`: the output's
        slots per view (default K; a noisy model may need more than its input's, for false
        positives: `max_false_positives`). The identity returns `obs` itself."""
        return obs

    def apply_one(self, obs: dict, episode_seed: int, step: int, state: int) -> dict:
        """`apply` for one view's unstacked arrays (as `ObjectNavEnv` gives them; `count` an
        int): the same result as row of a batch with the same keys."""
        return obs

    def apply_flat(self, detections: dict, offset, count, k_in: int, episode_seed, step, state,
                   width: int) -> dict:
        """`apply` on detections that lie flat, as a vector env's table of every state's
        holds them: each of `detections`' arrays has one row per detection, and view v's
        are the min(count[v], k_in) rows from offset[v]. Returns the detection keys and
        `count`, stacked (N, `width`); the same as `apply` on the views stacked k_in wide.
        The identity gathers the ground truth (one compiled pass,
        `cirn_mj.robustness.gather_kernel`), padded to `width` as the envs pad; it reads no keys."""
        from cirn_mj.robustness.gather_kernel import gather_views

        if width < k_in:
            raise CirnError(f"width {width} is narrower than the {k_in} detections a view may "
                            f"hold: the ground truth is never cut here")
        out, count = _flat_outputs(detections, len(count), width), np.ascontiguousarray(count)
        gather_views(*(detections[key] for key in DETECTION_KEYS), np.asarray(offset), count,
                     int(k_in), *(out[key] for key in DETECTION_KEYS), out["count"])
        return out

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
        from cirn_mj.spec.embeddings import load_embeddings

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

    def apply(self, obs, episode_seed, step, state, width=None):
        if self.severity == 0:
            return obs
        n, k = np.shape(obs["class_id"])
        flat = {key: np.asarray(obs[key]).reshape(n * k, *np.shape(obs[key])[2:])
                for key in DETECTION_KEYS}
        out = dict(obs)
        out.update(self.apply_flat(flat, np.arange(n) * k, obs["count"], k, episode_seed, step,
                                   state, k if width is None else int(width)))
        return out

    def apply_flat(self, detections, offset, count, k_in, episode_seed, step, state, width):
        from cirn_mj.robustness.noise_kernel import apply_noise, gaussian_table

        if self.severity == 0:
            return super().apply_flat(detections, offset, count, k_in, episode_seed, step,
                                      state, width)
        P = self.parameters
        count = np.ascontiguousarray(count)
        n = len(count)
        keys = [np.ascontiguousarray(np.broadcast_to(np.asarray(a, dtype=np.int64), (n,)))
                for a in (episode_seed, step, state)]
        out = _flat_outputs(detections, n, width)
        fp_cdf = self._poisson_cdf if P.fp_rate else np.zeros(0)
        apply_noise(*(detections[key] for key in DETECTION_KEYS), np.asarray(offset), count,
                    int(k_in), *keys, self._detect_table, gaussian_table(),
                    float(P.flicker_steps), float(P.center_std), float(P.size_std), fp_cdf,
                    self._confusion_cdf, float(P.fp_size_std), self.size, MIN_PIXELS,
                    FALSE_POSITIVE, out["class_id"], out["instance"], out["boxes"],
                    out["pixels"], out["distance"], out["count"])
        return out


def _flat_outputs(detections: dict, n: int, width: int) -> dict:
    """Empty observation arrays for n views `width` wide, in the observed dtypes, and their
    `count`: what `apply_flat`'s kernels fill, every slot, padding included. They share one
    fresh block of memory: with six blocks a step, freed and taken again, glibc at times
    handed the pages back and faulted them in anew (after other work, a vector env's next
    50 steps faulted in 180 MB and ran 3x slower)."""
    shapes = {key: (n, width, *np.shape(detections[key])[1:]) for key in DETECTION_KEYS}
    shapes["count"] = (n,)
    dtypes = {**OBSERVED_DTYPES, "count": np.dtype(np.int64)}
    order = sorted(shapes, key=lambda key: -np.dtype(dtypes[key]).itemsize)  # aligned
    sizes = [math.prod(shapes[key]) * np.dtype(dtypes[key]).itemsize for key in order]
    block = np.empty(sum(sizes), np.uint8)
    out, start = {}, 0
    for key, size in zip(order, sizes):
        out[key] = block[start:start + size].view(dtypes[key]).reshape(shapes[key])
        start += size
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
    "hash_keys",
    "is_false_positive",
    "load_perception",
    "parse_noise_parameters",
]
