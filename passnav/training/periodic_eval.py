"""Deterministic evaluation during training, through the same runner as ``passnav eval``.

Every ``eval_every_updates`` updates a runner calls :func:`evaluate_during_training`, which
runs :func:`passnav.rl.episodes.evaluate_policy` on the evaluation env (rank ``n_envs`` of
the run's env factory: ``cfg.levels`` with ``cfg.env``) for ``cfg.eval_episodes`` episodes,
episode ``k`` seeded ``cfg.run.seed + EVAL_SEED_OFFSET + k``. So the ``eval_*`` columns, and
the choice of ``best.pt``, are the figures that
``passnav eval CKPT --levels L --sets 1 --episodes N --seed S`` prints for that checkpoint
(L = ``cfg.levels``, N = ``cfg.eval_episodes``, S = ``cfg.run.seed + 1000000``).
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from passnav.rl.episodes import Actor, episode_stats, evaluate_policy
from passnav.training.config import TrainConfig

EVAL_SEED_OFFSET = 1_000_000  # eval episodes never share seeds with training envs
EVAL_KEYS = ("eval_success_rate", "eval_collision_rate", "eval_reward_mean", "eval_length_mean",
             "eval_passages_mean")


def eval_seed(cfg: TrainConfig) -> int:
    """The base seed of a run's evaluations."""
    return cfg.run.seed + EVAL_SEED_OFFSET


def evaluate_during_training(act: Actor, env: gym.Env, cfg: TrainConfig,
                             episodes: int | None = None) -> dict[str, float]:
    """The :data:`EVAL_KEYS` of ``episodes`` (default ``cfg.eval_episodes``) deterministic
    episodes of ``act``; ``eval_passages_mean`` is the mean number of passages passed."""
    runs = evaluate_policy(act, env, cfg.eval_episodes if episodes is None else episodes,
                           eval_seed(cfg))
    stats = episode_stats(runs)
    return {
        "eval_success_rate": stats["success_rate"],
        "eval_collision_rate": stats["collision_rate"],
        "eval_reward_mean": stats["ep_reward_mean"],
        "eval_length_mean": stats["ep_length_mean"],
        "eval_passages_mean": float(np.mean([e.passages for e in runs])) if runs else math.nan,
    }


class BestEvaluation:
    """The rule of ``best.pt`` (``best.zip``) that every runner shares: the best periodic
    evaluation so far, by :func:`improves`; the checkpoint is saved when :meth:`offer` says so.

    ``best`` is what the run's checkpoint keeps (``extra["best_eval"]``, or
    ``checkpoints/best_eval.json`` for SB3 runs), so a resumed run compares against the best
    of its whole history, not only of the part after the resume.
    """

    def __init__(self, best: dict[str, float] | None = None):
        from passnav.rl.migrations import renamed_columns  # DAgger's val_* names, before 12-17

        self.best = renamed_columns(best)

    def offer(self, evaluation: dict[str, float], update: int) -> bool:
        """Whether ``evaluation`` (the :data:`EVAL_KEYS` at ``update``; empty or NaN when the
        update was not evaluated) is the new best; if so it is kept."""
        if not evaluation or math.isnan(evaluation.get("eval_success_rate", math.nan)):
            return False
        if not improves(evaluation, self.best):
            return False
        self.best = {**evaluation, "update": update}
        return True


def improves(evaluation: dict[str, float], best: dict[str, float] | None) -> bool:
    """Whether an evaluation beats the best so far: success first, then mean reward (a best
    saved without one, a DAgger run's before 2026-12-17, loses a tie)."""
    return best is None or (
        (evaluation["eval_success_rate"], evaluation["eval_reward_mean"])
        > (best["eval_success_rate"], best.get("eval_reward_mean", -math.inf)))
