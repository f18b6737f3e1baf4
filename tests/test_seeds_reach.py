"""Seeds reach what they seed: every seed a runner or an evaluation takes, set to a value other
than 0, changes the episodes and reproduces them (at seed 0, ``seed + k`` and ``k`` look the
same, so these tests use 5 and 6)."""

from __future__ import annotations

import io
import json
import zipfile

import numpy as np
import pytest
import torch
from helpers import LEVELS, ROOT, mirrored_set

from passnav.algorithms.dagger.collect import collect_round
from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.generator import GeneratorConfig, layout
from passnav.rl.checkpoint import load_checkpoint
from passnav.rl.networks import actor_critic_for
from passnav.teachers import ScriptedTeacher
from passnav.training.config import resolve_config
from passnav.training.periodic_eval import eval_seed
from passnav.training.train import train

LEVEL = str(LEVELS / "gen2")


def _episodes(seed):
    spec = PolicySpec(checkpoint=str(ROOT / "policies" / "dagger_s2025" / "policy.pt"))
    summary, eps = evaluate(EvalRequest(spec, LEVEL, sets=1, episodes=3, seed=seed,
                                        workers=1, env={"noise": {"strength": 0.1}}))
    return [(e.level, e.length, round(e.reward, 9)) for e in eps]


def test_the_evaluation_seed_changes_and_reproduces_its_episodes():
    a, b, c = _episodes(5), _episodes(5), _episodes(6)
    assert a == b and a != c
    assert _episodes(6)[:2] == c[:2]


def test_the_run_seed_reaches_the_evaluation_seed():
    cfg5, cfg6 = (resolve_config("paper", overrides={"run.seed": s}) for s in (5, 6))
    assert eval_seed(cfg6) - eval_seed(cfg5) == 1 and eval_seed(cfg5) != 5


def test_the_dagger_seed_changes_and_reproduces_its_collection(tmp_path):
    mirrored = mirrored_set(tmp_path / "m")
    dirs = sorted(p for p in mirrored.iterdir() if p.is_dir())
    out = {}
    for seed in (5, 5, 6):
        cfg = resolve_config("paper", overrides={
            "algo": "dagger", "levels": [str(mirrored)], "run.seed": seed,
            "dagger.steps_per_round": 150, "dagger.batch_size": 32, "dagger.beta_start": 0.5,
            "dagger.wind_max": 1.0})
        env = PassageNavEnv(level=mirrored, config=cfg.env.model_dump(mode="json"))
        torch.manual_seed(0)  # the same student for every seed: only the run seed differs
        policy = actor_critic_for(env.observation_space.shape, 0.0)
        stats, obs, labels, _ = collect_round(env, policy, ScriptedTeacher(), dirs, cfg, 1)
        env.close()
        out.setdefault(seed, []).append(labels)
    assert np.array_equal(out[5][0], out[5][1])
    assert not np.array_equal(out[5][0], out[6][0])


def test_the_ppo_seed_changes_and_reproduces_its_weights(tmp_path):
    level = str(LEVELS / "main" / "level_000")

    def run(seed, name):
        cfg = resolve_config("fast", overrides={
            "levels": [level], "run.seed": seed, "ppo.n_steps": 64, "ppo.batch_size": 32,
            "ppo.n_epochs": 1, "run.total_timesteps": 64, "run.torch_threads": 1,
            "eval_every_updates": 0, "env.max_steps": 20})
        return load_checkpoint(train(cfg, tmp_path / name, progress=False)
                               .final_checkpoint)["model"]

    a, b, c = run(5, "a"), run(5, "b"), run(6, "c")
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert any(not torch.equal(a[k], c[k]) for k in a)


def test_the_generator_seed_changes_and_reproduces_training_and_evaluation_levels():
    for training in (False, True):
        key = [[(w.passage.y, w.passage.z) for w in layout(GeneratorConfig(seed=s), 3,
                                                               training=training).walls]
               for s in (5, 5, 6)]
        assert key[0] == key[1] and key[0] != key[2]


@pytest.mark.parametrize("algo", ["sac", "td3", "ddpg"])
def test_the_offpolicy_seed_reaches_sb3(tmp_path, algo):
    """run.seed reaches SB3: a 32-step run that ends before its first update (learning_starts
    32) holds the initial weights (SB3's torch seed) and the warm-up actions (its action
    space's seed); seeds 5 and 5 give the same, 5 and 6 other ones."""
    from stable_baselines3.common.save_util import load_from_pkl

    def run(seed, name):
        cfg = resolve_config("paper", overrides={
            "algo": algo, "run.seed": seed, "run.total_timesteps": 32, "run.torch_threads": 1,
            "levels": [str(LEVELS / "main" / "level_000")], "env.max_steps": 10,
            "eval_every_updates": 0, "offpolicy.learning_starts": 32,
            "offpolicy.train_freq": 16, "offpolicy.batch_size": 8,
            "offpolicy.buffer_size": 100, "offpolicy.checkpoint_every": 32})
        final = train(cfg, tmp_path / name, progress=False).final_checkpoint
        with zipfile.ZipFile(final) as z:
            weights = torch.load(io.BytesIO(z.read("policy.pth")), weights_only=True)
        actions = load_from_pkl(final.parent / "replay_buffer.pkl").actions[:32].copy()
        return weights, actions

    (a, act_a), (b, act_b), (c, act_c) = run(5, "a"), run(5, "b"), run(6, "c")
    assert all(torch.equal(a[k], b[k]) for k in a) and np.array_equal(act_a, act_b)
    assert any(not torch.equal(a[k], c[k]) for k in a)
    assert not np.allclose(act_a[:1], act_c[:1])  # the first action already differs


