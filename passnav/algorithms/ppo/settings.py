"""PPO's settings: the hyperparameters of the ``ppo:`` section, :class:`PPOConfig` (what
:class:`passnav.algorithms.ppo.learner.PPO` reads), the PPO runner's checks of a run config
(:func:`check_ppo_run`); its presets are :mod:`passnav.algorithms.ppo.presets`, and what
``ppo:`` held before is converted by :mod:`passnav.algorithms.ppo.migrations`. No torch here:
a config is read, validated and reported in an error before any network exists (``passnav
train`` answers a bad option at once, not after importing torch)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from passnav.rl.migrations import RUN_KEYS


class PPOHyperparameters(BaseModel):
    """PPO's own hyperparameters; the defaults are the paper's Table 1 (the ``paper`` preset).

    The ``ppo:`` section of a run config (:class:`passnav.training.config.TrainConfig`); what
    every algorithm shares (seed, step budget, threads, device) is its ``run:`` section.
    """

    model_config = ConfigDict(extra="forbid")

    learning_rate: float = Field(7e-5, gt=0, description="Adam learning rate (constant).")
    n_steps: int = Field(
        2048,
        ge=1,
        description="Rollout size T per update, in TOTAL across envs; each of the n_envs "
        "envs collects n_steps // n_envs steps (must divide evenly).",
    )
    batch_size: int = Field(128, ge=1, description="Minibatch size (a last partial one is kept).")
    n_epochs: int = Field(30, ge=1, description="Passes over the rollout per update (K).")
    gamma: float = Field(0.99, ge=0, le=1, description="Discount factor.")
    gae_lambda: float = Field(0.7, ge=0, le=1, description="GAE lambda (eq. 6).")
    max_grad_norm: float = Field(0.5, gt=0, description="Global gradient-norm clip.")
    clip_start: float = Field(0.3, gt=0, lt=1, description="Clip range at the start (eq. 16).")
    clip_end: float = Field(0.05, gt=0, lt=1, description="Clip range at the end (eq. 16).")
    ent_coef: float = Field(0.0, ge=0, description="Entropy coefficient c2 (eq. 17).")
    vf_coef: float = Field(1.0, ge=0, description="Value-loss coefficient c1 (eq. 17).")
    norm_adv: bool = Field(
        True,
        description="Normalise advantages per minibatch to zero mean and unit std. The paper "
        "does not say; Stable-Baselines3 (which it follows) and CleanRL do this by default.",
    )
    adam_eps: float = Field(1e-5, gt=0, description="Adam epsilon (the SB3 / CleanRL value).")
    log_std_init: float = Field(
        0.0, ge=-5, le=2, description="Initial log-std of the action Normal (0: sigma 1, as "
        "SB3; the paper does not say).")
    rollout_engine: Literal["torch", "onnxruntime"] = Field(
        "torch", description="What runs the policy's forward in the rollout: torch, or ONNX "
        "Runtime (needs passnav[export]; 2-3x faster at batch 1 on a CPU, the weights copied "
        "in once per update; the action mean differs from torch's by float rounding, so runs "
        "are deterministic by seed but not identical to torch's). The update is torch either "
        "way. Not in the paper.")
    separate_critic: bool = Field(
        False, description="Give the critic its own CNN instead of the shared trunk (DAAC-style), "
        "so value gradients never reach the actor's features. Not in the paper.")
    drac_coef: float = Field(
        0.0, ge=0, description="Weight of the DrAC regulariser (0: off): the policy mean's and "
        "the value's change under a photometric augmentation of the observation "
        "(passnav.rl.augment), as a loss. DrAC used 0.1 on Procgen. Not in the paper.")
    norm_return: bool = Field(
        False, description="Divide each reward by a running std of the discounted return (as "
        "CleanRL's and Gymnasium's NormalizeReward, used by robust PLR), so value targets are of "
        "unit scale whatever the reward's constants. Logged episode rewards stay raw; the "
        "running statistics are checkpointed. Not in the paper.")

    critic_warmup_updates: int = Field(
        0, ge=0, description="Fine-tuning (train --init): for this many first updates only the "
        "critic's head learns (value loss on detached features); the actor and the shared CNN "
        "stay as initialised, so a random critic cannot drag a good student off course. 0: off. "
        "Not in the paper.")
    anchor_coef: float = Field(
        0.0, ge=0, description="Fine-tuning: weight of sum((mu - mu_init)^2), the squared "
        "distance of the action mean to the initial policy's (the student), a guard against "
        "forgetting; it decays linearly to 0 over anchor_decay_updates. 0: off. Not in the "
        "paper.")
    anchor_decay_updates: int = Field(
        20, ge=1, description="Updates over which anchor_coef decays to 0 (counted after the "
        "critic warm-up).")

    @model_validator(mode="after")
    def _check_consistency(self) -> PPOHyperparameters:
        if self.batch_size > self.n_steps:
            raise ValueError(
                f"batch_size ({self.batch_size}) must be <= n_steps ({self.n_steps}), "
                "the minibatch cannot exceed the rollout"
            )
        return self


class PPOConfig(PPOHyperparameters):
    """Everything :class:`PPO` reads: the hyperparameters, the seed, the budget and threads.

    ``passnav train`` builds it from the run config's ``ppo:`` and ``run:`` sections.
    """

    seed: int = Field(2024, description="Seed for torch, numpy, python and the envs.")
    total_timesteps: int = Field(
        100_000,
        ge=1,
        description="Training budget; runs ceil(total / n_steps) updates, so the last "
        "update may overshoot (100k -> 49 updates, 100,352 steps, as Stable-Baselines3).",
    )
    torch_threads: int | None = Field(
        None, ge=1, description="torch.set_num_threads; None keeps torch's default."
    )
    precision: Literal["fp32", "bf16"] = Field(
        "fp32", description="The update's arithmetic (run.precision, passnav.rl.precision): "
        "the minibatch forward and loss in fp32 or under bfloat16 autocast; the rollout's "
        "forward is fp32 either way.")

    @classmethod
    def from_run(cls, cfg: Any) -> PPOConfig:
        """What :class:`passnav.algorithms.ppo.learner.PPO` reads of a run config: its ``ppo:`` section with
        ``run:``'s seed, budget and threads."""
        run = cfg.run.model_dump(include=set(RUN_FIELDS) - {"device"})
        return cls(**cfg.ppo.model_dump(), **run)


def update_work(config: dict) -> float | None:
    """Samples updated per env step of a PPO run's config.yaml: each rollout sample is used
    in ``n_epochs`` passes (None: a config that does not say)."""
    ppo = config.get("ppo") or {}
    return float(ppo["n_epochs"]) if "n_epochs" in ppo else None


def check_ppo_run(cfg: Any) -> None:
    """The PPO runner's checks of a whole run config: a rollout split evenly over the envs."""
    if cfg.ppo.n_steps % cfg.run.n_envs:
        raise ValueError(
            f"ppo.n_steps ({cfg.ppo.n_steps}) must be divisible by run.n_envs ({cfg.run.n_envs})")


#: What a PPO preset (a :class:`PPOConfig` dump) holds of ``run:``: the keys that lived in
#: ``ppo:`` before 2026-12-17 (:data:`passnav.rl.migrations.RUN_KEYS`) and ``precision``
#: (added 2026-12-25, never in ``ppo:``).
RUN_FIELDS = (*RUN_KEYS, "precision")
