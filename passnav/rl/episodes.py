"""Episodes: the one episode runner, the episode record, and the statistics built from it.

:func:`evaluate_policy` is used by the training callbacks (PPO and the off-policy baselines)
and by ``passnav eval`` alike (as Stable-Baselines3 has one ``evaluate_policy``), so the
figure that picks ``best.pt`` during training is the figure ``passnav eval`` prints for the
same policy, levels, env and seed: episode ``k`` is reset with seed ``seed + k``, and that
seed alone picks its level and start.

:func:`episode_stats` is the one place where episode records become rates and means; the
PPO rollout logs, the evaluation columns of ``metrics.csv`` and the per-set figures of
``passnav eval`` all come from it.

This module knows the Gymnasium API and the info keys ``is_success`` (SB3's convention),
``collision``, ``passages_passed`` and ``level``; it imports no simulator.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

#: ``act(obs, generator) -> action``. ``generator`` is None for deterministic (mean) actions,
#: else a per-episode random generator (torch.Generator or numpy Generator) to sample with.
Actor = Callable[[np.ndarray, Any], np.ndarray]


@dataclass
class Episode:
    """One finished episode."""

    index: int
    level: str
    reward: float
    length: int
    success: bool
    collision: bool
    timeout: bool  # truncated by the time limit
    passages: int = 0
    actions: list[list[float]] = field(default_factory=list)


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
    ks = range(indices) if isinstance(indices, int) else indices
    low, high = env.action_space.low, env.action_space.high
    out = []
    for k in ks:
        obs, info = env.reset(seed=seed + k)
        gen = generator(seed + k) if generator is not None else None
        total, steps, actions = 0.0, 0, []
        while True:
            a = np.clip(np.asarray(act(obs, gen), dtype=np.float64), low, high)
            if record_actions:
                actions.append([round(float(a[0]), 5), round(float(a[1]), 5)])
            obs, r, term, trunc, info = env.step(a)
            total += float(r)
            steps += 1
            if term or trunc:
                break
        out.append(Episode(int(k), str(info.get("level", "")), total, steps,
                           bool(info.get("is_success", False)), bool(info.get("collision", False)),
                           bool(trunc and not term), int(info.get("passages_passed", 0)), actions))
    return out
