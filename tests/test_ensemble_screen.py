"""experiments/ensemble/evaluate_ensemble.py: the action-averaging screen of docs/results.md."""

from __future__ import annotations

import json

import pytest
from helpers import ROOT, load_script

from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec

PILOT = str(ROOT / "policies" / "plr_reward1_s2024" / "policy.pt")
OTHER = str(ROOT / "policies" / "fast_tuned_s2024" / "policy.pt")  # also 3 stacked frames


@pytest.fixture(scope="module")
def screen():
    return load_script("evaluate_ensemble", "experiments/ensemble")


def test_one_pilot_and_copies_of_it_fly_as_passnav_eval(screen):
    levels = str(ROOT / "levels" / "main")
    summary, _ = evaluate(EvalRequest(PolicySpec(checkpoint=PILOT), levels, sets=1, episodes=4,
                                      seed=7, workers=1, env={"max_steps": None}))
    want = summary["per_set"][0]
    for pilots in ([PILOT], [PILOT, PILOT]):
        got = screen.evaluate_ensemble(pilots, levels, episodes=4, seed=7)
        assert {k: got[k] for k in want} == pytest.approx(want)
        assert got["per_level"] == summary["per_level"]


def test_the_mean_action_is_the_mean_of_the_pilots(screen):
    import numpy as np

    # the pilots see 3 gray 50 x 50 frames side by side: (1, 50, 150)
    obs = np.random.default_rng(0).uniform(0, 1, (1, 50, 150)).astype(np.float32)
    a, b = (screen.load_actor(PolicySpec(checkpoint=p)) for p in (PILOT, OTHER))
    both = screen.ensemble_actor([PILOT, OTHER])
    assert both(obs, None) == pytest.approx((a(obs, None) + b(obs, None)) / 2, abs=1e-6)


def test_cli_writes_the_figures(screen, tmp_path, capsys):
    out = tmp_path / "e.json"
    screen.main(["--policy", PILOT, "--levels", str(ROOT / "levels" / "gen2"), "--episodes", "2",
                 "--out", str(out)])
    data = json.loads(out.read_text())
    assert data["meta"]["policies"] == [PILOT] and len(data["results"]) == 1
    assert data["results"][0]["episodes"] == 2 and "success" in capsys.readouterr().out


def test_the_committed_summary_is_rebuilt_from_the_committed_evaluations():
    report = load_script("report", "experiments/ensemble")
    committed = json.loads((report.DATA / "summary.json").read_text())
    assert report.table() == committed["rows"]
    finals = [r for r in committed["rows"] if r["kind"] == "final"]
    assert len(finals) >= 3  # the recipe's seeds alone, each flown on the same episodes
    assert all(r["members"] == 4 for r in committed["rows"] if r["kind"] == "own checkpoints")


def test_merged_per_level_weights_by_episodes():
    report = load_script("report", "experiments/ensemble")
    a = {"x": {"episodes": 1, "success": 1.0}}
    b = {"x": {"episodes": 3, "success": 0.0}, "y": {"episodes": 2, "success": 0.5}}
    got = report._merged(a, b)
    assert got == {"x": {"episodes": 4, "success": 0.25}, "y": {"episodes": 2, "success": 0.5}}
