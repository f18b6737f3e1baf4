"""The committed evaluation figures are reproduced by re-running part of them.

`docs/results.md` quotes deterministic evaluations of the shipped policies. An evaluation is
deterministic by seed (episode k uses seed + k), so the first set of 100 episodes of each
committed JSON must come out identical when evaluated again, on any number of workers. One
100-episode set of the shortest-episode corridor set per shipped policy keeps this cheap.
"""

from __future__ import annotations

import json

import pytest
from helpers import ROOT

from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec

pytestmark = pytest.mark.slow  # ~15-30 s per shipped policy

CASES = [
    ("policies/paper_s2024/policy.pt", "policies/paper_s2024/eval_25x100.json", "levels/gen2"),
    ("policies/fast_tuned_s2024/policy.pt", "policies/fast_tuned_s2024/eval_sets.json",
     "levels/gen2"),
    ("policies/plr_reward1_s2024/policy.pt", "policies/plr_reward1_s2024/eval_10x100.json",
     "levels/gen1"),
]


@pytest.mark.parametrize(("policy", "committed", "levels"), CASES)
def test_first_committed_set_is_reproduced(policy, committed, levels):
    data = json.loads((ROOT / committed).read_text())
    result = next(r for r in data["results"] if r["levels"] == levels)
    assert data["meta"]["stochastic"] is False and data["meta"]["noise"] == 0.0
    expected = result["per_set"][0]
    summary, episodes = evaluate(EvalRequest(
        PolicySpec(checkpoint=str(ROOT / policy)), str(ROOT / levels), sets=1,
        episodes=result["episodes_per_set"], seed=result["seed"], workers=2,
    ))
    got = summary["per_set"][0]
    assert got["success"] == expected["success"]
    assert got["collision"] == expected["collision"]
    assert got["length"] == pytest.approx(expected["length"], abs=1e-9)
    assert got["reward"] == pytest.approx(expected["reward"], rel=1e-6)
