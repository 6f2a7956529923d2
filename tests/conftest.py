"""Shared fixtures: a session-wide temporary navigation-cache directory, and the caches of
one small canonical scene per room type, built once per session (about 17 s in all); and
helpers several test files use."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pytest

# One canonical scene per room type, the smallest ones: caches build in ~2 s (bathroom)
# to ~7 s (kitchen) on two cores.
SCENES = {
    "bathroom": "bathroom_test_00",
    "bedroom": "bedroom_test_00",
    "kitchen": "kitchen_test_00",
    "living_room": "living_room_test_00",
}


@pytest.fixture(scope="session", autouse=True)
def navcache_dir(tmp_path_factory):
    """Every test reads and writes navigation caches here, never in ~/.cache/cirn-mj."""
    directory = tmp_path_factory.mktemp("navcache")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CIRN_MJ_CACHE", str(directory))
        yield directory


@pytest.fixture(scope="session")
def scene_cache(navcache_dir):
    """`scene_cache(name)`: the scene's `SceneCache`, built into `navcache_dir` on first use."""
    from cirn_mj.nav.navcache import build_caches, load_scene_cache

    caches = {}

    def get(name: str):
        if not caches:  # the four are wanted by most test files: build them on both cores at once
            build_caches(sorted(SCENES.values()), navcache_dir, workers=2, progress=False)
        if name not in caches:
            caches[name] = load_scene_cache(name, navcache_dir)
        return caches[name]

    return get


@dataclass
class CliResult:
    """What a `cirn-mj` command did, as `subprocess.CompletedProcess` would say it."""

    returncode: int
    stdout: str
    stderr: str


def run_cli(capsys, *args: str) -> CliResult:
    """`cirn-mj ARGS` run in this process (`cirn_mj.cli.main`, the console script's entry
    point): no interpreter start and torch import per call. Tests of the installed script
    itself, and of a killed run, start a real process instead."""
    from cirn_mj.cli import main

    capsys.readouterr()  # what earlier steps of the test printed is not this command's
    try:
        code = main([str(a) for a in args])
    except SystemExit as stop:  # argparse: --help, or a usage error
        code = stop.code if isinstance(stop.code, int) else 2
    out = capsys.readouterr()
    return CliResult(code, out.out, out.err)


def write_small_suite(directory, name: str, per_group: int, seed: int = 0):
    """A copy of zs-18-4 named `name` whose committed episodes (`per_group` per group) lie
    on the four scenes of SCENES, so that runs need only the caches the tests build."""
    from cirn_mj.nav.episodes import sample_episodes, save_episodes
    from cirn_mj.tasks import GROUPS, load_suite
    from cirn_mj.tasks.suite import SUITES_DIR, sha256_of

    base = load_suite("zs-18-4")
    text = (SUITES_DIR / "zs-18-4.toml").read_text().split("# Episode datasets")[0]
    text = text.replace('name = "zs-18-4"', f'name = "{name}"')
    lines = ["[datasets]"]
    for g, group in enumerate(GROUPS):
        episodes = sample_episodes(sorted(SCENES.values()), per_group, seed=seed + g, targets=base.targets(group))
        path = save_episodes(directory / f"{group}.json.gz", episodes)
        lines.append(f'{group} = {{ file = "{path.name}", sha256 = "{sha256_of(path)}" }}')
    (directory / f"{name}.toml").write_text(text + "\n".join(lines) + "\n")
    return directory / f"{name}.toml"


def states_facing(graph, point, near: float = 0.35, far: float = 0.9, across: float = 0.3) -> list[int]:
    """Every other state of `graph` with `point` (x, y) ahead, `near`..`far` metres along the
    heading and within `across` of its line, nearest first (the physics tests' pushes)."""
    found = []
    for s in range(0, graph.n_states, 2):
        x, y, h, _ = graph.pose_of(s)
        dx, dy = point[0] - x, point[1] - y
        along = dx * math.cos(math.radians(h)) + dy * math.sin(math.radians(h))
        side = -dx * math.sin(math.radians(h)) + dy * math.cos(math.radians(h))
        if near < along < far and abs(side) < across:
            found.append((along, s))
    return [s for _, s in sorted(found)]


def replay_slot(single, record, actions, i: int, k: int) -> tuple[int, bool]:
    """Step the single env (reset to slot i's episode) by slot i's actions and assert each
    step equals `record` (the vector env's (obs, reward, term, trunc, info) per step), the
    observations cut to the vector env's `k` detections. Returns the steps compared and
    whether the episode ended."""
    import numpy as np

    compared = 0
    for t in range(len(actions)):
        obs, reward, term, trunc, info = single.step(int(actions[t, i]))
        v_obs, v_reward, v_term, v_trunc, v_info = record[t]
        assert (reward, term, trunc, info["success"]) == \
            pytest.approx((v_reward[i], v_term[i], v_trunc[i], v_info["success"][i]))
        compared += 1
        if term or trunc:
            return compared, True
        for key in ("count", "class_id", "instance", "pixels", "distance", "target", "boxes"):
            expected = obs[key][:k] if np.ndim(obs[key]) else obs[key]
            assert np.array_equal(expected, v_obs[key][i]), key
        assert not obs["count"] > k and np.all(obs["class_id"][k:] == -1)
    return compared, False
