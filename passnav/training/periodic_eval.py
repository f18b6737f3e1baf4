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

import gymnasium as gym

from passnav.rl.episodes import Actor, episode_stats, evaluate_policy
from passnav.training.config import TrainConfig

EVAL_SEED_OFFSET = 1_000_000  # eval episodes never share seeds with training envs
EVAL_KEYS = ("eval_success_rate", "eval_collision_rate", "eval_reward_mean", "eval_length_mean")


def eval_seed(cfg: TrainConfig) -> int:
    """The base seed of a run's evaluations."""
    return cfg.run.seed + EVAL_SEED_OFFSET


def evaluate_during_training(act: Actor, env: gym.Env, cfg: TrainConfig) -> dict[str, float]:
    """The :data:`EVAL_KEYS` of ``cfg.eval_episodes`` deterministic episodes of ``act``."""
    stats = episode_stats(evaluate_policy(act, env, cfg.eval_episodes, eval_seed(cfg)))
    return {
        "eval_success_rate": stats["success_rate"],
        "eval_collision_rate": stats["collision_rate"],
        "eval_reward_mean": stats["ep_reward_mean"],
        "eval_length_mean": stats["ep_length_mean"],
    }


def improves(evaluation: dict[str, float], best: dict[str, float] | None) -> bool:
    """Whether an evaluation beats the best so far: success first, then mean reward."""
    return best is None or (
        (evaluation["eval_success_rate"], evaluation["eval_reward_mean"])
        > (best["eval_success_rate"], best["eval_reward_mean"]))
