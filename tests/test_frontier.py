"""`frontier` (agents/frontier.py): its map from depth and pose, its frontiers, its lattice,
and the agent on real rendered episodes (online: these tests render)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cirn_mj.agents.frontier as F
from cirn_mj.spec.rules import DONE, LOOK_DOWN, MOVE_AHEAD, ROTATE_LEFT, within_reach

N = F.FrontierAgent.image_size


@pytest.fixture(scope="module")
def kitchen(scene_cache):
    """An online env in kitchen_test_00 (4.25 x 4 m), standing at (2.5, 2.0) facing +x: the
    wall x = 4.25 is 1.75 m straight ahead with the floor clear up to it."""
    from cirn_mj.envs.env import ObjectNavEnv

    scene_cache("kitchen_test_00")
    env = ObjectNavEnv(mode="online", observations=("depth", "pose"), image_size=N)
    yield env
    env.close()


def _reset(env, start=(2.5, 2.0, 0.0, 0.0)):
    obs, _ = env.reset(options={"scene": "kitchen_test_00", "target": "Fridge", "start": start})
    return obs


def _first_obstacle_ahead(occupied: np.ndarray) -> float:
    """Metres along the start heading to the first obstacle cell within two cells of the axis."""
    band = occupied[F.HALF:, F.HALF - 2:F.HALF + 3].any(axis=1)
    return float(np.flatnonzero(band)[0] * F.CELL)


@pytest.mark.parametrize("look_down", [False, True])
def test_the_map_puts_a_known_wall_at_its_true_distance(kitchen, look_down):
    obs = _reset(kitchen)
    horizon = 0.0
    if look_down:  # the pitched camera's points land in the same cells
        obs, *_ = kitchen.step(LOOK_DOWN)
        horizon = 30.0
    m = F.OccupancyMap()
    m.integrate(obs["depth"], obs["pose"].astype(np.float64), horizon)
    assert _first_obstacle_ahead(m.occupied) == pytest.approx(1.75, abs=2 * F.CELL)
    # Between the agent and the wall the floor is free (the rays say so), not unknown.
    ahead = m.free[F.HALF + 6:F.HALF + 32, F.HALF]
    assert ahead.all() and not m.occupied[F.HALF:F.HALF + 32, F.HALF - 2:F.HALF + 3].any()


def test_a_flat_depth_image_maps_to_one_line_of_obstacles():
    """Depth 2 m everywhere at horizon 0 is a wall 2 m ahead across the view (+-2 m)."""
    m = F.OccupancyMap()
    m.integrate(np.full((N, N), 2.0, np.float32), np.zeros(3), 0.0)
    rows = np.flatnonzero(m.occupied.any(axis=1))
    assert rows.min() == rows.max() == F.HALF + 40
    cols = np.flatnonzero(m.occupied[F.HALF + 40])
    assert abs(cols.min() - (F.HALF - 40)) <= 1 and abs(cols.max() - (F.HALF + 40)) <= 1


def test_frontiers_exist_at_the_start_and_shrink_as_the_room_is_seen(kitchen):
    obs = _reset(kitchen)
    m = F.OccupancyMap()
    counts, known = [], []
    for _ in range(8):  # a full turn in place
        m.integrate(obs["depth"], obs["pose"].astype(np.float64), 0.0)
        layers = m.layers()
        counts.append(int(m.frontiers(layers).sum()))
        known.append(int((~layers["unknown"]).sum()))
        obs, *_ = kitchen.step(ROTATE_LEFT)
    assert counts[0] > 0
    assert counts[-1] < counts[0] / 2
    assert all(b >= a for a, b in zip(known, known[1:])) and known[-1] > 2 * known[0]


def test_the_lattice_turns_with_a_diagonal_start_and_cuts_blocked_moves():
    depth = np.full((N, N), 3.0, np.float32)
    agent = F.FrontierAgent()
    agent.reset(None)
    obs = {"count": 0, "target": 1, "class_id": np.full(48, -1), "boxes": np.zeros((48, 4)),
           "distance": np.zeros(48), "depth": depth, "pose": np.zeros(3, np.float32)}
    slot = agent._slots[0]
    slot.last_action, slot.last_pose = MOVE_AHEAD, np.zeros(3)
    agent.act(obs)  # the pose did not change: that move was blocked
    assert slot.blocked == [(0.0, 0.0, 0)] and slot.parity is None
    slot.last_action, slot.last_pose = MOVE_AHEAD, np.zeros(3)
    agent.act({**obs, "pose": np.array([0.354, 0.0, 0.0], np.float32)})
    assert slot.parity == 1  # 0.354 m along the start heading: it is diagonal to the room
    lattice = F.Lattice(slot.map.layers(), 1, slot.blocked, np.zeros(3), known_only=False)
    assert np.allclose(lattice.xy[1:, 1:] - lattice.xy[:-1, :-1], [0.0, 0.354], atol=1e-3)
    assert not lattice.edges[lattice.direction(0)][lattice.node_of(0.0, 0.0)]


def _val_specs(n):
    from cirn_mj.eval.runner import specs_for
    from cirn_mj.tasks import load_suite

    suite = load_suite("zs-18-4")
    specs = [s for s in specs_for(suite.episodes("val"), "val", suite.seed)
             if s.episode.scene == "bathroom_val_00" and s.episode.optimal_length >= 4]
    return suite, specs[:n]


@pytest.fixture(scope="module")
def val_runs(scene_cache):
    """A few val episodes of zs-18-4 (one bathroom, the target at least 3 moves away), run
    by the lockstep engine (act_batch) and one by one (act)."""
    from cirn_mj.eval.runner import run_episodes

    suite, specs = _val_specs(4)
    assert len(specs) == 4
    runs = {engine: sorted(run_episodes(F.FrontierAgent(), specs, mode="online", engine=engine,
                                        max_steps=suite.eval_steps), key=lambda r: r.id)
            for engine in ("lockstep", "single")}
    return specs, runs


def test_act_and_act_batch_agree(val_runs):
    specs, runs = val_runs
    assert [r.id for r in runs["single"]] == [s.id for s in specs]
    assert [r.actions for r in runs["lockstep"]] == [r.actions for r in runs["single"]]


def test_it_finds_targets_out_of_view_and_calls_done_only_in_reach(val_runs):
    _, runs = val_runs
    records = runs["lockstep"]
    assert all(r.success for r in records if r.actions and r.actions[-1] == DONE)
    assert sum(r.success for r in records) > len(records) / 2
    # It explores: successes take more actions than the shortest path needs, not fewer.
    assert all(r.P >= r.L for r in records if r.success)


def test_done_exactly_when_the_target_is_in_reach():
    agent = F.FrontierAgent()
    agent.reset(None)
    obs = {"count": 1, "target": 7, "class_id": np.array([7] + [-1] * 47),
           "boxes": np.array([[140, 140, 160, 160]] + [[0, 0, 0, 0]] * 47),
           "distance": np.array([1.5] + [0.0] * 47, np.float32),
           "depth": np.full((N, N), 1.2, np.float32), "pose": np.zeros(3, np.float32)}
    assert within_reach(obs["distance"][:1]).all() and agent.act(obs) == DONE
    agent.reset(None)
    far = {**obs, "distance": np.array([1.51] + [0.0] * 47, np.float32)}
    assert agent.act(far) != DONE
    batch = {k: np.stack([np.asarray(obs[k]), np.asarray(far[k])]) for k in obs}
    assert agent.act_batch(batch, np.array([True, True])).tolist()[0] == DONE
    assert agent.act_batch(batch, np.array([True, True])).tolist()[1] != DONE


def test_the_box_projects_to_the_point_the_depth_says():
    """A box in the middle of a view whose depth is 2 m: the point 2 m ahead, camera high."""
    depth = np.full((N, N), 2.0, np.float32)
    x, y, height = F.target_point(depth, (140, 140, 160, 160), np.array([1.0, 0.5, math.pi / 2]), 0.0)
    assert (x, y) == pytest.approx((1.0, 2.5), abs=0.05) and height == pytest.approx(1.5, abs=0.1)
