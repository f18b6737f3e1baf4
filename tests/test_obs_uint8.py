"""``obs_dtype="uint8"``: the SB3 / Atari image convention next to the paper's float obs."""

from __future__ import annotations

import warnings
from functools import partial

import gymnasium as gym
import numpy as np
import pytest
import torch
from helpers import LEVELS, ROOT

import passnav  # noqa: F401  (registers the env id)
from passnav.algorithms.ppo.learner import PPO, make_vector_env
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.registration import ENV_ID
from passnav.rl.checkpoint import load_policy
from passnav.rl.networks import ActorCritic, count_parameters, policy_actor

LEVEL = str(LEVELS / "main" / "level_000")
ACTIONS = [(0.3, -0.2), (-0.5, 0.4), (1.0, 1.0), (-1.0, 0.0)]


@pytest.fixture(autouse=True)
def _one_thread():
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def quantise(obs: np.ndarray) -> np.ndarray:
    """The documented mapping float [-1, 1] -> uint8: round((x + 1) * 127.5), clipped."""
    return np.clip(np.rint((obs.astype(np.float64) + 1.0) * 127.5), 0, 255)


def paired_obs(obs_mode: str = "gray", noise: float = 0.0, seed: int = 5):
    """Float and uint8 observations of the same episode: two lists of (C, 50, 150) arrays."""
    kwargs = {"obs_mode": obs_mode, "noise": {"strength": noise}}
    envs = [PassageNavEnv(LEVEL, **kwargs), PassageNavEnv(LEVEL, obs_dtype="uint8", **kwargs)]
    out = []
    for env in envs:
        obs = [env.reset(seed=seed)[0]]
        obs += [env.step(np.array(a))[0] for a in ACTIONS]
        out.append((env.observation_space, obs))
        env.close()
    return out


@pytest.mark.parametrize(("obs_mode", "noise"), [("gray", 0.0), ("gray", 0.1), ("rgb", 0.0),
                                                 ("depth", 0.0)])
def test_uint8_obs_is_the_float_obs_quantised(obs_mode, noise):
    (fspace, fobs), (uspace, uobs) = paired_obs(obs_mode, noise)
    channels = 3 if obs_mode == "rgb" else 1
    assert fspace == gym.spaces.Box(-1.0, 1.0, (channels, 50, 150), np.float32)
    assert uspace == gym.spaces.Box(0, 255, (channels, 50, 150), np.uint8)
    for f, u in zip(fobs, uobs, strict=True):
        assert u.dtype == np.uint8 and u.shape == (channels, 50, 150) and uspace.contains(u)
        diff = np.abs(quantise(f) - u)
        assert diff.max() <= 1 and np.mean(diff == 0) > 0.999  # exact but for rounding ties
        assert np.abs(u / 127.5 - 1.0 - f).max() <= 1 / 255 + 1e-6
    # at reset the empty frames are float 0 <-> uint8 128; the newest frame is on the right
    assert np.all(fobs[0][..., :100] == 0) and np.all(uobs[0][..., :100] == 128)
    assert uobs[0][..., 100:].std() > 0


def test_gym_make_uint8_and_check_env_is_silent():
    from stable_baselines3.common.env_checker import check_env

    env = gym.make(ENV_ID, level=LEVEL, obs_dtype="uint8", max_steps=5)
    assert env.observation_space == gym.spaces.Box(0, 255, (1, 50, 150), np.uint8)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    env.close()
    assert [str(w.message) for w in caught] == []


def test_sb3_ppo_cnnpolicy_with_defaults_runs():
    from stable_baselines3 import PPO as SB3PPO
    from stable_baselines3.common.preprocessing import is_image_space
    from stable_baselines3.common.torch_layers import NatureCNN

    env = gym.make(ENV_ID, level=LEVEL, obs_dtype="uint8", max_steps=8)
    assert is_image_space(env.observation_space)  # channel-first uint8: no VecTransposeImage
    # SB3's defaults but for a short rollout (its n_steps 2048 would take minutes here)
    model = SB3PPO("CnnPolicy", env, n_steps=32, batch_size=16, n_epochs=1, seed=0,
                   device="cpu")
    assert isinstance(model.policy.features_extractor, NatureCNN)
    assert model.policy.normalize_images  # SB3 scales uint8 to [0, 1] itself
    model.learn(total_timesteps=64)
    assert model.num_timesteps == 64
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert action.shape == (2,)
    env.close()


def test_uint8_input_maps_to_the_float_input_bit_for_bit():
    torch.manual_seed(0)
    model = ActorCritic(3).eval()
    u = torch.randint(0, 256, (4, 1, 50, 150), dtype=torch.uint8)
    f = u.float() / 127.5 - 1.0
    assert f.min() == -1.0 and torch.equal(torch.tensor([0, 255]).float() / 127.5 - 1.0,
                                           torch.tensor([-1.0, 1.0]))
    assert torch.equal(model.act(u), model.act(f))
    assert torch.equal(model.get_value(u), model.get_value(f))
    _, lp_u, _, v_u = model.get_action_and_value(u, torch.zeros(4, 2))
    _, lp_f, _, v_f = model.get_action_and_value(f, torch.zeros(4, 2))
    assert torch.equal(lp_u, lp_f) and torch.equal(v_u, v_f)


