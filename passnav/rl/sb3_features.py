"""The paper's CNN as a Stable-Baselines3 features extractor (imports SB3; optional extra)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

from passnav.rl.networks import FEATURES_DIM, cnn_trunk


class PaperFeatures(BaseFeaturesExtractor):
    """obs (B, C, H, W*stack) -> (B, 512) through :func:`passnav.rl.networks.cnn_trunk`; with
    ``trunk_dim`` then -> (B, trunk_dim) through Linear + LayerNorm + tanh (DrQ's encoder
    output; ``OffPolicyConfig.heads`` "drq").

    Its parameter count equals the ``features`` part of our ActorCritic for the same stack,
    and it feeds the CNN the same [-1, 1] values as ActorCritic for either observation dtype:

    * float32 space (the paper's, [-1, 1]): the input goes in as it is (SB3 only casts it).
    * uint8 space (``obs_dtype="uint8"``): SB3's ``preprocess_obs`` hands over floats, in
      [0, 1] (``x / 255``) when the policy's ``normalize_images`` is True (SB3's default), in
      [0, 255] when it is False. Set ``normalize_images`` here to the policy's value (as
      :func:`passnav.algorithms.sb3.learner.policy_kwargs` does): [0, 1] input becomes ``2 x - 1``,
      [0, 255] input ``x / 127.5 - 1``, bit for bit ActorCritic's mapping of the uint8 obs.
      A uint8 tensor given directly is mapped by the CNN (:func:`~passnav.rl.networks.
      image_to_float`). With ``normalize_images`` True, input above 1 raises ``ValueError``
      (the policy's flag is False and this one was left at its default).

    Args:
        observation_space: ``Box`` of shape (C, H, W*stack), float32 or uint8.
        normalize_images: the SB3 policy's ``normalize_images`` (matters for uint8 only).
        trunk_dim: None (the 512 CNN features), or the width of a Linear + LayerNorm + tanh
            layer after them.
    """

    def __init__(self, observation_space: gym.spaces.Box, normalize_images: bool = True,
                 trunk_dim: int | None = None) -> None:
        super().__init__(observation_space, features_dim=trunk_dim or FEATURES_DIM)
        channels, height, width = observation_space.shape
        self.uint8_space = observation_space.dtype == np.uint8
        self.normalize_images = normalize_images
        self.cnn = cnn_trunk(channels, height, width)
        self.trunk = None if trunk_dim is None else torch.nn.Sequential(
            torch.nn.Linear(FEATURES_DIM, trunk_dim), torch.nn.LayerNorm(trunk_dim),
            torch.nn.Tanh())

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        if self.uint8_space and obs.dtype != torch.uint8:
            if not self.normalize_images:
                obs = obs / 127.5 - 1.0
            elif obs.numel() and obs.max() > 1.0:
                raise ValueError(
                    "PaperFeatures(normalize_images=True) got uint8-space input above 1: the "
                    "policy has normalize_images=False, pass features_extractor_kwargs="
                    "{'normalize_images': False} too")
            else:
                obs = obs * 2.0 - 1.0
        features = self.cnn(obs)
        return features if self.trunk is None else self.trunk(features)
