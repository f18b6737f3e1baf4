"""Reinforcement learning: the paper's actor-critic, PPO, checkpoints."""

from passnav.rl.checkpoint import CheckpointError, load_checkpoint, load_policy
from passnav.rl.networks import ActorCritic, count_parameters
from passnav.rl.ppo import (
    PPO,
    PRESETS,
    Callback,
    PPOConfig,
    TrainingDiverged,
    clip_range_at,
    compute_gae,
    make_vector_env,
)

__all__ = [
    "PPO",
    "PRESETS",
    "ActorCritic",
    "Callback",
    "CheckpointError",
    "PPOConfig",
    "TrainingDiverged",
    "clip_range_at",
    "compute_gae",
    "count_parameters",
    "load_checkpoint",
    "load_policy",
    "make_vector_env",
]
