"""Ensembles: ``passnav eval --policy A --policy B`` (PolicySpec.members) flies the mean of the
pilots' actions, and the committed ensemble screen of docs/history.md follows from its files;
``passnav eval --teacher`` flies the scripted teacher."""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import ROOT, passnav
from typer.testing import CliRunner

from passnav.cli import app
from passnav.core.errors import PassnavError
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec, load_actor

PILOT = str(ROOT / "policies" / "plr_reward1_s2024" / "policy.pt")
OTHER = str(ROOT / "policies" / "fast_tuned_s2024" / "policy.pt")  # also 3 stacked frames
#: How a report run from the checkout names them (relative: no path of this machine)
SHOWN = ["policies/plr_reward1_s2024/policy.pt", "policies/fast_tuned_s2024/policy.pt"]


def test_one_pilot_and_copies_of_it_fly_as_the_pilot_alone(monkeypatch):
    monkeypatch.chdir(ROOT)
    levels = str(ROOT / "levels" / "main")
    env = {"max_steps": None}
    alone, _ = evaluate(EvalRequest(PolicySpec(checkpoint=PILOT), levels, sets=1, episodes=2,
                                    seed=7, workers=1, env=env))
    copies, _ = evaluate(EvalRequest(PolicySpec(checkpoint=PILOT, members=(PILOT,)), levels,
                                     sets=1, episodes=2, seed=7, workers=1, env=env))
    assert copies["per_set"][0] == pytest.approx(alone["per_set"][0])
    assert copies["per_level"] == alone["per_level"]
    assert copies["policy"] == f"{SHOWN[0]} + {SHOWN[0]}"


def test_the_mean_action_is_the_mean_of_the_pilots():
    # the pilots see 3 gray 50 x 50 frames side by side: (1, 50, 150)
    obs = np.random.default_rng(0).uniform(0, 1, (1, 50, 150)).astype(np.float32)
    a, b = (load_actor(PolicySpec(checkpoint=p)) for p in (PILOT, OTHER))
    both = load_actor(PolicySpec(checkpoint=PILOT, members=(OTHER,)))
    assert both(obs, None) == pytest.approx((a(obs, None) + b(obs, None)) / 2, abs=1e-6)
    with pytest.raises(PassnavError, match="no stochastic policy"):
        both(obs, np.random.default_rng(0))


def test_passnav_eval_takes_an_ensemble_and_writes_its_pilots(tmp_path):
    out = tmp_path / "e"
    r = passnav("eval", "--policy", PILOT, "--policy", OTHER, "--levels",
                ROOT / "levels" / "gen2", "--sets", "1", "--episodes", "2", "--workers", "1",
                "--out", out)
    assert r.returncode == 0, r.stderr
    data = json.loads((tmp_path / "e.json").read_text())
    assert data["meta"]["policies"] == SHOWN
    assert data["results"][0]["episodes_per_set"] == 2
    r = CliRunner().invoke(app, ["eval", "--policy", PILOT, "--policy", OTHER, "--stochastic",
                                 "--levels", str(ROOT / "levels" / "gen2")])
    assert r.exit_code == 2 and "ensemble" in r.output


def test_the_committed_summary_holds_the_screen_s_pilots():
    """The table itself is rebuilt byte for byte by `passnav report
    experiments/ensemble/report.yaml` (tests/test_study_reports.py)."""
    table = json.loads((ROOT / "docs/data/ensemble/summary.json").read_text())["seeds"]
    finals = [r for r in table if r["name"] == "final, alone"]
    assert len(finals) >= 3  # the recipe's seeds alone, each flown on the same episodes
    assert all("heldout_300_success" in r for r in finals)  # episodes 0-299 of each
    own = [r for r in table if r["name"].startswith("own ")]
    assert {r["seed"] for r in own} == {2025, 2026, 2027}
    three = next(r for r in table if r["name"] == "s2024+s2025+s2026")
    assert three["heldout_300_success"] > max(r["heldout_300_success"] for r in finals[:3])


def test_merged_per_level_weights_by_episodes():
    from passnav.storage.run_record import merge_per_level

    a = {"x": {"episodes": 1, "success": 1.0, "failed_after_passages": {}}}
    b = {"x": {"episodes": 3, "success": 0.0, "failed_after_passages": {"2": 3}},
         "y": {"episodes": 2, "success": 0.5, "failed_after_passages": {"0": 1}}}
    got = merge_per_level([a, b])
    assert got == {"x": {"episodes": 4, "success": 0.25, "failed_after_passages": {"2": 3}},
                   "y": {"episodes": 2, "success": 0.5, "failed_after_passages": {"0": 1}}}


def test_passnav_eval_flies_the_teacher_alone(tmp_path):
    """--teacher: the dagger_pilot preset's scripted teacher, from the simulator's state."""
    r = passnav("eval", "--teacher", "--levels", ROOT / "levels" / "gen2", "--sets", "1",
                "--episodes", "2", "--workers", "1", "--out", tmp_path / "t")
    assert r.returncode == 0, r.stderr
    data = json.loads((tmp_path / "t.json").read_text())
    assert data["meta"]["policy"] == "scripted:teacher"
    assert data["meta"]["teacher"]["lookahead"] == "blend"
    assert data["results"][0]["success"]["mean"] == 1.0
    r = CliRunner().invoke(app, ["eval", "--teacher", "--policy", PILOT, "--levels",
                                 str(ROOT / "levels" / "gen2")])
    assert r.exit_code == 2 and "--teacher flies alone" in r.output
