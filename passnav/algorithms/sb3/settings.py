"""The settings of the off-policy baselines of the paper's Table 2 (SAC, TD3, DDPG) through
Stable-Baselines3: the ``offpolicy:`` section (:class:`OffPolicyConfig`) and what it implies.
No SB3 and no torch here (the models are built by :mod:`passnav.algorithms.sb3.learner`).
``passnav train --algo sac|td3|ddpg`` trains them through :func:`passnav.training.train.train`,
with the same env, levels, budget (``run.total_timesteps``), seed (``run.seed``) and run
directory layout as PPO.

All three use :class:`~passnav.rl.sb3_features.PaperFeatures`, the paper's CNN
(:func:`passnav.rl.networks.cnn_trunk`),
as the feature extractor, and by default the paper's 64-64 tanh heads for the actor and the
critics (``OffPolicyConfig.heads``: SB3's or DrQ's instead, :data:`HEADS`).
The image-specific settings (:class:`OffPolicyConfig`) are documented where they are
declared; they are SB3's defaults except where a 50x150 float image or the 2-core CPU asks
for something else.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.errors import notice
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
        description="The actor's and critics' MLPs after the CNN "
        "(passnav.algorithms.sb3.settings.HEADS). 'paper': 64-64 tanh on the 512 CNN features "
        "(Table 1's heads; every run before "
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
