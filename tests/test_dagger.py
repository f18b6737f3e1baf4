"""DAgger (``passnav train --algo dagger``): it learns, it resumes exactly, its dataset stays
under its cap, and ``--init`` starts PPO from a student and changes only what it says."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch
from helpers import LEVELS, mirrored_set, passnav

from passnav.algorithms.dagger.checkpoint import load_rounds, save_round
from passnav.algorithms.dagger.learner import AggregateDataset
from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.rl.checkpoint import load_checkpoint, load_policy
from passnav.teachers import ScriptedTeacher, TeacherConfig, fly_scripted
from passnav.training.config import ConfigError, resolve_config
from passnav.training.curves import read_metrics
from passnav.training.train import train

SEED = 700


def dagger_config(levels, steps, **extra):
    """DAgger on the two mirrored corridors (curriculum none: it flies `levels`)."""
    return resolve_config("paper", overrides={
        "algo": "dagger", "levels": [str(levels)], "run.total_timesteps": steps,
        "run.seed": 3, "run.torch_threads": 1, "dagger.steps_per_round": 400,
        "dagger.batch_size": 64, "dagger.epochs": 6, "dagger.learning_rate": 1e-3,
        "dagger.val_levels": 2, **extra})


@pytest.fixture(scope="module")
def mirrored(tmp_path_factory):
    return mirrored_set(tmp_path_factory.mktemp("mirrored"))


#: Round 1 is not validated, round 2 (the last) is.
EVERY2 = {"dagger.val_every": 2}


@pytest.fixture(scope="module")
def whole(mirrored, tmp_path_factory):
    """An uninterrupted 2-round run, the reference of the resume tests."""
    return train(dagger_config(mirrored, 800, **EVERY2), tmp_path_factory.mktemp("w") / "whole",
                 progress=False)


@pytest.fixture(scope="module")
def student(mirrored, tmp_path_factory):
    """A 1-round DAgger student, the start of the --init tests."""
    return train(dagger_config(mirrored, 400), tmp_path_factory.mktemp("s") / "student",
                 progress=False)


@pytest.mark.slow
def test_dagger_learns_what_no_constant_action_flies(mirrored, tmp_path):
    env = PassageNavEnv(level=mirrored)
    teacher = ScriptedTeacher()
    for level in (0, 1):  # the default (soft) teacher flies both, from several starts
        assert all(fly_scripted(env, SEED + k, level, teacher).success for k in range(5))
    for a in (-0.3, 0.0, 0.3):  # a constant action fails one side
        per = [np.mean([fly_scripted(env, SEED + k, lv, lambda e, a=a: np.array([a, 0.0])).success
                        for k in range(5)]) for lv in (0, 1)]
        assert min(per) == 0.0, a
    env.close()
    result = train(dagger_config(mirrored, 2400), tmp_path / "run", progress=False)
    assert result.updates == 6 and result.global_step == 2400
    summary, _ = evaluate(EvalRequest(PolicySpec(checkpoint=str(result.final_checkpoint)),
                                      str(mirrored), sets=1, episodes=20, seed=SEED, workers=1))
    assert summary["success"]["mean"] >= 0.9, summary["success"]
    per_level = summary["per_level"]
    assert min(v["success"] for v in per_level.values()) >= 0.8, per_level
    rows = (tmp_path / "run" / "metrics.csv").read_text().splitlines()
    assert len(rows) == 7 and rows[0].startswith("update,global_step,beta")
    assert (tmp_path / "run" / "training_curves.png").stat().st_size > 0


def test_resume_gives_the_same_dataset_and_weights(mirrored, whole, tmp_path):
    train(dagger_config(mirrored, 400, **EVERY2), tmp_path / "split", progress=False)
    resumed = train(dagger_config(mirrored, 800, **EVERY2), tmp_path / "split", resume=True,
                    progress=False)
    assert resumed.updates == whole.updates == 2
    a, b = (load_checkpoint(r.final_checkpoint)["model"] for r in (whole, resumed))
    assert all(torch.equal(a[k], b[k]) for k in a)
    da, db = (_aggregate(run, 2) for run in (whole.out_dir, tmp_path / "split"))
    assert np.array_equal(da[0], db[0]) and np.array_equal(da[1], db[1])
    assert len(da[1]) == 800
    assert ((whole.out_dir / "metrics.csv").read_text()
            .count("\n") == (tmp_path / "split" / "metrics.csv").read_text().count("\n") == 3)


def _aggregate(run, rounds, cap_mb=2048.0):
    with np.load(run / "checkpoints" / "dataset" / "round_0001.npz") as first:
        data = AggregateDataset(first["obs"].shape[1:], cap_mb)
    assert not load_rounds(data, run / "checkpoints" / "dataset", rounds)
    return data.arrays()


def test_a_kill_between_a_rounds_samples_and_its_checkpoint_collects_it_once(
        mirrored, whole, tmp_path, monkeypatch):
    """Round 2's samples are on disk, its last.pt is not: resume discards them, collects
    round 2 again, and ends where an uninterrupted run ends."""
    import passnav.algorithms.dagger.checkpoint as runner

    every2 = EVERY2
    real = runner.write_checkpoint

    def killed(ckpt, path):
        if path.name == "last.pt" and ckpt["update"] == 2:
            raise KeyboardInterrupt
        return real(ckpt, path)

    monkeypatch.setattr(runner, "write_checkpoint", killed)
    with pytest.raises(KeyboardInterrupt):
        train(dagger_config(mirrored, 800, **every2), tmp_path / "killed", progress=False)
    monkeypatch.undo()
    rounds = tmp_path / "killed" / "checkpoints" / "dataset"
    assert sorted(p.name for p in rounds.iterdir()) == ["round_0001.npz", "round_0002.npz"]
    resumed = train(dagger_config(mirrored, 800, **every2), tmp_path / "killed", resume=True,
                    progress=False)
    a, b = (load_checkpoint(r.final_checkpoint)["model"] for r in (whole, resumed))
    assert all(torch.equal(a[k], b[k]) for k in a)
    da, db = (_aggregate(run, 2) for run in (whole.out_dir, tmp_path / "killed"))
    assert np.array_equal(da[0], db[0]) and len(db[1]) == 800
    rows = read_metrics(tmp_path / "killed" / "metrics.csv")
    assert len(rows) == 2 and math.isnan(rows[0]["eval_success_rate"])
    assert not math.isnan(rows[1]["eval_success_rate"])
    assert load_checkpoint(tmp_path / "killed" / "checkpoints" / "best.pt")["update"] == 2


def test_rounds_replay_into_the_same_fifo_after_it_wraps(tmp_path):
    shape = (1, 50, 150)
    live = AggregateDataset(shape, 0.1)  # 13 samples
    for k in range(1, 5):  # 4 rounds of 5: the FIFO wraps in round 3
        obs = np.full((5, *shape), k, np.uint8)
        labels = np.stack([np.arange(5) + 10 * k, -np.arange(5)], 1)
        live.add(obs, labels)
        save_round(tmp_path, k, obs, labels)
    save_round(tmp_path, 5, obs, labels)  # a round past the checkpoint
    replayed = AggregateDataset(shape, 0.1)
    stale = load_rounds(replayed, tmp_path, 4)
    assert [p.name for p in stale] == ["round_0005.npz"]
    assert (replayed.size, replayed.head, replayed.seen) == (live.size, live.head, live.seen) \
        == (13, 7, 20)
    for x, y in zip(replayed.arrays(), live.arrays(), strict=True):
        assert np.array_equal(x, y)
    with pytest.raises(FileNotFoundError, match="round"):
        load_rounds(AggregateDataset(shape, 0.1), tmp_path, 6)


def test_collection_is_dagger_not_behaviour_cloning(mirrored):
    """The student flies a 1 - beta share of the steps, and every stored label is what the
    teacher said at that state, never the action the drone executed."""
    from passnav.algorithms.dagger.collect import beta_at, collect_round
    from passnav.rl.networks import actor_critic_for

    cfg = dagger_config(mirrored, 2400, **{"dagger.beta_start": 0.5, "dagger.beta_decay": 0.5,
                                           "dagger.steps_per_round": 400})
    env = PassageNavEnv(level=mirrored, config=cfg.env.model_dump(mode="json"))
    said, flown = [], []
    inner = ScriptedTeacher(cfg.dagger.teacher)

    def teacher(e):
        said.append(inner(e))
        return said[-1]

    step = env.step

    def recording_step(action):
        flown.append(np.asarray(action, np.float32))
        return step(action)

    env.step = recording_step
    policy = actor_critic_for(env.observation_space.shape, 0.0)
    dirs = sorted(p for p in mirrored.iterdir() if p.is_dir())
    for k in (0, 1):
        said.clear(), flown.clear()
        stats, obs, labels, _ = collect_round(env, policy, teacher, dirs, cfg, k)
        beta = beta_at(cfg, k)
        assert stats["beta"] == beta and abs(stats["student_share"] - (1 - beta)) < 0.08
        assert np.array_equal(labels, np.stack(said))
        executed = np.stack(flown)
        student = ~np.all(np.isclose(executed, labels, atol=1e-6), axis=1)
        assert abs(student.mean() - stats["student_share"]) < 0.02  # students' steps differ
        assert obs.shape == (400, *env.observation_space.shape) and obs.dtype == np.uint8
    env.close()


def test_the_dataset_cap_holds_and_keeps_the_newest():
    shape = (1, 50, 150)
    cap_mb = 0.1  # 104,857 bytes: 13 samples of 7,508 bytes
    data = AggregateDataset(shape, cap_mb)
    assert data.capacity == 13
    for step in range(40):
        data.add(np.full((1, *shape), step % 256, np.uint8), [[step, -step]])
        assert data.nbytes <= cap_mb * 2**20
    obs, labels = data.arrays()
    assert data.size == 13 and data.seen == 40
    assert sorted(labels[:, 0].tolist()) == list(range(27, 40))  # FIFO: the 13 newest
    assert all(int(o[0, 0, 0]) == int(y) for o, y in zip(obs, labels[:, 0], strict=True))
    with pytest.raises(ValueError, match="uint8"):
        data.add(np.zeros((1, *shape), np.float32), [[0, 0]])


def test_init_loads_a_student_and_changes_only_what_it_says(mirrored, student, tmp_path):
    ppo_overrides = {"levels": [str(mirrored)], "run.init": str(student.final_checkpoint),
                     "ppo.n_steps": 128, "ppo.batch_size": 64, "ppo.n_epochs": 2,
                     "run.total_timesteps": 128, "ppo.critic_warmup_updates": 1,
                     "ppo.log_std_init": -1.5, "run.torch_threads": 1,
                     "eval_every_updates": 0, "env.obs_dtype": "uint8"}
    tuned = train(resolve_config("fast", overrides=ppo_overrides), tmp_path / "tuned",
                  progress=False)
    before = load_policy(student.final_checkpoint).state_dict()
    after = load_policy(tuned.final_checkpoint).state_dict()
    for key in before:
        if key.startswith("critic."):  # the warm-up moves the critic's head only
            continue
        if key == "log_std":  # reset to ppo.log_std_init
            assert torch.allclose(after[key], torch.full((2,), -1.5))
        else:
            assert torch.equal(before[key], after[key]), key
    assert any(not torch.equal(before[k], after[k]) for k in before if k.startswith("critic."))
    # without the warm-up, the first update moves the actor
    moved = train(resolve_config("fast", overrides={**ppo_overrides,
                                                    "ppo.critic_warmup_updates": 0}),
                  tmp_path / "moved", progress=False)
    moved_sd = load_policy(moved.final_checkpoint).state_dict()
    assert not torch.equal(before["actor_mean.4.weight"], moved_sd["actor_mean.4.weight"])


def test_init_defaults_to_fine_tuning_and_loads_into_a_separate_critic(mirrored, student,
                                                                       tmp_path):
    """--init alone is the finetune preset (small std, critic warm-up, anchor); a run with a
    separate critic starts both CNNs from the student's, and the anchor's weight and loss are
    in metrics.csv."""
    from passnav.training.config import resolve_run

    cfg = resolve_run(None, None, {"run.init": "student.pt"})
    assert cfg.algo == "ppo" and cfg.curriculum.kind == "random"
    assert (cfg.ppo.log_std_init, cfg.ppo.critic_warmup_updates, cfg.ppo.anchor_coef) == \
        (-1.5, 2, 1.0)
    assert resolve_run(None, None, {"run.init": "s.pt", "levels": ["x"]}).curriculum.kind == "none"
    tuned = train(resolve_run(None, None, {
        "run.init": str(student.final_checkpoint), "levels": [str(mirrored)],
        "ppo.separate_critic": True, "ppo.n_steps": 128, "ppo.batch_size": 64,
        "ppo.n_epochs": 1, "run.total_timesteps": 384, "ppo.critic_warmup_updates": 1,
        "ppo.anchor_decay_updates": 4}), tmp_path / "tuned", progress=False)
    before = load_policy(student.final_checkpoint).state_dict()
    first = load_checkpoint(tuned.final_checkpoint)["model"]
    assert all(k in first for k in before)
    rows = read_metrics(tmp_path / "tuned" / "metrics.csv")
    assert [r["anchor_weight"] for r in rows] == [1.0, 1.0, 0.75]  # warm-up, then decay
    assert math.isnan(rows[0]["anchor_loss"]) and rows[1]["anchor_loss"] >= 0


def test_bad_dagger_settings_fail_in_one_line(tmp_path):
    with pytest.raises(ConfigError, match="run.init: a DAgger run"):
        resolve_config("paper", overrides={"algo": "dagger", "run.init": "x.pt"})
    with pytest.raises(ConfigError, match="curriculum.kind 'plr'"):
        resolve_config("paper", overrides={"algo": "dagger", "curriculum.kind": "plr"})
    with pytest.raises(ConfigError, match="dagger.teacher.closing_time"):
        resolve_config("paper", overrides={"algo": "dagger", "dagger.teacher.closing_time": 0})
    r = passnav("train", "--algo", "ppo", "--out", tmp_path / "r", "--init", tmp_path / "no.pt",
                "--steps", "64")
    assert r.returncode == 2 and "no.pt" in r.stderr and "Traceback" not in r.stderr


def test_teacher_settings_steer_as_documented():
    cfg = TeacherConfig()
    assert cfg.closing_time == 1.5 and cfg.lookahead == "next"
    env = PassageNavEnv(level=LEVELS / "main", drone={"model": "sphere"})
    env.reset(seed=1)
    soft, hard = ScriptedTeacher(), ScriptedTeacher({"closing_time": 0.5})
    err = env.unwrapped.level.walls[0].passage.y - env.unwrapped.drone_position[1]
    assert soft(env)[0] == pytest.approx(np.clip(err / (0.6 * 1.5), -1, 1))
    assert hard(env)[0] == pytest.approx(np.clip(err / (0.6 * 0.5), -1, 1))
    # blend: just past wall 1 the target is still its passage, 1 m past the slab the next one
    blend = ScriptedTeacher({"lookahead": "blend", "blend_distance": 1.0})
    u = env.unwrapped
    w0, w1 = u.level.walls[:2]
    clear = w0.x + w0.thickness / 2 + u.config.drone.radius
    u._passed = 1
    for x, want in ((w0.x + 0.01, w0.passage), (clear + 1.0, w1.passage)):
        u.world.reset_drone(np.array([x, 0.0, 2.0]), np.array([0.4, 0.0, 0.0]))
        assert blend.target(env) == pytest.approx([want.y, want.z])
    u.world.reset_drone(np.array([clear + 0.5, 0.0, 2.0]), np.array([0.4, 0.0, 0.0]))
    mid = [(w0.passage.y + w1.passage.y) / 2, (w0.passage.z + w1.passage.z) / 2]
    assert blend.target(env) == pytest.approx(mid)
    assert ScriptedTeacher().target(env) == pytest.approx([w1.passage.y, w1.passage.z])
    env.close()


def test_the_angle_gain_steers_by_the_bearing_far_away_and_by_the_offset_near(mirrored):
    env = PassageNavEnv(level=mirrored, config={"randomize_start": False})
    env.reset(seed=1, options={"level": 0})
    u = env.unwrapped
    w = u.level.walls[0]
    law = ScriptedTeacher({"angle_gain": 2.0})
    entry = w.x - w.thickness / 2
    for ahead in (4.0, 2.5):  # far: c * u * tan(bearing) / v_max, whatever the distance
        u.world.reset_drone(np.array([entry - ahead, 0.0, w.passage.z]),
                            np.array([0.4, 0.0, 0.0]))
        tan = (w.passage.y - 0.0) / ahead
        assert law(env)[0] == pytest.approx(np.clip(2.0 * 0.4 * tan / 0.6, -1, 1))
    u.world.reset_drone(np.array([entry - 0.5, 0.0, w.passage.z]), np.array([0.4, 0.0, 0.0]))
    assert law(env)[0] == pytest.approx(ScriptedTeacher()(env)[0])  # near: the offset law
    # and it flies both mirrored corridors, as the offset law does
    assert all(fly_scripted(env, SEED + k, lv, law).success for lv in (0, 1) for k in range(3))
    env.close()


def test_eval_wind_and_tilt_reach_the_env_and_bad_values_fail_in_one_line(tmp_path):
    from passnav.cli import disturbance_overrides
    from passnav.cli.common import body_pilot
    from passnav.evaluation.evaluate import check_policy_matches

    assert disturbance_overrides(0.0, 0.0) == {}
    env = check_policy_matches(str(body_pilot("sphere")), disturbance_overrides(1.0, 0.1))
    assert env["disturbances"]["wind_accel"] == 1.0
    assert env["disturbances"]["camera_tilt_gain"] == 0.1
    # one wind model replaces the other the policy's env may have had
    assert disturbance_overrides(1.0, 0.1) == {"disturbances": {"wind_accel": 1.0,
                                                                "gust_speed": 0.0,
                                                                "camera_tilt_gain": 0.1}}
    r = passnav("eval", "--levels", LEVELS / "main", "--sets", "1", "--episodes", "1",
                "--wind", "-1")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().splitlines()[-1] == "error: --wind must be >= 0, got -1.0"
    r = passnav("eval", "--levels", LEVELS / "main", "--sets", "1", "--episodes", "1",
                "--workers", "1", "--wind", "1.0", "--tilt", "0.1", "--drone", "sphere",
                "--out", tmp_path / "ev")
    assert r.returncode == 0, r.stderr[-800:]
    meta = __import__("json").loads((tmp_path / "ev.json").read_text())["meta"]
    assert meta["wind"] == 1.0 and meta["tilt"] == 0.1


def test_the_difficulty_mixture_draws_the_hard_corridors_four_times_as_often():
    from passnav.algorithms.dagger.corridors import corridor_weights
    from passnav.levels.generator import GeneratorConfig, layout

    easy = GeneratorConfig(walls=2, spacing=(6.0, 6.0), passage_size=(2.4, 2.4), seed=5)
    mid = GeneratorConfig(walls=5, spacing=(4.5, 4.5), passage_size=(1.7, 1.7), seed=5)
    hard = GeneratorConfig(walls=8, spacing=(3.0, 3.0), passage_size=(1.0, 1.0), seed=5)
    levels = [layout(cfg, 0, name=name) for name, cfg in
              (("easy", easy), ("mid", mid), ("hard", hard))]
    assert corridor_weights(levels, "uniform") is None
    w = corridor_weights(levels, "difficulty")
    assert w == pytest.approx(np.array([1.0, 2.5, 4.0]) / 7.5)


def test_the_bearing_mixture_weighs_each_large_turn_three_times_a_corridor():
    """dagger.mixture bearing: 1 + 3k, k the passage-to-passage bearings >= 25 degrees; the
    bearing is atan(shift / distance from the exit face to the next passage's centre)."""
    from passnav.algorithms.dagger.corridors import corridor_weights
    from passnav.levels.generator import GeneratorConfig, layout

    straight = layout(GeneratorConfig(walls=3, lateral_offset=(0.0, 0.0),
                                      vertical_offset=(0.0, 0.0), seed=7), 0, name="straight")
    assert straight.bearings() == [0.0, 0.0]
    # three walls 4 m apart, 0.3 m thick: 3.85 m from an exit face to the next centre
    turning = layout(GeneratorConfig(walls=3, lateral_offset=(-1.5, 1.5),
                                     max_lateral_shift=None, max_vertical_shift=None, seed=9),
                     0, name="turning")
    ys = [w.passage.y for w in turning.walls]
    zs = [w.passage.z for w in turning.walls]
    expect = [math.degrees(math.atan2(math.hypot(ys[i + 1] - ys[i], zs[i + 1] - zs[i]), 3.85))
              for i in range(2)]
    assert turning.bearings() == pytest.approx(expect)
    k = sum(b >= 25.0 for b in expect)
    assert k == 2  # seed 9's two turns: 28.7 and 38.2 degrees
    single = layout(GeneratorConfig(walls=1, seed=7), 0, name="single")
    assert single.bearings() == []
    w = corridor_weights([straight, turning, single], "bearing")
    assert w == pytest.approx(np.array([1.0, 1.0 + 3 * k, 1.0]) / (3.0 + 3 * k))


def test_lazy_corridors_are_prepared_when_drawn_and_resume_the_same(tmp_path):
    """dagger.lazy_corridors: only drawn corridors are written and checked (recorded in
    teacher_check.json), and a run resumed after round 1 ends with the same weights and the
    same verdicts as an uninterrupted one."""
    def cfg(steps):
        return resolve_config("dagger_pilot", overrides={
            "run.total_timesteps": steps, "run.seed": 5, "dagger.steps_per_round": 100,
            "dagger.batch_size": 32, "dagger.max_updates_per_round": 2,
            "dagger.train_levels": 50, "dagger.val_levels": 1, "dagger.lazy_corridors": True,
            "curriculum.random.walls": 1})

    whole = train(cfg(200), tmp_path / "whole", progress=False)
    written = sorted(p.name for p in (tmp_path / "whole" / "levels" / "train").iterdir())
    check = json.loads((tmp_path / "whole" / "teacher_check.json").read_text())
    assert 0 < len(written) < 50 and check["flown"] == len(written) and check["lazy"]
    assert sorted(f"train_{int(i):05d}" for i in check["verdicts"]) == written
    train(cfg(100), tmp_path / "split", progress=False)
    resumed = train(cfg(200), tmp_path / "split", resume=True, progress=False)
    a, b = (load_checkpoint(r.final_checkpoint)["model"] for r in (whole, resumed))
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert json.loads((tmp_path / "split" / "teacher_check.json").read_text()) == check


def test_each_state_gets_its_transitions_bearing_read_at_the_previous_exit():
    """state_bearings: a state's bearing is its transition's, read where that transition
    began (the start, then the first position beyond each slab's exit face), NaN once past
    the last wall's exit; the same angle passnav analyze bearings reads."""
    from passnav.algorithms.dagger.collect import state_bearings
    from passnav.levels.generator import GeneratorConfig, layout
    from passnav.levels.model import bearing_from

    level = layout(GeneratorConfig(walls=2, spacing=(4.0, 4.0), max_lateral_shift=None,
                                   seed=9), 0, name="two")
    w1, w2 = level.walls
    xs = np.arange(0.0, w2.x + 2.0, 0.2)
    positions = np.stack([xs, np.full_like(xs, 0.3), np.full_like(xs, 1.9)], axis=1)
    got = state_bearings(positions, level.walls, len(xs) - 1)
    second = int(np.nonzero(xs >= w1.x + w1.thickness / 2)[0][0])
    end = int(np.nonzero(xs >= w2.x + w2.thickness / 2)[0][0])
    assert got[:second] == pytest.approx(bearing_from(positions[0], w1)[1])
    assert got[second:end] == pytest.approx(bearing_from(positions[second], w2)[1])
    assert np.isnan(got[end:]).all() and len(got) == len(xs) - 1
    # a flight that never left wall 1's slab: every state in the first transition
    short = state_bearings(positions[:second], level.walls, second - 1)
    assert short == pytest.approx(np.full(second - 1, bearing_from(positions[0], w1)[1]))


def test_the_focus_fit_steps_on_the_large_bearing_states_and_resumes_the_same(mirrored, whole,
                                                                             tmp_path):
    """dagger.focus_updates: each round's samples keep their bearings (round files too), the
    fit takes focus_updates more steps on the states at or above focus_bearing (0 here: every
    state before the last exit), and a resumed run ends with the same weights."""
    focus = {**EVERY2, "dagger.focus_updates": 5, "dagger.focus_bearing": 0.0}
    focused = train(dagger_config(mirrored, 800, **focus), tmp_path / "whole", progress=False)
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    assert [int(float(r["focus_steps"])) for r in rows] == [5, 5]
    with np.load(tmp_path / "whole" / "checkpoints" / "dataset" / "round_0001.npz") as r1:
        b = r1["bearings"]
        assert b.shape == (400,) and np.isfinite(b).mean() > 0.8 and np.nanmax(b) < 60
    a, p = (load_checkpoint(r.final_checkpoint)["model"] for r in (focused, whole))
    assert not all(torch.equal(a[k], p[k]) for k in a)  # the focus steps moved the actor
    train(dagger_config(mirrored, 400, **focus), tmp_path / "split", progress=False)
    resumed = train(dagger_config(mirrored, 800, **focus), tmp_path / "split", resume=True,
                    progress=False)
    c = load_checkpoint(resumed.final_checkpoint)["model"]
    assert all(torch.equal(a[k], c[k]) for k in a)
