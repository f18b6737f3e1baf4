"""The env's Gymnasium id and its registration (``import passnav`` registers it)."""

from __future__ import annotations

import gymnasium as gym

#: ``gymnasium.make(ENV_ID, level=..., **EnvConfig fields)``.
ENV_ID = "passnav/PassageNav-v0"


def register() -> None:
    """Register :data:`ENV_ID` with Gymnasium once (entry point loaded on first ``make``)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="passnav.envs.passage_nav:PassageNavEnv")
