"""The PPO runner: ours, the paper's Algorithm 1, on fixed levels or a curriculum.

``train_ppo`` builds the vector env (wrapped in a
:class:`~passnav.curriculum.vec_feed.CurriculumVecEnv` when a scheduler drives the levels),
restores a checkpoint on resume, runs :meth:`passnav.rl.ppo.PPO.learn` with a callback that
evaluates, logs and checkpoints after every update, and writes ``final.pt`` and the curves.

Resume continues from ``last.pt``: same weights, optimizer state, global step, update index
and RNG states; metrics rows written after that checkpoint are dropped so none is
duplicated. The envs restart their episodes (a simulator's mid-episode state is not
checkpointed). A curriculum run also restores its scheduler (stage, window, PLR buffer, RNG).
"""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import Any

import torch

from passnav.curriculum.level_cache import LevelCache
from passnav.curriculum.schedulers import Scheduler, describe, make_scheduler
from passnav.curriculum.vec_feed import CurriculumVecEnv
from passnav.rl.checkpoint import CheckpointError, load_policy, make_checkpoint, restore, write_checkpoint
from passnav.rl.networks import policy_actor
from passnav.rl.ppo import PPO, Callback, make_vector_env
from passnav.training.config import TrainConfig
from passnav.training.curves import plot_training_curves
from passnav.training.env_factory import EnvFactory
from passnav.training.periodic_eval import BestEvaluation, eval_seed, evaluate_during_training
from passnav.training.run_dir import (
    MetricsCSV,
    TrainResult,
    fmt,
    progress_bar,
    tensorboard_writer,
)


class PPORunCallback(Callback):
    """After each update: evaluate (if due), log a row, write checkpoints, show progress."""

    def __init__(self, cfg, out_dir, n_updates, metrics, tb, bar, task, eval_env_fn, best,
                 feed: CurriculumVecEnv | None = None):
        self.cfg, self.ckpt_dir, self.n_updates = cfg, out_dir / "checkpoints", n_updates
        self.out_dir, self.feed = out_dir, feed
        self.metrics, self.tb, self.bar, self.task = metrics, tb, bar, task
        self.eval_env_fn, self.eval_env, self.best = eval_env_fn, None, BestEvaluation(best)

    def _evaluate(self, ppo: PPO) -> dict[str, float]:
        if self.eval_env is None:
            self.eval_env = self.eval_env_fn()
        return evaluate_during_training(policy_actor(ppo.policy, ppo.device), self.eval_env,
                                        self.cfg)

    def on_update(self, ppo: PPO, logs: dict[str, float]) -> bool:
        last = ppo.update >= self.n_updates
        every = self.cfg.eval_every_updates
        evaluation = self._evaluate(ppo) if every and (ppo.update % every == 0 or last) else {}
        curriculum = self.feed.flush(ppo.last_advantages) if self.feed is not None else {}
        row = {**logs, **evaluation, **curriculum}
        self.metrics.append(row)
        if self.tb is not None:
            for key, value in row.items():
                self.tb.add_scalar(key, value, ppo.global_step)
        improved = self.best.offer(evaluation, ppo.update)
        due = ppo.update % self.cfg.checkpoint_every_updates == 0 or last
        if due or improved:
            config = self.cfg.model_dump(mode="json")
            checkpoint = make_checkpoint(ppo, config, self.extra())
            if due:
                write_checkpoint(checkpoint, self.ckpt_dir / "last.pt")
                if self.feed is not None:
                    self.feed.scheduler.save(self.out_dir / "curriculum_state.json")
            if improved:
                write_checkpoint(checkpoint, self.ckpt_dir / "best.pt")
        self.bar.update(
            self.task,
            completed=ppo.global_step,
            sps=f"{logs['steps_per_s']:.0f}",
            success=fmt(logs["success_rate"]),
            reward=fmt(logs["ep_reward_mean"]),
            cur=describe(self.feed.scheduler) if self.feed is not None else "",
        )
        return True

    def extra(self) -> dict[str, Any]:
        """Checkpoint extras: the best evaluation and the scheduler state."""
        extra: dict[str, Any] = {"best_eval": self.best.best}
        if self.feed is not None:
            extra["curriculum"] = self.feed.scheduler.state()
        return extra

    def close(self) -> None:
        if self.eval_env is not None:
            self.eval_env.close()



