"""A short real training run learns to steer from pixels, which no constant action can do."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import mirrored_set

from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.teachers import fly_scripted, scripted_action
from passnav.training.config import resolve_config
from passnav.training.train import train

EPISODES, SEED = 40, 500
CONSTANTS = np.round(np.arange(-0.6, 0.61, 0.1), 2)


def successes(env, policy):
    """Success per level name over the evaluation's episodes (seed SEED + k)."""
    out = {}
    for k in range(EPISODES):
        flight = fly_scripted(env, seed=SEED + k, policy=policy)
        out.setdefault(env.unwrapped.level.name, []).append(flight.success)
    return out


@pytest.mark.slow
def test_short_training_beats_the_best_constant_action(tmp_path):
    levels = mirrored_set(tmp_path / "mirrored")
    env = PassageNavEnv(level=levels)
    assert all(all(s) for s in successes(env, scripted_action)
               .values())  # flyable: the privileged pilot gets through both
    best = 0.0
    for a in CONSTANTS:  # a constant action fails on one side (at least 80 % of the time)
        per_level = successes(env, lambda e, a=a: np.array([a, 0.0]))
        assert len(per_level) == 2 and min(np.mean(s) for s in per_level.values()) <= 0.2, a
        best = max(best, np.mean([x for s in per_level.values() for x in s]))
    env.close()
    assert best <= 0.7
    cfg = resolve_config("fast", overrides={
        "levels": [str(levels)], "run.total_timesteps": 4096, "ppo.n_steps": 512,
        "ppo.batch_size": 128, "ppo.n_epochs": 4, "ppo.learning_rate": 1e-3, "run.seed": 1,
        "ppo.log_std_init": -1.0, "env.reward.scale": 0.1,
        "run.torch_threads": 1, "eval_every_updates": 0})
    result = train(cfg, tmp_path / "run", progress=False)
    assert result.global_step == 4096
    trained, _ = evaluate(EvalRequest(PolicySpec(checkpoint=str(result.final_checkpoint)),
                                      levels=str(levels), sets=1, episodes=EPISODES, seed=SEED,
                                      workers=1))
    assert trained["success"]["mean"] >= max(best + 0.25, 0.8), (trained["success"], best)
