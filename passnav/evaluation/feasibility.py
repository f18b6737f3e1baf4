"""Is a layout flyable at all? A scripted pilot with privileged state answers it.

The scripted pilot reads the drone's TRUE position (never part of the observation) and
steers at full authority towards the centre of the next passage. It is not a baseline for
learning: it separates "infeasible" (the dynamics cannot make the shift between walls) from
"unlearnable" (a camera-only policy does not find it). Check a generator config with
:func:`check_flyable` before training on it, and every corridor of an evaluation set.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.model import Level


def scripted_action(env: PassageNavEnv) -> np.ndarray:
    """The privileged pilot's action (2,): towards the next passage's centre, clipped to [-1, 1].

    The command asks for the whole offset to be closed within half an action (0.5 s at the
    default action duration), so it saturates whenever the drone is off-centre.
    """
    u = env.unwrapped
    w = u.level.walls[min(u.passages_passed, len(u.level.walls) - 1)]
    pos = u.drone_position
    cfg = u.config.drone
    err = np.array([w.passage.y - pos[1], w.passage.z - pos[2]])
    return np.clip(err / (np.array([cfg.max_lateral_speed, cfg.max_vertical_speed]) * 0.5), -1, 1)


@dataclass
class FlightResult:
    """One scripted flight."""

    level: str
    walls: int
    success: bool
    collision: bool
    passages: int
    steps: int
    reward: float


def fly_scripted(env: PassageNavEnv, seed: int = 0, level: Level | int | None = None,
                 policy: Callable[[PassageNavEnv], np.ndarray] = scripted_action) -> FlightResult:
    """One episode of ``policy`` (default the scripted pilot) from ``env.reset(seed=seed)``."""
    env.reset(seed=seed, options=None if level is None else {"level": level})
    steps, total = 0, 0.0
    while True:
        _, r, term, trunc, info = env.step(policy(env))
        steps, total = steps + 1, total + float(r)
        if term or trunc:
            break
    u = env.unwrapped
    return FlightResult(u.level.name, len(u.level.walls), bool(info["is_success"]),
                        bool(info["collision"]), int(info["passages_passed"]), steps, total)


def check_flyable(levels: Sequence[Level], starts: int = 3, seed: int = 0,
                  env_config: dict | None = None) -> list[FlightResult]:
    """Fly the scripted pilot ``starts`` times on each level (random starts, seeds
    ``seed + k``); returns every flight, level by level."""
    env = PassageNavEnv(level=list(levels), config=env_config)
    try:
        out = []
        for i, level in enumerate(levels):
            for k in range(starts):
                out.append(fly_scripted(env, seed + i * starts + k, level))
        return out
    finally:
        env.close()
