"""`cirn-mj bench scenes`: generation rates (one worker, two, Ray) over throwaway rooms in a
temporary data folder, and training memory/speed on a set's train rooms (null with a note
when the set is not generated). Speeds are not asserted, only that they were measured."""

from __future__ import annotations

import json
import os

import pytest
from conftest import run_cli

from cirn_mj.bench.scenes import bench_generation, bench_train_sets

GENERATION_KEYS = {"rooms", "room_types", "workers", "generate_s_per_scene", "cache_s_per_scene",
                   "single_s", "single_rooms_per_s", "local_rooms", "local_s", "local_rooms_per_s",
                   "local_speedup", "ray_rooms", "ray_start_s", "ray_s", "ray_rooms_per_s",
                   "ray_speedup", "ray_speedup_target", "ray_note"}
TRAIN_KEYS = {"train_set", "train_rooms", "train_baseline_rooms", "train_rss_gib",
              "train_baseline_rss_gib", "train_steps_per_s", "train_baseline_steps_per_s",
              "train_steps_ratio", "train_note"}

def throwaway_set(name: str, tag: str, rooms: str):
    """A scene set declared inline for this generator (`rooms`: its [rooms.*] tables)."""
    from cirn_mj.world.scene_sets import parse_scene_set
    from cirn_mj.scenegen.pipeline import GENERATOR_VERSION

    head = (f'name = "{name}"\ntitle = "a test set"\ntag = "{tag}"\n'
            f'generator_version = "{GENERATOR_VERSION}"\n')
    return parse_scene_set(head + rooms, f"'{name}'")


TINY_TRAIN = """
[rooms.bathroom]
train = { count = 1, first_seed = 992000 }
"""


def _data_folder_untouched(before: str | None, directory) -> None:
    assert os.environ.get("CIRN_MJ_CACHE") == before  # restored
    assert not (directory / "scene_sets" / "bench-scenes").exists()  # made elsewhere, removed


@pytest.mark.scenegen
def test_generation_on_one_and_two_workers_in_a_temporary_folder(navcache_dir):
    before = os.environ.get("CIRN_MJ_CACHE")
    result = bench_generation(1, ray=False)
    assert GENERATION_KEYS <= set(result)
    assert result["rooms"] == 1 and result["local_rooms"] == 2
    for key in ("generate_s_per_scene", "cache_s_per_scene", "single_rooms_per_s",
                "local_rooms_per_s", "local_speedup"):
        assert result[key] > 0, key
    assert result["ray_speedup"] is None and result["ray_note"]
    _data_folder_untouched(before, navcache_dir)
    json.dumps(result)


@pytest.mark.ray
@pytest.mark.scenegen
def test_generation_through_ray(navcache_dir):
    pytest.importorskip("ray")
    before = os.environ.get("CIRN_MJ_CACHE")
    result = bench_generation(1, ray=True, local=False)  # local: the test above
    assert result["ray_note"] is None, result["ray_note"]
    assert result["ray_rooms_per_s"] > 0 and result["ray_speedup"] > 0 and result["ray_start_s"] > 0
    _data_folder_untouched(before, navcache_dir)


def test_train_fields_are_null_with_a_note_when_the_set_is_not_generated():
    result = bench_train_sets("procedural-10k")
    assert TRAIN_KEYS <= set(result)
    assert result["train_rooms"] == 9600 and result["train_baseline_rooms"] == 80
    assert result["train_rss_gib"] is None and result["train_steps_ratio"] is None
    assert result["train_note"] == ("procedural-10k is not generated; run cirn-mj generate "
                                    "--set procedural-10k")


