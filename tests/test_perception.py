"""Perception models (`cirn_mj.robustness.perception`) on synthetic observation arrays: no scenes needed.

The arrays are laid out as `VectorObjectNavEnv._observe` gives them (N views x K slots, in
instance order, padding class and instance -1 and zeros) and, one view, as
`env.pack_detections` does."""

from __future__ import annotations

import math
import re
from itertools import pairwise

import numpy as np
import pytest

from cirn_mj.spec.embeddings import load_embeddings
from cirn_mj.core.errors import CirnError
from cirn_mj.robustness.perception import (
    FALSE_POSITIVE,
    default_parameters_file,
    flicker_uniform,
    hash_keys,
    is_false_positive,
    load_perception,
)
from cirn_mj.spec.rules import MIN_PIXELS
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY

SIZE = 300
KEYS = ("class_id", "instance", "boxes", "pixels", "distance")


def make_obs(n=64, k=48, seed=0, counts=None, pixels=None, classes=None):
    """Random views: `counts` detections each (default random), boxes inside the image."""
    rng = np.random.default_rng(seed)
    counts = rng.integers(0, k + 1, n) if counts is None else np.broadcast_to(counts, (n,))
    obs = {"class_id": np.full((n, k), -1, np.int32), "instance": np.full((n, k), -1, np.int32),
           "boxes": np.zeros((n, k, 4), np.int32), "pixels": np.zeros((n, k), np.int32),
           "distance": np.zeros((n, k), np.float32), "count": np.asarray(counts, np.int64).copy(),
           "target": np.full(n, CLASS_ID["Microwave"], np.int64),
           "target_name": np.full(n, "Microwave", dtype=object)}
    for r in range(n):
        c = int(counts[r])
        ids = np.sort(rng.choice(500, c, replace=False))
        x1, y1 = rng.integers(0, 250, c), rng.integers(0, 250, c)
        w, h = rng.integers(1, 50, c), rng.integers(1, 50, c)
        obs["instance"][r, :c] = ids
        obs["class_id"][r, :c] = ids % len(VOCABULARY) if classes is None else classes
        obs["boxes"][r, :c] = np.stack([x1, y1, x1 + w, y1 + h], 1)
        obs["pixels"][r, :c] = np.maximum(MIN_PIXELS, w * h) if pixels is None else pixels
        obs["distance"][r, :c] = rng.uniform(0.3, 8.0, c)
    return obs


def keys_for(n, seed0=0, step=5):
    return np.arange(seed0, seed0 + n), np.full(n, step), np.arange(n) * 7 + 3


def with_values(tmp_path, severity=3, **values):
    """A noise file like the shipped one with some of severity `severity`'s values replaced."""
    text = default_parameters_file().read_text()
    head, sep, rest = text.partition(f"[{severity}]\n")
    table, nxt, tail = rest.partition("\n[")
    for key, value in values.items():
        table, n = re.subn(rf"^{key} = .*$", f"{key} = {value}", table, flags=re.MULTILINE)
        assert n == 1, key
    path = tmp_path / "noise.toml"
    path.write_text(head + sep + table + nxt + tail)
    return path


def rows_of(obs, i):
    return {k: np.asarray(obs[k])[i] for k in (*KEYS, "count")}


def assert_same(a, b):
    for key in (*KEYS, "count"):
        assert np.asarray(a[key]).dtype == np.asarray(b[key]).dtype, key
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)


# --- specs and parameter files ----------------------------------------------------------------
def test_gt_and_severity_zero_are_the_identity():
    obs = make_obs()
    seed, step, state = keys_for(64)
    assert load_perception("gt").apply(obs, seed, step, state) is obs
    assert load_perception("noisy:0").apply(obs, seed, step, state) is obs
    one = rows_of(obs, 3)
    one["count"] = int(one["count"])
    assert load_perception("noisy:0").apply_one(one, 1, 2, 3) is one


@pytest.mark.parametrize("spec, shown", [("foo", "'foo'"), ("noisy:9", "9"), ("noisy:-1", "-1"),
                                         ("noisy", "'noisy'"), ("noisy:x", "'noisy:x'"),
                                         ("gt:2", "'gt:2'")])
