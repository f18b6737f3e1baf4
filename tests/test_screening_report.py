"""The committed screening summary (docs/data/screening/summary.*) follows from the committed
runs' evaluation files, and each row compares one candidate with the control."""

from __future__ import annotations

import json
import math

from helpers import ROOT, load_script

DATA = ROOT / "docs" / "data" / "screening"


def _report():
    return load_script("report", "experiments/screen")


def test_summary_is_rebuilt_from_the_committed_runs():
    rows = _report().rows(DATA)
    committed = json.loads((DATA / "summary.json").read_text())
    assert rows == committed
    names = {r["name"] for r in rows}
    assert "control" in names and len(names) >= 2
    for r in rows:
        run = DATA / f"{r['name']}_s{r['seed']}"
        evaluation = json.loads((run / "eval_screen.json").read_text())
        assert evaluation["meta"]["sets"] == 3 and evaluation["meta"]["episodes"] == 100
        held = next(x for x in evaluation["results"] if x["levels"] == "levels/heldout")
        assert math.isclose(r["heldout_success"], held["success"]["mean"])
        assert r["steps"] >= 100_000  # the screening budget
