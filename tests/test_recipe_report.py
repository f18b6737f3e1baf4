"""The committed confirmation of the recipe (docs/data/recipe/summary.json) follows from the
committed evaluation files of its seeds, and its verdict is the minimum over seeds."""

from __future__ import annotations

import json
import math

from helpers import ROOT, load_script

DATA = ROOT / "docs" / "data" / "recipe"


def _report():
    return load_script("report", "experiments/recipe")


def test_summary_is_rebuilt_from_the_committed_seeds():
    report = _report()
    table = report.rows(DATA)
    committed = json.loads((DATA / "summary.json").read_text())
    assert table == committed["seeds"]
    assert report.verdict(table) == committed["tests"]
    assert len({r["seed"] for r in table}) >= 3  # the claim is over 3 seeds
    for r in table:
        assert r["steps"] <= 200_704  # the budget (200k, the last update overshoots)
        for test in report.BARS:
            assert r[f"{test}_sets"] >= 3


def test_the_verdict_is_the_minimum_over_seeds_against_each_bar():
    report = _report()
    rows = [{"main_success": 0.99}, {"main_success": 0.96}, {"main_success": 0.98}]
    got = report.verdict(rows)["main"]
    assert got["min"] == 0.96 and math.isclose(got["mean"], 0.9766666, rel_tol=1e-6)
    assert got["bar"] == 0.97 and got["met"] is False
    assert report.verdict([{"main_success": 0.97}])["main"]["met"] is True


PILOT = ROOT / "docs" / "data" / "pilot"


def test_the_pilot_summary_is_rebuilt_from_the_committed_seeds():
    """The DAgger pilot's confirmation (experiments/dagger/confirm.sh, 3 seeds)."""
    report = _report()
    table = report.rows(PILOT)
    committed = json.loads((PILOT / "summary.json").read_text())
    assert table == committed["seeds"]
    assert report.verdict(table, report.PILOT_BARS) == committed["tests"]
    assert len({r["seed"] for r in table}) >= 3
    for r in table:
        assert r["steps"] <= 100_000  # the budget, every phase
        for test in ("main", "gen1", "gen2", "heldout"):
            assert r[f"{test}_sets"] == 10
        for test in ("noise_0.05", "noise_0.1", "noise_0.15", "heldout_wind_tilt"):
            assert r[f"{test}_sets"] >= 3