def test_bad_specs(spec, shown):
    with pytest.raises(CirnError, match=re.escape(shown)):
        load_perception(spec)


@pytest.mark.parametrize("key, value, allowed", [
    ("detect_max", "1.5", "probability in [0, 1]"), ("detect_max", "-0.1", "probability"),
    ("fp_rate", "-0.2", "rate"), ("center_std", "-1", "std >= 0"), ("size_std", "-0.5", "std"),
    ("fp_temperature", "0", "temperature > 0"), ("flicker_steps", "0.5", "steps >= 1"),
    ("detect_b", "-2", ">= 0"), ("fp_rate", "\"high\"", "rate"), ("detect_a", "nan", "finite"),
    ("center_std", "true", "std")])
def test_bad_parameter_values(tmp_path, key, value, allowed):
    path = with_values(tmp_path, 3, **{key: value})
    with pytest.raises(CirnError) as error:
        load_perception("noisy:2", parameters=path)  # every table is checked, not just the used one
    message = str(error.value)
    assert key in message and value.strip('"').lower() in message.lower() and allowed in message and "[3]" in message


def test_bad_parameter_files(tmp_path):
    path = tmp_path / "noise.toml"
    text = default_parameters_file().read_text()
    path.write_text(text.replace("fp_rate = 0.2\n", ""))
    with pytest.raises(CirnError, match="lacks fp_rate"):
        load_perception("noisy:3", parameters=path)
    path.write_text(text.replace("fp_rate = 0.2\n", "fp_rate = 0.2\nblur = 1\n"))
    with pytest.raises(CirnError, match="unknown key 'blur'"):
        load_perception("noisy:3", parameters=path)
    path.write_text(text + "\n[6]\ndetect_a = 1\n")
    with pytest.raises(CirnError, match=r"unknown table \[6\]"):
        load_perception("noisy:3", parameters=path)
    path.write_text("[1\n")
    with pytest.raises(CirnError, match="not valid TOML"):
        load_perception("noisy:3", parameters=path)
    with pytest.raises(CirnError, match="cannot read"):
        load_perception("noisy:3", parameters=tmp_path / "missing.toml")


def test_shipped_severities_grow_worse():
    models = [load_perception(f"noisy:{s}").parameters for s in range(1, 6)]
    p100 = [float(m.detection_probability(100)) for m in models]
    assert all(a > b for a, b in pairwise(p100))
    for key in ("center_std", "size_std", "fp_rate"):
        values = [getattr(m, key) for m in models]
        assert all(a < b for a, b in pairwise(values)), key


# --- determinism and layout -------------------------------------------------------------------
@pytest.mark.parametrize("severity", [1, 3, 5])
def test_deterministic_and_step_dependent(severity):
    model = load_perception(f"noisy:{severity}")
    obs = make_obs()
    seed, step, state = keys_for(64)
    a = model.apply(obs, seed, step, state)
    b = load_perception(f"noisy:{severity}").apply(obs, seed.copy(), step.copy(), state.copy())
    assert_same(a, b)
    c = model.apply(obs, seed, step + 1, state)
    assert not np.array_equal(a["boxes"], c["boxes"])
    d = model.apply(obs, seed + 1000, step, state)
    assert not np.array_equal(a["boxes"], d["boxes"])
    assert a["target"] is obs["target"] and a["target_name"] is obs["target_name"]


def test_batch_equals_one_by_one():
    model = load_perception("noisy:5")
    obs = make_obs(n=40)
    seed, step, state = keys_for(40)
    batch = model.apply(obs, seed, step, state)
    for i in range(40):
        row = {k: np.asarray(obs[k])[i:i + 1] for k in (*KEYS, "count")}
        assert_same(rows_of(model.apply(row, seed[i:i + 1], step[i:i + 1], state[i:i + 1]), 0),
                    rows_of(batch, i))
        one = rows_of(obs, i)
        one["count"] = int(one["count"])
        one["target"], one["target_name"] = 7, "Microwave"
        single = model.apply_one(one, int(seed[i]), int(step[i]), int(state[i]))
        assert isinstance(single["count"], int) and single["target"] == 7
        expect = rows_of(batch, i)
        expect["count"] = int(expect["count"])
        for key in KEYS:
            np.testing.assert_array_equal(single[key], expect[key])
            assert single[key].dtype == expect[key].dtype
        assert single["count"] == expect["count"]


