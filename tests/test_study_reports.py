"""Tables of other studies' runs (``report.sources``, passnav.studies.tables): the committed
ensemble, teacher-vs-students and paper tables follow byte for byte from the committed
evaluation files; a test joins files and takes the first N episodes, picks one noise level,
names a study's own level set as ``{sweep}/levels/NAME``; bad input fails in one line."""

from __future__ import annotations

import json
import math
import shutil

import pytest
from helpers import ROOT, passnav
from typer.testing import CliRunner

from passnav.cli import app
from passnav.storage.run_record import RunRecord
from passnav.studies.schema import ReportSpec, ReportTest
from passnav.studies.tables import load_report, rows, select

REPORTS = {"ensemble": ("experiments/ensemble/report.yaml", "summary"),
           "comparison": ("experiments/dagger/compare.yaml", "comparison"),
           "paper": ("experiments/paper/report.yaml", "summary"),
           "offpolicy screens": ("experiments/table2/offpolicy_screen_report.yaml", "screens"),
           "sac ratio 1": ("experiments/table2/offpolicy_sac_ratio1_report.yaml", "ratio1")}


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the sources name their folders from the repository root


@pytest.mark.parametrize("name", REPORTS)
def test_passnav_report_rewrites_the_committed_table_byte_for_byte(name, tmp_path):
    path, stem = REPORTS[name]
    _, publish, _, _ = load_report(ROOT / path)
    r = CliRunner().invoke(app, ["report", path, "--data", str(tmp_path)])  # in this process
    assert r.exit_code == 0, r.output
    written = sorted(p.name for p in tmp_path.iterdir())
    assert f"{stem}.md" in written and f"{stem}.png" in written
    for f in written:
        assert (tmp_path / f).read_bytes() == (ROOT / publish / f).read_bytes(), f


def test_a_test_joins_the_files_and_takes_the_first_episodes():
    spec, _, conditions, _ = load_report(ROOT / "experiments" / "ensemble" / "report.yaml")
    table = {(r["name"], r["seed"]): r for r in rows(spec, None, conditions)}
    three = table[("s2024+s2025+s2026", None)]
    ens = ROOT / "docs" / "data" / "ensemble"
    first = json.loads((ens / "seeds3_heldout.json").read_text())["results"][0]
    rest = next(r for r in json.loads((ens / "seeds3_sets23.json").read_text())["results"]
                if r["levels"] == "levels/heldout")
    assert three["heldout_success"] == first["success"]  # episodes 0-99: the first file
    want = (first["success"] * 100 + rest["success"] * 200) / 300
    assert math.isclose(three["heldout_300_success"], want)
    assert math.isnan(three["heldout_300_std"])  # blocks of 100 and 200: no std over sets
    assert "main_300_success" not in table[("s2024+s2025", None)]  # flew 100 episodes only
    single = table[("final, alone", 2024)]  # 3 sets of 100: the first, and all three
    ev = json.loads((ROOT / "docs/data/recipe/control_s2024/eval_3x100.json").read_text())
    main = next(r for r in ev["results"] if r["levels"] == "levels/main")
    assert single["main_success"] == main["per_set"][0]["success"]
    assert single["main_300_success"] == pytest.approx(main["success"]["mean"])
    assert single["main_300_std"] == pytest.approx(main["success"]["std"])
    # more episodes than a folder holds: no figure
    test = ReportTest(name="m", eval="all:levels/main", episodes=400)
    assert select(RunRecord.read(ROOT / "docs/data/recipe/control_s2024"), test,
                  {"all": ["eval_3x100.json"]}) is None


def test_a_test_picks_its_noise_level_of_a_robustness_file():
    spec, _, conditions, _ = load_report(ROOT / "experiments" / "paper" / "report.yaml")
    (row,) = rows(spec, None, conditions)
    noise = json.loads((ROOT / "policies/paper_s2024/noise/robustness.json").read_text())
    for r in noise["results"]:
        assert row[f"noise_{r['noise']:g}_success"] == r["success"]["mean"]
    assert len({row[f"noise_{n}_success"] for n in ("0.05", "0.1", "0.15")}) == 3


def test_a_study_s_own_level_set_is_found_under_its_sweep_folder(tmp_path):
    """experiments/curriculum/study.yaml names its held-out set {sweep}/levels/heldout_s9000:
    a rerun's run folder holds it as OUT/levels/heldout_s9000."""
    spec, _, conditions, _ = load_report(ROOT / "experiments" / "curriculum" / "study.yaml")
    run = tmp_path / "plr_s2025"
    run.mkdir()
    ev = json.loads((ROOT / "docs/data/ablation/plr_reward1_s2025/eval_heldout.json").read_text())
    ev["results"][0]["levels"] = "runs/curriculum/levels/heldout_s9000"
    (run / "eval_sets.json").write_text(json.dumps(ev))
    shutil.copy(ROOT / "docs/data/ablation/plr_reward1_s2025/metrics.csv", run)
    (row,) = rows(spec, tmp_path, conditions, {"plr_s2025"})
    assert row["heldout_success"] == ev["results"][0]["success"]["mean"]
    assert "main_success" not in row and row["final_rollout_success"] >= 0


def test_bad_report_input_fails_in_one_line(tmp_path):
    bad = tmp_path / "report.yaml"
    bad.write_text("publish: out\nreport:\n  title: t\n  tests: [{name: m, eval: 'a:levels/main'}]\n"
                   "  sources: [{runs: [no/such/folder], files: {a: [x.json]}}]\n")
    r = passnav("report", bad, cwd=tmp_path)
    assert r.returncode == 2 and "no/such/folder: no such directory" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    with pytest.raises(ValueError, match="'gen9' is not a test"):
        ReportSpec(title="t", tests=[{"name": "m", "eval": "a:x"}],
                   references=[{"row": "paper", "values": {"gen9": 0.9}}])
    bad.write_text("publish: out\nreport: {title: t, tests: [{name: m, eval: 'a:x'}], typo: 1}\n")
    r = passnav("report", bad, cwd=tmp_path)
    assert r.returncode == 2 and "typo" in r.stderr and len(r.stderr.strip().splitlines()) == 1
