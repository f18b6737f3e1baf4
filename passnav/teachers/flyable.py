"""Is a layout flyable at all? A privileged teacher answers it.

A teacher reads the drone's TRUE position (never part of the observation). Flying it
separates "infeasible" (the dynamics cannot make the shift between walls) from "unlearnable"
(a camera-only policy does not find it). Check a generator config with :func:`check_flyable`
before training on it, every corridor of an evaluation set, and every teacher setting before
a student learns from it (``passnav levels check --teacher``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.rollout import Episode, Start, fly_episodes, privileged
from passnav.levels.model import Level
from passnav.teachers.scripted import scripted_action

Teacher = Callable[[PassageNavEnv], np.ndarray]
"""``teacher(env) -> action (2,)``: reads ``env.unwrapped``'s privileged state."""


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

    @classmethod
    def of(cls, episode: Episode, level: Level) -> FlightResult:
        """The flight of ``episode``, flown on ``level``."""
        return cls(level.name, len(level.walls), episode.success, episode.collision,
                   episode.passages, episode.length, episode.reward)


def fly_scripted(env: PassageNavEnv, seed: int = 0, level: Level | int | None = None,
                 policy: Teacher = scripted_action, blind: bool = True) -> FlightResult:
    """One episode of ``policy`` (default the full-gain scripted pilot) from
    ``env.reset(seed=seed)`` (on ``level`` when given), flown by
    :func:`passnav.envs.rollout.fly_episodes`. ``blind`` (a privileged teacher never reads the
    image) skips the camera, about halving a flight's cost; the flight is the same as a
    rendered one."""
    u = env.unwrapped
    was, u.blind = u.blind, blind
    try:
        start = Start(0, seed, None if level is None else {"level": level})
        [episode] = fly_episodes(privileged(policy, env), env, [start])
    finally:
        u.blind = was
    return FlightResult.of(episode, u.level)


def check_flyable(levels: Sequence[Level], starts: int = 3, seed: int = 0,
                  env_config: dict | None = None,
                  teacher: Teacher = scripted_action,
                  progress: Callable[[int], None] | None = None) -> list[FlightResult]:
    """Fly ``teacher`` ``starts`` times on each level (random starts, seeds
    ``seed + i * starts + k``) in an env of ``env_config`` (wind and tilt included);
    returns every flight, level by level. ``progress(1)`` after each flight."""
    env = PassageNavEnv(level=list(levels), config=env_config)
    try:
        out = []
        for i, level in enumerate(levels):
            for k in range(starts):
                out.append(fly_scripted(env, seed + i * starts + k, level, teacher))
                if progress is not None:
                    progress(1)
        return out
    finally:
        env.close()
