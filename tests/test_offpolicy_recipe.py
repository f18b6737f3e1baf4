"""The off-policy recipe's parts (issue 24): who trains the CNN, replay augmentation, SAC's
temperature, n-step returns, the noise schedule, and the metrics that show learning."""

from __future__ import annotations

import csv

import gymnasium as gym
import numpy as np
import pytest
import torch
from helpers import LEVELS, passnav

from passnav.algorithms.sb3.learner import build_model
from passnav.algorithms.sb3.settings import SHARED_CNN_SETTINGS, OffPolicyConfig
from passnav.rl.augment import random_shift
from passnav.training.config import resolve_config

pytest.importorskip("stable_baselines3")
LEVEL = str(LEVELS / "main" / "level_000")


class ImageEnv(gym.Env):
    """A uint8 (1, 50, 150) image env with 2 actions: enough for SB3 to build its models."""

    observation_space = gym.spaces.Box(0, 255, (1, 50, 150), np.uint8)
    action_space = gym.spaces.Box(-1, 1, (2,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self.observation_space.sample(), {}

    def step(self, action):
        return self.observation_space.sample(), float(action[0]), False, False, {}


def model_of(algo: str, **settings):
    from stable_baselines3.common.vec_env import DummyVecEnv

    cfg = OffPolicyConfig(learning_starts=0, buffer_size=200, batch_size=8, **settings)
    return build_model(algo, DummyVecEnv([ImageEnv]), cfg, seed=5)


def cnn_weights(model) -> list[torch.Tensor]:
    return [p.detach().clone() for p in model.actor.features_extractor.parameters()]


def changed(before, model) -> bool:
    return any(not torch.equal(a, b) for a, b in zip(before, cnn_weights(model)))


@pytest.mark.parametrize("algo", ["sac", "td3"])
def test_with_the_critic_encoder_only_the_critic_trains_the_cnn(algo):
    model = model_of(algo, encoder="critic")
    assert model.actor.features_extractor is model.critic.features_extractor
    obs = torch.as_tensor(np.stack([ImageEnv.observation_space.sample() for _ in range(8)]))
    act = torch.rand(8, 2) * 2 - 1
    # an actor update: its loss through the critic, as SAC's and TD3's actor losses are
    before = cnn_weights(model)
    if algo == "sac":  # SAC's actor loss: min over Q heads of critic(obs, pi), CNN included
        pi, _ = model.actor.action_log_prob(obs)
        loss = -torch.cat(model.critic(obs, pi), dim=1).min(dim=1).values.mean()
    else:  # TD3's: -Q1(obs, actor(obs))
        loss = -model.critic.q1_forward(obs, model.actor(obs)).mean()
    model.actor.optimizer.zero_grad()
    loss.backward()
    model.actor.optimizer.step()
    assert not changed(before, model)
    # a critic update
    before = cnn_weights(model)
    q = model.critic(obs, act)
    loss = sum(((qi - 1.0) ** 2).mean() for qi in q)
    model.critic.optimizer.zero_grad()
    loss.backward()
    model.critic.optimizer.step()
    assert changed(before, model)


def test_the_preact_penalty_adds_its_gradient_to_the_actor_loss_only():
    """lambda * mean(sum(u^2)) of the pre-tanh output: the actor's gradient with the penalty
    equals the plain loss's plus the penalty's own, computed by hand."""
    from passnav.algorithms.sb3.learner import set_preact_penalty

    obs = torch.as_tensor(np.stack([ImageEnv.observation_space.sample() for _ in range(8)]))
    grads = {}
    for lam in (0.0, 0.5):
        model = model_of("td3", encoder="critic", actor_preact_penalty=lam)
        set_preact_penalty(model, OffPolicyConfig(actor_preact_penalty=lam))
        assert model.actor.preact_penalty == model.actor_target.preact_penalty == lam
        model.actor.zero_grad()
        (-model.critic.q1_forward(obs, model.actor(obs)).mean()).backward()
        grads[lam] = [p.grad.clone() for p in model.actor.mu.parameters()]
    model.actor.zero_grad()  # the penalty alone, by hand, on the same (seed 5) weights
    features = model.actor.extract_features(obs, model.actor.features_extractor)
    (0.5 * (model.actor.mu[:-1](features) ** 2).sum(1).mean()).backward()
    by_hand = [p.grad for p in model.actor.mu.parameters()]
    for g0, g1, h in zip(grads[0.0], grads[0.5], by_hand, strict=True):
        assert torch.allclose(g1, g0 + h, atol=1e-6)
    with pytest.raises(Exception, match="actor_preact_penalty"):
        set_preact_penalty(model_of("sac"), OffPolicyConfig(actor_preact_penalty=0.5))


def test_the_actor_encoder_is_sb3_sharing_and_separate_has_two_cnns():
    actor = model_of("sac", encoder="actor")
    assert actor.actor.features_extractor is actor.critic.features_extractor
    separate = model_of("sac", encoder="separate")
    assert separate.actor.features_extractor is not separate.critic.features_extractor


def test_a_shift_is_one_for_all_frames_and_differs_between_draws():
    frames = torch.arange(50 * 50, dtype=torch.int32).view(1, 1, 50, 50) % 251
    obs = torch.cat([frames, frames, frames], dim=3).to(torch.uint8).repeat(16, 1, 1, 1)
    gen = torch.Generator().manual_seed(123)
    a, b = random_shift(obs, 50, 2, gen), random_shift(obs, 50, 2, gen)
    for x in (a, b):  # every frame of an observation moved alike
        assert torch.equal(x[..., :50], x[..., 50:100]) and torch.equal(x[..., :50], x[..., 100:])
    assert not torch.equal(a, b) and not torch.equal(a, obs)
    again = torch.Generator().manual_seed(123)
    assert torch.equal(random_shift(obs, 50, 2, again), a)
    other = torch.Generator().manual_seed(124)
    assert not torch.equal(random_shift(obs, 50, 2, other), a)
    assert random_shift(obs, 50, 0, gen) is obs  # pad 0: no augmentation


def test_the_replay_shifts_obs_and_next_obs_independently_and_by_seed():
    def sampled(seed):
        model = model_of("sac", augment="shift", shift_pad=3)
        buf = model.replay_buffer
        img = np.tile((np.arange(150, dtype=np.uint8) % 50)[None, None, None], (1, 1, 50, 1))
        for _ in range(10):
            buf.add(img, img, np.zeros((1, 2)), np.zeros(1), np.zeros(1), [{}])
        buf.generator.manual_seed(seed)
        s = buf._get_samples(np.arange(8))
        return s.observations, s.next_observations

    obs, nxt = sampled(7)
    assert not torch.equal(obs, nxt)  # the same stored image, two independent shifts
    again, again_next = sampled(7)
    assert torch.equal(obs, again) and torch.equal(nxt, again_next)
    assert not torch.equal(sampled(8)[0], obs)


def test_temperature_n_step_and_noise_reach_sb3():
    from stable_baselines3.common.buffers import NStepReplayBuffer

    sac = model_of("sac", ent_coef="auto_0.1", n_step=3, gamma=0.97)
    assert float(torch.exp(sac.log_ent_coef.detach())) == pytest.approx(0.1)
    assert isinstance(sac.replay_buffer, NStepReplayBuffer)
    assert sac.replay_buffer.n_steps == 3 and sac.replay_buffer.gamma == 0.97
    fixed = model_of("sac", ent_coef="0.05")
    assert fixed.ent_coef_optimizer is None and float(fixed.ent_coef_tensor) == pytest.approx(0.05)
    td3 = model_of("td3", action_noise=0.4, action_noise_final=0.1, action_noise_decay_steps=100)
    noise = td3.action_noise
    assert noise.std == pytest.approx(0.4)
    for _ in range(50):
        noise()
    assert noise.std == pytest.approx(0.25)
    for _ in range(100):
        noise()
    assert noise.std == pytest.approx(0.1)


def test_an_old_config_loads_with_the_settings_it_ran_with(capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())  # notices are once per process
    old = {"learning_rate": 3e-4, "buffer_size": 100_000, "learning_starts": 1000,
           "batch_size": 64, "tau": 0.005, "gamma": 0.99, "train_freq": 16,
           "gradient_steps": 1, "share_features_extractor": True, "action_noise": 0.1,
           "checkpoint_every": 10_000}
    cfg = OffPolicyConfig.model_validate(old)
    assert cfg.model_dump(include=set(SHARED_CNN_SETTINGS)) == SHARED_CNN_SETTINGS
    assert "offpolicy.share_features_extractor is now offpolicy.encoder" in capsys.readouterr().err
    preset = resolve_config("offpolicy_shared_cnn", None, {"algo": "sac"}).offpolicy
    assert preset == cfg


@pytest.mark.slow
def test_passnav_train_sac_writes_the_learning_columns(tmp_path):
    out = tmp_path / "sac"
    # a replay of 2k (not the whole run's 100k): its checkpoint pickles every slot, 1.5 GB;
    # 100 gradient steps of 32 (learning from step 400, one per 8 steps): enough for every
    # column, a tenth of the recipe's cost
    small = tmp_path / "small_replay.yaml"
    small.write_text("offpolicy:\n  buffer_size: 2000\n  learning_starts: 400\n"
                     "  train_freq: 8\n  batch_size: 32\n")
    r = passnav("train", "--algo", "sac", "--steps", "1200", "--levels", LEVEL,
                "--config", small, "--out", out, "--no-progress")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader((out / "metrics.csv").open()))
    last = rows[-1]
    assert int(last["global_step"]) == 1200
    for key in ("ent_coef", "entropy", "q_mean", "action_saturation", "policy_loss",
                "value_loss", "ep_length_mean", "success_rate"):
        assert last[key] not in ("", "nan"), key
    assert 0 < float(last["ent_coef"]) < 0.2  # learned from 0.1
    assert 0.0 <= float(last["action_saturation"]) <= 1.0
    assert (out / "training_curves.png").exists()


def linear_widths(module) -> list[tuple[int, int]]:
    return [(m.in_features, m.out_features) for m in module.modules()
            if isinstance(m, torch.nn.Linear)]


# (algo, heads) -> (features after the CNN's 512, hidden widths, activation)
HEAD_SHAPES = {
    ("sac", "paper"): (512, [64, 64], torch.nn.Tanh), ("td3", "paper"): (512, [64, 64], torch.nn.Tanh),
    ("sac", "sb3"): (512, [256, 256], torch.nn.ReLU), ("td3", "sb3"): (512, [400, 300], torch.nn.ReLU),
    ("ddpg", "sb3"): (512, [400, 300], torch.nn.ReLU),
    ("sac", "drq"): (50, [1024, 1024], torch.nn.ReLU), ("td3", "drq"): (50, [1024, 1024], torch.nn.ReLU),
}


@pytest.mark.parametrize(("algo", "heads"), list(HEAD_SHAPES))
def test_each_heads_choice_builds_its_layer_sizes(algo, heads):
    features, widths, activation = HEAD_SHAPES[(algo, heads)]
    model = model_of(algo, heads=heads)
    extractor = model.actor.features_extractor
    trunk = linear_widths(extractor)[1:]  # the CNN's own Linear (-> 512) comes first
    assert trunk == ([] if features == 512 else [(512, features)])
    if features != 512:
        assert any(isinstance(m, torch.nn.LayerNorm) for m in extractor.modules())
    dims = [features, *widths]
    hidden = list(zip(dims[:-1], dims[1:]))
    head = model.actor.latent_pi if algo == "sac" else model.actor.mu
    assert linear_widths(head)[:len(hidden)] == hidden
    assert any(isinstance(m, activation) for m in head.modules())
    for q_net in model.critic.q_networks:  # Q(s, a): the 2 actions join the features
        assert linear_widths(q_net) == [(features + 2, widths[0]), *hidden[1:], (widths[-1], 1)]
        assert sum(isinstance(m, activation) for m in q_net.modules()) == len(widths)


def test_a_config_without_heads_means_the_paper_heads():
    assert OffPolicyConfig().heads == "paper"
    assert OffPolicyConfig.model_validate({"train_freq": 2}).heads == "paper"


@pytest.mark.slow
@pytest.mark.parametrize("heads", ["sb3", "drq"])
def test_a_short_sac_run_trains_with_other_heads(tmp_path, heads):
    out = tmp_path / heads
    small = tmp_path / "small.yaml"
    small.write_text(f"offpolicy:\n  heads: {heads}\n  buffer_size: 2000\n"
                     "  learning_starts: 400\n  train_freq: 8\n  batch_size: 32\n")
    # 100 gradient steps, as the learning-columns test (was 2000 env steps: 200, ~20 s more)
    r = passnav("train", "--algo", "sac", "--steps", "1200", "--levels", LEVEL,
                "--config", small, "--out", out, "--no-progress")
    assert r.returncode == 0, r.stderr
    last = list(csv.DictReader((out / "metrics.csv").open()))[-1]
    assert int(last["global_step"]) == 1200
    for key in ("value_loss", "q_mean", "entropy"):
        assert last[key] not in ("", "nan"), key
