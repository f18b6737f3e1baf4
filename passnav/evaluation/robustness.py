"""The image-noise sweep (the paper's Table 4): one evaluation per noise strength."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from passnav.core.errors import PassnavError
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec


def robustness(spec: PolicySpec, levels: str, noises: Sequence[float], env_kwargs: dict,
               sets: int = 10, episodes: int = 100, seed: int = 0, workers: int = 1,
               progress: Callable[[int], None] | None = None
               ) -> tuple[list[dict[str, Any]], dict[float, np.ndarray]]:
    """Evaluate under each image-noise strength (the paper's Table 4).

    Returns one summary per strength (with ``noise`` added) and, per strength, every action
    taken, (n_actions, 2) float, for the action-distribution figures.
    """
    summaries, actions = [], {}
    for s in noises:
        if not 0.0 <= s <= 1.0:
            raise PassnavError(f"noise strength must be within [0, 1], got {s}")
        env = {**env_kwargs, "noise": {**env_kwargs.get("noise", {}), "strength": float(s)}}
        req = EvalRequest(spec, levels, sets, episodes, seed, False, workers, env,
                          record_actions=True)
        summary, eps = evaluate(req, progress)
        summary["noise"] = float(s)
        summaries.append(summary)
        actions[float(s)] = np.array([a for e in eps for a in e.actions], dtype=float)
    return summaries, actions
