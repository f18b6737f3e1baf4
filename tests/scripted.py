"""A scripted pilot for tests only: it reads the TRUE position (privileged) and steers to the
centre of the next passage. It proves levels are solvable and the success logic is right."""

from __future__ import annotations

import numpy as np


def scripted_action(env) -> np.ndarray:
    u = env.unwrapped
    w = u.level.walls[min(u.passages_passed, len(u.level.walls) - 1)]
    pos = u.drone_position
    cfg = u.config.drone
    err = np.array([w.passage.y - pos[1], w.passage.z - pos[2]])
    return np.clip(err / (np.array([cfg.max_lateral_speed, cfg.max_vertical_speed]) * 0.5), -1, 1)


def fly(env, level=None, seed=0, policy=scripted_action):
    """One episode; returns (final info, steps, total reward)."""
    obs, info = env.reset(seed=seed, options=None if level is None else {"level": level})
    total, steps = 0.0, 0
    while True:
        obs, r, term, trunc, info = env.step(policy(env))
        total += r
        steps += 1
        if term or trunc:
            return info, steps, total
