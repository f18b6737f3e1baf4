"""The shipped seed is picked on the training stream's validation (issue 25)."""

from __future__ import annotations

import pytest
from helpers import ROOT

from passnav.training.selection import pick_seed, validation_scores

PILOT = ROOT / "docs" / "data" / "pilot"


def _metrics(path, values):
    lines = ["update,val_success_rate"] + [f"{k + 1},{v}" for k, v in enumerate(values)]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_the_rule_on_hand_made_runs(tmp_path):
    a = _metrics(tmp_path / "a.csv", [0.5, "nan", 0.9, 1.0])
    b = _metrics(tmp_path / "b.csv", [0.9, 1.0, 1.0, 1.0])
    c = _metrics(tmp_path / "c.csv", [1.0, 1.0, 1.0, 0.95])
    assert validation_scores(a) == (1.0, pytest.approx((0.5 + 0.9 + 1.0) / 3))
    assert pick_seed({7: a, 8: b, 9: c}) == 8  # ties on the last; b's tail is higher
    assert pick_seed({8: b, 3: b}) == 3  # a full tie: the lower seed
    with pytest.raises(ValueError, match="no validated round"):
        validation_scores(_metrics(tmp_path / "d.csv", ["nan"]))


def test_the_committed_pilot_runs_pick_seed_2026():
    """The rule on the committed DAgger pilot runs picks 2026 (final validation 1.0, the last
    four 1.0), not the shipped 2025 (chosen as the held-out median before the rule); 2026's
    weights were not kept, so the shipped pilot stays 2025 until a new one is trained
    (docs/results.md, "The shipped seed")."""
    runs = {s: PILOT / f"s{s}" / "metrics.csv" for s in (2024, 2025, 2026)}
    assert pick_seed(runs) == 2026


def test_a_legacy_dagger_metrics_file_reads_and_resumes_under_the_new_names(tmp_path):
    """DAgger's validation columns were val_* before 2026-12-17: read_metrics gives them as
    eval_* too, and a resumed run's metrics.csv keeps their values under the new names."""
    from passnav.training.curves import read_metrics
    from passnav.training.dagger_runner import DAGGER_COLUMNS
    from passnav.training.run_dir import MetricsCSV

    path = _metrics(tmp_path / "metrics.csv", [0.5, 0.75, 1.0])
    assert [r["eval_success_rate"] for r in read_metrics(path)] == [0.5, 0.75, 1.0]
    MetricsCSV(path, keep_up_to_update=2, columns=DAGGER_COLUMNS).close()
    rows = read_metrics(path)
    assert [r["eval_success_rate"] for r in rows] == [0.5, 0.75]
    assert "val_success_rate" not in path.read_text().splitlines()[0].split(",")
