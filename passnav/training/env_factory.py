"""How a run builds its envs: ``make_env(rank, seed) -> gymnasium.Env``."""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import gymnasium as gym

from passnav.envs.registration import ENV_ID, register
from passnav.training.config import TrainConfig

EnvFactory = Callable[[int, int], gym.Env]
"""``make_env(rank, seed) -> gymnasium.Env``; the trainer seeds envs at reset itself.

Ranks ``0 .. n_envs-1`` are the training envs; rank ``n_envs`` builds the evaluation env.
"""


def default_env_factory(cfg: TrainConfig) -> EnvFactory:
    """``make_env`` for the passnav env: ``gymnasium.make(ENV_ID, level=cfg.levels, config=cfg.env)``."""
    return partial(_make_passnav_env, levels=list(cfg.levels),
                   env_config=cfg.env.model_dump(mode="json"))


def _make_passnav_env(rank: int, seed: int, levels: list[str], env_config: dict) -> gym.Env:
    register()  # a spawned worker process may not have imported passnav yet
    return gym.make(ENV_ID, level=levels, config=env_config)
