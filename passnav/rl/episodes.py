"""Episodes: the evaluation runner, and the statistics built from episode records.

:func:`evaluate_policy` is used by the training callbacks (PPO and the off-policy baselines)
and by ``passnav eval`` alike (as Stable-Baselines3 has one ``evaluate_policy``), so the
figure that picks ``best.pt`` during training is the figure ``passnav eval`` prints for the
same policy, levels, env and seed: episode ``k`` is reset with seed ``seed + k``, and that
seed alone picks its level and start. It flies through the rollout layer,
:func:`passnav.envs.rollout.fly_episodes`, whose :class:`~passnav.envs.rollout.Episode` and
:class:`~passnav.envs.rollout.Actor` this module re-exports.

:func:`episode_stats` is the one place where episode records become rates and means; the
PPO rollout logs, the evaluation columns of ``metrics.csv`` and the per-set figures of
``passnav eval`` all come from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from passnav.envs.rollout import Actor, Episode, fly_episodes, seeded

__all__ = ["Actor", "Episode", "episode_stats", "evaluate_policy", "final_flag"]


def final_flag(final_info: dict, key: str, env_index: int) -> bool:
    """A boolean from the info of a vector env's episode that just ended (SAME_STEP autoreset).

    False when the env omits ``key``.
    """
    mask = final_info.get(f"_{key}")
    return bool(mask is not None and mask[env_index] and final_info[key][env_index])


def episode_stats(episodes: Iterable[Episode]) -> dict[str, float]:
    """Means over ``episodes`` (NaN when there are none).

    Returns ``episodes`` (count), ``ep_reward_mean``, ``ep_length_mean``, ``success_rate``,
    ``collision_rate`` and ``timeout_rate``.
    """
    eps = list(episodes)

    def mean(values: list[float]) -> float:
        return float(np.mean(values)) if values else math.nan

    return {
        "episodes": len(eps),
        "ep_reward_mean": mean([e.reward for e in eps]),
        "ep_length_mean": mean([e.length for e in eps]),
        "success_rate": mean([float(e.success) for e in eps]),
        "collision_rate": mean([float(e.collision) for e in eps]),
        "timeout_rate": mean([float(e.timeout) for e in eps]),
    }


def evaluate_policy(act: Actor, env: gym.Env, indices: int | Sequence[int], seed: int = 0,
                    generator: Callable[[int], Any] | None = None,
                    record_actions: bool = False) -> list[Episode]:
    """Run episodes on one env; episode ``k`` is reset with seed ``seed + k``.

    Args:
        act: ``act(obs, generator) -> action (2,)``; actions are clipped to the action space.
        env: a Gymnasium env (its info has ``is_success``; ``collision``, ``level`` and
            ``passages_passed`` are read when present).
        indices: the episode indices to run, or a count ``n`` for ``range(n)``.
        seed: base seed.
        generator: ``generator(seed + k)`` gives the random generator handed to ``act``
            (stochastic actions); None gives ``act`` None (deterministic actions).
        record_actions: keep every (clipped) action, rounded to 5 decimals.

    Returns:
        One :class:`Episode` per index, in order.
    """
    return fly_episodes(act, env, seeded(indices, seed), generator=generator,
                        record_actions=record_actions)
