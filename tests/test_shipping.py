"""Shipping a run's kept checkpoint: into the checkout when cirn-mj runs from one, else into the
data folder ($CIRN_MJ_CACHE), saying where; the table of the shipped checkpoints."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
import torch

import cirn_mj.train.shipping as shipping
from cirn_mj.agents import make_agent
from cirn_mj.agents.learned import CHECKPOINTS_DIR, read_checkpoint, save_checkpoint
from cirn_mj.core.provenance import machine

from conftest import SCENES, write_small_suite

ROOT = Path(__file__).resolve().parents[1]


def fake_run(folder: Path, perception: str | None = None) -> Path:
    """A run folder as `train` leaves one (best.pt of an untrained CIRN, config.json, log.jsonl,
    curve.png), without training; its config says it trained to 1,000 episodes."""
    from cirn_mj.agents.cirn import CirnAgent

    agent = CirnAgent(suite="zs-18-4", untrained=True)
    folder.mkdir(parents=True)
    save_checkpoint(folder / "best.pt", {
        "agent": "cirn", "suite": "zs-18-4", "network": agent.network_config(),
        "weights": agent.network.state_dict(),
        "training": {"episodes": 500, "env_steps": 16_000, "updates": 4, "wall_s": 3.0, "val_SR": 10.0,
                     "val_SPL": 5.0, "config": {"perception": perception} if perception else {},
                     "machine": machine(), "torch_threads": 1}})
    (folder / "log.jsonl").write_text(json.dumps({"episodes": 800, "wall_s": 5.0}) + "\n")
    (folder / "config.json").write_text(json.dumps({"agent": "cirn", "suite": "zs-18-4", "episodes": 1000}))
    (folder / "curve.png").write_bytes(b"\x89PNG not really")
    return folder


def _digests(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}  # the seeds' copies too


def test_this_checkout_is_detected():
    if not Path(shipping.__file__).resolve().is_relative_to(ROOT):
        pytest.skip("cirn_mj is not imported from this checkout")
    assert shipping.checkout_root() == ROOT
    checkpoints, curves, data_folder = shipping.ship_folders()
    assert (checkpoints, curves, data_folder) == (ROOT / "agents" / "checkpoints", ROOT / "eval" / "curves", False)


def test_outside_a_checkout_ship_writes_into_the_data_folder(tmp_path, monkeypatch):
    data = tmp_path / "data"
    monkeypatch.setenv("CIRN_MJ_CACHE", str(data))
    monkeypatch.setattr(shipping, "checkout_root", lambda: None)  # as from an installed wheel
    monkeypatch.setattr(shipping, "_val_sr", lambda record, suite, perception: 12.5)  # no val caches needed
    committed = _digests(CHECKPOINTS_DIR)
    run = fake_run(tmp_path / "run")

    shipped = shipping.ship(run)
    path = data / "checkpoints" / "cirn-zs-18-4.pt"
    assert shipped["path"] == str(path) and shipped["data_folder"] is True
    assert shipped["curve"] == str(data / "curves" / "cirn-zs-18-4.png")
    assert Path(shipped["curve"]).read_bytes() == (run / "curve.png").read_bytes()
    record = read_checkpoint(path)
    assert all(v.dtype == torch.float16 for v in record["weights"].values())
    assert record["training"]["val_SR_float16"] == 12.5 and record["training"]["run_episodes"] == 800
    assert record["training"]["run_budget"] == 1000  # the run's own budget, from its config.json
    assert _digests(CHECKPOINTS_DIR) == committed, "nothing written beside the package's checkpoints"
    message = shipping.shipped_message(shipped)
    assert message.splitlines()[0] == f"shipped {path} (val SR 12.5% with float16 weights)"
    assert "not running from a source checkout" in message and f"--checkpoint {path}" in message
    agent = make_agent("cirn", checkpoint=path, suite="zs-18-4")  # usable as it says
    assert agent.checkpoint_path == str(path)


def test_in_a_checkout_the_message_is_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(shipping, "_val_sr", lambda record, suite, perception: 7.0)
    shipped = shipping.ship(fake_run(tmp_path / "run"), checkpoints_dir=tmp_path / "ck",
                            curves_dir=tmp_path / "cv")
    assert shipped["path"] == str(tmp_path / "ck" / "cirn-zs-18-4.pt") and not shipped["data_folder"]
    assert shipping.shipped_message(shipped) == (f"shipped {shipped['path']} (val SR 7.0% with "
                                                 "float16 weights)")


def test_a_noise_trained_run_ships_beside_the_default_and_is_judged_under_its_noise(tmp_path, monkeypatch):
    judged = []
    monkeypatch.setattr(shipping, "_val_sr", lambda record, suite, perception: judged.append(perception) or 9.0)
    shipped = shipping.ship(fake_run(tmp_path / "run", perception="noisy:3"), checkpoints_dir=tmp_path / "ck",
                            curves_dir=tmp_path / "cv")
    assert Path(shipped["path"]).name == "cirn-zs-18-4-noisy3.pt" and judged == ["noisy:3"]
    assert "cirn (trained under noisy:3)" in shipping.checkpoint_table(tmp_path / "ck")


def test_the_float16_val_sr_is_measured_on_the_suites_val_episodes(tmp_path, scene_cache):
    """`_val_sr` (what `ship` records as val_SR_float16), on a small suite whose val episodes
    lie on the scenes the tests cache: the float16 weights, through the runner."""
    from cirn_mj.agents.cirn import CirnAgent
    from cirn_mj.agents.learned import half_weights
    from cirn_mj.tasks import load_suite

    for name in SCENES.values():
        scene_cache(name)
    suite = load_suite(write_small_suite(tmp_path, "ship-small", per_group=12))
    agent = CirnAgent(suite=suite, untrained=True)
    record = {"agent": "cirn", "suite": suite.name, "network": agent.network_config(),
              "weights": half_weights(agent.network.state_dict()), "training": {}}
    sr = shipping._val_sr(record, suite)
    assert 0.0 <= sr <= 100.0 and sr == shipping._val_sr(record, suite)


def test_the_checkpoint_table_lists_every_shipped_file_in_the_papers_order():
    from cirn_mj.tasks import all_suites

    rows = shipping.checkpoint_table().splitlines()[2:]
    assert len(rows) == len(list(CHECKPOINTS_DIR.glob("*.pt"))) > 0
    listed = [tuple(c.strip() for c in r.split("|")[1:3]) for r in rows]
    order = [s.name for s in sorted(all_suites(), key=lambda s: s.paper_order)]
    assert order[:2] == ["zs-18-4", "zs-14-8"]
    assert listed == sorted(listed, key=lambda sa: (order.index(sa[0]), sa[1]))
