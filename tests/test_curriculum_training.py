"""The curriculum wired into training: level feed, PLR scoring, resume, CLI (issue 6)."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from helpers import LEVELS

from passnav.algorithms.ppo.learner import PPO
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.curriculum.config import CurriculumSettings, LadderConfig, PLRConfig, load_curriculum_file
from passnav.curriculum.level_cache import LevelCache
from passnav.curriculum.schedulers import LadderScheduler, PLRScheduler, UniformScheduler
from passnav.curriculum.vec_feed import CurriculumVecEnv, _Finished
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig
from passnav.rl.seeding import seed_everything
from passnav.teachers import scripted_action
from passnav.training.config import resolve_config
from passnav.training.train import train

EASY = {"walls": 1, "shape": "mixed"}


def feed(tmp_path, scheduler, n=2, capacity=64):
    vec = SyncVectorEnv([lambda: PassageNavEnv(LEVELS / "main" / "level_000", max_steps=12)
                         for _ in range(n)], autoreset_mode=AutoresetMode.SAME_STEP)
    return CurriculumVecEnv(vec, scheduler, LevelCache(tmp_path / "cache", capacity))


def play(env, steps, seed=0):
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    played = []
    for _ in range(steps):
        _, _, term, trunc, infos = env.step(rng.uniform(-1, 1, (env.num_envs, 2)))
        for i in np.flatnonzero(term | trunc):
            played.append((int(i), infos["final_info"]["level_id"][i]))
    return played


def test_feed_plays_the_sampled_levels_in_order(tmp_path):
    sched = UniformScheduler(GeneratorConfig(**EASY, seed=5))
    env = feed(tmp_path, sched, capacity=4)
    played = play(env, 60)
    assert len(played) >= 6
    # every finished episode was reported with the level the worker really played (the feed
    # raises if they differ); level ids of reset k were sampled two episodes earlier
    ids = [ep.choice.level_id for ep in env.finished]
    assert ids == [pid for _, pid in played]
    assert len(set(ids)) == len(ids)  # random: a new level every episode
    stats = env.flush()
    assert stats["cur_episodes"] == len(played) and stats["cur_new_frac"] == 1.0
    assert 0 <= stats["cur_sphere_frac"] <= 1 and stats["cur_gen_ms"] > 0
    # the cache evicted old levels but kept every level still in play
    dirs = {p.name for p in (tmp_path / "cache").iterdir()}
    assert len(dirs) <= 4 + 2 * 3
    for slot in env.current + env.sent:
        assert (slot.generated.path / "level.yaml").exists()
    env.close()


def test_feed_is_deterministic(tmp_path):
    runs, files = [], []
    for k in range(2):
        env = feed(tmp_path / str(k), UniformScheduler(GeneratorConfig(**EASY, seed=5)))
        runs.append(play(env, 40, seed=3))
        files.append([(s.generated.path / "level.urdf").read_bytes() for s in env.current])
        env.close()
    assert runs[0] == runs[1]
    assert files[0] == files[1]  # the same level files, byte for byte


def test_ladder_stage_noise_reaches_the_env(tmp_path):
    ladder = LadderConfig(stages=[{"name": "noisy", "generator": EASY, "noise": 0.15, "wind": 0.5}])
    env = feed(tmp_path, LadderScheduler(ladder), n=1)
    env.reset(seed=0)
    inner = env.env.envs[0]
    assert inner.config.noise.strength == 0.15 and inner.config.disturbances.wind_accel == 0.5
    inner.pending_level = None
    inner.reset(seed=0)  # a plain reset goes back to the env's own level and settings
    assert inner.level_id == inner.level.name
    assert inner.config.noise.strength == 0.0 and inner.config.disturbances.wind_accel == 0.0
    env.close()


def test_plr_scores_episodes_by_mean_abs_advantage_of_their_rollout_rows(tmp_path):
    sched = PLRScheduler(PLRConfig(buffer_size=4, replay_probability=0.0, generator=EASY))
    env = feed(tmp_path, sched, n=2)
    env.reset(seed=0)
    a, b = sched.sample(), sched.sample()
    env.steps = 10  # a rollout of T=4 rows covered vector steps 6..9
    env.finished = [
        _Finished(0, a, start=3, end=8, episode_return=1.0, success=False, sphere_frac=0, new=True),
        _Finished(1, b, start=7, end=10, episode_return=2.0, success=True, sphere_frac=1, new=True),
    ]
    adv = np.array([[1.0, -5.0], [-3.0, 2.0], [9.0, -4.0], [9.0, 6.0]])  # (T=4, N=2)
    stats = env.flush(adv)
    # env 0 played rows 0-1 of this rollout (steps 6, 7): mean(|1|, |-3|) = 2
    # env 1 played rows 1-3 (steps 7..9): mean(|2|, |-4|, |6|) = 4
    assert sched.buffer[a.level_id].score == pytest.approx(2.0)
    assert sched.buffer[b.level_id].score == pytest.approx(4.0)
    assert stats["cur_score_mean"] == pytest.approx(3.0) and stats["cur_buffer"] >= 2
    env.close()


def real_feed(tmp_path, scheduler, n=2, max_steps=40):
    """A feed whose episodes are long enough to reach the exit of a one-wall level."""
    vec = SyncVectorEnv([lambda: PassageNavEnv(LEVELS / "main" / "level_000", max_steps=max_steps)
                         for _ in range(n)], autoreset_mode=AutoresetMode.SAME_STEP)
    return CurriculumVecEnv(vec, scheduler, LevelCache(tmp_path / "cache", 64))


def crash(env) -> np.ndarray:
    return np.array([1.0, 1.0])  # full speed into the corner: every episode collides


def play_until(env, policy, episodes, seed=0):
    """Play real episodes on the scheduler's generated levels; report them; return them."""
    env.reset(seed=seed)
    while len(env.finished) < episodes:
        env.step(np.stack([policy(e) for e in env.env.envs]))
    finished = list(env.finished)
    env.flush()
    return finished


