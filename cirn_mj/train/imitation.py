"""Imitation of the graph teacher: behaviour cloning and DAgger, and what fine-tuning needs.

Both methods run on the A2C trainer's machinery (`cirn_mj.train.loop.Trainer`): the same
`VectorObjectNavEnv` (seen classes, train rooms, 30-step episodes, the suite's start rule),
the same network and state, the same val selection, checkpoints and `--resume`. Only an
update differs. Each of `rollout` steps, every slot's state is labelled by the teacher
(`cirn_mj.train.teacher.GraphTeacher`: the first action of a shortest path, Done at a goal)
and the network is trained by cross-entropy on the labels, averaged over steps and slots,
through the recurrent state over the rollout (truncated back-propagation, as A2C's).

- `bc`: the teacher drives; the student learns on the teacher's own trajectories.
- `dagger`: each slot's action is the teacher's with probability beta, else drawn from the
  student's policy; beta falls linearly from 1 to 0 over `beta_episodes` training episodes,
  so the states learnt on become the student's own (the ones it meets when it acts alone).

The critic is fitted too, on the visited trajectories' returns (A2C's value target, the
rollout bootstrapped by the critic) but from the detached LSTM state: it does not touch the
policy, and a fine-tuning run (`--method finetune --init CHECKPOINT`, the A2C of
`cirn_mj.train.loop` starting from the imitation weights) starts with a critic of the policy
it improves rather than a random one (`cirn_mj.train.finetune`).
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from cirn_mj.core.errors import CirnError
from cirn_mj.train.config import TrainConfig
from cirn_mj.train.loop import Trainer


class ImitationTrainer(Trainer):
    """A `bc` or `dagger` run (module docstring); everything but `update` is the A2C trainer's."""

    def __init__(self, cfg: TrainConfig, out, **kwargs):
        from cirn_mj.train.teacher import GraphTeacher

        if cfg.method not in ("bc", "dagger"):
            raise CirnError(f"the imitation trainer runs bc or dagger, not {cfg.method!r}")
        super().__init__(cfg, out, **kwargs)
        self.teacher = GraphTeacher(self.env, self.suite, cfg.scene_set)
        self.loss_log: list[float] = []  # imitation losses since the last checkpoint
        self.agreement: list[float] = []  # the student's greedy action = the label, same

    def beta(self) -> float:
        """The teacher's share of the actions now (1 throughout for bc)."""
        if self.cfg.method == "bc":
            return 1.0
        return max(0.0, 1.0 - self.stats.episodes / self.cfg.beta_episodes)

    def update(self) -> None:
        from cirn_mj.agents.learned import detach_recurrent, reset_recurrent

        cfg, env, net = self.cfg, self.env, self.net
        beta = self.beta()
        ce, values, rewards, dones, agree = [], [], [], [], []
        recurrent = detach_recurrent(self.recurrent)
        obs, first = self.obs, self.first
        for _ in range(cfg.rollout):
            recurrent = reset_recurrent(recurrent, first)
            label = torch.from_numpy(self.teacher.act())
            logits, _, recurrent = net(torch.from_numpy(self.agent.build_state(obs)), recurrent)
            ce.append(F.cross_entropy(logits, label))
            agree.append((logits.detach().argmax(1) == label).float().mean())
            values.append(net.critic(recurrent[0].detach()).squeeze(1))  # the policy untouched
            action = self._mix(label, logits.detach(), beta)
            obs, reward, terminated, truncated, info = env.step(action.numpy())
            done = terminated | truncated
            rewards.append(torch.from_numpy(reward))
            dones.append(torch.from_numpy(done.astype(np.float32)))
            self._count(done, info["success"], reward)
            first = done
        with torch.no_grad():
            _, bootstrap, _ = net(torch.from_numpy(self.agent.build_state(obs)), reset_recurrent(recurrent, first))
        imitation = torch.stack(ce).mean()
        loss = imitation + cfg.value_coef * _value_loss(values, rewards, dones, bootstrap, cfg.gamma)
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), cfg.grad_clip)
        self.optimizer.step()
        self.obs, self.first, self.recurrent = obs, first, recurrent
        self.loss_log.append(imitation.item())
        self.agreement.append(float(torch.stack(agree).mean()))
        self.stats.updates += 1
        self.stats.env_steps += cfg.rollout * cfg.num_envs

    def _mix(self, label: torch.Tensor, logits: torch.Tensor, beta: float) -> torch.Tensor:
        """Each slot's action: the teacher's with probability beta, else the student's (drawn
        from its policy, or its most probable action with `student` "greedy").
        Nothing is drawn at beta 1 (bc), so a bc run's random stream is the env's alone."""
        if beta >= 1.0:
            return label
        if self.cfg.student == "greedy":
            student = logits.argmax(1)
        else:
            student = torch.multinomial(torch.softmax(logits, 1), 1, generator=self.generator).squeeze(1)
        teacher = torch.rand(len(label), generator=self.generator) < beta
        return torch.where(teacher, label, student)

    def _row(self) -> dict:
        row = super()._row()
        row["beta"] = round(self.beta(), 4)
        if self.loss_log:  # means over the updates since the last checkpoint
            row["imitation_loss"] = round(float(np.mean(self.loss_log)), 4)
            row["train_agreement"] = round(100.0 * float(np.mean(self.agreement)), 2)
        self.loss_log, self.agreement = [], []
        return row


def _value_loss(values, rewards, dones, bootstrap, gamma: float):
    """A2C's value loss (`loop.a2c_loss`'s): 0.5 (R - V)^2 summed over steps, R the discounted
    return of the rollout, bootstrapped by the critic, cut at episode ends."""
    R = bootstrap
    loss = 0.0
    for t in reversed(range(len(rewards))):
        R = rewards[t] + gamma * R * (1.0 - dones[t])
        loss = loss + 0.5 * (R - values[t]).pow(2).mean()
    return loss


def train(cfg: TrainConfig, out=None, resume: bool = False, twins: dict | None = None, **kwargs) -> dict:
    """Train (or resume) a run of any method: bc and dagger with the imitation trainer, a2c and
    finetune with the A2C loop's (`cirn_mj.train.loop.train`, which takes the same arguments)."""
    from cirn_mj.train import loop

    trainer_class = ImitationTrainer if cfg.method in ("bc", "dagger") else None
    return loop.train(cfg, out, resume=resume, twins=twins, trainer_class=trainer_class, **kwargs)
