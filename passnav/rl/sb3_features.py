"""The paper's CNN as a Stable-Baselines3 features extractor (imports SB3; optional extra)."""

from __future__ import annotations

import gymnasium as gym
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

from passnav.rl.networks import FEATURES_DIM, cnn_trunk


class PaperFeatures(BaseFeaturesExtractor):
    """obs (B, C, H, W*stack) -> (B, 512) through :func:`passnav.rl.networks.cnn_trunk`.

    Its parameter count equals the ``features`` part of our ActorCritic for the same stack.
    """

    def __init__(self, observation_space: gym.spaces.Box) -> None:
        super().__init__(observation_space, features_dim=FEATURES_DIM)
        channels, height, width = observation_space.shape
        self.cnn = cnn_trunk(channels, height, width)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.cnn(obs)