@pytest.mark.parametrize(("policy", "promote_above", "promoted"), [
    (crash, 0.6, False), (scripted_action, 0.6, True), (crash, 0.0, True)])
def test_ladder_promotes_on_real_success_only(tmp_path, policy, promote_above, promoted):
    ladder = LadderConfig(window=3, promote_above=promote_above, demote_below=0.0,
                          stages=[{"name": "a", "generator": EASY}, {"name": "b", "generator": EASY}])
    sched = LadderScheduler(ladder)
    env = real_feed(tmp_path, sched)
    finished = play_until(env, policy, 4)
    env.close()
    assert all(f.success == (policy is scripted_action) for f in finished)
    assert sched.stage == (1 if promoted else 0), sched.state()
    if not promoted:
        assert sched.state()["window"] == [False] * 3


def test_plr_scores_of_a_real_rollout_are_mean_abs_gae_of_each_episode(tmp_path):
    """A real PPO rollout on generated levels: each level's PLR score is the mean |GAE
    advantage| over its episode's rows, found here from the rollout's own done flags."""
    seed_everything(0)
    sched = PLRScheduler(PLRConfig(buffer_size=64, replay_probability=0.0, generator=EASY))
    env = real_feed(tmp_path, sched, max_steps=12)
    ppo = PPO(env, PPOConfig(n_steps=60, batch_size=30, n_epochs=1, seed=0, torch_threads=1))
    ppo._reset_envs()
    ro, _ = ppo.collect_rollout()
    ppo.optimize(ro, clip_range=0.2)
    adv = ppo.last_advantages  # (T, N)
    done = (ro.terminated | ro.truncated).numpy()
    expected = {}  # (env, k-th episode of that env) -> mean |A| over its rows
    for i in range(env.num_envs):
        start = 0
        for k, t in enumerate(np.flatnonzero(done[:, i])):
            expected[i, k] = float(np.abs(adv[start:t + 1, i]).mean())
            start = t + 1
    finished = list(env.finished)
    assert len(finished) == len(expected) >= 4
    env.flush(adv)
    seen = {i: 0 for i in range(env.num_envs)}
    for ep in finished:
        want = expected[ep.env, seen[ep.env]]
        seen[ep.env] += 1
        assert sched.buffer[ep.choice.level_id].score == pytest.approx(want, rel=1e-6)
    scores = [e.score for e in sched.buffer.values()]
    assert len(set(np.round(scores, 6))) > 1  # not a constant
    env.close()