def test_flat_detections_anywhere_in_a_table_equal_the_stacked_views():
    """`apply_flat` (what the vector env calls on its table of every state's detections)
    reads view v's rows from offset[v], whatever lies between them, in int16 rows as the
    table stores them, cut at k_in: the same observation as `apply` on the views stacked
    k_in wide (for the identity, those views padded to the width)."""
    model = load_perception("noisy:5")
    k_in = 12
    source = make_obs(n=30, k=20, seed=4)  # up to 20 stored detections per view
    stored = source["count"]
    stacked = {key: source[key][:, :k_in] for key in KEYS}
    stacked["count"] = np.minimum(stored, k_in)
    rng = np.random.default_rng(9)
    # rows: class, instance, x1, y1, x2, y2, then pixels and distance as two int16 each
    table = rng.integers(-500, 500, size=(40 + int(stored.sum()) * 2, 10)).astype(np.int16)
    fields = {"class_id": table[:, 0], "instance": table[:, 1], "boxes": table[:, 2:6],
              "pixels": table.view(np.int32)[:, 3], "distance": table.view(np.float32)[:, 4]}
    offset = np.zeros(30, dtype=np.int64)
    at = 7
    for v in rng.permutation(30):
        offset[v] = at
        for key in KEYS:
            fields[key][at:at + stored[v]] = source[key][v, :stored[v]]
        at += int(stored[v]) + int(rng.integers(0, 3))
    keys = keys_for(30)
    assert_same(model.apply_flat(fields, offset, stored, k_in, *keys, width=k_in + 4),
                model.apply(stacked, *keys, width=k_in + 4))
    assert (stored > k_in).any() and (stored < k_in).any()  # the cut, and short views
    # The identity gathers the views as they lie, padded to the width as the envs pad.
    width = k_in + 4
    expected = {key: source[key][:, :width].copy() for key in KEYS}
    expected["count"] = np.minimum(stored, k_in)
    beyond = np.arange(width) >= expected["count"][:, None]
    for key, pad in (("class_id", -1), ("instance", -1), ("boxes", 0), ("pixels", 0), ("distance", 0)):
        expected[key][beyond] = pad
    for identity in ("gt", "noisy:0"):
        assert_same(load_perception(identity).apply_flat(fields, offset, stored, k_in, *keys,
                                                         width=width), expected)
    with pytest.raises(CirnError, match="width 11 is narrower than the 12 detections"):
        load_perception("gt").apply_flat(fields, offset, stored, k_in, *keys, width=k_in - 1)


def test_noise_is_independent_of_the_other_detections():
    """An instance is seen or missed, and its box moved, whatever else the view holds."""
    model = load_perception("noisy:4")
    obs = make_obs(n=1, counts=30)
    half = {k: v.copy() for k, v in obs.items()}
    for key in KEYS:
        half[key][0, 15:] = -1 if key in ("class_id", "instance") else 0
    half["count"][:] = 15
    keys = (np.array([3]), np.array([9]), np.array([11]))
    a, b = model.apply(obs, *keys), model.apply(half, *keys)
    real_a = a["instance"][0][(a["instance"][0] >= 0)]
    real_b = b["instance"][0][(b["instance"][0] >= 0)]
    assert set(real_b) == set(real_a) & set(obs["instance"][0, :15])
    for inst in real_b:
        np.testing.assert_array_equal(a["boxes"][0][a["instance"][0] == inst],
                                      b["boxes"][0][b["instance"][0] == inst])


