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
    """The DAgger pilot's confirmation (experiments/dagger/confirm.yaml, 3 seeds)."""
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


def test_the_report_reads_a_study_s_files_as_the_old_script_s(tmp_path):
    """A seed written by `passnav sweep` (experiments/dagger/confirm.yaml: eval_wind_tilt_*,
    one eval_noise_* per noise level) gives the report the row that the shell script's files
    (wind_tilt_*, noise_*/robustness.json) give."""
    import shutil

    report = _report()
    old = tmp_path / "old" / "s2025"
    shutil.copytree(PILOT / "s2025", old)
    new = tmp_path / "new" / "s2025"
    shutil.copytree(old, new, ignore=shutil.ignore_patterns("noise_*", "wind_tilt_*"))
    (new / "eval_wind_tilt_3x100.json").write_bytes((old / "wind_tilt_3x100.json").read_bytes())
    robustness = json.loads((old / "noise_3x100" / "robustness.json").read_text())
    for r in robustness["results"]:
        ev = {"meta": {**robustness.get("meta", {}), "noise": r["noise"]}, "results": [r]}
        (new / f"eval_noise_{r['noise']:g}_3x100.json").write_text(json.dumps(ev))
    assert report.rows(new.parent) == report.rows(old.parent)
    assert report.rows(new.parent)[0]["noise_0.15_sets"] == 3