def tiny(tmp_path, kind, steps=128, **extra):
    overrides = {"run.total_timesteps": steps, "ppo.n_steps": 64, "ppo.batch_size": 32,
                 "ppo.n_epochs": 1, "eval_every_updates": 0, "levels": [str(LEVELS / "main" / "level_000")],
                 "env.max_steps": 20, "curriculum.kind": kind, **extra}
    return resolve_config("fast", None, overrides)


def test_short_ladder_run_logs_stage_and_resumes_the_curriculum(tmp_path):
    ladder = {"window": 2, "promote_above": 0.0, "demote_below": 0.0, "stages": [
        {"name": "a", "generator": EASY}, {"name": "b", "generator": EASY},
        {"name": "c", "generator": EASY}]}
    out = tmp_path / "run"
    train(tiny(tmp_path, "ladder", **{"curriculum.ladder": ladder}), out, progress=False)
    rows = (out / "metrics.csv").read_text().splitlines()
    header = rows[0].split(",")
    stage = [r.split(",")[header.index("cur_stage")] for r in rows[1:]]
    assert stage and all(s != "" for s in stage)
    state = json.loads((out / "curriculum_state.json").read_text())
    assert state["stage"] >= 1 and state["count"] > 0  # promote_above 0: it climbed
    # resume with a larger budget: the scheduler continues from its saved state
    train(tiny(tmp_path, "ladder", steps=256, **{"curriculum.ladder": ladder}), out,
          resume=True, progress=False)
    after = json.loads((out / "curriculum_state.json").read_text())
    assert after["count"] > state["count"] and after["stage"] >= state["stage"]
    assert after["history"][: len(state["history"])] == state["history"]


def test_plr_run_keeps_a_buffer(tmp_path):
    out = tmp_path / "plr"
    train(tiny(tmp_path, "plr", **{"curriculum.plr": {"buffer_size": 3, "generator": EASY}}),
          out, progress=False)
    state = json.loads((out / "curriculum_state.json").read_text())
    assert 1 <= len(state["buffer"]) <= 3
    assert all(e["score"] > 0 for e in state["buffer"].values())


def test_curriculum_settings_and_files_fail_loudly(tmp_path):
    assert len(CurriculumSettings(kind="ladder").ladder.stages) >= 3  # the shipped ladder
    bad = tmp_path / "ladder.yaml"
    bad.write_text("stages: [{name: a, generator: {walls: 1}}]\nwindw: 3\n")
    with pytest.raises(Exception, match="windw"):
        load_curriculum_file("ladder", bad)
    cli = [sys.executable, "-m", "passnav", "train", "--out", str(tmp_path / "x")]
    r = subprocess.run([*cli, "--curriculum", "ladderr"], capture_output=True, text=True)
    assert r.returncode == 2 and "ladderr" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([*cli, "--curriculum", "ladder", "--curriculum-config", str(bad)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "windw" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_a_custom_scheduler_from_the_example_trains_and_resumes(tmp_path):
    import importlib.util

    from helpers import ROOT

    spec = importlib.util.spec_from_file_location("custom", ROOT / "examples" / "custom_curriculum.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "custom"
    sched = mod.WideningShapes(ramp_episodes=10)
    train(tiny(tmp_path, "none", **{"curriculum.kind": "none"}), out, progress=False, scheduler=sched)
    saved = json.loads((out / "curriculum_state.json").read_text())["count"]
    assert sched.count > 2 and saved > 0
    again = mod.WideningShapes(ramp_episodes=10)  # a fresh object: its state comes from the run
    train(tiny(tmp_path, "none", steps=256), out, resume=True, progress=False, scheduler=again)
    assert again.count > saved
