"""Schedulers: ladder promotion/demotion, PLR probabilities, state round trips."""

from __future__ import annotations

import numpy as np
import pytest

from passnav.curriculum.config import LadderConfig, PLRConfig
from passnav.curriculum.schedulers import (
    EpisodeResult,
    LadderScheduler,
    PLRScheduler,
    UniformScheduler,
    episode_score,
)
from passnav.levels.generator import GeneratorConfig, layout


def ladder(window=4):
    return LadderScheduler(LadderConfig(
        window=window, promote_above=0.75, demote_below=0.25,
        stages=[{"name": "easy", "generator": {"walls": 1, "lateral_offset": [0, 0]}},
                {"name": "mid", "generator": {"walls": 3}},
                {"name": "hard", "generator": {"walls": 5, "shape": "mixed"}, "noise": 0.1}]))


def play(s, outcomes):
    for ok in outcomes:
        choice = s.sample()
        s.update(choice.level_id, EpisodeResult(ok, 0.0, 10))


def test_ladder_promotes_and_demotes_on_full_windows():
    s = ladder()
    play(s, [True, True, True])
    assert s.stage == 0  # window not full yet
    play(s, [True])
    assert s.stage == 1 and not s.window  # 4/4 >= 0.75: promoted, window cleared
    play(s, [True, False, True, False])
    assert s.stage == 1  # 0.5: stay
    play(s, [False, False, False, False])
    assert s.stage == 0  # a full window at 0.0 < 0.25: demoted
    play(s, [True] * 4 + [True] * 4)
    assert s.stage == 2
    play(s, [True] * 8)
    assert s.stage == 2  # top stage
    assert s.sample().noise == 0.1 and s.sample().config.shape == "mixed"
    assert [h[1] for h in s.history] == [1, 0, 1, 2]


def test_ladder_ignores_results_from_an_earlier_stage():
    s = ladder(window=1)
    old = s.sample()
    play(s, [True])
    assert s.stage == 1
    s.update(old.level_id, EpisodeResult(False, 0, 1))
    assert s.stage == 1 and not s.window


def test_ladder_state_survives_a_round_trip(tmp_path):
    s = ladder()
    play(s, [True] * 4 + [True, False])
    s.save(tmp_path / "sched.json")
    t = ladder()
    t.load(tmp_path / "sched.json")
    assert t.state() == s.state()
    assert t.sample().level_id == s.sample().level_id


def test_ladder_config_errors():
    with pytest.raises(ValueError, match="walz"):
        LadderConfig(stages=[{"name": "a", "generator": {"walz": 1}}])
    with pytest.raises(ValueError, match="demote_below"):
        LadderConfig(stages=[{"name": "a"}], promote_above=0.2, demote_below=0.5)


def test_plr_probabilities_match_a_hand_computed_case():
    s = PLRScheduler(PLRConfig(buffer_size=3, replay_probability=0.0, temperature=0.5,
                               staleness_coef=0.2))
    for score in (0.3, 0.9, 0.6):  # three new levels: p0, p1, p2
        c = s.sample()
        s.update(c.level_id, EpisodeResult(True, 0, 10, score=score))
    # ranks by score: p1 -> 1, p2 -> 2, p0 -> 3; h = 1/rank, h^(1/beta) = h^2
    h = np.array([1 / 9, 1, 1 / 4])  # in buffer order p0, p1, p2
    p_score = h / h.sum()
    # sampled c = 3; last_sampled: p0 at 1, p1 at 2, p2 at 3 -> staleness 2, 1, 0
    p_stale = np.array([2, 1, 0]) / 3
    ids, p = s.probabilities()
    assert ids == ["p0", "p1", "p2"]
    np.testing.assert_allclose(p, 0.8 * p_score + 0.2 * p_stale)


def test_plr_replaces_the_lowest_weight_level_only_when_the_new_scores_higher():
    s = PLRScheduler(PLRConfig(buffer_size=2, replay_probability=0.0))
    for score in (0.5, 0.2, 0.1, 0.9):
        c = s.sample()
        s.update(c.level_id, EpisodeResult(False, 0, 5, score=score))
    assert set(s.buffer) == {"p0", "p3"}  # 0.1 did not enter; 0.9 replaced 0.2


def test_plr_replays_from_the_buffer_and_round_trips(tmp_path):
    s = PLRScheduler(PLRConfig(buffer_size=4, replay_probability=1.0, seed=3))
    first = s.sample()  # empty buffer: a new level even at replay probability 1
    s.update(first.level_id, EpisodeResult(True, 1, 5, score=0.4))
    assert s.sample().level_id == first.level_id
    s.save(tmp_path / "plr.json")
    t = PLRScheduler(PLRConfig(buffer_size=4, replay_probability=1.0, seed=3))
    t.load(tmp_path / "plr.json")
    assert t.state() == s.state()


def test_uniform_levels_are_fresh():
    # Generation speed is measured by benchmarks/level_generation.py, not asserted here.
    s = UniformScheduler(GeneratorConfig(shape="mixed", seed=9))
    a, b = s.sample(), s.sample()
    assert a.index != b.index
    assert layout(b.config, b.index).walls


def test_episode_score():
    assert episode_score(np.array([-1.0, 1.0, 2.0])) == pytest.approx(4 / 3)
    assert episode_score(np.array([-1.0, 1.0, 2.0]), "positive_gae") == pytest.approx(1.0)
