"""``run.precision``: the updates' forward and loss in fp32 or under bfloat16 autocast."""

from __future__ import annotations

from functools import partial

import numpy as np
import pytest
import torch
from rl_toy_env import make_toy_env

from passnav.algorithms.dagger.learner import AggregateDataset, actor_parameters, fit_actor
from passnav.algorithms.ppo.learner import PPO, make_vector_env
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.core import errors
from passnav.rl.networks import actor_critic_for
from passnav.rl.precision import autocast, check_precision, cpu_has_bf16
from passnav.rl.seeding import seed_everything
from passnav.training.config import ConfigError, resolve_run

OBS = (1, 36, 108)


def _fit(precision: str) -> tuple[torch.nn.Module, dict]:
    torch.manual_seed(0)
    policy = actor_critic_for(OBS, 0.0)
    opt = torch.optim.Adam(actor_parameters(policy, False), lr=1e-3)
    rng = np.random.default_rng(0)
    data = AggregateDataset(OBS, 64)
    obs = rng.integers(0, 256, (64, *OBS), dtype=np.uint8)
    data.add(obs, np.tanh(obs[:, 0, :2, 0].astype(np.float32) / 64 - 2))  # a learnable map
    fit = fit_actor(policy, opt, data, epochs=6, batch_size=16,
                    generator=torch.Generator().manual_seed(1), precision=precision)
    return policy, fit


def test_a_bf16_fit_rounds_differently_learns_alike_and_is_deterministic():
    p32, f32 = _fit("fp32")
    p16, f16 = _fit("bf16")
    again, f16b = _fit("bf16")
    # the weights stay float32 tensors; bf16 changes the arithmetic, so the weights
    for w in p16.parameters():
        assert w.dtype == torch.float32
    assert not all(torch.equal(a, b) for a, b in zip(p32.parameters(), p16.parameters()))
    # the same seed gives the same bf16 weights
    assert all(torch.equal(a, b) for a, b in zip(p16.parameters(), again.parameters()))
    assert f16 == f16b
    # and both fits bring the loss down by a like factor
    assert f32["loss"] < 0.7 * f32["loss_first_epoch"]
    assert f16["loss"] < 0.7 * f16["loss_first_epoch"]
    assert abs(f16["loss"] - f32["loss"]) < 0.25 * f32["loss"]


def test_autocast_runs_the_convolutions_in_bf16_only_when_asked():
    conv = torch.nn.Conv2d(1, 2, 3)
    x = torch.randn(1, 1, 5, 5)
    with autocast("bf16"):
        assert conv(x).dtype == torch.bfloat16
    with autocast("fp32"):
        assert conv(x).dtype == torch.float32


def test_ppo_updates_in_bf16_and_records_it():
    seed_everything(3)
    env = make_vector_env([partial(make_toy_env, 0, 0)])
    ppo = PPO(env, PPOConfig(n_steps=64, batch_size=32, n_epochs=2, total_timesteps=64, seed=3,
                             torch_threads=1, precision="bf16"))
    ppo._reset_envs()
    ro, _ = ppo.collect_rollout()
    before = [p.detach().clone() for p in ppo.policy.parameters()]
    stats = ppo.optimize(ro, 0.2)
    env.close()
    assert np.isfinite(stats["policy_loss"]) and np.isfinite(stats["value_loss"])
    assert any(not torch.equal(a, b) for a, b in zip(before, ppo.policy.parameters()))
    assert all(p.dtype == torch.float32 for p in ppo.policy.parameters())
    cfg = resolve_run("paper", None, {"run.precision": "bf16"})
    assert PPOConfig.from_run(cfg).precision == "bf16"


def test_precision_defaults_and_refusals():
    # a config recorded without it trained in fp32; the presets say fp32 unless they say bf16
    assert resolve_run("paper", None, {}).run.precision == "fp32"
    with pytest.raises((ConfigError, ValueError), match="precision"):
        resolve_run("paper", None, {"run.precision": "fp16"})
    with pytest.raises((ConfigError, ValueError), match="fp32 only"):
        resolve_run(None, None, {"algo": "sac", "run.precision": "bf16"})
    with pytest.raises(ValueError, match="fp32 | bf16"):
        check_precision("fp16")


def test_bf16_on_a_cpu_without_it_is_a_notice_not_a_silent_slow_path(tmp_path, capsys,
                                                                       monkeypatch):
    monkeypatch.setattr(errors, "_SAID", set())
    old = tmp_path / "cpuinfo_avx2"
    old.write_text("flags\t\t: fpu sse2 avx avx2 fma\n")
    new = tmp_path / "cpuinfo_zen4"
    new.write_text("flags\t\t: fpu sse2 avx avx2 avx512f avx512_bf16\n")
    assert cpu_has_bf16(old) is False and cpu_has_bf16(new) is True
    assert cpu_has_bf16(tmp_path / "missing") is None
    check_precision("bf16", "cpu", new)
    check_precision("fp32", "cpu", old)
    assert capsys.readouterr().err == ""
    check_precision("bf16", "cpu", old)
    err = capsys.readouterr().err
    assert "no native bfloat16" in err and "run.precision: fp32" in err
    assert len(err.strip().splitlines()) == 1