@pytest.mark.parametrize("severity", [2, 5])
def test_output_layout(severity):
    model = load_perception(f"noisy:{severity}")
    obs = make_obs(n=200, k=20)
    seed, step, state = keys_for(200)
    out = model.apply(obs, seed, step, state)
    assert set(out) == set(obs)
    for key in KEYS:
        assert out[key].shape == obs[key].shape and out[key].dtype == obs[key].dtype
    assert out["count"].dtype == obs["count"].dtype
    k = obs["class_id"].shape[1]
    slots = np.arange(k)
    for r in range(200):
        c = int(out["count"][r])
        assert c <= k
        pad = slots >= c
        assert (out["class_id"][r, pad] == -1).all() and (out["instance"][r, pad] == -1).all()
        assert (out["boxes"][r, pad] == 0).all() and (out["pixels"][r, pad] == 0).all()
        assert (out["distance"][r, pad] == 0).all()
        inst, box = out["instance"][r, :c], out["boxes"][r, :c]
        fp = is_false_positive(inst)
        real = inst[~fp]
        assert (real >= 0).all() and (np.diff(real) > 0).all()  # instance order, each once
        assert not fp.any() or fp[np.argmax(fp):].all()  # false positives after the real ones
        assert set(real) <= set(obs["instance"][r, :obs["count"][r]])
        assert (box[:, 0] >= 0).all() and (box[:, 1] >= 0).all()
        assert (box[:, 2] <= SIZE).all() and (box[:, 3] <= SIZE).all()
        assert (box[:, 2] > box[:, 0]).all() and (box[:, 3] > box[:, 1]).all()
        # a detection keeps its class, pixels and distance; a false positive's are plausible
        src = {int(i): j for j, i in enumerate(obs["instance"][r, :obs["count"][r]])}
        for j in np.flatnonzero(~fp):
            s = src[int(inst[j])]
            assert out["class_id"][r, j] == obs["class_id"][r, s]
            assert out["pixels"][r, j] == obs["pixels"][r, s]
            assert out["distance"][r, j] == obs["distance"][r, s]
        for j in np.flatnonzero(fp):
            area = (box[j, 2] - box[j, 0]) * (box[j, 3] - box[j, 1])
            assert MIN_PIXELS <= out["pixels"][r, j] <= area
            assert out["distance"][r, j] in obs["distance"][r, :obs["count"][r]]
            assert 0 <= out["class_id"][r, j] < len(VOCABULARY)


def test_empty_views_stay_empty_and_overflow_keeps_the_most_visible(tmp_path):
    model = load_perception("noisy:3", parameters=with_values(
        tmp_path, fp_rate=15, detect_a=30, detect_max=1.0))
    obs = make_obs(n=50, k=12, counts=12)
    obs["count"][:10] = 0
    for key in KEYS:
        obs[key][:10] = -1 if key in ("class_id", "instance") else 0
    out = model.apply(obs, *keys_for(50))
    assert (out["count"][:10] == 0).all() and (out["class_id"][:10] == -1).all()
    assert (out["count"][10:] == 12).all()
    assert is_false_positive(out["instance"][10:]).any()
    # a view with false positives beyond the width drops its least visible detections
    for r in range(10, 50):
        kept = out["pixels"][r]
        real = out["instance"][r] >= 0
        dropped = set(obs["instance"][r]) - set(out["instance"][r][real])
        if dropped:
            lost = obs["pixels"][r][np.isin(obs["instance"][r], list(dropped))]
            assert lost.max() <= kept.min()


# --- the noise follows its parameters ---------------------------------------------------------
def test_miss_rate_follows_the_logistic(tmp_path):
    model = load_perception("noisy:3", parameters=with_values(tmp_path, fp_rate=0))
    levels = np.array([16, 24, 40, 64, 100, 200, 500, 3000])
    n = 4000
    for px in levels:
        obs = make_obs(n=n, k=1, counts=1, pixels=px, seed=int(px))
        seed, step, state = keys_for(n, seed0=int(px) * 100_000)
        rate = (model.apply(obs, seed, step, state)["count"] == 1).mean()
        p = float(model.parameters.detection_probability(px))
        assert abs(rate - p) < 4.5 * np.sqrt(p * (1 - p) / n) + 1e-3, (px, rate, p)
    p = model.parameters.detection_probability(levels)
    assert (np.diff(p) > 0).all() and p[0] < 0.35 and p[-1] > 0.95  # small ones go first


def test_false_positive_rate_is_poisson(tmp_path):
    model = load_perception("noisy:4", parameters=with_values(tmp_path, 4, fp_rate=0.7))
    n = 20000
    obs = make_obs(n=n, k=8, counts=2)
    fps = is_false_positive(model.apply(obs, *keys_for(n))["instance"]).sum(axis=1)
    assert abs(fps.mean() - 0.7) < 4 * np.sqrt(0.7 / n)
    assert abs(fps.var() - 0.7) < 0.05  # Poisson: variance = mean
    assert abs((fps == 0).mean() - np.exp(-0.7)) < 4 * np.sqrt(0.25 / n)


