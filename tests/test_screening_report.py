"""The committed screening table (docs/data/screening/summary.*, `passnav report
experiments/screen/study.yaml`) follows from the committed runs' evaluation files, and each
row compares one candidate with the control at the same seed."""

from __future__ import annotations

import json
import math
import shutil

from helpers import ROOT
from typer.testing import CliRunner

from passnav.cli import app
from passnav.studies.schema import load_sweep_config
from passnav.studies.tables import rows, verdict

STUDY = ROOT / "experiments" / "screen" / "study.yaml"
DATA = ROOT / "docs" / "data" / "screening"


def test_summary_is_rebuilt_from_the_committed_runs(monkeypatch):
    monkeypatch.chdir(ROOT)
    cfg = load_sweep_config(STUDY)
    conditions = {c.name: c.model_dump() for c in cfg.eval.conditions}
    table = rows(cfg.report, DATA, conditions)
    committed = json.loads((DATA / "summary.json").read_text())
    assert table == committed["seeds"]
    assert verdict(cfg.report, table) == committed["tests"]  # per row: one seed, min = mean
    names = {r["name"] for r in table}
    assert "control" in names and len(names) >= 2
    control = next(r for r in table if r["name"] == "control")
    for r in table:
        run = DATA / f"{r['name']}_s{r['seed']}"
        evaluation = json.loads((run / "eval_screen.json").read_text())
        assert evaluation["meta"]["sets"] == 3 and evaluation["meta"]["episodes"] == 100
        held = next(x for x in evaluation["results"] if x["levels"] == "levels/heldout")
        assert math.isclose(r["heldout_success"], held["success"]["mean"])
        assert r["steps"] >= 100_000  # the screening budget
        if r is not control:
            assert math.isclose(r["heldout_vs_control"],
                                r["heldout_success"] - control["heldout_success"])
        assert "heldout_success_by_walls" in r  # the control's: scripts/per_level_failures.py's, converted


def test_passnav_report_rewrites_the_committed_screening_byte_for_byte(tmp_path):
    copy = tmp_path / "screening"
    shutil.copytree(DATA, copy)
    r = CliRunner().invoke(app, ["report", str(STUDY), "--data", str(copy)])
    assert r.exit_code == 0, r.output
    for name in ("summary.csv", "summary.json", "summary.md", "summary.png", "curves.png"):
        assert (copy / name).read_bytes() == (DATA / name).read_bytes(), name
