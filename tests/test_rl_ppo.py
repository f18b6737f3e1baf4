"""PPO pieces: GAE with termination vs truncation, clip schedule, autoreset, learning."""

from functools import partial

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from pydantic import ValidationError
from rl_toy_env import ToyTargetEnv, make_toy_env

from passnav.algorithms.ppo.learner import (
    PPO,
    Callback,
    Rollout,
    TrainingDiverged,
    clip_range_at,
    compute_gae,
    make_vector_env,
)
from passnav.algorithms.ppo.presets import HYPERPARAMETERS
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.rl.episodes import episode_stats, evaluate_policy
from passnav.rl.networks import policy_actor
from passnav.rl.seeding import seed_everything

TINY = dict(n_steps=64, batch_size=32, n_epochs=2, total_timesteps=128, torch_threads=1)


def test_gae_hand_computed():
    # gamma 0.9, lambda 0.5 (gamma * lambda = 0.45). Env 0: step 1 terminates, step 3 is
    # truncated and bootstraps from V(final obs) = 10. Env 1: same rewards, but step 3
    # terminates, so the 10 must be ignored.
    rewards = torch.tensor([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]])
    values = torch.tensor([[0.5, 0.5], [1.0, 1.0], [1.5, 1.5], [2.0, 2.0]])
    next_values = torch.tensor([[1.0, 1.0], [99.0, 99.0], [2.0, 2.0], [10.0, 10.0]])
    terminated = torch.tensor([[False, False], [True, True], [False, False], [False, True]])
    truncated = torch.tensor([[False, False], [False, False], [False, False], [True, False]])
    adv, ret = compute_gae(rewards, values, next_values, terminated, truncated, 0.9, 0.5)
    # env 0: d3 = 4 + 0.9*10 - 2 = 11      A3 = 11
    #        d2 = 3 + 0.9*2 - 1.5 = 3.3    A2 = 3.3 + 0.45*11 = 8.25
    #        d1 = 2 - 1 = 1 (terminated)   A1 = 1 (no look-ahead past the end)
    #        d0 = 1 + 0.9*1 - 0.5 = 1.4    A0 = 1.4 + 0.45*1 = 1.85
    # env 1: d3 = 4 - 2 = 2                A3 = 2
    #        A2 = 3.3 + 0.45*2 = 4.2, A1 = 1, A0 = 1.85
    expected = torch.tensor([[1.85, 1.85], [1.0, 1.0], [8.25, 4.2], [11.0, 2.0]])
    assert torch.allclose(adv, expected)
    assert torch.allclose(ret, expected + values)


def test_clip_schedule():
    assert clip_range_at(0.0, 0.3, 0.05) == pytest.approx(0.3)
    assert clip_range_at(0.5, 0.3, 0.05) == pytest.approx(0.175)
    assert clip_range_at(1.0, 0.3, 0.05) == pytest.approx(0.05)
    assert clip_range_at(1.2, 0.3, 0.05) == pytest.approx(0.05)


def test_paper_preset_is_table_1():
    paper = PPOConfig(**HYPERPARAMETERS["paper"])
    assert (paper.seed, paper.learning_rate, paper.n_steps, paper.batch_size) == (
        2024,
        7e-5,
        2048,
        128,
    )
    assert (paper.n_epochs, paper.gamma, paper.gae_lambda, paper.max_grad_norm) == (
        30,
        0.99,
        0.7,
        0.5,
    )
    assert (paper.clip_start, paper.clip_end, paper.ent_coef, paper.vf_coef) == (
        0.3,
        0.05,
        0.0,
        1.0,
    )
    assert paper.total_timesteps == 100_000
    assert PPOConfig(**HYPERPARAMETERS["fast"]).learning_rate == 3e-4


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"learning_rate": -1e-4}, "learning_rate"),
        ({"batch_size": 256, "n_steps": 128}, "batch_size"),
        ({"clip_start": 1.5}, "clip_start"),
        ({"bogus": 1}, "bogus"),
    ],
)
def test_config_validation(kwargs, field):
    with pytest.raises(ValidationError, match=field):
        PPOConfig(**kwargs)


