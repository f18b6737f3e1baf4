"""The seed map (docs/training.md, "Seed map"): for each random choice the project makes, a test
that the choice follows its seed. Seeds 5 and 5 give the same draws, seeds 5 and 6 other
ones (never seed 0: at 0, ``seed + k`` and ``k`` agree). Each test goes through the public
entry point where there is one (the Gymnasium env, ``passnav generate``, ``train``, the
runner functions); scripts/mutation_check.py (``seeds:``) makes each choice ignore its seed in
turn and checks that its test here (or in tests/test_seeds_reach.py) fails.

The training tests record what a run draws with wrappers around the functions that draw it
(the pattern of test_seeds_reach.py's real DAgger run): each run is tiny (32 to 150 env
steps), and the runs of seeds 5, 5 and 6 are made once per module for all the tests of a
runner.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch
from helpers import LEVELS, mirrored_set

import passnav.algorithms.dagger.collect as dagger_collect
import passnav.algorithms.dagger.learner as dagger_learner
import passnav.algorithms.ppo.learner as ppo_module
from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.registration import ENV_ID
from passnav.levels.model import discover_all, load_level
from passnav.rl.networks import ActorCritic, actor_critic_for
from passnav.teachers import ScriptedTeacher
from passnav.training.config import resolve_config
from passnav.training.train import train

LEVEL = str(LEVELS / "main" / "level_000")
SEEDS = (5, 5, 6)


def follows_seed(a, b, c) -> bool:
    """Seed 5 twice gave the same (``a == b``), seed 6 another (``a != c``); arrays compared
    exactly."""
    def same(x, y):
        return np.array_equal(np.asarray(x), np.asarray(y))

    return same(a, b) and not same(a, c)


def walls(level) -> list[tuple[float, ...]]:
    """A level's geometry: per wall x and the passage's shape, y, z and size."""
    return [(w.x, w.passage.shape, w.passage.y, w.passage.z, w.passage.size) for w in level.walls]


# -- the env: randomized start, level choice, image noise, gusts ------------------------------
def _env(level=LEVEL, **config):
    return gym.make(ENV_ID, level=level, config=config)


def test_the_reset_seed_draws_the_start_position():
    """``reset(seed=S)`` draws the start (y, z) in the level's start region from S."""
    def start(seed):
        env = _env()
        _, info = env.reset(seed=seed)
        env.close()
        return info["position"][1:]

    assert follows_seed(*(start(s) for s in SEEDS))


def test_the_reset_seed_draws_the_level_of_a_level_set(tmp_path):
    """An env on a level set picks each episode's level from its seed: the first reset's
    seed, then the stream it started (resets without a seed, as a training env's)."""
    levels = mirrored_set(tmp_path / "m")

    def chosen(seed):
        env = _env(str(levels), randomize_start=False)
        names = [env.reset(seed=seed)[1]["level"]]
        names += [env.reset()[1]["level"] for _ in range(9)]
        env.close()
        return names

    assert follows_seed(*(chosen(s) for s in SEEDS))


def test_the_reset_seed_draws_the_image_noise():
    """The image noise of every frame is drawn from the episode's seed (the start fixed, so
    only the noise can differ): the reset frame and two more."""
    def frames(seed):
        env = _env(randomize_start=False, noise={"strength": 0.3})
        obs = [env.reset(seed=seed)[0]]
        obs += [env.step(np.zeros(2))[0] for _ in range(2)]
        env.close()
        return np.stack(obs)

    assert follows_seed(*(frames(s) for s in SEEDS))


@pytest.mark.parametrize("wind", [{"wind_accel": 3.0}, {"gust_speed": 6.0}])
def test_the_reset_seed_draws_the_gusts(wind):
    """``disturbances.wind_accel`` (the push) or ``gust_speed`` (air speed): when gusts start,
    their direction and strength come from the episode's seed; flying straight from a fixed
    start, the drifts differ by seed."""
    def flight(seed):
        env = _env(randomize_start=False, max_steps=12,
                   disturbances={**wind, "gust_probability": 0.5})
        env.reset(seed=seed)
        path = [env.step(np.zeros(2))[4]["position"] for _ in range(12)]
        env.close()
        return np.round(np.stack(path), 9)

    a, b, c = (flight(s) for s in SEEDS)
    assert np.abs(a[:, 1:] - a[0, 1:]).max() > 0.01  # the wind moved it
    assert follows_seed(a, b, c)


