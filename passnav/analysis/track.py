"""The rollout hook the analyses share: every episode's infos, the reset's and each step's."""

from __future__ import annotations

import numpy as np

from passnav.envs.rollout import RolloutHook


class InfoTrack(RolloutHook):
    """Every info of a rollout: ``episodes[i]`` holds episode i's reset info, then one info
    per step (so ``length + 1`` of them), each as the env returned it (``position``,
    ``velocity``, ``attitude``, ``level``, ...)."""

    def __init__(self) -> None:
        self.episodes: list[list[dict]] = []

    def on_reset(self, env, obs, info) -> None:
        self.episodes.append([info])

    def on_step(self, env, obs, reward, info) -> None:
        self.episodes[-1].append(info)

    def array(self, key: str, episode: int = -1) -> np.ndarray:
        """``key`` of every info of ``episode`` (default: the last), stacked: (length + 1, ...)."""
        return np.array([info[key] for info in self.episodes[episode]])
