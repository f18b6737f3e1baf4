"""PPO options beyond the paper: ``norm_return`` (rewards divided by a running std of the
discounted return), ``separate_critic`` (a critic with its own CNN) and ``rollout_engine``
(the rollout's forward on ONNX Runtime)."""

from __future__ import annotations

import sys
from functools import partial

import numpy as np
import pytest
import torch
from rl_toy_env import make_toy_env

from passnav.algorithms.ppo.checkpoint import make_checkpoint, restore
from passnav.algorithms.ppo.learner import PPO, RunningMeanStd, make_vector_env
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.rl.checkpoint import load_policy, write_checkpoint
from passnav.rl.networks import ActorCritic, count_parameters
from passnav.rl.seeding import seed_everything


def test_running_mean_std_matches_numpy_over_batches():
    rng = np.random.default_rng(0)
    batches = [rng.normal(3.0, 2.0, size=n) for n in (1, 7, 50, 3)]
    rms = RunningMeanStd()
    for b in batches:
        rms.update(b)
    allx = np.concatenate(batches)
    assert abs(rms.mean - allx.mean()) < 1e-3 and abs(rms.var - allx.var()) < 1e-2


def _ppo(norm: bool) -> PPO:
    seed_everything(3)
    env = make_vector_env([partial(make_toy_env, i, i) for i in range(2)])
    cfg = PPOConfig(n_steps=64, batch_size=32, n_epochs=1, total_timesteps=64, seed=3,
                    torch_threads=1, norm_return=norm)
    return PPO(env, cfg)


def test_rollout_rewards_are_scaled_and_episode_rewards_stay_raw():
    runs = []
    for norm in (False, True):
        p = _ppo(norm)
        p._reset_envs()
        runs.append((p, *p.collect_rollout()))
    (raw, ro_raw, eps_raw), (scaled, ro_scaled, eps_scaled) = runs
    # the same seeds, policy init and actions: logged episodes are identical (raw rewards)
    assert [e.reward for e in eps_raw] == [e.reward for e in eps_scaled]
    ratio = (ro_raw.rewards / ro_scaled.rewards)[ro_raw.rewards != 0]
    std = np.sqrt(scaled.return_rms.var + 1e-8)
    assert scaled.return_rms.count > 64  # every env step updated the statistics
    # the last step's rewards were divided by the final running std
    assert np.allclose(ratio.reshape(-1)[-2:].numpy(), std, rtol=1e-4)
    assert not np.allclose(ro_raw.rewards.numpy(), ro_scaled.rewards.numpy())
    raw.vec_env.close()
    scaled.vec_env.close()


def test_the_statistics_survive_a_checkpoint():
    a = _ppo(True)
    a.learn()
    ckpt = make_checkpoint(a, {}, {})
    b = _ppo(True)
    restore(b, ckpt)
    assert b.return_rms.state() == a.return_rms.state() and a.return_rms.count > 1
    for p in (a, b):
        p.vec_env.close()


def test_a_separate_critic_keeps_value_gradients_out_of_the_actor_features(tmp_path):
    shared, separate = ActorCritic(3), ActorCritic(3, separate_critic=True)
    cnn = count_parameters(shared.features)
    assert count_parameters(separate) == count_parameters(shared) + cnn
    obs = torch.rand(4, 1, 50, 150) * 2 - 1
    for net, reaches in ((shared, True), (separate, False)):
        net.zero_grad()
        net.get_value(obs).sum().backward()
        grad = sum(float(p.grad.abs().sum()) for p in net.features.parameters()
                   if p.grad is not None)
        assert (grad > 0) == reaches
    # the same seed gives the same shared network with or without the option
    torch.manual_seed(0)
    a = ActorCritic(3)
    torch.manual_seed(0)
    b = ActorCritic(3, separate_critic=True)
    assert all(torch.equal(a.state_dict()[k], b.state_dict()[k]) for k in a.state_dict())


def test_a_separate_critic_policy_trains_and_reloads(tmp_path):
    seed_everything(3)
    env = make_vector_env([partial(make_toy_env, 0, 0)])
    ppo = PPO(env, PPOConfig(n_steps=64, batch_size=32, n_epochs=1, total_timesteps=64,
                             seed=3, torch_threads=1, separate_critic=True))
    ppo.learn()
    env.close()
    path = write_checkpoint(make_checkpoint(ppo, {}, {}), tmp_path / "c.pt")
    policy = load_policy(path)
    assert policy.critic_features is not None
    obs = torch.zeros(1, *policy.obs_shape)
    assert torch.allclose(policy.get_value(obs), ppo.policy.get_value(obs))