# -- levels: passnav generate, the curricula --------------------------------------------------
def test_passnav_generate_draws_its_levels_from_the_seed(tmp_path):
    """``passnav generate --seed S`` (the evaluation stream): the same seed writes the same
    corridors, another seed other ones."""
    from typer.testing import CliRunner

    from passnav.cli import app

    def generate(seed, name):
        out = tmp_path / name
        r = CliRunner().invoke(app, ["generate", "--out", str(out), "--count", "2",
                                     "--seed", str(seed), "--no-map"])
        assert r.exit_code == 0, r.output
        return [walls(load_level(p)) for p in discover_all(out)]

    assert follows_seed(generate(5, "a"), generate(5, "b"), generate(6, "c"))


def _ppo_overrides(seed, **more):
    """A 32-step PPO run on one level (one update, 20-step episodes)."""
    return {"levels": [LEVEL], "run.seed": seed, "ppo.n_steps": 32, "ppo.batch_size": 16,
            "ppo.n_epochs": 1, "run.total_timesteps": 32, "run.torch_threads": 1,
            "eval_every_updates": 0, "env.max_steps": 20, **more}


@pytest.mark.parametrize("kind", ["random", "ladder", "plr"])
def test_the_run_seed_reaches_each_curriculums_levels(tmp_path, kind):
    """``passnav train --curriculum KIND``: the scheduler's levels are generated at its seed
    + run.seed from the training stream; the first level of run seed 5 is the same twice and
    another at run seed 6."""
    def first_level(seed, name):
        out = tmp_path / name
        train(resolve_config("fast", overrides=_ppo_overrides(seed, **{"curriculum.kind": kind})),
              out, progress=False)
        first = sorted((out / "level_cache").glob("*-000000"))
        assert len(first) == 1
        return walls(load_level(first[0]))

    assert follows_seed(first_level(5, "a"), first_level(5, "b"), first_level(6, "c"))


def test_the_run_seed_reaches_plrs_replay_draws():
    """PLR's replay decisions and replayed levels come from its own generator, seeded with
    its seed + run.seed (:func:`make_scheduler`, what the PPO runner calls): with the same
    scores, the order of the levels played follows the run seed."""
    from passnav.curriculum.config import CurriculumSettings, PLRConfig
    from passnav.curriculum.schedulers import EpisodeResult, make_scheduler

    def played(seed):
        sch = make_scheduler(CurriculumSettings(kind="plr", plr=PLRConfig(buffer_size=4)), seed)
        ids = []
        for _ in range(40):
            choice = sch.sample()
            ids.append(choice.level_id)
            sch.update(choice.level_id, EpisodeResult(True, 0.0, 1, float(choice.index % 3)))
        return ids

    assert follows_seed(*(played(s) for s in SEEDS))


# -- PPO: network init, minibatch order, exploration, training episodes -----------------------
def _record_ppo(seed, out) -> dict:
    """What a tiny PPO run of ``seed`` drew: the initial weights, the minibatch orders, the
    sampled action noise (action - mean) and the start of each episode."""
    seen = {"orders": [], "noise": [], "starts": []}
    learn, randperm, draw, reset = (ppo_module.PPO.learn, torch.randperm, ActorCritic.draw,
                                    PassageNavEnv.reset)

    def learn_(self, *args, **kwargs):
        seen["init"] = {k: v.clone() for k, v in self.policy.state_dict().items()}
        return learn(self, *args, **kwargs)

    def randperm_(*args, **kwargs):
        seen["orders"].append(randperm(*args, **kwargs))
        return seen["orders"][-1]

    def draw_(self, mean):
        action, log_prob = draw(self, mean)
        seen["noise"].append(action - mean)
        return action, log_prob

    def reset_(self, *args, **kwargs):
        obs, info = reset(self, *args, **kwargs)
        seen["starts"].append(info["position"].copy())
        return obs, info

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(ppo_module.PPO, "learn", learn_)
        mp.setattr(torch, "randperm", randperm_)
        mp.setattr(ActorCritic, "draw", draw_)
        mp.setattr(PassageNavEnv, "reset", reset_)
        train(resolve_config("fast", overrides=_ppo_overrides(seed)), out, progress=False)
    return seen


@pytest.fixture(scope="module")
def ppo_runs(tmp_path_factory):
    """:func:`_record_ppo` of seeds 5, 5 and 6."""
    return [_record_ppo(seed, tmp_path_factory.mktemp("ppo")) for seed in SEEDS]


