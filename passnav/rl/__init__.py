"""Reinforcement learning's shared pieces: the paper's actor-critic, checkpoints, checkpoint
formats, the dated conversions; the algorithms themselves are :mod:`passnav.algorithms`.

The names below are imported on first use (PEP 562), so the torch-free modules of this
package load without torch.
"""

from __future__ import annotations

import importlib

_HOMES = {
    "ActorCritic": "passnav.rl.networks", "count_parameters": "passnav.rl.networks",
    "CheckpointError": "passnav.core.errors", "load_checkpoint": "passnav.rl.checkpoint",
    "load_policy": "passnav.rl.checkpoint",
}

__all__ = sorted(_HOMES)


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(importlib.import_module(_HOMES[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
