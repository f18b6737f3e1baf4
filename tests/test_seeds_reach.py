"""Seeds reach what they seed: every seed a runner or an evaluation takes, set to a value other
than 0, changes the episodes and reproduces them (at seed 0, ``seed + k`` and ``k`` look the
same, so these tests use 5 and 6)."""

from __future__ import annotations

import numpy as np
import torch
from helpers import LEVELS, ROOT, mirrored_set

from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.generator import GeneratorConfig, layout
from passnav.rl.checkpoint import load_checkpoint
from passnav.rl.networks import actor_critic_for
from passnav.teachers import ScriptedTeacher
from passnav.training.config import resolve_config
from passnav.training.dagger_runner import collect_round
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
        stats, obs, labels = collect_round(env, policy, ScriptedTeacher(), dirs, cfg, 1)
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