def init_from_policy(ppo: PPO, path: str, fresh: bool = True):
    """Fine-tuning: start ``ppo.policy`` from the weights of the policy file ``path``.

    With ``fresh`` (a new run), every weight of the network (CNN, actor, critic) is copied
    and ``log_std`` is set to ``ppo.config.log_std_init``; a run with ``separate_critic``
    starts its critic's CNN from the student's CNN. Nothing else changes (the optimiser,
    counters and env are the run's). On resume the checkpoint's weights stay.
    Returns the loaded policy, frozen, as the anchor of ``ppo.config.anchor_coef``.

    Raises:
        CheckpointError: unreadable file, or a network of another shape.
    """
    student = load_policy(path, ppo.device)
    if tuple(student.obs_shape) != tuple(ppo.policy.obs_shape):
        raise CheckpointError(f"{path}: --init policy takes observations "
                              f"{tuple(student.obs_shape)}, the env gives "
                              f"{tuple(ppo.policy.obs_shape)}")
    if fresh:
        state = student.state_dict()
        if ppo.policy.critic_features is not None and student.critic_features is None:
            # a separate critic starts from the student's CNN (a DAgger student has one)
            state.update({f"critic_features.{k}": v for k, v in
                          student.features.state_dict().items()})
        try:
            ppo.policy.load_state_dict(state)
        except RuntimeError as exc:
            raise CheckpointError(f"{path}: --init weights do not fit the run's network: "
                                  f"{str(exc).splitlines()[0]}") from None
        with torch.no_grad():
            ppo.policy.log_std.fill_(ppo.config.log_std_init)
    for p in student.parameters():
        p.requires_grad_(False)
    return student.eval()


def train_ppo(cfg: TrainConfig, out_dir: Path, make_env: EnvFactory, checkpoint: dict | None,
              progress: bool = True, device: str = "cpu",
              scheduler: Scheduler | None = None) -> TrainResult:
    """Train PPO into ``out_dir`` (prepared by :func:`passnav.training.train.train`).

    Args:
        cfg: the resolved config (its ``config.yaml`` is already written).
        out_dir: the run directory.
        make_env: ``make_env(rank, seed) -> Env``.
        checkpoint: the loaded ``last.pt`` to resume from, or None for a new run.
        progress: show a rich progress bar.
        device: torch device.
        scheduler: a user scheduler instead of ``cfg.curriculum``'s.
    """
    ckpt_dir = out_dir / "checkpoints"
    seed = cfg.run.seed
    vec_env = make_vector_env([partial(make_env, rank, seed + rank) for rank in range(cfg.n_envs)])
    feed = None
    if cfg.curriculum.kind != "none" or scheduler is not None:
        scheduler = scheduler or make_scheduler(cfg.curriculum, seed)
        state = (checkpoint or {}).get("extra", {}).get("curriculum")
        if state is not None:
            scheduler.load_state(state)
        plr = cfg.curriculum.plr
        feed = vec_env = CurriculumVecEnv(
            vec_env, scheduler, LevelCache(out_dir / "level_cache", cfg.curriculum.cache_size),
            score=plr.score if plr is not None else "abs_gae",
        )
    metrics = tb = run_cb = None
    try:
        ppo = PPO(vec_env, cfg.ppo_config(), device=device)
        if cfg.init is not None:
            ppo.anchor = init_from_policy(ppo, cfg.init, fresh=checkpoint is None)
        best = None
        if checkpoint is not None:
            restore(ppo, checkpoint, ckpt_dir / "last.pt")
            best = checkpoint.get("extra", {}).get("best_eval")
        n_updates = ppo.n_updates(cfg.run.total_timesteps)
        metrics = MetricsCSV(
            out_dir / "metrics.csv",
            keep_up_to_update=ppo.update if checkpoint is not None else None,
        )
        tb = tensorboard_writer(out_dir / "tensorboard")
        with progress_bar(progress) as bar:
            task = bar.add_task(
                "train",
                total=n_updates * cfg.ppo.n_steps,
                completed=ppo.global_step,
                sps="-",
                success="-",
                reward="-",
                cur=describe(feed.scheduler) if feed is not None else "",
            )
            run_cb = PPORunCallback(cfg, out_dir, n_updates, metrics, tb, bar, task,
                                    partial(make_env, cfg.n_envs, eval_seed(cfg)), best, feed)
            ppo.learn(
                cfg.run.total_timesteps,
                callback=run_cb,
                progress=lambda step: bar.update(task, completed=step),
            )
        final = write_checkpoint(
            make_checkpoint(ppo, cfg.model_dump(mode="json"), run_cb.extra()),
            ckpt_dir / "final.pt",
        )
    finally:
        vec_env.close()
        for closable in (run_cb, metrics, tb):
            if closable is not None:
                closable.close()
    plot_training_curves(out_dir / "metrics.csv", out_dir / "training_curves.png")
    return TrainResult(out_dir, ppo.global_step, ppo.update, final, run_cb.best.best)