def test_confusion_follows_similarity(tmp_path):
    temperature = 0.12
    model = load_perception("noisy:3", parameters=with_values(tmp_path, fp_rate=3))
    n = 30000
    toaster = CLASS_ID["Toaster"]
    obs = make_obs(n=n, k=6, counts=1, classes=toaster)
    out = model.apply(obs, *keys_for(n))
    fp = is_false_positive(out["instance"])
    classes = out["class_id"][fp]
    total = len(classes)
    assert total > 50000
    freq = np.bincount(classes, minlength=len(VOCABULARY)) / total
    sim = load_embeddings().similarities("Toaster", VOCABULARY)
    weight = np.exp(sim / temperature)
    weight[toaster] = 0
    weight /= weight.sum()
    assert freq[toaster] == 0  # a class is confused with others, never itself
    np.testing.assert_allclose(model.confusion[toaster], weight, rtol=1e-9, atol=1e-12)
    for name in ("Microwave", "Pillow", "Bread", "Fridge"):
        c = CLASS_ID[name]
        assert abs(freq[c] - weight[c]) < 4.5 * np.sqrt(weight[c] * (1 - weight[c]) / total) + 1e-4
    assert freq[CLASS_ID["Microwave"]] > 2 * freq[CLASS_ID["Pillow"]]
    # the episode's target shows up among the false positives at its weight
    target = obs["target"][0]
    assert freq[target] > 0 and abs(freq[target] - weight[target]) < 0.01
    # and a false positive never counts as an instance the env could succeed on
    assert (out["instance"][fp] == FALSE_POSITIVE).all()


@pytest.mark.parametrize("severity", [3, 5])
def test_flicker_is_correlated_over_steps(severity):
    model = load_perception(f"noisy:{severity}")
    L = model.parameters.flicker_steps
    p50 = float(np.exp(-model.parameters.detect_a / model.parameters.detect_b))  # ~ half seen
    episodes, steps = 400, 60
    obs = make_obs(n=episodes, k=4, counts=3, pixels=round(p50))
    present = np.zeros((steps, episodes, 3), bool)
    for t in range(steps):
        out = model.apply(obs, np.arange(episodes) + 77, np.full(episodes, t),
                          np.full(episodes, 5))  # a view that does not change
        for j in range(3):
            present[t, :, j] = (out["instance"] == obs["instance"][:, j:j + 1]).any(axis=1)
    x = present.astype(float)
    x = (x - x.mean()) / x.std()

    def corr(lag):
        return float((x[lag:] * x[:-lag]).mean())
    assert 0.3 < present.mean() < 0.7
    assert corr(1) > 0.5
    far = math.ceil(2 * L) + 1
    assert abs(corr(far)) < 0.1 and corr(far) < corr(1) - 0.4
    # presence does change within an episode: it flickers, slowly
    changes = (present[1:] != present[:-1]).mean()
    assert 0.02 < changes < 0.4


def test_flicker_uniform_is_uniform_at_every_step():
    for step in (0, 3, 7):
        v = flicker_uniform(11, np.arange(100_000), step, 6.0)
        hist = np.histogram(v, bins=10, range=(0, 1))[0]
        assert (abs(hist - 10_000) < 500).all()


def test_hash_is_counter_based():
    a = hash_keys(3, np.arange(10), 5)
    assert a.dtype == np.uint64 and len(set(a.tolist())) == 10
    np.testing.assert_array_equal(a, hash_keys(3, np.arange(10), np.full(10, 5)))
    np.testing.assert_array_equal(a[4:5], hash_keys(3, 4, 5).reshape(1))
    assert hash_keys(3, -1, 5) != hash_keys(3, 2 ** 64 - 2, 5)  # negative keys differ
    assert not np.array_equal(a, hash_keys(4, np.arange(10), 5))
    assert hash_keys(3) == hash_keys(3) and hash_keys(3) != hash_keys(4)  # a stream's own hash
