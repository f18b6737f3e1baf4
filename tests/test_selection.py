"""The shipped seed is picked on the training stream's validation (issue 25)."""

from __future__ import annotations

import json
import shutil

import pytest
import torch
from helpers import ROOT
from typer.testing import CliRunner

from passnav.cli import app
from passnav.training.selection import pick_run, pick_seed, validation_scores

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
    """The rule on the committed DAgger pilot runs (their recorded seeds and the validation
    columns of their metrics.csv: 20 corridors of each run's training stream, one flight
    each, every round) picks 2026 (final validation 1.00, the last four 1.00), not the shipped
    2025 (0.95, 0.96; chosen as the held-out median before the rule); 2026's weights were
    not kept, so the shipped pilot stays 2025 until a new one is trained (docs/results.md,
    "A camera pilot taught by a privileged teacher")."""
    seed, folder, scores = pick_run([PILOT / f"s{s}" for s in (2024, 2025, 2026)])
    assert (seed, folder) == (2026, PILOT / "s2026")
    assert scores[2026] == (1.0, 1.0) and scores[2024] == (1.0, 0.975)
    assert scores[2025] == (0.95, pytest.approx(0.9625))
    r = CliRunner().invoke(app, ["ship", "--pick-only",
                                 *(str(PILOT / f"s{s}") for s in (2025, 2024, 2026))])
    assert r.exit_code == 0, r.output
    assert "2026  1.000            1.000  <- picked" in r.output


def test_ship_ships_the_run_the_rule_picks(tmp_path):
    """Given the three seeds' runs, `passnav ship` ships the picked one, named by its seed
    (the runs here: the committed config.yaml and metrics.csv, made-up weights)."""
    from passnav.rl.checkpoint import load_policy, training_checkpoint, write_checkpoint
    from passnav.rl.networks import actor_critic_for

    runs = []
    for seed in (2024, 2025, 2026):
        run = tmp_path / f"s{seed}"
        (run / "checkpoints").mkdir(parents=True)
        for name in ("config.yaml", "metrics.csv", "training_curves.png"):
            shutil.copy2(PILOT / f"s{seed}" / name, run / name)
        torch.manual_seed(seed)
        policy = actor_critic_for((1, 50, 150), 0.0)
        write_checkpoint(training_checkpoint(policy, torch.optim.Adam(policy.parameters()),
                                             80_000, 16, {"run": {"seed": seed}}),
                         run / "checkpoints" / "final.pt")
        runs.append(run)
    r = CliRunner().invoke(app, ["ship", *map(str, runs),
                                 str(tmp_path / "policies" / "dagger_s{seed}"),
                                 "--command", "made up"])
    assert r.exit_code == 0, r.output
    shipped = tmp_path / "policies" / "dagger_s2026"
    info = json.loads((shipped / "run.json").read_text())
    assert info["command"] == "made up" and info["updates"] == len(
        (runs[2] / "metrics.csv").read_text().splitlines()) - 1
    assert (shipped / "metrics.csv").read_bytes() == (runs[2] / "metrics.csv").read_bytes()
    assert load_policy(shipped / "policy.pt") is not None
    assert sorted(p.name for p in (tmp_path / "policies").iterdir()) == ["dagger_s2026"]


def test_a_legacy_dagger_metrics_file_reads_and_resumes_under_the_new_names(tmp_path):
    """DAgger's validation columns were val_* before 2026-12-17: read_metrics gives them as
    eval_* too, and a resumed run's metrics.csv keeps their values under the new names."""
    from passnav.algorithms.dagger.runner import DAGGER_COLUMNS
    from passnav.training.curves import read_metrics
    from passnav.training.run_dir import MetricsCSV

    path = _metrics(tmp_path / "metrics.csv", [0.5, 0.75, 1.0])
    assert [r["eval_success_rate"] for r in read_metrics(path)] == [0.5, 0.75, 1.0]
    MetricsCSV(path, keep_up_to_update=2, columns=DAGGER_COLUMNS).close()
    rows = read_metrics(path)
    assert [r["eval_success_rate"] for r in rows] == [0.5, 0.75]
    assert "val_success_rate" not in path.read_text().splitlines()[0].split(",")