@pytest.mark.slow
def test_the_dagger_seed_reaches_its_corridors_and_check_flights_in_a_real_run(tmp_path,
                                                                               monkeypatch):
    """In a real run (the pilot recipe's random corridors, the teacher checked on each):
    run.seed 5 twice gives the same corridors, check flights and first round; seed 6 draws
    other corridors; seed 6 with its generator seed one lower (the corridors are drawn at
    generator seed + run seed: the same as seed 5's) flies other check flights and another
    round on them, so the seed reaches the flights itself, not only through the corridors."""
    import passnav.algorithms.dagger.corridors as corridors

    flights = []

    def recorded(*args, **kwargs):
        flights.append(fly(*args, **kwargs))
        return flights[-1]

    fly = corridors.fly_scripted
    monkeypatch.setattr(corridors, "fly_scripted", recorded)
    def run(name, seed, generator_seed=1):
        flights.clear()
        out = tmp_path / name
        train(resolve_config("dagger_pilot", overrides={
            "run.seed": seed, "run.total_timesteps": 40, "run.torch_threads": 1,
            "curriculum.random.seed": generator_seed, "dagger.steps_per_round": 40,
            "dagger.train_levels": 3, "dagger.val_levels": 1, "dagger.batch_size": 16,
            "dagger.max_updates_per_round": 1}), out, progress=False)
        levels = {p.relative_to(out).as_posix(): p.read_text()
                  for p in sorted((out / "levels").glob("*/*/level.yaml"))}
        with np.load(out / "checkpoints" / "dataset" / "round_0001.npz") as data:
            first = data["labels"].copy()
        return levels, [(f.level, f.steps, f.reward) for f in flights], first

    a, b, c = run("a", 5), run("b", 5), run("c", 6)
    d = run("d", 6, 0)
    assert len(a[0]) == 4 and len(a[1]) == 3
    assert a[0] == b[0] and a[1] == b[1] and np.array_equal(a[2], b[2])
    assert all(a[0][k] != c[0][k] for k in a[0])  # every corridor, training and validation
    assert d[0] == a[0]
    assert all(x[2] != y[2] for x, y in zip(a[1], d[1], strict=True))
    assert not np.array_equal(a[2], d[2])


def test_the_stochastic_evaluation_seed_changes_and_reproduces_its_actions(tmp_path):
    """``passnav eval --stochastic --seed S``: seed 5 twice flies the same episodes, seed 6
    others. The action noise itself follows the seed: on one level from a fixed start, every
    episode's first observation (and mean action) is the same, so its first sampled action
    differs from another episode's by its generator alone. Episode k's is seeded S + k: the
    three episodes sample three actions, seed 5 twice the same, and seed 6's first two are
    seed 5's last two (a generator seeded with a constant gives one action everywhere)."""
    from typer.testing import CliRunner

    from passnav.cli import app

    def cli(seed, name):
        out = tmp_path / name
        r = CliRunner().invoke(app, ["eval", "--stochastic", "--seed", str(seed),
                                     "--levels", LEVEL, "--sets", "1", "--episodes", "2",
                                     "--workers", "1", "--out", str(out)])
        assert r.exit_code == 0, r.output
        result = json.loads(out.with_suffix(".json").read_text())["results"][0]
        assert result["stochastic"] is True and result["seed"] == seed
        return result["per_set"]

    assert cli(5, "a") == cli(5, "b") != cli(6, "c")

    def first_actions(seed, stochastic):
        spec = PolicySpec(checkpoint=str(ROOT / "policies" / "dagger_s2025" / "policy.pt"))
        _, eps = evaluate(EvalRequest(spec, f"{LEVEL}/level_000", sets=1, episodes=3,
                                      seed=seed, stochastic=stochastic, workers=1,
                                      env={"max_steps": 1, "randomize_start": False},
                                      record_actions=True))
        return np.array([e.actions[0] for e in eps])

    assert len(np.unique(first_actions(5, False), axis=0)) == 1  # one observation
    a, b, c = first_actions(5, True), first_actions(5, True), first_actions(6, True)
    assert np.array_equal(a, b) and len(np.unique(a, axis=0)) == 3
    assert np.array_equal(a[1:], c[:2]) and not np.array_equal(a, c)
