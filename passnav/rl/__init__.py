"""Reinforcement learning: the paper's actor-critic, PPO, checkpoints.

The names below are imported on first use (PEP 562), so ``passnav.rl.ppo_config`` and the
other torch-free modules of this package load without torch.
"""

from __future__ import annotations

import importlib

_HOMES = {
    "PPO": "passnav.rl.ppo", "Callback": "passnav.rl.ppo",
    "TrainingDiverged": "passnav.rl.ppo", "clip_range_at": "passnav.rl.ppo",
    "compute_gae": "passnav.rl.ppo", "make_vector_env": "passnav.rl.ppo",
    "PRESETS": "passnav.rl.ppo_config", "PPOConfig": "passnav.rl.ppo_config",
    "ActorCritic": "passnav.rl.networks", "count_parameters": "passnav.rl.networks",
    "CheckpointError": "passnav.core.errors", "load_checkpoint": "passnav.rl.checkpoint",
    "load_policy": "passnav.rl.checkpoint",
}

__all__ = sorted(_HOMES)


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(importlib.import_module(_HOMES[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
