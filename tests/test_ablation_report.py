"""The committed ablation table (docs/data/ablation/summary.*) follows from the committed runs.

`passnav report experiments/ablation/report.yaml` (a table of other studies' runs alone:
report.sources) rebuilds it from each configuration's committed metrics.csv and evaluation
JSON; rerunning it must give the committed files byte for byte, and every figure in it must
be one of the committed evaluations' numbers.
"""

from __future__ import annotations

import json

import pytest
from helpers import ROOT
from typer.testing import CliRunner

from passnav.cli import app
from passnav.studies.tables import load_report

STUDY = ROOT / "experiments" / "ablation" / "report.yaml"
DATA = ROOT / "docs" / "data" / "ablation"


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the sources name their folders from the repository root


def test_summary_is_rebuilt_from_the_committed_runs_byte_for_byte(tmp_path):
    r = CliRunner().invoke(app, ["report", str(STUDY), "--data", str(tmp_path)])
    assert r.exit_code == 0, r.output
    for name in ("summary.csv", "summary.json", "summary.md", "summary.png", "curves.png"):
        assert (tmp_path / name).read_bytes() == (DATA / name).read_bytes(), name
    assert "| paper (Table 3) | – | – | 0.978 | 0.981 | 0.971 |" in r.output


def test_each_figure_is_its_evaluation_s():
    spec, _, _, _ = load_report(STUDY)
    table = json.loads((DATA / "summary.json").read_text())["seeds"]
    assert len(table) == 10 and {r["seed"] for r in table} == {2024, 2025}
    files = {src.row: src.files for src in spec.sources}
    for row in table:
        for test in spec.tests:
            cond, levels = test.eval.split(":", 1)
            if cond not in files[row["name"]]:
                assert f"{test.name}_success" not in row
                continue
            path = ROOT / row["folder"] / files[row["name"]][cond][0]
            res = next(x for x in json.loads(path.read_text())["results"]
                       if x["levels"] == levels)
            assert row[f"{test.name}_success"] == res["success"]["mean"]
            assert row[f"{test.name}_sets"] == res["sets"]
            assert row[f"{test.name}_collision"] == res["collision"]["mean"]
