"""SB3 off-policy baselines and the depth/rgb PPO options (issue 7)."""

from __future__ import annotations

import json
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from helpers import LEVELS

from passnav.rl.networks import ActorCritic, count_parameters
from passnav.training.config import resolve_config
from passnav.training.periodic_eval import improves
from passnav.training.train import train

pytest.importorskip("stable_baselines3")
LEVEL = str(LEVELS / "main" / "level_000")


@pytest.mark.parametrize("stack", [1, 3, 5])
def test_extractor_has_the_paper_cnn_parameter_count(stack):
    from passnav.rl.sb3_features import PaperFeatures

    space = gym.spaces.Box(-1, 1, (1, 50, 50 * stack), np.float32)
    extractor = PaperFeatures(space)
    assert count_parameters(extractor) == count_parameters(ActorCritic(stack).features)
    assert extractor(torch_zeros((2, 1, 50, 50 * stack))).shape == (2, 512)


def torch_zeros(shape):
    import torch

    return torch.zeros(shape)


def tiny(algo, steps=64, **extra):
    return resolve_config("paper", None, {
        "algo": algo, "run.total_timesteps": steps, "offpolicy.steps_per_row": 32,
        "levels": [LEVEL],
        "env.max_steps": 10, "eval_every_updates": 2, "eval_episodes": 1,
        "offpolicy.learning_starts": 48, "offpolicy.train_freq": 16, "offpolicy.batch_size": 8,
        "offpolicy.buffer_size": 200, "offpolicy.checkpoint_every": 32, **extra})


@pytest.mark.parametrize("algo", ["sac", "td3", "ddpg"])
@pytest.mark.slow
def test_one_update_smoke_run(tmp_path, algo):
    result = train(tiny(algo), tmp_path / algo, progress=False)
    assert result.global_step == 64 and result.final_checkpoint.name == "final.zip"
    run = tmp_path / algo
    rows = (run / "metrics.csv").read_text().splitlines()
    assert len(rows) == 3  # header + one row per 32 steps
    assert (run / "checkpoints" / "replay_buffer.pkl").exists()
    assert (run / "training_curves.png").exists()
    if algo == "sac":  # an SB3 checkpoint evaluates through passnav eval, and resumes
        r = subprocess.run([sys.executable, "-m", "passnav", "eval", "--policy",
                            str(result.final_checkpoint), "--levels", LEVEL, "--sets", "1",
                            "--episodes", "2", "--workers", "1"], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        state = json.loads((run / "checkpoints" / "last.json").read_text())  # the shared loop's
        assert (state["update"], state["global_step"], state["checkpoint"]) == (2, 64, "last.zip")
        assert result.best_eval is not None and state["best_eval"] == result.best_eval
        # resumed as a run made before last.json (last_update.txt and best_eval.json)
        (run / "checkpoints" / "last.json").unlink()
        (run / "checkpoints" / "last_update.txt").write_text("2")
        (run / "checkpoints" / "best_eval.json").write_text(json.dumps(result.best_eval))
        more = train(tiny(algo, steps=96), run, resume=True, progress=False)
        assert more.global_step == 96
        # the best is the whole run's: kept across the resume unless update 3 (the last one,
        # evaluated) beats it
        assert more.best_eval["update"] in (result.best_eval["update"], 3)
        assert not improves(result.best_eval, more.best_eval)
        assert len((run / "metrics.csv").read_text().splitlines()) == 4


def test_depth_and_rgb_ppo(tmp_path):
    for obs in ("depth", "rgb"):
        cfg = resolve_config("fast", None, {"run.total_timesteps": 32, "ppo.n_steps": 32,
                                            "ppo.batch_size": 16, "ppo.n_epochs": 1,
                                            "levels": [LEVEL], "env.obs_mode": obs,
                                            "env.max_steps": 10, "eval_every_updates": 1,
                                            "eval_episodes": 1})
        result = train(cfg, tmp_path / obs, progress=False)
        assert result.global_step == 32
    from passnav.rl.checkpoint import load_policy

    assert load_policy(tmp_path / "rgb" / "checkpoints" / "final.pt").obs_shape == (3, 50, 150)


def test_curriculum_with_an_off_policy_algo_is_refused(tmp_path):
    from passnav.core.errors import PassnavError

    with pytest.raises(PassnavError, match=r"algo 'sac' takes none \(random drives ppo \| dagger\)"):
        train(tiny("sac", **{"curriculum.kind": "random"}), tmp_path / "x", progress=False)