@pytest.mark.scenegen
@pytest.mark.train
def test_train_memory_and_speed_on_a_generated_set(scene_cache):
    from cirn_mj.scenegen.set_generation import generate_set

    tiny = throwaway_set("bench-tiny", "benchtiny", TINY_TRAIN)
    baseline = ["bathroom_test_00"]
    scene_cache(baseline[0])
    assert bench_train_sets(tiny, baseline=baseline)["train_note"] == \
        "bench-tiny is not generated; run cirn-mj generate --set bench-tiny"
    generate_set(tiny, workers=1, build_cache=True, progress=False)
    result = bench_train_sets(tiny, baseline=baseline, num_envs=8, rollout=5, updates=2, warmup=1)
    assert result["train_note"] is None, result["train_note"]
    assert result["train_rooms"] == 1 and result["train_baseline_rooms"] == 1
    for key in ("train_rss_gib", "train_baseline_rss_gib", "train_steps_per_s",
                "train_baseline_steps_per_s", "train_steps_ratio"):
        assert result[key] > 0, key


def test_bench_scenes_command_prints_json_and_a_summary(capsys, monkeypatch):
    from cirn_mj.bench import scenes

    fake = {"rooms": 1, "room_types": ["bathroom"], "workers": 2, "generate_s_per_scene": 0.5,
            "cache_s_per_scene": 1.0, "single_s": 1.5, "single_rooms_per_s": 0.66,
            "local_rooms": 2, "local_s": 2.0, "local_rooms_per_s": 1.0, "local_speedup": 1.5,
            "ray_rooms": 2, "ray_start_s": None, "ray_s": None, "ray_rooms_per_s": None,
            "ray_speedup": None, "ray_speedup_target": 1.7, "ray_note": "Ray is not installed"}
    monkeypatch.setattr(scenes, "bench_generation", lambda rooms, ray=True: dict(fake, rooms=rooms))
    result = run_cli(capsys, "bench", "scenes", "--json", "--rooms", "3")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["rooms"] == 3 and (GENERATION_KEYS | TRAIN_KEYS) <= set(out) and "machine" in out
    assert out["train_note"].startswith("procedural-10k is not generated")
    text = run_cli(capsys, "bench", "scenes", "--rooms", "3").stdout
    assert "Ray: n/a (Ray is not installed)" in text and "procedural-10k is not generated" in text
    bad = run_cli(capsys, "bench", "scenes", "--train-set", "nope")
    assert bad.returncode != 0 and "nope" in bad.stderr
    only_train = json.loads(run_cli(capsys, "bench", "scenes", "--json", "--rooms", "0").stdout)
    assert only_train["rooms"] == 0 and "generate_s_per_scene" not in only_train and TRAIN_KEYS <= set(only_train)
    assert run_cli(capsys, "bench", "scenes", "--rooms", "0").stdout.startswith("training on procedural-10k: n/a")
    bad = run_cli(capsys, "bench", "scenes", "--rooms", "-1")
    assert bad.returncode == 2 and "--rooms must be 0" in bad.stderr and "-1" in bad.stderr


SAMPLED = """
[rooms.bathroom]
test = { count = 3, first_seed = 993000 }
[rooms.kitchen]
val = { count = 2, first_seed = 994000 }
"""


@pytest.mark.scenegen
def test_a_sets_generation_time_is_measured_on_every_kth_room_of_each_range(navcache_dir):
    """`cirn_mj.eval.time_set_generation`: every k-th room of each (room type, split), made in a
    temporary folder, and the whole set's hours at the sample's rate."""
    from cirn_mj.core.errors import CirnError
    from cirn_mj.eval.time_set_generation import main, time_sample

    s = throwaway_set("sampled", "sampled", SAMPLED)
    before = os.environ.get("CIRN_MJ_CACHE")
    out = time_sample(s, every=2, workers=1, progress=False)
    assert out["sample_rooms"] == 3 and out["sample_by_type"] == {"bathroom": 2, "kitchen": 1}
    assert out["set_rooms"] == 5
    assert out["set_hours"] == pytest.approx(5 * out["seconds"] / 3 / 3600, rel=0.05)
    assert out["rooms_per_s"] > 0 and out["cache_s_per_room"] > 0
    assert os.environ.get("CIRN_MJ_CACHE") == before
    assert not (navcache_dir / "scene_sets" / "sampled").exists()
    with pytest.raises(CirnError, match="--every 0 must be at least 1"):
        time_sample(s, every=0)
    assert main(["--set", "canonical"]) == 2
