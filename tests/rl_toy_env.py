"""A tiny image env for the RL unit tests (not part of passnav).

The agent sits at a lateral offset ``d`` from a target. Each frame is 50x50, background
-1, with a bright column (+1) at pixel ``25 + 20 * d``; the last ``stack`` frames are
concatenated along the width like the real env, observation (1, 50, 50 * stack). Action
``a[0]`` in [-1, 1] moves the offset by ``-0.25 * a[0]`` (``a[1]`` is ignored).

* ``|d| < 0.15``: terminated, ``is_success``, reward +1;
* ``|d| > 1.5``: terminated, ``collision``, reward -1;
* otherwise reward ``-0.1 * |d|``; truncated after ``max_steps`` steps.
"""

from __future__ import annotations

import time

import gymnasium as gym
import numpy as np

SIZE = 50


class ToyTargetEnv(gym.Env):
    """See the module docstring. ``step_sleep`` slows steps down; ``nan_after`` makes the
    reward NaN after that many steps of this env instance (to test divergence)."""

    def __init__(
        self,
        stack: int = 1,
        max_steps: int = 12,
        step_sleep: float = 0.0,
        nan_after: int | None = None,
    ) -> None:
        self.stack, self.max_steps = stack, max_steps
        self.step_sleep, self.nan_after = step_sleep, nan_after
        self.observation_space = gym.spaces.Box(-1.0, 1.0, (1, SIZE, SIZE * stack), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        self.total_steps = 0

    def _frame(self) -> np.ndarray:
        frame = -np.ones((SIZE, SIZE), dtype=np.float32)
        column = int(np.clip(round(SIZE / 2 + 20 * self.d), 1, SIZE - 2))
        frame[:, column - 1 : column + 2] = 1.0
        return frame

    def _push_frame(self) -> np.ndarray:
        self.obs = np.roll(self.obs, -SIZE, axis=2)
        self.obs[0, :, -SIZE:] = self._frame()
        return self.obs.copy()

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.d = float(self.np_random.choice([-1, 1]) * self.np_random.uniform(0.4, 1.0))
        self.t = 0
        self.obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        return self._push_frame(), {}

    def step(self, action):
        if self.step_sleep:
            time.sleep(self.step_sleep)
        self.t += 1
        self.total_steps += 1
        self.d -= 0.25 * float(np.clip(action[0], -1, 1))
        success, collision = abs(self.d) < 0.15, abs(self.d) > 1.5
        reward = 1.0 if success else -1.0 if collision else -0.1 * abs(self.d)
        if self.nan_after is not None and self.total_steps > self.nan_after:
            reward = float("nan")
        terminated = success or collision
        truncated = not terminated and self.t >= self.max_steps
        info = {"is_success": success, "collision": collision}
        return self._push_frame(), reward, terminated, truncated, info


def make_toy_env(rank: int, seed: int, **kwargs) -> ToyTargetEnv:
    """The ``make_env(rank, seed)`` factory that ``passnav.training.train.train`` expects."""
    return ToyTargetEnv(**kwargs)
