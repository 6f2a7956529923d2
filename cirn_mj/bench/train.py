"""How fast training runs, against the floor that the network alone sets on this machine.

For each learned agent: `train_env_steps_per_s` times whole updates of the training loop
(env steps, state building, forward, sampling, backward, optimiser) on the suite's train
scenes; `fwd_bwd_steps_per_s` times the same network, batch and rollout length through
forward, the same loss, backward and the optimiser step alone, on states prepared
beforehand (the floor under any training loop here); `ratio` is the first over the second.
The two are timed in alternating blocks, so that a machine whose speed drifts slows both.
For the first agent, a third trainer steps the same loop under `noisy:3` perception in the
same blocks (`train_noisy_steps_per_s`, `train_noisy_ratio` over the clean loop): what the
perception noise costs a training run, the vector env's share of it being small.
"""

from __future__ import annotations

import tempfile
import time

import torch

from cirn_mj.core.provenance import machine
from cirn_mj.spec.rules import N_ACTIONS, STEP_PENALTY
from cirn_mj.train.loop import TrainConfig, Trainer, a2c_loss


def ready_rollout(n: int, rollout: int):
    """A rollout's actions, rewards and dones for the floor's timing: random actions over the
    task's (`rules.N_ACTIONS`), every step rewarded as a plain step is (`rules.STEP_PENALTY`),
    no episode ending; what the loss does with them costs the same whatever they are."""
    actions = torch.randint(0, N_ACTIONS, (rollout, n), generator=torch.Generator().manual_seed(0))
    rewards = [torch.full((n,), STEP_PENALTY) for _ in range(rollout)]
    dones = [torch.zeros(n) for _ in range(rollout)]
    return actions, rewards, dones


def _fwd_bwd(trainer: Trainer, states: list[torch.Tensor], updates: int) -> float:
    """Seconds for `updates` forward/backward/step passes over ready-made rollout states."""
    cfg, net, opt = trainer.cfg, trainer.net, trainer.optimizer
    n = cfg.num_envs
    actions, rewards, dones = ready_rollout(n, cfg.rollout)
    start = time.perf_counter()
    for _ in range(updates):
        recurrent = net.initial_state(n)
        logps, entropies, values = [], [], []
        for t in range(cfg.rollout):
            logits, value, recurrent = net(states[t], recurrent)
            logp_all = torch.log_softmax(logits, 1)
            logps.append(logp_all.gather(1, actions[t].unsqueeze(1)).squeeze(1))
            entropies.append(-(logp_all.exp() * logp_all).sum(1))
            values.append(value)
        with torch.no_grad():
            _, bootstrap, _ = net(states[-1], recurrent)
        loss = a2c_loss(logps, entropies, values, rewards, dones, bootstrap, cfg)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), cfg.grad_clip)
        opt.step()
    return time.perf_counter() - start


NOISY = "noisy:3"


def _trainer(agent: str, suite: str, num_envs: int, rollout: int, perception: str, out: str) -> Trainer:
    cfg = TrainConfig(agent=agent, suite=suite, episodes=10 ** 12, num_envs=num_envs, rollout=rollout,
                      eval_every=10 ** 9, perception=perception)
    trainer = Trainer(cfg, out, progress=False)
    trainer.start()
    for _ in range(3):  # warm up: allocator, first env draws
        trainer.update()
    return trainer


def bench_train(agents=("cirn", "ssnet"), suite: str = "zs-18-4", updates: int = 30,
                blocks: int = 3, num_envs: int = 256, rollout: int = 20) -> dict:
    out = {"suite": suite, "num_envs": num_envs, "rollout": rollout,
           "torch_threads": torch.get_num_threads(), "machine": machine()}
    for agent in agents:
        noisy = agent == agents[0]
        with tempfile.TemporaryDirectory() as tmp:
            trainers = {p: _trainer(agent, suite, num_envs, rollout, p, f"{tmp}/{p}")
                        for p in (("gt", NOISY) if noisy else ("gt",))}
            trainer = trainers["gt"]
            # Ready-made states: the ones the env gives now, one rollout's worth.
            states = [torch.from_numpy(trainer.agent.build_state(trainer.obs))] * rollout
            _fwd_bwd(trainer, states, 2)
            t_loop = dict.fromkeys(trainers, 0.0)
            t_floor = 0.0
            per = max(1, updates // blocks)
            for _ in range(blocks):
                for p, t in trainers.items():
                    start = time.perf_counter()
                    for _ in range(per):
                        t.update()
                    t_loop[p] += time.perf_counter() - start
                t_floor += _fwd_bwd(trainer, states, per)
        steps = blocks * per * num_envs * rollout
        out[agent] = {"train_env_steps_per_s": steps / t_loop["gt"], "fwd_bwd_steps_per_s": steps / t_floor,
                      "ratio": t_floor / t_loop["gt"]}
        if noisy:
            out["train_noisy_steps_per_s"] = steps / t_loop[NOISY]
            out["train_noisy_ratio"] = t_loop["gt"] / t_loop[NOISY]
            out["train_noisy_perception"] = NOISY
    first = out[agents[0]]
    # The headline keys are CIRN's (the targets); each agent's are under its name.
    out.update({k: first[k] for k in ("train_env_steps_per_s", "fwd_bwd_steps_per_s", "ratio")})
    return out

