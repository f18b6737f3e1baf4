"""Off-policy baselines of the paper's Table 2 (SAC, TD3, DDPG) through Stable-Baselines3.

Optional: ``pip install passnav[baselines]``; this module imports SB3 only when a baseline
is built, and says how to install it otherwise. ``passnav train --algo sac|td3|ddpg``
drives it through :func:`passnav.training.train.train`, with the same env, levels, budget
(``run.total_timesteps``), seed (``run.seed``) and run directory layout as PPO.

All three use :class:`PaperFeatures`, the paper's CNN (:func:`passnav.rl.networks.cnn_trunk`),
as the feature extractor, and by default the paper's 64-64 tanh heads for the actor and the
critics (``OffPolicyConfig.heads``: SB3's or DrQ's instead, :data:`HEADS`).
The image-specific settings (:class:`OffPolicyConfig`) are documented where they are
declared; they are SB3's defaults except where a 50x150 float image or the 2-core CPU asks
for something else.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from pydantic import Field, model_validator

from passnav.core.errors import PassnavError, notice
from passnav.core.models import StrictModel

OffPolicyAlgo = Literal["sac", "td3", "ddpg"]
OFF_POLICY = ("sac", "td3", "ddpg")


#: The settings of the off-policy rows made before the encoder, temperature, n-step, noise
#: schedule and augmentation options existed (docs/data/table2_100k, "shared actor-trained
#: CNN, ratio 1/16: does not learn"): ``--preset offpolicy_shared_cnn`` reproduces them, and a
#: saved config that still has ``share_features_extractor`` loads with them.
SHARED_CNN_SETTINGS: dict[str, Any] = {
    "encoder": "actor", "batch_size": 64, "train_freq": 16, "ent_coef": "auto", "n_step": 1,
    "action_noise": 0.1, "action_noise_final": None, "augment": "none",
}
#: The keys added with the new recipe; a config written before them (it has the old key
#: ``share_features_extractor``) meant the values in SHARED_CNN_SETTINGS.
_ADDED_KEYS = ("encoder", "ent_coef", "n_step", "action_noise_final", "action_noise_decay_steps",
               "augment", "shift_pad")

Encoder = Literal["critic", "separate", "actor"]
Augment = Literal["none", "shift", "photometric"]
Heads = Literal["paper", "sb3", "drq"]

#: The actor's and critics' MLPs of each ``OffPolicyConfig.heads`` choice, per algorithm:
#: (hidden widths, activation name, trunk). ``trunk``: the width of a Linear + LayerNorm + tanh
#: layer after the CNN's 512 features, part of the features extractor (so with encoder
#: "critic" the critic's loss trains it and the actor reads its output detached, as in DrQ),
#: or None. "paper": the paper's 64-64 tanh (Table 1's PPO heads; every run before 2026-12-20).
#: "sb3": Stable-Baselines3's defaults, 256-256 ReLU for SAC, 400-300 ReLU for TD3 and DDPG
#: (SB3's per-algorithm defaults, after Fujimoto et al. 2018). "drq": DrQ's / DrQ-v2's 50-d
#: LayerNorm + tanh trunk, then 1024-1024 ReLU heads (Kostrikov et al. 2020, Yarats et al. 2021).
HEADS: dict[str, dict[str, tuple[list[int], str, int | None]]] = {
    "paper": {algo: ([64, 64], "tanh", None) for algo in ("sac", "td3", "ddpg")},
    "sb3": {"sac": ([256, 256], "relu", None), "td3": ([400, 300], "relu", None),
            "ddpg": ([400, 300], "relu", None)},
    "drq": {algo: ([1024, 1024], "relu", 50) for algo in ("sac", "td3", "ddpg")},
}


class OffPolicyConfig(StrictModel):
    """Stable-Baselines3 settings of the off-policy baselines (image observations, CPU).

    The defaults are the recipe meant to let SAC, TD3 and DDPG learn from pixels (docs/results.md,
    "Off-policy baselines that learn"): after DrQ (Kostrikov et al. 2020) and DrQ-v2 (Yarats
    et al. 2021), the critic trains the CNN, the actor reads its features detached, one
    gradient step per ``train_freq`` env steps of a batch of ``batch_size``, and obs and next
    obs shifted by a few pixels at replay sampling.
    """

    learning_rate: float = Field(3e-4, gt=0, description="Adam step size (SB3's default).")
    buffer_size: int = Field(
        100_000, ge=100,
        description="Replay transitions kept: by default the whole 100k run. SB3 stores obs and "
        "next obs in the env's dtype: with uint8 observations (what the off-policy runs use) "
        "2 x 7.5 kB a 3-stack transition, 1.5 GB for 100k; float32 would be 6 GB.")
    learning_starts: int = Field(
        1_000, ge=0, description="Env steps with random actions before the first update.")
    batch_size: int = Field(
        64, ge=1, description="Replay minibatch (64, as the old rows: 128, DrQ-v2's smallest, doubles a "
        "gradient step's cost, ~0.2 s here, and a 100k run's to ~90 min).")
    tau: float = Field(0.005, gt=0, le=1, description="Polyak rate of the target networks.")
    gamma: float = Field(0.99, gt=0, le=1, description="Discount (Table 1's gamma).")
    train_freq: int = Field(
        4, ge=1,
        description="Env steps (per env) between updates: the update-to-data ratio is "
        "gradient_steps / train_freq. DrQ makes one update per env step, DrQ-v2 one per two; "
        "a gradient step of the pixel critic costs ~0.1 s on one core here, so 4 (25k steps in "
        "100k) is what fits an hour. The old rows used 16 and did not learn.")
    gradient_steps: int = Field(1, ge=1, description="Gradient steps per update.")
    encoder: Encoder = Field(
        "critic",
        description="Which loss trains the CNN. 'critic': the critic's optimiser trains it and "
        "the actor reads its features detached (SAC-AE, DrQ, DrQ-v2); 'separate': actor and "
        "critic have a CNN each (SB3's default for SAC/TD3, about twice the CNN passes); "
        "'actor': one CNN trained by the actor's loss only (SB3's sharing; the old rows).")
    ent_coef: str = Field(
        "auto_0.1", pattern=r"^(auto(_[0-9.eE+-]+)?|[0-9.eE+-]+)$",
        description="SAC's temperature: 'auto_X' learns it from X (DrQ starts at 0.1), 'auto' "
        "from SB3's 1.0 (as large as the per-step shaping; the old rows), a number fixes it.")
    n_step: int = Field(
        1, ge=1, description="n-step returns in the replay (SB3's NStepReplayBuffer); 1 = off.")
    action_noise: float = Field(
        0.3, ge=0, description="TD3/DDPG exploration: Gaussian std, as a fraction of the "
        "action range, at the start (SAC explores by its entropy term instead). A tanh actor "
        "pinned at +-1 loses a small noise to the clip; the old rows used 0.1, constant.")
    action_noise_final: float | None = Field(
        0.05, ge=0, description="The std reached after action_noise_decay_steps env steps, "
        "linearly (DrQ-v2's schedule); None keeps action_noise constant.")
    action_noise_decay_steps: int = Field(
        50_000, ge=1, description="Env steps over which the std decays to its final value.")
    augment: Augment = Field(
        "shift",
        description="Augmentation of obs and next obs at replay sampling (the SAC screen: "
        "docs/results.md, 'Off-policy baselines that learn'). 'shift': a random "
        "shift of at most shift_pad px, one per observation for all its frames, drawn "
        "independently for obs and next obs (DrQ); 'photometric': passnav.rl.augment's "
        "brightness/contrast/gamma/cutout, which moves no pixel.")
    shift_pad: int = Field(
        2, ge=0, le=8, description="The largest shift of augment 'shift', px of a 50 px frame "
        "(DrQ: 4 px of 84). Small: the passage's place in the image is the steering signal.")
    heads: Heads = Field(
        "paper",
        description="The actor's and critics' MLPs after the CNN (passnav.rl.baselines.HEADS). "
        "'paper': 64-64 tanh on the 512 CNN features (Table 1's heads; every run before "
        "2026-12-20, and a config without the key); 'sb3': SB3's defaults, 256-256 ReLU for "
        "SAC, 400-300 ReLU for TD3/DDPG; 'drq': a 50-d Linear + LayerNorm + tanh trunk after the "
        "CNN (trained with it by the encoder's loss), then 1024-1024 ReLU (DrQ, DrQ-v2).")
    actor_preact_penalty: float = Field(
        0.0, ge=0, description="TD3/DDPG with the critic encoder: lambda of a penalty "
        "lambda * mean(sum(u^2)) on the actor's pre-tanh output u, added to the actor's loss, "
        "against an actor pinned at +-1 (where tanh passes no gradient); 0 = off.")
    checkpoint_every: int = Field(
        10_000, ge=1, description="Env steps between last.zip (+ replay buffer) checkpoints.")
    steps_per_row: int = Field(
        2048, ge=1, description="Env steps per metrics.csv row (an 'update': what "
        "eval_every_updates and run.snapshots count); 2,048, PPO's rollout, so Table 2's "
        "curves line up. A config written before 2026-12-24 took it from the PPO section "
        "(its n_steps).")

    @model_validator(mode="before")
    @classmethod
    def _moved_keys(cls, data: Any) -> Any:
        """``share_features_extractor`` (configs written before 2026-12-17) became ``encoder``;
        the settings added with it take the values that such a run used."""
        if isinstance(data, dict) and "share_features_extractor" in data:
            data = dict(data)
            shared = data.pop("share_features_extractor")
            data.setdefault("encoder", "actor" if shared else "separate")
            for key in _ADDED_KEYS:
                if key in SHARED_CNN_SETTINGS:
                    data.setdefault(key, SHARED_CNN_SETTINGS[key])
            notice("offpolicy.share_features_extractor is now offpolicy.encoder "
                   f"({data['encoder']!r}); the keys added with it keep that run's settings")
        return data

    def ent_coef_value(self) -> float | str:
        """``ent_coef`` as SB3 takes it: a float when fixed, else the 'auto...' string."""
        return self.ent_coef if self.ent_coef.startswith("auto") else float(self.ent_coef)

    def noise_std(self, step: int) -> float:
        """TD3/DDPG exploration std after ``step`` env steps (a fraction of the range)."""
        if self.action_noise_final is None:
            return self.action_noise
        frac = min(max(step, 0) / self.action_noise_decay_steps, 1.0)
        return self.action_noise + frac * (self.action_noise_final - self.action_noise)


def update_work(config: dict) -> float:
    """Samples updated per env step of an off-policy run's config.yaml: a gradient step of
    ``batch_size`` per ``train_freq`` env steps (SB3's defaults where a key is missing)."""
    off = {"batch_size": 256, "gradient_steps": 1, "train_freq": 1, **config["offpolicy"]}
    return off["batch_size"] * off["gradient_steps"] / off["train_freq"]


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
    _sb3()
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
    sb3 = _sb3()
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


def load_model(algo: OffPolicyAlgo, path, env=None, device: str = "cpu"):
    """Load an SB3 model zip (SB3's loader unpickles parts of it: load only trusted files)."""
    sb3 = _sb3()
    classes = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
    return classes[algo].load(path, env=env, device=device)
