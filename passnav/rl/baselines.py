"""Off-policy baselines of the paper's Table 2 (SAC, TD3, DDPG) through Stable-Baselines3.

Optional: ``pip install passnav[baselines]``; this module imports SB3 only when a baseline
is built, and says how to install it otherwise. ``passnav train --algo sac|td3|ddpg``
drives it through :func:`passnav.training.train.train`, with the same env, levels, budget
(``ppo.total_timesteps``), seed (``ppo.seed``) and run directory layout as PPO.

All three use :class:`PaperFeatures`, the paper's CNN (:func:`passnav.rl.networks.cnn_trunk`),
as the feature extractor, and the paper's 64-64 tanh heads for the actor and the critics.
The image-specific settings (:class:`OffPolicyConfig`) are documented where they are
declared; they are SB3's defaults except where a 50x150 float image or the 2-core CPU asks
for something else.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel
from passnav.rl.networks import HIDDEN_DIM

OffPolicyAlgo = Literal["sac", "td3", "ddpg"]
OFF_POLICY = ("sac", "td3", "ddpg")


class OffPolicyConfig(StrictModel):
    """Stable-Baselines3 settings of the off-policy baselines (image observations, CPU)."""

    learning_rate: float = Field(3e-4, gt=0, description="Adam step size (SB3's default).")
    buffer_size: int = Field(
        100_000, ge=100,
        description="Replay transitions kept: by default the whole 100k run. SB3 stores obs and "
        "next obs in the env's dtype: with uint8 observations (what the off-policy runs use) "
        "2 x 7.5 kB a 3-stack transition, 1.5 GB for 100k; float32 would be 6 GB.")
    learning_starts: int = Field(
        1_000, ge=0, description="Env steps with random actions before the first update.")
    batch_size: int = Field(64, ge=1, description="Replay minibatch (PPO's minibatch size).")
    tau: float = Field(0.005, gt=0, le=1, description="Polyak rate of the target networks.")
    gamma: float = Field(0.99, gt=0, le=1, description="Discount (Table 1's gamma).")
    train_freq: int = Field(
        16, ge=1,
        description="Env steps (per env) between updates. Ours, for the budget: a SAC gradient "
        "step of the image CNN costs ~100 ms on one core here, so SB3's default 1 would make a "
        "100k run ~3 h and the Atari-DQN rate 4 ~45 min; 16 keeps SAC, TD3 and DDPG >= 100 env "
        "steps/s (benchmarks/offpolicy_throughput.py), ~6k gradient steps in 100k.")
    gradient_steps: int = Field(1, ge=1, description="Gradient steps per update.")
    share_features_extractor: bool = Field(
        True,
        description="Actor and critic(s) share one CNN, trained by the actor's loss (SB3's "
        "sharing; the critic reads the features without gradient). SB3's default for SAC/TD3 "
        "is separate CNNs, about twice the CNN passes per gradient step "
        "(benchmarks/offpolicy_throughput.py).")
    action_noise: float = Field(
        0.1, ge=0, description="TD3/DDPG exploration: Gaussian std as a fraction of the action "
        "range (SAC explores by its entropy term instead).")
    checkpoint_every: int = Field(
        10_000, ge=1, description="Env steps between last.zip (+ replay buffer) checkpoints.")


def _sb3():
    try:
        import stable_baselines3 as sb3
    except ImportError:
        raise PassnavError(
            "the SAC/TD3/DDPG baselines need Stable-Baselines3: pip install 'passnav[baselines]'"
        ) from None
    return sb3


def paper_features_class():
    """The SB3 ``BaseFeaturesExtractor`` wrapping the paper's CNN (features 512)."""
    _sb3()
    from passnav.rl.sb3_features import PaperFeatures

    return PaperFeatures


def policy_kwargs(share_features_extractor: bool = True) -> dict[str, Any]:
    """SB3 policy kwargs: paper CNN, 64-64 tanh heads, no image rescaling by SB3.

    A float32 obs is already in [-1, 1]; a uint8 one (``obs_dtype="uint8"``) reaches the
    extractor as floats in [0, 255], which :class:`PaperFeatures` maps to ``x / 127.5 - 1``.
    """
    import torch

    return {
        "features_extractor_class": paper_features_class(),
        "features_extractor_kwargs": {"normalize_images": False},
        "net_arch": [HIDDEN_DIM, HIDDEN_DIM],
        "activation_fn": torch.nn.Tanh,
        "normalize_images": False,
        "share_features_extractor": share_features_extractor,
    }


def build_model(algo: OffPolicyAlgo, env, cfg: OffPolicyConfig, seed: int):
    """A fresh SB3 SAC/TD3/DDPG model on a VecEnv ``env``."""
    import numpy as np

    sb3 = _sb3()
    from stable_baselines3.common.noise import NormalActionNoise

    classes = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
    if algo not in classes:
        raise PassnavError(f"algo: unknown off-policy algorithm {algo!r} (sac, td3, ddpg)")
    kwargs: dict[str, Any] = {}
    if algo in ("td3", "ddpg") and cfg.action_noise > 0:
        n = env.action_space.shape[0]
        kwargs["action_noise"] = NormalActionNoise(np.zeros(n), cfg.action_noise * np.ones(n))
    return classes[algo](
        "CnnPolicy", env, learning_rate=cfg.learning_rate, buffer_size=cfg.buffer_size,
        learning_starts=cfg.learning_starts, batch_size=cfg.batch_size, tau=cfg.tau,
        gamma=cfg.gamma, train_freq=cfg.train_freq, gradient_steps=cfg.gradient_steps,
        policy_kwargs=policy_kwargs(cfg.share_features_extractor), seed=seed, device="cpu",
        verbose=0, **kwargs,
    )


def load_model(algo: OffPolicyAlgo, path, env=None):
    """Load an SB3 model zip (SB3's loader unpickles parts of it: load only trusted files)."""
    sb3 = _sb3()
    classes = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
    return classes[algo].load(path, env=env, device="cpu")