def test_photometric_augmentation_treats_the_frames_of_a_stack_alike():
    from passnav.rl.augment import photometric

    torch.manual_seed(0)
    frame = torch.rand(6, 1, 50, 50) * 2 - 1
    obs = torch.cat([frame, frame, frame], dim=3)  # three identical frames
    aug = photometric(obs, 50)
    assert aug.shape == obs.shape and aug.dtype == torch.float32
    assert aug.min() >= -1 and aug.max() <= 1
    # the same transform on every frame (up to float rounding of vectorised pow)
    assert torch.allclose(aug[..., :50], aug[..., 50:100], atol=1e-5)
    assert torch.allclose(aug[..., :50], aug[..., 100:], atol=1e-5)
    assert not torch.allclose(aug, obs)
    same = photometric(obs[:1].expand(4, -1, -1, -1), 50)
    assert not torch.allclose(same[0], same[1])  # each sample draws its own transform
    u8 = ((obs + 1) * 127.5).round().to(torch.uint8)
    torch.manual_seed(1)
    a = photometric(u8, 50)
    torch.manual_seed(1)
    assert torch.equal(a, photometric(u8, 50))  # reproducible from the global seed


def test_drac_regulariser_runs_and_is_logged():
    seed_everything(3)
    env = make_vector_env([partial(make_toy_env, 0, 0)])
    ppo = PPO(env, PPOConfig(n_steps=64, batch_size=32, n_epochs=1, total_timesteps=64,
                             seed=3, torch_threads=1, drac_coef=0.1))
    ppo._reset_envs()
    ro, _ = ppo.collect_rollout()
    stats = ppo.optimize(ro, 0.2)
    env.close()
    assert stats["drac_loss"] > 0 and np.isfinite(stats["drac_loss"])


def _learn(engine: str, n_envs: int, separate_critic: bool = False) -> tuple[PPO, list[dict]]:
    seed_everything(11)
    env = make_vector_env([partial(make_toy_env, i, i) for i in range(n_envs)])
    cfg = PPOConfig(n_steps=128, batch_size=64, n_epochs=2, total_timesteps=384, seed=11,
                    torch_threads=1, rollout_engine=engine, separate_critic=separate_critic)
    logs: list[dict] = []

    class Record:
        def on_update(self, ppo: PPO, row: dict) -> bool:
            logs.append(row)
            return True

    ppo = PPO(env, cfg).learn(callback=Record())
    env.close()
    return ppo, logs


@pytest.mark.parametrize("n_envs,separate_critic", [(1, False), (2, True)])
def test_the_onnxruntime_rollout_trains_like_the_torch_one(n_envs, separate_critic):
    pytest.importorskip("onnxruntime")
    (torch_ppo, torch_logs), (ort_ppo, ort_logs) = (
        _learn(engine, n_envs, separate_critic) for engine in ("torch", "onnxruntime"))
    # the same random stream draws the actions around means equal up to float rounding:
    # the same episodes and, to rounding, the same losses, update after update
    for a, b in zip(torch_logs, ort_logs, strict=True):
        assert a["episodes"] == b["episodes"] and a["success_rate"] == b["success_rate"]
        assert abs(a["policy_loss"] - b["policy_loss"]) < 1e-4
        assert abs(a["value_loss"] - b["value_loss"]) < 1e-3 * max(1.0, a["value_loss"])
    for p, q in zip(torch_ppo.policy.parameters(), ort_ppo.policy.parameters(), strict=True):
        assert torch.allclose(p, q, atol=1e-4)


def test_the_onnxruntime_forward_follows_the_weights_after_each_refresh():
    pytest.importorskip("onnxruntime")
    from passnav.rl.onnx_rollout import OnnxRollout

    torch.manual_seed(0)
    policy = ActorCritic(3)  # fresh: its zero biases are equal, and must stay separate
    engine = OnnxRollout(policy, torch.uint8)
    obs = torch.randint(0, 256, (4, *policy.obs_shape), dtype=torch.uint8)
    for _ in range(2):
        engine.refresh()
        mean, value = engine.forward(obs.numpy())
        with torch.no_grad():
            features = policy.features(obs)
            assert torch.allclose(mean, policy.actor_mean(features), atol=1e-5)
            assert torch.allclose(value, policy.critic(features).squeeze(-1), atol=1e-5)
            for p in policy.parameters():  # a different set of weights, biases included
                p.add_(torch.randn_like(p) * 0.05)
    assert mean.shape == (4, 2) and value.shape == (4,)


def test_the_onnxruntime_rollout_without_the_extra_is_a_clear_error(monkeypatch):
    from passnav.core.errors import PassnavError
    from passnav.rl.onnx_rollout import OnnxRollout

    monkeypatch.setitem(sys.modules, "onnx", None)  # as if not installed
    with pytest.raises(PassnavError, match=r"onnx is not installed: pip install .passnav\[export\]"):
        OnnxRollout(ActorCritic(1), torch.float32)
