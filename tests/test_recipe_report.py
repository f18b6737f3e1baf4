"""A study's table (``passnav report STUDY.yaml``, passnav.studies.tables): the committed
confirmations of the recipe (docs/data/recipe) and of the DAgger pilot (docs/data/pilot)
follow, byte for byte, from the committed evaluation files of their seeds, and the verdict
is the minimum over seeds."""

from __future__ import annotations

import json
import math
import shutil

import pytest
from helpers import ROOT, load_script, passnav
from typer.testing import CliRunner

from passnav.cli import app
from passnav.studies.schema import ReportSpec, SweepConfig, load_sweep_config
from passnav.studies.tables import rows, verdict

RECIPE = ROOT / "experiments" / "recipe" / "study.yaml"
PILOT_STUDY = ROOT / "experiments" / "dagger" / "confirm.yaml"
DATA = ROOT / "docs" / "data" / "recipe"
PILOT = ROOT / "docs" / "data" / "pilot"


def _study(path):
    cfg = load_sweep_config(path)
    return cfg.report, {c.name: c.model_dump() for c in cfg.eval.conditions}


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the evaluations name their level sets from the repository root


def test_summary_is_rebuilt_from_the_committed_seeds():
    spec, conditions = _study(RECIPE)
    table = rows(spec, DATA, conditions)
    committed = json.loads((DATA / "summary.json").read_text())
    assert table == committed["seeds"]
    assert verdict(spec, table) == committed["tests"]
    assert len({r["seed"] for r in table}) >= 3  # the claim is over 3 seeds
    for r in table:
        assert r["steps"] <= 200_704  # the budget (200k, the last update overshoots)
        for test in spec.tests:
            assert r[f"{test.name}_sets"] >= 3
    # seeds 2025 and 2026 kept snapshots (2024 is an older run): five, then the final pilot
    assert [len(r.get("heldout_over_training", [])) for r in table] == [0, 6, 6]


def test_the_verdict_is_the_minimum_over_seeds_against_each_bar():
    spec = ReportSpec(title="t", tests=[{"name": "main", "eval": "c:levels/main", "bar": 0.97}])
    table = [{"main_success": 0.99}, {"main_success": 0.96}, {"main_success": 0.98}]
    got = verdict(spec, table)["main"]
    assert got["min"] == 0.96 and math.isclose(got["mean"], 0.9766666, rel_tol=1e-6)
    assert got["bar"] == 0.97 and got["met"] is False
    assert verdict(spec, [{"main_success": 0.97}])["main"]["met"] is True


def test_the_pilot_summary_is_rebuilt_from_the_committed_seeds():
    """The DAgger pilot's confirmation (experiments/dagger/confirm.yaml, 3 seeds)."""
    spec, conditions = _study(PILOT_STUDY)
    table = rows(spec, PILOT, conditions)
    committed = json.loads((PILOT / "summary.json").read_text())
    assert table == committed["seeds"]
    assert verdict(spec, table) == committed["tests"]
    assert len({r["seed"] for r in table}) >= 3
    for r in table:
        assert r["steps"] <= 100_000  # the budget, every phase
        for test in ("main", "gen1", "gen2", "heldout"):
            assert r[f"{test}_sets"] == 10
        for test in ("noise_0.05", "noise_0.1", "noise_0.15", "heldout_wind_tilt"):
            assert r[f"{test}_sets"] >= 3


def test_the_converter_turns_the_old_script_s_files_into_the_study_s(tmp_path):
    """scripts/convert_run_folders.py: a seed of the shell script's layout (wind_tilt_*,
    noise_*/robustness.json, snapshots/NAME_SET.json, SET_per_level.json) becomes one of
    `passnav sweep`'s (one eval_NAME.json per condition), with the same row; twice is once."""
    convert = _converter()
    spec, conditions = _study(PILOT_STUDY)
    new = PILOT / "s2025"
    old = tmp_path / "pilot" / "s2025"
    shutil.copytree(new, old, ignore=shutil.ignore_patterns("eval_noise_*", "eval_wind_*"))
    (old / "wind_tilt_3x100.json").write_bytes((new / "eval_wind_tilt_3x100.json").read_bytes())
    noise = [json.loads((new / f"eval_noise_{n}_3x100.json").read_text())
             for n in ("0.05", "0.1", "0.15")]
    (old / "noise_3x100").mkdir(exist_ok=True)
    (old / "noise_3x100" / "robustness.json").write_text(json.dumps(
        {"meta": noise[0]["meta"], "results": [ev["results"][0] for ev in noise]}))
    ev = json.loads((old / "eval_10x100.json").read_text())
    held = next(r for r in ev["results"] if r["levels"] == "levels/heldout")
    (old / "heldout_per_level.json").write_text(json.dumps(
        {"levels": [{"level": k, **v} for k, v in held.pop("per_level").items()]}))
    held["per_level"] = {}
    (old / "eval_10x100.json").write_text(json.dumps(ev))
    done = [p for name, cond in conditions.items()
            for p in convert.convert_condition(old, name, cond)]
    done += convert.merge_per_level(old, [old / "eval_10x100.json"])
    assert {p.name for p in done} == {"robustness.json", "heldout_per_level.json"}
    assert (old / "eval_wind_tilt_3x100.json").is_file() and not (old / "wind_tilt_3x100.json").exists()
    assert rows(spec, old.parent, conditions) == rows(spec, PILOT, conditions)[1:2]
    assert not [p for name, cond in conditions.items()
                for p in convert.convert_condition(old, name, cond)]


def _converter():
    return load_script("convert_run_folders")


def test_no_committed_run_folder_holds_an_older_layout():
    """Every study reads one layout (eval_NAME.json): the committed folders were converted."""
    old = [p for base in ("docs/data", "policies") for pattern in
           ("**/snapshots/*.json", "**/*_per_level.json", "**/noise_*x100/robustness.json")
           for p in (ROOT / base).glob(pattern)]
    assert not old, old


@pytest.mark.parametrize("study, data", [(RECIPE, DATA), (PILOT_STUDY, PILOT)])
def test_passnav_report_rewrites_the_committed_files_byte_for_byte(study, data, tmp_path):
    copy = tmp_path / data.name
    shutil.copytree(data, copy)
    r = CliRunner().invoke(app, ["report", str(study), "--data", str(copy)])  # in this process
    assert r.exit_code == 0, r.output
    assert "| **min** |" in r.output
    for name in ("summary.csv", "summary.json", "summary.md", "summary.png", "curves.png"):
        assert (copy / name).read_bytes() == (data / name).read_bytes(), name


def test_a_report_that_names_no_evaluation_of_the_study_fails_in_one_line(tmp_path):
    with pytest.raises(ValueError, match="not an evaluation of eval.conditions"):
        SweepConfig.model_validate({
            "publish": "x", "eval": {"conditions": [{"name": "a", "levels": ["levels/main"]}]},
            "report": {"title": "t", "tests": [{"name": "m", "eval": "b:levels/main",
                                                "bar": 0.9}]}})
    with pytest.raises(ValueError, match="'gen9' is not a test"):
        ReportSpec(title="t", tests=[{"name": "m", "eval": "a:x", "bar": 0.9}],
                   breakdown="gen9")
    r = passnav("report", ROOT / "experiments" / "ablation" / "study.yaml")
    assert r.returncode == 2 and "no report: section" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