def test_float_trained_policy_acts_the_same_on_uint8_obs():
    policy = load_policy(ROOT / "policies" / "paper_s2024" / "policy.pt")
    act = policy_actor(policy)
    diffs = []
    for seed in (2, 11):  # noisy frames; the input differs by the quantisation, <= 1/255
        (_, fobs), (_, uobs) = paired_obs("gray", 0.1, seed=seed)
        for f, u in zip(fobs, uobs, strict=True):
            diffs.append(np.abs(act(f, None) - act(u, None)))
            gen = [torch.Generator().manual_seed(3) for _ in range(2)]
            diffs.append(np.abs(act(f, gen[0]) - act(u, gen[1])))
    # measured: mean 0.006, max 0.052, with actions spread over [-0.3, 1.2]
    assert np.max(diffs) < 0.1 and np.mean(diffs) < 0.02, (np.mean(diffs), np.max(diffs))


def test_paper_features_maps_sb3_preprocessed_uint8_like_actor_critic():
    from passnav.algorithms.sb3.learner import policy_kwargs
    from passnav.rl.sb3_features import PaperFeatures

    assert policy_kwargs()["features_extractor_kwargs"] == {"normalize_images": False}
    fspace = gym.spaces.Box(-1, 1, (1, 50, 150), np.float32)
    uspace = gym.spaces.Box(0, 255, (1, 50, 150), np.uint8)
    torch.manual_seed(0)
    raw = PaperFeatures(uspace, normalize_images=False)  # SB3 hands over obs.float()
    scaled = PaperFeatures(uspace)  # SB3's default: obs.float() / 255
    scaled.load_state_dict(raw.state_dict())
    assert count_parameters(raw) == count_parameters(PaperFeatures(fspace)) \
        == count_parameters(ActorCritic(3).features)
    u = torch.randint(0, 256, (2, 1, 50, 150), dtype=torch.uint8)
    expected = raw.cnn(u.float() / 127.5 - 1.0)
    assert torch.equal(raw(u.float()), expected) and torch.equal(raw(u), expected)
    assert torch.allclose(scaled(u.float() / 255.0), expected, atol=1e-5)
    with pytest.raises(ValueError, match="normalize_images"):
        scaled(u.float())


def rollout(obs_dtype: str):
    env = make_vector_env([partial(PassageNavEnv, LEVEL, obs_dtype=obs_dtype, max_steps=20)])
    ppo = PPO(env, PPOConfig(n_steps=64, batch_size=32, n_epochs=1, seed=1))
    ppo._reset_envs()
    ro, episodes = ppo.collect_rollout()
    ppo.optimize(ro, 0.2)  # minibatches of uint8 obs go through the policy
    env.close()
    return ro, episodes


def test_ppo_rollout_buffer_keeps_uint8_and_is_4x_smaller():
    ro, episodes = rollout("uint8")
    assert ro.obs.dtype == torch.uint8 and ro.obs.shape == (64, 1, 1, 50, 150)
    assert ro.obs.nbytes * 4 == 64 * 50 * 150 * torch.float32.itemsize
    assert len(episodes) >= 3 and int(ro.obs.max()) > 128 > int(ro.obs.min())


def test_sac_one_update_on_uint8_obs(tmp_path):
    from stable_baselines3.common.vec_env import DummyVecEnv

    from passnav.algorithms.sb3.learner import build_model
    from passnav.algorithms.sb3.settings import OffPolicyConfig

    env = DummyVecEnv([partial(PassageNavEnv, LEVEL, obs_dtype="uint8", max_steps=10)])
    cfg = OffPolicyConfig(buffer_size=100, learning_starts=16, batch_size=8, train_freq=16)
    model = build_model("sac", env, cfg, seed=0)
    model.learn(total_timesteps=32)
    assert model.replay_buffer.observations.dtype == np.uint8
    assert model._n_updates == 1
    extractor = model.policy.actor.features_extractor
    assert not extractor.normalize_images and not model.policy.normalize_images
    obs = torch.as_tensor(model.replay_buffer.observations[:4, 0])
    assert torch.equal(model.policy.actor.extract_features(obs, extractor),
                       extractor.cnn(obs.float() / 127.5 - 1.0))
    model.save(tmp_path / "sac.zip")
    env.close()


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_runs_on_uint8_obs(tmp_path, algo):
    from passnav.training.config import resolve_config
    from passnav.training.train import train

    cfg = resolve_config("fast", None, {
        "algo": algo, "run.total_timesteps": 64, "ppo.n_steps": 32, "ppo.batch_size": 16,
        "ppo.n_epochs": 1, "levels": [LEVEL], "env.obs_dtype": "uint8", "env.max_steps": 10,
        "eval_every_updates": 2, "eval_episodes": 1, "offpolicy.learning_starts": 48,
        "offpolicy.train_freq": 16, "offpolicy.batch_size": 8, "offpolicy.buffer_size": 200,
        "offpolicy.checkpoint_every": 32, "offpolicy.steps_per_row": 32})
    result = train(cfg, tmp_path / algo, progress=False)
    assert result.global_step == 64
    assert "eval_success_rate" in (tmp_path / algo / "metrics.csv").read_text()
