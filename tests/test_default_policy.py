"""The default policy of demo, eval, robustness / noise-test and export is the shipped pilot of
the `pilot` recipe (the DAgger preset `passnav train --curriculum` runs), and it flies
levels/main."""

from __future__ import annotations

import pytest
from helpers import ROOT, reproduce_first_set

from passnav.cli import DEFAULT_POLICY, PAPER_POLICY
from passnav.rl.checkpoint import policy_config
from passnav.training.config import TrainConfig, resolve_config

#: A floor for the default pilot on levels/main on a small budget, against regressions: the
#: DAgger pilot flies every one of main's 1,000 committed episodes (10 x 100), so the first
#: 100 must reach the issue's 0.99 (docs/results.md, "A camera pilot taught by a privileged
#: teacher").
MAIN_BAR = 0.99


def test_the_default_policy_is_a_pilot_of_the_shipped_recipe():
    raw = policy_config(DEFAULT_POLICY)
    # trained before 2026-12-15, in the 240 Hz flight (no drone.response): evaluated in it
    assert raw["env"]["drone"]["physics_hz"] == 240 and "response" not in raw["env"]["drone"]
    saved = TrainConfig.model_validate(raw)
    want = resolve_config("pilot", overrides={"ppo.seed": saved.ppo.seed,
                                              "env.drone.physics_hz": 240})
    # the off-policy baselines' settings (unused by DAgger) have changed since it was trained
    assert saved.model_dump(exclude={"offpolicy"}) == want.model_dump(exclude={"offpolicy"})
    assert DEFAULT_POLICY.parent.name.endswith(f"_s{saved.ppo.seed}")
    # the checkout's policies/ folder holds the same file as the package data
    assert (ROOT / "policies" / DEFAULT_POLICY.parent.name / "policy.pt").resolve() \
        == DEFAULT_POLICY.resolve()


def test_the_paper_preset_pilot_is_still_shipped_and_is_table_1():
    saved = TrainConfig.model_validate(policy_config(PAPER_POLICY))
    assert saved.ppo == resolve_config("paper").ppo


@pytest.mark.slow
def test_the_default_policy_flies_main_on_a_small_budget():
    """First 100 episodes of main (seed 0): identical to the committed 10 x 100 evaluation's
    first set, and at least MAIN_BAR."""
    got = reproduce_first_set(DEFAULT_POLICY, ROOT / "policies" / DEFAULT_POLICY.parent.name
                              / "eval_10x100.json",
                              "levels/main")
    assert got["success"] >= MAIN_BAR