class CountEnv(gym.Env):
    """Observation filled with 0.1 * steps since reset; truncated after ``limit`` steps."""

    observation_space = gym.spaces.Box(-1.0, 1.0, (1, 50, 50), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)

    def __init__(self, limit):
        self.limit = limit

    def _obs(self):
        return np.full((1, 50, 50), 0.1 * self.t, dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return self._obs(), {}

    def step(self, action):
        self.t += 1
        return self._obs(), 0.0, False, self.t >= self.limit, {"is_success": self.t == 2}


def test_truncation_bootstraps_from_final_obs():
    env = SyncVectorEnv(
        [partial(CountEnv, 3), partial(CountEnv, 2)], autoreset_mode=AutoresetMode.SAME_STEP
    )
    ppo = PPO(env, PPOConfig(n_steps=8, batch_size=4))
    ppo._reset_envs()
    ro, episodes = ppo.collect_rollout()

    def value_of(t):
        return ppo.policy.get_value(torch.full((1, 1, 50, 50), 0.1 * t))[0]

    # env 0 truncates at rows 2 (obs 0.3 is the final obs, the next row is the reset obs 0.0)
    assert torch.allclose(ro.obs[3, 0], torch.zeros(1, 50, 50))
    assert ro.truncated[2, 0] and not ro.terminated[2, 0]
    assert torch.allclose(ro.next_values[2, 0], value_of(3), atol=1e-6)
    # inside an episode the next value is the next row's value
    assert torch.allclose(ro.next_values[0, 0], ro.values[1, 0])
    assert torch.allclose(ro.next_values[1, 1], value_of(2), atol=1e-6)
    assert len(episodes) == 1 + 2  # env 0 ends once in 4 steps, env 1 twice
    assert [e.success for e in episodes if e.length == 2] == [True, True]


def test_rejects_next_step_autoreset():
    env = SyncVectorEnv([partial(CountEnv, 3)])
    with pytest.raises(ValueError, match="SAME_STEP"):
        PPO(env, PPOConfig(**TINY))


def test_rejects_rollout_not_divisible_by_envs():
    env = SyncVectorEnv([partial(CountEnv, 3)] * 3, autoreset_mode=AutoresetMode.SAME_STEP)
    with pytest.raises(ValueError, match="divisible"):
        PPO(env, PPOConfig(**TINY))


def test_nan_loss_raises_training_diverged():
    seed_everything(0)
    env = make_vector_env([partial(ToyTargetEnv, nan_after=80)])
    ppo = PPO(env, PPOConfig(**{**TINY, "total_timesteps": 256}))
    with pytest.raises(TrainingDiverged, match="update 2"):
        ppo.learn()
    assert ppo.update == 1


class Recorder(Callback):
    def __init__(self):
        self.logs = []

    def on_update(self, ppo, logs):
        self.logs.append(logs)
        return True


def test_ppo_learns_toy_env():
    seed_everything(1)
    env = make_vector_env([partial(make_toy_env, 0, 0)])
    config = PPOConfig(
        learning_rate=3e-4,
        n_steps=256,
        batch_size=64,
        n_epochs=4,
        gae_lambda=0.9,
        total_timesteps=2048,
        seed=1,
        torch_threads=1,
    )
    ppo = PPO(env, config)
    eval_env = ToyTargetEnv()
    before = episode_stats(evaluate_policy(policy_actor(ppo.policy), eval_env, 40, seed=123))
    recorder = Recorder()
    ppo.learn(callback=recorder)
    logs = recorder.logs
    after = episode_stats(evaluate_policy(policy_actor(ppo.policy), eval_env, 40, seed=123))
    env.close()
    assert logs[-1]["success_rate"] > logs[0]["success_rate"] + 0.3
    assert after["success_rate"] >= 0.9 > before["success_rate"]
    assert after["ep_reward_mean"] > before["ep_reward_mean"] + 0.5


# ------------------------------------------------------- the clipped surrogate, by hand


def _hand_rollout(ppo: PPO, advantages: torch.Tensor, log_ratio: torch.Tensor) -> Rollout:
    """A rollout of T = len(advantages) rows (one env) whose GAE advantages are exactly
    ``advantages`` (gamma 0, values 0: A_t = r_t) and whose stored log-probs make the
    current policy's ratio pi_new / pi_old = exp(log_ratio) on the first minibatch."""
    T = len(advantages)
    gen = torch.Generator().manual_seed(0)
    obs = torch.rand((T, 1, *ppo.obs_shape), generator=gen) * 2 - 1
    actions = torch.randn((T, 1, 2), generator=gen)
    with torch.no_grad():
        _, log_prob, _, _ = ppo.policy.get_action_and_value(obs[:, 0], actions[:, 0])
    zeros = torch.zeros(T, 1)
    return Rollout(obs=obs, actions=actions, log_probs=(log_prob - log_ratio)[:, None],
                   values=zeros, rewards=advantages[:, None].clone(), next_values=zeros,
                   terminated=zeros.bool(), truncated=zeros.bool())


def _one_step_ppo(T: int) -> PPO:
    """One minibatch of the whole rollout, one epoch, policy loss only, raw advantages."""
    seed_everything(0)
    env = make_vector_env([ToyTargetEnv])
    config = PPOConfig(n_steps=T, batch_size=T, n_epochs=1, gamma=0.0, gae_lambda=0.0,
                       vf_coef=0.0, ent_coef=0.0, norm_adv=False, learning_rate=1e-2,
                       torch_threads=1)
    return PPO(env, config)


def test_optimize_clips_the_ratio_when_it_left_the_trust_region():
    """Every row is outside [1 - eps, 1 + eps] on the side where eq. 11 clips (A > 0 and
    ratio e, A < 0 and ratio 1/e): the loss is the hand-computed clipped value, the clipped
    objective has zero gradient, so the policy does not move at all."""
    T, eps = 8, 0.2
    ppo = _one_step_ppo(T)
    adv = torch.tensor([3.0, 1.0, 2.0, 5.0, -4.0, -1.0, -2.0, -3.0])
    log_ratio = torch.where(adv > 0, 1.0, -1.0)
    ro = _hand_rollout(ppo, adv, log_ratio)
    before = [p.detach().clone() for p in ppo.policy.parameters()]
    stats = ppo.optimize(ro, clip_range=eps)
    clipped = torch.where(adv > 0, 1 + eps, 1 - eps)
    assert stats["policy_loss"] == pytest.approx(float((-adv * clipped).mean()), rel=1e-5)
    unclipped = float((-adv * log_ratio.exp()).mean())
    assert abs(stats["policy_loss"] - unclipped) > 1.0
    assert stats["clip_fraction"] == 1.0
    assert stats["approx_kl"] == pytest.approx(float((log_ratio.exp() - 1 - log_ratio).mean()),
                                               rel=1e-5)
    assert all(torch.equal(a, b) for a, b in zip(before, ppo.policy.parameters()))
    ppo.vec_env.close()


def test_optimize_keeps_the_pessimistic_unclipped_term():
    """Where the unclipped term is the larger loss (A > 0 with ratio 1/e, A < 0 with ratio e)
    eq. 11 keeps it: the loss is max(-A r, -A clip(r)) row by row, and the policy moves."""
    T, eps = 8, 0.2
    ppo = _one_step_ppo(T)
    adv = torch.tensor([3.0, 1.0, 2.0, 5.0, -4.0, -1.0, -2.0, -3.0])
    log_ratio = torch.tensor([1.0, -1.0, 0.1, -1.0, 1.0, -1.0, 1.0, 0.0])
    ratio = log_ratio.exp()
    ro = _hand_rollout(ppo, adv, log_ratio)
    before = [p.detach().clone() for p in ppo.policy.parameters()]
    stats = ppo.optimize(ro, clip_range=eps)
    expected = torch.max(-adv * ratio, -adv * ratio.clamp(1 - eps, 1 + eps)).mean()
    assert stats["policy_loss"] == pytest.approx(float(expected), rel=1e-5)
    assert stats["clip_fraction"] == pytest.approx(float(((ratio - 1).abs() > eps).float().mean()))
    assert not all(torch.equal(a, b) for a, b in zip(before, ppo.policy.parameters()))
    ppo.vec_env.close()
