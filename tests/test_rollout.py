"""The rollout layer (passnav.envs.rollout): one function flies every single-env episode.

Its callers (evaluation, the teacher's flights, the video, DAgger's collection) are checked
bit for bit against their own tests (test_evaluate, test_env, test_dagger, test_seed_map);
here: the step budget, the lazy starts, the hooks, the beta-mixture and the video's count.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import EXAMPLES

from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.rollout import (
    BetaMixture,
    FrameRecorder,
    RolloutHook,
    Start,
    fly_episodes,
    privileged,
    seeded,
)
from passnav.evaluation.policies import PolicySpec
from passnav.rl.episodes import evaluate_policy
from passnav.teachers import ScriptedTeacher, fly_scripted

HAND = str(EXAMPLES / "hand_written")
ONE_WALL = str(EXAMPLES / "one_wall")


@pytest.fixture
def env():
    e = PassageNavEnv(level=HAND)
    yield e
    e.close()


def straight(obs, gen):
    return np.zeros(2, np.float32)


def test_a_step_budget_cuts_the_last_episode_and_reads_no_further_start(env):
    """The episode under way when the budget is spent comes back unfinished, and no start is
    read after it (a start may draw from a generator: DAgger's corridors)."""
    whole = fly_episodes(straight, env, seeded(2))
    read = []

    def starts():
        for k in range(10):
            read.append(k)
            yield Start(k, k)

    budget = whole[0].length + 3
    cut = fly_episodes(straight, env, starts(), step_budget=budget, record_observations=True)
    assert read == [0, 1]
    assert [e.finished for e in cut] == [True, False]
    assert [e.length for e in cut] == [whole[0].length, 3]
    assert cut[0].reward == whole[0].reward and cut[0].success == whole[0].success
    assert not (cut[1].success or cut[1].collision or cut[1].timeout)
    assert cut[1].observations.shape == (3, *env.observation_space.shape)
    assert cut[1].observations.dtype == env.observation_space.dtype


def test_hooks_see_every_reset_action_and_step_in_order(env):
    calls = []

    class Log(RolloutHook):
        def on_reset(self, env, obs, info):
            calls.append("reset")

        def on_action(self, env, obs, action):
            calls.append("action")
            assert action.shape == (2,) and action.dtype == np.float64

        def on_step(self, env, obs, reward, info):
            calls.append("step")

    eps = fly_episodes(lambda obs, gen: np.array([3.0, -3.0]), env, seeded(2, seed=4),
                       hooks=[Log()], record_actions=True)
    assert all(a == [1.0, -1.0] for e in eps for a in e.actions)  # clipped to the space
    expected = []
    for e in eps:
        expected += ["reset"] + ["action", "step"] * e.length
    assert calls == expected


def test_the_beta_mixture_labels_every_state_and_draws_after_each_label(env):
    """beta 1: the teacher flies every step; beta 0: the student does; in between, one
    ``rng.random()`` a step decides, and the label of every state is the teacher's."""
    teacher = ScriptedTeacher()
    for beta, share in ((1.0, 0.0), (0.0, 1.0)):
        mix = BetaMixture(privileged(teacher, env), straight, beta, np.random.default_rng(0))
        [ep] = fly_episodes(mix, env, [Start(0, 1)], record_actions=True)
        assert len(mix.labels) == ep.length and mix.student_steps == share * ep.length
        flown = np.array(ep.actions)
        if beta == 1.0:
            np.testing.assert_allclose(flown, np.stack(mix.labels), atol=1e-5)
        else:
            assert not flown.any()
    rng = np.random.default_rng(7)
    mix = BetaMixture(privileged(teacher, env), straight, 0.5, rng)
    [ep] = fly_episodes(mix, env, [Start(0, 1)])
    draws = np.random.default_rng(7).random(ep.length)
    assert mix.student_steps == int((draws >= 0.5).sum())


def test_evaluation_and_the_teachers_flight_are_rollouts(env):
    """evaluate_policy is fly_episodes on seeded starts; fly_scripted one privileged
    episode."""
    a = evaluate_policy(straight, env, [3, 5], seed=10, record_actions=True)
    b = fly_episodes(straight, env, [Start(3, 13), Start(5, 15)], record_actions=True)
    assert a == b
    flight = fly_scripted(env, seed=2, level=0)
    [ep] = fly_episodes(privileged(ScriptedTeacher({"closing_time": 0.5}), env), env,
                        [Start(0, 2, {"level": 0})])
    assert (flight.steps, flight.reward, flight.success) == (ep.length, ep.reward, ep.success)


def test_frames_are_one_per_reset_and_one_per_step():
    env = PassageNavEnv(level=ONE_WALL, render_mode="rgb_array")
    try:
        rec = FrameRecorder()
        eps = fly_episodes(straight, env, seeded(2), hooks=[rec])
    finally:
        env.close()
    assert len(rec.frames) == sum(e.length + 1 for e in eps)
    assert rec.frames[0].ndim == 3 and rec.frames[0].shape[2] == 3


@pytest.mark.slow
def test_the_video_reports_each_episodes_actions_flown(tmp_path):
    """``steps`` is each episode's own count of actions (the evaluation's length), not the
    frames recorded so far (which held every earlier episode and each reset frame)."""
    from passnav.evaluation.video import record_video

    rec = record_video(PolicySpec(scripted="straight"), ONE_WALL, {}, tmp_path / "v.gif",
                       episodes=2, seed=3)
    env = PassageNavEnv(level=ONE_WALL)
    try:
        lengths = [e.length for e in evaluate_policy(straight, env, 2, seed=3)]
    finally:
        env.close()
    assert [e["steps"] for e in rec["episodes"]] == lengths
    assert rec["frames"] == sum(n + 1 for n in lengths)
