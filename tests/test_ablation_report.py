"""The committed ablation summary (docs/data/ablation/summary.*) follows from the committed runs.

`experiments/ablation/report.py` rebuilds the table of docs/results.md from each configuration's
committed metrics.csv and evaluation JSON; rerunning it must give the committed summary.json
exactly, and every figure in it must be one of the committed evaluations' numbers.
"""

from __future__ import annotations

import json

from helpers import ROOT, load_script


def _report():
    return load_script("report", "experiments/ablation")


def test_summary_is_rebuilt_from_the_committed_runs(tmp_path, capsys):
    report = _report()
    assert report.main(["--root", str(ROOT), "--out", str(tmp_path)]) == 0
    table = capsys.readouterr().out
    got = json.loads((tmp_path / "summary.json").read_text())
    committed = json.loads((ROOT / "docs/data/ablation/summary.json").read_text())
    assert got == committed
    assert (tmp_path / "summary.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for row in got:  # each success figure is its evaluation's, and the table prints it
        paths = row["eval"]
        results = [r for p in paths for r in json.loads((ROOT / p).read_text())["results"]]
        for res in results:
            key = report.SETS.get(res["levels"], "heldout")
            assert row[f"{key}_success"] == res["success"]["mean"]
            assert f"{res['success']['mean']:.3f}" in table
