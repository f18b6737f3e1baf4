"""The off-policy learners: a fresh Stable-Baselines3 SAC / TD3 / DDPG model of an
:class:`~passnav.algorithms.sb3.settings.OffPolicyConfig` (:func:`build_model`): the paper's
CNN as the features extractor (:func:`policy_kwargs`), the policy class (:func:`policy_class`),
the replay buffer (:func:`replay_buffer`) and TD3/DDPG's exploration noise. SB3 is imported
only when a model is built (:func:`passnav.rl.formats.stable_baselines3` says how to install
it otherwise). The SB3 classes a model's zip names (:mod:`passnav.rl.sb3_features`,
:mod:`passnav.rl.sb3_offpolicy`) and the loader (:func:`passnav.rl.formats.load_sb3_model`)
are the checkpoint format's, in ``rl``, where evaluation reads them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from passnav.algorithms.sb3.settings import HEADS, Encoder, Heads, OffPolicyAlgo, OffPolicyConfig
from passnav.core.errors import PassnavError
from passnav.rl.formats import stable_baselines3


def paper_features_class():
    """The SB3 ``BaseFeaturesExtractor`` wrapping the paper's CNN (features 512)."""
    stable_baselines3()
    from passnav.rl.sb3_features import PaperFeatures

    return PaperFeatures


def policy_kwargs(encoder: Encoder = "critic", heads: Heads = "paper",
                  algo: OffPolicyAlgo = "sac") -> dict[str, Any]:
    """SB3 policy kwargs: paper CNN, the ``heads`` of ``algo`` (:data:`HEADS`; by default
    the paper's 64-64 tanh), no image rescaling by SB3, and which loss trains the CNN
    (``encoder``; "critic" takes a policy class of its own, see :func:`policy_class`).

    A float32 obs is already in [-1, 1]; a uint8 one (``obs_dtype="uint8"``) reaches the
    extractor as floats in [0, 255], which :class:`PaperFeatures` maps to ``x / 127.5 - 1``.
    """
    import torch

    widths, activation, trunk = HEADS[heads][algo]
    extractor_kwargs: dict[str, Any] = {"normalize_images": False}
    if trunk is not None:
        extractor_kwargs["trunk_dim"] = trunk
    return {
        "features_extractor_class": paper_features_class(),
        "features_extractor_kwargs": extractor_kwargs,
        "net_arch": list(widths),
        "activation_fn": {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[activation],
        "normalize_images": False,
        "share_features_extractor": encoder == "actor",
    }


def policy_class(algo: OffPolicyAlgo, encoder: Encoder):
    """SB3's "CnnPolicy", or ours where the critic owns the CNN."""
    if encoder != "critic":
        return "CnnPolicy"
    stable_baselines3()
    from passnav.rl.sb3_offpolicy import CriticEncoderSACPolicy, CriticEncoderTD3Policy

    return CriticEncoderSACPolicy if algo == "sac" else CriticEncoderTD3Policy


def replay_buffer(cfg: OffPolicyConfig, frame_width: int, seed: int) -> tuple[Any, dict]:
    """(replay_buffer_class, replay_buffer_kwargs) for ``cfg.n_step`` and ``cfg.augment``."""
    from stable_baselines3.common.buffers import NStepReplayBuffer

    from passnav.rl.sb3_offpolicy import AugmentedNStepReplayBuffer, AugmentedReplayBuffer

    kwargs: dict[str, Any] = {}
    if cfg.n_step > 1:
        kwargs.update(n_steps=cfg.n_step, gamma=cfg.gamma)
    if cfg.augment == "none":
        return (NStepReplayBuffer if cfg.n_step > 1 else None), kwargs
    kwargs.update(augment=cfg.augment, frame_width=frame_width, shift_pad=cfg.shift_pad,
                  augment_seed=seed + AUGMENT_SEED_OFFSET)
    return (AugmentedNStepReplayBuffer if cfg.n_step > 1 else AugmentedReplayBuffer), kwargs


#: The replay augmentation's generator is seeded ``seed + AUGMENT_SEED_OFFSET`` (its own stream).
AUGMENT_SEED_OFFSET = 7_919


def build_model(algo: OffPolicyAlgo, env, cfg: OffPolicyConfig, seed: int, frame_width: int = 50,
                device: str = "cpu"):
    """A fresh SB3 SAC/TD3/DDPG model on a VecEnv ``env`` (``frame_width``: px of one frame of
    the stacked observation, for the shift augmentation) on torch ``device``."""
    sb3 = stable_baselines3()
    from stable_baselines3.common.noise import NormalActionNoise

    from passnav.rl.sb3_offpolicy import DecayingNormalNoise

    classes = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
    if algo not in classes:
        raise PassnavError(f"algo: unknown off-policy algorithm {algo!r} (sac, td3, ddpg)")
    kwargs: dict[str, Any] = {}
    n = env.action_space.shape[0]
    if algo in ("td3", "ddpg") and cfg.action_noise > 0:
        if cfg.action_noise_final is None:
            kwargs["action_noise"] = NormalActionNoise(np.zeros(n), cfg.action_noise * np.ones(n))
        else:
            kwargs["action_noise"] = DecayingNormalNoise(n, cfg.noise_std)
    if algo == "sac":
        kwargs["ent_coef"] = cfg.ent_coef_value()
    buffer_class, buffer_kwargs = replay_buffer(cfg, frame_width, seed)
    return classes[algo](
        policy_class(algo, cfg.encoder), env, learning_rate=cfg.learning_rate,
        buffer_size=cfg.buffer_size, learning_starts=cfg.learning_starts,
        batch_size=cfg.batch_size, tau=cfg.tau, gamma=cfg.gamma, train_freq=cfg.train_freq,
        gradient_steps=cfg.gradient_steps, replay_buffer_class=buffer_class,
        replay_buffer_kwargs=buffer_kwargs or None,
        policy_kwargs=policy_kwargs(cfg.encoder, cfg.heads, algo),
        seed=seed, device=device, verbose=0, **kwargs,
    )


def set_preact_penalty(model, cfg: OffPolicyConfig) -> None:
    """Give a TD3/DDPG model's actors the config's pre-tanh penalty (after a build or a load:
    the value is a setting, not saved in the zip). SAC, or another encoder: must be 0."""
    from passnav.rl.sb3_offpolicy import DetachedTD3Actor

    if cfg.actor_preact_penalty == 0:
        return
    actor = getattr(model.policy, "actor", None)
    if not isinstance(actor, DetachedTD3Actor):
        raise PassnavError("offpolicy.actor_preact_penalty: needs td3 or ddpg with encoder "
                           "'critic'")
    for a in (model.policy.actor, model.policy.actor_target):
        a.preact_penalty = cfg.actor_preact_penalty