def _all_equal(a, b):
    return len(a) == len(b) and all(torch.equal(a[k], b[k]) for k in a)


def test_the_run_seed_draws_the_ppo_networks_initial_weights(ppo_runs):
    """The actor-critic's initial weights come from torch's RNG seeded with run.seed."""
    a, b, c = (r["init"] for r in ppo_runs)
    assert _all_equal(a, b) and not _all_equal(a, c)


def test_the_run_seed_orders_the_ppo_minibatches(ppo_runs):
    """PPO's shuffled minibatch order follows run.seed."""
    a, b, c = ([o.tolist() for o in r["orders"]] for r in ppo_runs)
    assert a and a == b and a != c


def test_the_run_seed_draws_the_ppo_exploration(ppo_runs):
    """The noise of PPO's sampled actions (action - mean) follows run.seed."""
    a, b, c = (torch.cat(r["noise"]).numpy() for r in ppo_runs)
    assert follows_seed(a, b, c)


def test_the_run_seed_seeds_the_ppo_training_episodes(ppo_runs):
    """PPO's training envs are reset with run.seed + update * n_envs + i: the first training
    episode's start follows run.seed."""
    assert follows_seed(*(r["starts"][0] for r in ppo_runs))


# -- DAgger: the round's draws (corridor, beta, noise, wind, tilt, start) ---------------------
class _RecordingEnv(PassageNavEnv):
    """PassageNavEnv that records each episode's pending level and start, and every action."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.episodes, self.flown = [], []

    def reset(self, *, seed=None, options=None):
        obs, info = super().reset(seed=seed, options=options)
        self.episodes.append({**self.pending_level, "start": info["position"][1:].tolist()})
        return obs, info

    def step(self, action):
        self.flown.append(np.array(action, dtype=np.float64))
        return super().step(action)


def _one_round(mirrored, seed: int, **dagger):
    """One DAgger round (collect_round) on ``mirrored`` at run seed ``seed`` with the
    ``dagger.*`` settings given, the same student every time: (the recording env, closed; the
    round's labels)."""
    dirs = sorted(p for p in mirrored.iterdir() if p.is_dir())
    cfg = resolve_config("paper", overrides={
        "algo": "dagger", "levels": [str(mirrored)], "run.seed": seed,
        **{f"dagger.{k}": v for k, v in dagger.items()}})
    env = _RecordingEnv(level=mirrored, config=cfg.env.model_dump(mode="json"))
    torch.manual_seed(0)  # the same student for every seed: only the run seed differs
    policy = actor_critic_for(env.observation_space.shape, 0.0)
    labels = dagger_collect.collect_round(env, policy, ScriptedTeacher(), dirs, cfg, 1).labels
    env.close()
    return env, labels


@pytest.fixture(scope="module")
def dagger_rounds(tmp_path_factory):
    """One DAgger round (collect_round, 150 steps, beta 0.5, noise, wind and tilt drawn per
    episode) at run seeds 5, 5 and 6, the same student each time: per seed the episodes'
    draws and, per step, whether the teacher flew it."""
    mirrored = mirrored_set(tmp_path_factory.mktemp("m") / "m")
    runs = []
    for seed in SEEDS:
        env, labels = _one_round(mirrored, seed, steps_per_round=150, batch_size=32,
                                 beta_start=0.5, noise_max=0.2, wind_max=1.0, tilt_max=0.1)
        eps = env.episodes
        runs.append({"corridor": [e["id"] for e in eps], "noise": [e["noise"] for e in eps],
                     "wind": [e["wind"] for e in eps], "tilt": [e["tilt"] for e in eps],
                     "start": [e["start"] for e in eps],
                     "beta": [bool(np.array_equal(f, lab))
                              for f, lab in zip(env.flown, labels, strict=True)]})
    return runs


@pytest.mark.parametrize("draw", ["corridor", "beta", "noise", "wind", "tilt", "start"])
def test_the_run_seed_reaches_each_dagger_round_draw(dagger_rounds, draw):
    """Each draw of a DAgger round follows run.seed on its own: the corridor of each episode,
    who flies each step (beta), the episode's noise strength, wind and camera tilt gain, and
    its reset seed (seen in the start)."""
    a, b, c = (r[draw] for r in dagger_rounds)
    assert len(a) > 3 and len(set(map(str, a))) > 1  # several episodes (steps), not one draw
    assert follows_seed(a, b, c)


def test_the_run_seed_draws_each_dagger_episodes_gust_peak(tmp_path):
    """``dagger.gust_max`` (air speed, m/s): each episode's gust peak is drawn from the run
    seed, and the env flies it (``disturbances.gust_speed``); the push is off."""
    mirrored = mirrored_set(tmp_path / "m")
    peaks = []
    for seed in SEEDS:
        env, _ = _one_round(mirrored, seed, steps_per_round=60, batch_size=16, gust_max=8.0,
                            gust_min=2.0)
        assert env.config.disturbances.gust_speed == env.episodes[-1]["gust"]
        assert env.config.disturbances.wind_accel == 0.0
        peaks.append([e["gust"] for e in env.episodes])
    assert all(2.0 <= g <= 8.0 for g in peaks[0]) and len(set(peaks[0])) > 1
    assert follows_seed(*peaks)
    with pytest.raises(ValueError, match="two wind models"):
        resolve_config("paper", overrides={"algo": "dagger", "dagger.gust_max": 5.0,
                                           "dagger.wind_max": 1.0})


# -- DAgger: network init and minibatch order in a real run -----------------------------------
def _record_dagger_fit(seed, levels, out) -> dict:
    """A tiny DAgger run (40 steps, one gradient step) of ``seed`` on ``levels``: the
    student's weights and the first minibatch order when the first fit starts."""
    seen = {}
    fit = dagger_learner.fit_actor

    def fit_(policy, optimizer, dataset, epochs, batch_size, generator, *args, **kwargs):
        if not seen:
            seen["init"] = {k: v.clone() for k, v in policy.state_dict().items()}
            probe = torch.Generator()
            probe.set_state(generator.get_state())
            seen["order"] = torch.randperm(dataset.size, generator=probe).tolist()
        return fit(policy, optimizer, dataset, epochs, batch_size, generator, *args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(dagger_learner, "fit_actor", fit_)
        train(resolve_config("paper", overrides={
            "algo": "dagger", "levels": [str(levels)], "run.seed": seed,
            "run.total_timesteps": 40, "run.torch_threads": 1, "dagger.steps_per_round": 40,
            "dagger.batch_size": 16, "dagger.max_updates_per_round": 1}), out, progress=False)
    return seen


@pytest.fixture(scope="module")
def dagger_fits(tmp_path_factory):
    """:func:`_record_dagger_fit` of seeds 5, 5 and 6 on the mirrored set."""
    mirrored = mirrored_set(tmp_path_factory.mktemp("m") / "m")
    return [_record_dagger_fit(seed, mirrored, tmp_path_factory.mktemp("dagger"))
            for seed in SEEDS]


def test_the_run_seed_draws_the_dagger_students_initial_weights(dagger_fits):
    """The DAgger student's initial weights come from torch's RNG seeded with run.seed."""
    a, b, c = (r["init"] for r in dagger_fits)
    assert _all_equal(a, b) and not _all_equal(a, c)


def test_the_run_seed_orders_the_dagger_minibatches(dagger_fits):
    """The fit's generator (minibatch order, flip augmentation) is seeded with run.seed."""
    a, b, c = (r["order"] for r in dagger_fits)
    assert len(a) == 40 and a == b and a != c


def test_the_run_seed_reaches_the_lazy_corridors_check_flights(tmp_path, monkeypatch):
    """``dagger.lazy_corridors``: the teacher's check flight of corridor i (on its first draw)
    is seeded run.seed + i. The corridors are drawn at generator seed + run.seed, so run seed
    6 with generator seed 0 lays out seed 5's corridors (generator seed 1): the same
    corridors, flown at other seeds."""
    import passnav.algorithms.dagger.corridors as corridors
    from passnav.storage.run_folder import RunFolder

    flights, fly = [], corridors.fly_scripted

    def recorded(*args, **kwargs):
        flights.append(fly(*args, **kwargs))
        return flights[-1]

    monkeypatch.setattr(corridors, "fly_scripted", recorded)

    def check(name, seed, generator_seed):
        flights.clear()
        cfg = resolve_config("dagger_pilot", overrides={
            "run.seed": seed, "curriculum.random.seed": generator_seed,
            "dagger.lazy_corridors": True, "dagger.train_levels": 2, "dagger.val_levels": 1})
        folder = RunFolder(tmp_path / name)
        folder.levels.mkdir(parents=True)
        pool, _, _ = corridors.prepare_corridors(cfg, folder, ScriptedTeacher(cfg.dagger.teacher))
        try:
            for i in range(pool.n):  # each corridor drawn once (a one-hot weight)
                pool.draw(np.random.default_rng(0), np.eye(pool.n)[i])
        finally:
            pool.close()
        return ([walls(level) for level in pool.layouts()],
                [(f.steps, round(f.reward, 9)) for f in flights])

    a, b, c = check("a", 5, 1), check("b", 5, 1), check("c", 6, 0)
    assert a[0] == b[0] == c[0] and len(a[1]) == 2
    assert a[1] == b[1] and all(x != y for x, y in zip(a[1], c[1], strict=True))


# -- off-policy: replay augmentation, exploration noise ---------------------------------------
def _record_td3(seed, out) -> dict:
    """A tiny TD3 run of ``seed`` (32 steps, an update at 16 and 32, shift augmentation,
    decaying exploration noise): the exploration noise drawn and the replay buffer's
    augmentation generator at the end."""
    from stable_baselines3.common.save_util import load_from_pkl

    from passnav.rl.sb3_offpolicy import DecayingNormalNoise

    noise = []
    call = DecayingNormalNoise.__call__

    def call_(self):
        noise.append(call(self))
        return noise[-1]

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(DecayingNormalNoise, "__call__", call_)
        final = train(resolve_config("paper", overrides={
            "algo": "td3", "run.seed": seed, "run.total_timesteps": 32, "run.torch_threads": 1,
            "levels": [LEVEL], "env.max_steps": 10, "eval_every_updates": 0,
            "offpolicy.learning_starts": 16, "offpolicy.train_freq": 16,
            "offpolicy.gradient_steps": 1, "offpolicy.batch_size": 8,
            "offpolicy.buffer_size": 100, "offpolicy.checkpoint_every": 32,
            "offpolicy.augment": "shift", "offpolicy.action_noise": 0.2,
            "offpolicy.action_noise_final": 0.1}), out, progress=False).final_checkpoint
    buffer = load_from_pkl(final.parent / "replay_buffer.pkl")
    return {"noise": np.stack(noise), "augment": buffer.generator.get_state()}


@pytest.fixture(scope="module")
def td3_runs(tmp_path_factory):
    """:func:`_record_td3` of seeds 5, 5 and 6."""
    return [_record_td3(seed, tmp_path_factory.mktemp("td3")) for seed in SEEDS]


def test_the_run_seed_draws_the_td3_exploration_noise(td3_runs):
    """TD3/DDPG's decaying Gaussian exploration noise follows run.seed (SB3 seeds numpy)."""
    a, b, c = (r["noise"] for r in td3_runs)
    assert len(a) == 32 and follows_seed(a, b, c)


def test_the_run_seed_seeds_the_replay_augmentation(td3_runs):
    """The replay buffer's augmentation generator is seeded run.seed + 7919: its state after
    the run's sampled batches follows run.seed."""
    a, b, c = (r["augment"] for r in td3_runs)
    assert torch.equal(a, b) and not torch.equal(a, c)


# -- evaluation: the random policy, sweeps ----------------------------------------------------
def test_the_evaluation_seed_draws_the_random_policys_actions():
    """The scripted ``random`` policy draws episode k's actions from seed + k."""
    from passnav.evaluation.evaluate import EvalRequest, evaluate
    from passnav.evaluation.policies import PolicySpec

    def actions(seed):
        _, eps = evaluate(EvalRequest(PolicySpec(scripted="random"), LEVEL, sets=1,
                                      episodes=2, seed=seed, workers=1, env={"max_steps": 3},
                                      record_actions=True))
        return [e.actions for e in eps]

    assert follows_seed(*(actions(s) for s in SEEDS))


def test_a_sweeps_seeds_are_its_runs_seeds(tmp_path):
    """``passnav sweep`` with ``seeds: [5, 6]``: each run's config (resolved as the sweep's
    run_one resolves it) has run.seed its own seed; the same sweep expands to the same."""
    from passnav.studies.grid import expand
    from passnav.studies.schema import SweepConfig

    def seeds():
        cfg = SweepConfig(preset="fast", seeds=[5, 6], steps=64, base={"levels": [LEVEL]})
        return [(spec.seed, resolve_config(spec.preset, spec.config, spec.overrides).run.seed)
                for spec in expand(cfg, tmp_path)]

    assert seeds() == seeds() == [(5, 5), (6, 6)]
