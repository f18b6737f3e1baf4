"""The Stable-Baselines3 pieces of the off-policy recipe (imports SB3; optional extra).

* :class:`CriticEncoderSACPolicy`, :class:`CriticEncoderTD3Policy`: the critic owns the CNN
  (``offpolicy.encoder = "critic"``). The critic's optimiser trains it; the actor reads its
  features detached and its optimiser holds only the actor's head, as in SAC-AE and DrQ.
  The target critic keeps a CNN of its own, Polyak-averaged with the rest of the critic.
* :class:`AugmentedReplayBuffer`, :class:`AugmentedNStepReplayBuffer`: SB3's replay buffers
  (one-step, and n-step returns) that augment obs and next obs when a batch is sampled
  (:func:`passnav.rl.augment.random_shift` or :func:`passnav.rl.augment.photometric`), with a
  torch generator of their own, seeded by the run's seed.
* :class:`DecayingNormalNoise`: TD3/DDPG's Gaussian exploration whose std falls linearly
  with the env steps (DrQ-v2's schedule).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from stable_baselines3.common.buffers import NStepReplayBuffer, ReplayBuffer
from stable_baselines3.common.noise import ActionNoise
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.sac.policies import Actor as SACActor
from stable_baselines3.sac.policies import SACPolicy
from stable_baselines3.td3.policies import Actor as TD3Actor
from stable_baselines3.td3.policies import TD3Policy

from passnav.rl.augment import photometric, random_shift

ENCODER = "features_extractor."


# -- the critic owns the CNN ---------------------------------------------------------------------
class _DetachedFeatures:
    """Mixin for an SB3 actor: its features come without gradient (the CNN is the critic's)."""

    def extract_features(self, obs, features_extractor):
        with torch.no_grad():
            return super().extract_features(obs, features_extractor)


class DetachedSACActor(_DetachedFeatures, SACActor):
    """SAC's actor on detached CNN features."""


class DetachedTD3Actor(_DetachedFeatures, TD3Actor):
    """TD3/DDPG's actor on detached CNN features.

    ``preact_penalty`` (``OffPolicyConfig.actor_preact_penalty``, set by
    :func:`passnav.algorithms.sb3.learner.set_preact_penalty`) adds ``lambda * mean_batch(sum(u^2))``
    of the pre-tanh output ``u`` to whatever loss is backpropagated through the actor (in TD3
    and DDPG only the actor's loss is): the gradient that a saturated tanh no longer passes
    on pulls it back into range (the pre-tanh regulariser of the original SAC code).
    """

    preact_penalty = 0.0

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        features = self.extract_features(obs, self.features_extractor)
        pre = self.mu[:-1](features)  # SB3's mu ends with the squashing Tanh
        if self.preact_penalty > 0 and pre.requires_grad:
            scale = 2.0 * self.preact_penalty / pre.shape[0]
            pre.register_hook(lambda grad, u=pre.detach(): grad + scale * u)
        return self.mu[-1](pre)


class CriticOwnedQ(ContinuousCritic):
    """SB3's Q networks on a CNN that their own loss trains. A call with actions that carry
    a gradient (the actor's loss: Q(s, pi(s))) computes the features without one: the CNN is
    not the actor's to train, so its backward pass there would be wasted work (one CNN
    backward per SAC gradient step; the numbers are the same)."""

    def forward(self, obs: torch.Tensor, actions: torch.Tensor) -> tuple[torch.Tensor, ...]:
        with torch.set_grad_enabled(torch.is_grad_enabled() and not actions.requires_grad):
            features = self.extract_features(obs, self.features_extractor)
        q_in = torch.cat([features, actions], dim=1)
        return tuple(q_net(q_in) for q_net in self.q_networks)


def _critic_owns_the_cnn(policy, lr_schedule) -> None:
    """The optimisers of a policy whose actor and critic share one CNN: the critic's holds the
    CNN and the Q heads, the actor's its head only."""
    head = [p for name, p in policy.actor.named_parameters() if not name.startswith(ENCODER)]
    policy.actor.optimizer = policy.optimizer_class(head, lr=lr_schedule(1),
                                                    **policy.optimizer_kwargs)
    policy.critic.optimizer = policy.optimizer_class(policy.critic.parameters(), lr=lr_schedule(1),
                                                     **policy.optimizer_kwargs)


class CriticEncoderSACPolicy(SACPolicy):
    """SAC's ``CnnPolicy`` with the CNN trained by the critic's loss only.

    ``actor.features_extractor is critic.features_extractor``; ``critic.optimizer`` holds the
    CNN and the Q heads, ``actor.optimizer`` the actor's head only.
    """

    def make_actor(self, features_extractor=None) -> DetachedSACActor:
        kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        return DetachedSACActor(**kwargs).to(self.device)

    def make_critic(self, features_extractor=None) -> CriticOwnedQ:
        kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return CriticOwnedQ(**kwargs).to(self.device)

    def _build(self, lr_schedule) -> None:
        self.actor = self.make_actor()
        self.critic = self.make_critic(features_extractor=self.actor.features_extractor)
        self.critic_target = self.make_critic(features_extractor=None)
        self.critic_target.load_state_dict(self.critic.state_dict())
        _critic_owns_the_cnn(self, lr_schedule)
        self.critic_target.set_training_mode(False)


class CriticEncoderTD3Policy(TD3Policy):
    """TD3's (and DDPG's) ``CnnPolicy`` with the CNN trained by the critic's loss only.

    The actor and the critic share the CNN; their targets share a target CNN (as SB3's own
    sharing does, so it is Polyak-averaged with both).
    """

    def make_actor(self, features_extractor=None) -> DetachedTD3Actor:
        kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        return DetachedTD3Actor(**kwargs).to(self.device)

    def _build(self, lr_schedule) -> None:
        self.actor = self.make_actor(features_extractor=None)
        self.actor_target = self.make_actor(features_extractor=None)
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic = self.make_critic(features_extractor=self.actor.features_extractor)
        self.critic_target = self.make_critic(features_extractor=self.actor_target.features_extractor)
        self.critic_target.load_state_dict(self.critic.state_dict())
        _critic_owns_the_cnn(self, lr_schedule)
        self.actor_target.set_training_mode(False)
        self.critic_target.set_training_mode(False)


# -- augmentation at replay sampling -------------------------------------------------------------
class _Augmenting:
    """Mixin for an SB3 replay buffer: augment obs and next obs of every sampled batch.

    ``augment``: "shift" or "photometric"; ``frame_width``: px of one frame of the stack;
    ``shift_pad``: the largest shift; ``augment_seed``: seeds the buffer's own generator (the
    shifts of obs and next obs are two independent draws from it).
    """

    def __init__(self, *args, augment: str = "shift", frame_width: int = 50, shift_pad: int = 2,
                 augment_seed: int = 0, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        if augment not in ("shift", "photometric"):
            raise ValueError(f"augment must be 'shift' or 'photometric', got {augment!r}")
        self.augment, self.frame_width, self.shift_pad = augment, frame_width, shift_pad
        self.generator = torch.Generator().manual_seed(int(augment_seed))

    def _augment(self, obs: torch.Tensor) -> torch.Tensor:
        if self.augment == "shift":
            return random_shift(obs, self.frame_width, self.shift_pad, self.generator)
        # photometric draws from torch's global RNG; fork it from the buffer's generator
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(int(torch.randint(0, 2**62, (1,), generator=self.generator)))
            out = photometric(obs, self.frame_width)
        # back to the observation space's dtype and scale (uint8 replay stays uint8)
        if obs.dtype == torch.uint8:
            return ((out + 1.0) * 127.5).round().clamp(0, 255).to(torch.uint8)
        return out.to(obs.dtype)

    def _get_samples(self, batch_inds: np.ndarray, env=None) -> ReplayBufferSamples:
        s = super()._get_samples(batch_inds, env)
        return s._replace(observations=self._augment(s.observations),
                          next_observations=self._augment(s.next_observations))

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["generator"] = self.generator.get_state()
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        gen = torch.Generator()
        gen.set_state(state["generator"])
        self.__dict__.update({**state, "generator": gen})


class AugmentedReplayBuffer(_Augmenting, ReplayBuffer):
    """SB3's ReplayBuffer, augmenting each sampled batch."""


class AugmentedNStepReplayBuffer(_Augmenting, NStepReplayBuffer):
    """SB3's NStepReplayBuffer (``n_steps``, ``gamma``), augmenting each sampled batch."""


# -- exploration noise ---------------------------------------------------------------------------
class DecayingNormalNoise(ActionNoise):
    """Gaussian action noise whose std follows ``std_at(calls)``: one call per env step (one
    env), so ``std_at`` is a function of the env steps taken (the run's
    ``OffPolicyConfig.noise_std``). Draws from numpy's global RNG, as SB3's NormalActionNoise
    does (seeded by the run's seed)."""

    def __init__(self, n_actions: int, std_at, start_step: int = 0) -> None:
        super().__init__()
        self.n_actions, self.std_at, self.step = n_actions, std_at, start_step

    def __call__(self) -> np.ndarray:
        std = self.std_at(self.step)
        self.step += 1
        return np.random.normal(0.0, std, self.n_actions).astype(np.float32)

    @property
    def std(self) -> float:
        return float(self.std_at(self.step))

    def reset(self) -> None:  # the schedule runs over the whole run, not per episode
        pass
