"""Evaluation: metrics on policies with known outcomes, worker-count independence, bad input."""

from __future__ import annotations

import pytest
from helpers import EXAMPLES, LEVELS

from passnav.core.errors import PassnavError
from passnav.evaluation.evaluate import EvalRequest, evaluate, per_level_summary, summarize
from passnav.evaluation.policies import PolicySpec
from passnav.rl.episodes import Episode

ONE_WALL = str(EXAMPLES / "one_wall")


@pytest.mark.slow
def test_a_policy_that_always_collides_has_collision_rate_one():
    req = EvalRequest(PolicySpec(scripted="collide"), str(LEVELS / "main"), sets=2, episodes=3,
                      workers=1)
    summary, episodes = evaluate(req)
    assert summary["collision"] == {"mean": 1.0, "std": 0.0}
    assert summary["success"]["mean"] == 0.0 and summary["timeout"]["mean"] == 0.0
    assert all(e.collision and not e.success for e in episodes)


def test_flying_straight_through_a_centred_passage_always_succeeds():
    req = EvalRequest(PolicySpec(scripted="straight"), ONE_WALL, sets=2, episodes=2, workers=1)
    summary, episodes = evaluate(req)
    assert summary["success"]["mean"] == 1.0 and summary["collision"]["mean"] == 0.0
    assert summary["per_level"] == {"level_000": {"episodes": 4, "success": 1.0,
                                                 "failed_after_passages": {}}}
    assert summary["length"]["mean"] == pytest.approx(episodes[0].length)


def test_summary_is_mean_and_std_across_sets():
    eps = [Episode(i, "l", reward=float(i), length=10, success=i < 2, collision=i >= 2,
                   timeout=False) for i in range(4)]
    s = summarize(eps, sets=2)
    assert s["success"] == {"mean": 0.5, "std": 0.5}
    assert s["reward"]["mean"] == pytest.approx(1.5) and s["reward"]["std"] == pytest.approx(1.0)


def test_per_level_summary_groups_episodes_by_corridor_and_failing_wall():
    eps = [Episode(0, "/x/a", 0.0, 9, success=True, collision=False, timeout=False, passages=5),
           Episode(1, "/x/b", 0.0, 9, success=False, collision=True, timeout=False, passages=2),
           Episode(2, "/x/b", 0.0, 9, success=False, collision=False, timeout=True, passages=0),
           Episode(3, "/x/b", 0.0, 9, success=True, collision=False, timeout=False, passages=5),
           Episode(4, "/x/b", 0.0, 9, success=False, collision=True, timeout=False, passages=2)]
    got = per_level_summary(eps)
    assert got == {"a": {"episodes": 1, "success": 1.0, "failed_after_passages": {}},
                   "b": {"episodes": 4, "success": 0.25,
                         "failed_after_passages": {"0": 1, "2": 2}}}


@pytest.mark.slow
def test_results_do_not_depend_on_the_worker_count(monkeypatch):
    import passnav.evaluation.evaluate as evaluation

    monkeypatch.setattr(evaluation, "MIN_EPISODES_PER_WORKER", 1)  # really use 2 processes
    base = dict(spec=PolicySpec(scripted="random"), levels=str(LEVELS / "gen1"), sets=2,
                episodes=3, seed=11, stochastic=True)
    one, _ = evaluate(EvalRequest(workers=1, **base))
    two, _ = evaluate(EvalRequest(workers=2, **base))
    assert one == two
    assert 0 < one["length"]["mean"] < 101


def test_empty_or_missing_level_directory_is_refused(tmp_path):
    with pytest.raises(PassnavError, match="empty level set"):
        evaluate(EvalRequest(PolicySpec(scripted="straight"), str(tmp_path), workers=1))
    with pytest.raises(PassnavError, match="no such level"):
        evaluate(EvalRequest(PolicySpec(scripted="straight"), str(tmp_path / "x"), workers=1))


def test_a_policy_is_refused_for_an_env_with_another_stack_size():
    from helpers import ROOT

    from passnav.evaluation.evaluate import check_policy_matches

    shipped = str(ROOT / "policies" / "paper_s2024" / "policy.pt")
    assert check_policy_matches(shipped, {})["frame_stack"] == 3
    with pytest.raises(PassnavError, match="frame_stack=3"):
        check_policy_matches(shipped, {"frame_stack": 2})


def test_an_unknown_precision_is_refused(tmp_path):
    from helpers import ROOT, passnav

    from passnav.evaluation.policies import load_actor

    with pytest.raises(PassnavError, match="precision: expected float32 or float64"):
        load_actor(PolicySpec(checkpoint=str(ROOT / "policies/dagger_s2025/policy.pt"),
                              precision="float16"))
    r = passnav("eval", "--levels", ONE_WALL, "--sets", "1", "--episodes", "1",
                "--precision", "half")
    assert r.returncode == 2 and "--precision" in r.stderr and "'half'" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
