"""`python -m cirn_mj.eval.compare_env`: this checkout's envs against an older commit's, in
alternating processes. Here the older commit is HEAD itself, on one small room."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.compare_env import compare, digest_step, digest_verdict, main


def _digests(*steps: dict) -> dict:
    digests: dict = {}
    for values in steps:
        digest_step(digests, "obs", values)
    return {key: h.hexdigest() for key, h in digests.items()}


def test_a_digest_sees_every_bit_dtype_shape_and_step():
    step = {"distance": np.array([1.5, 2.0], np.float32), "count": 2, "name": "chair"}
    base = _digests(step, step)
    assert set(base) == {"obs.distance", "obs.count", "obs.name"}
    assert _digests(dict(step), dict(step)) == base
    one_ulp = dict(step, distance=np.array([1.5, np.nextafter(np.float32(2), np.float32(3))]))
    assert _digests(step, one_ulp)["obs.distance"] != base["obs.distance"]
    wider = dict(step, distance=step["distance"].astype(np.float64))
    assert _digests(step, wider)["obs.distance"] != base["obs.distance"]
    assert _digests(step, dict(step, count=np.int64(2)))["obs.count"] != base["obs.count"]
    assert _digests(step)["obs.count"] != base["obs.count"]  # one step fewer
    strided = np.arange(8, dtype=np.int32).reshape(2, 4)[:, 1]  # a view, as older envs gave
    assert _digests({"a": strided}) == _digests({"a": np.array([1, 5], np.int32)})


def test_the_verdict_compares_shared_keys_and_lists_the_others():
    verdict = digest_verdict({"a": "1", "b": "2", "old": "3"}, {"a": "1", "b": "x", "new": "4"})
    assert verdict == {"compared": ["a", "b"], "only_older": ["old"], "only_this": ["new"],
                       "differing": ["b"], "identical": False}
    assert digest_verdict({"a": "1"}, {"a": "1", "new": "2"})["identical"]


def test_a_checkout_against_its_own_head_steps_the_same(scene_cache):
    scene_cache("bathroom_test_00")  # the first canonical test room, in the tests' cache folder
    result = compare("HEAD", envs=4, steps=6, cached_steps=40, rounds=2, rooms=1, check_steps=8,
                     memory_rooms=2)
    assert len(result["against"]) == 40 and result["rooms"] == 1 and result["envs"] == 4
    for name in ("older", "this"):
        for kind in ("vector", "cached"):
            rates = result[name][kind]
            assert rates["slowest_round"] <= rates["steps_per_s"] <= rates["fastest_round"]
    assert result["vector_ratio"] == pytest.approx(
        result["this"]["vector"]["steps_per_s"] / result["older"]["vector"]["steps_per_s"])
    assert result["identical"] and result["differing"] == []
    assert result["memory_rooms"] == 2 and result["this_memory"]["peak_rss_gib"] > 0.05
    assert result["memory_ratio"] == pytest.approx(
        result["this_memory"]["peak_rss_gib"] / result["older_memory"]["peak_rss_gib"])
    assert {"vector.obs.class_id", "vector.step.reward", "cached.obs.distance",
            "cached.info.state"} <= set(result["compared"])


def test_bad_input_is_one_sentence(capsys):
    with pytest.raises(CirnError, match="--steps 3 must be at least 4"):
        compare("HEAD", steps=3, rounds=4)
    with pytest.raises(CirnError, match="--envs 0 must be at least 1"):
        compare("HEAD", envs=0)
    with pytest.raises(CirnError, match="--memory-rooms -1 must be at least 0"):
        compare("HEAD", memory_rooms=-1)
    with pytest.raises(CirnError, match="passes the 40 canonical test rooms"):
        compare("HEAD", rooms=41)
    with pytest.raises(CirnError, match="not a commit"):
        compare("no-such-revision-anywhere")
    assert main(["--against", "no-such-revision-anywhere"]) == 2
    assert "not a commit" in capsys.readouterr().err
