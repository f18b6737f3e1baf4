"""The quadrotor pilot of the 2026-12-24 body (issue 35): its studies' committed tables follow
byte for byte from their committed run folders (the recipe's seeds, the screen, the cross
table), the shipped pilot (policies/dagger_quad1224_sNNNN, named dagger_quad_sNNNN until
2026-12-25) is the dagger_quad recipe of its day of the seed the seed rule picks, and it
flies levels/main on that body as its card says. The default pilot on today's body:
tests/test_default_policy.py."""

from __future__ import annotations

import shutil

import pytest
from helpers import QUAD_1224_RECIPE, ROOT, recorded_run_config
from typer.testing import CliRunner

from passnav.cli import DEFAULT_POLICY, app
from passnav.studies.tables import load_report
from passnav.training.config import resolve_config
from passnav.training.selection import pick_run

STUDIES = ["pilot", "screen", "screen2", "screen3", "teacher", "sphere_pilot"]
QUAD_PILOT = "policies/dagger_quad1224_s{seed}"


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # studies name their level sets from the repository root


@pytest.mark.parametrize("study", STUDIES)
def test_a_quadrotor_study_table_regenerates_byte_for_byte(study, tmp_path):
    path = ROOT / "experiments" / "quadrotor" / f"{study}.yaml"
    spec, publish, _, _ = load_report(path)
    data = tmp_path / "data"
    shutil.copytree(ROOT / publish, data)
    r = CliRunner().invoke(app, ["report", str(path), "--data", str(data)])
    assert r.exit_code == 0, r.output
    for f in ("summary.md", "summary.json", "summary.csv"):
        assert (data / f).read_bytes() == (ROOT / publish / f).read_bytes(), (study, f)


def test_the_cross_table_regenerates_byte_for_byte(tmp_path):
    path = "experiments/quadrotor/cross.yaml"
    _, publish, _, _ = load_report(ROOT / path)
    r = CliRunner().invoke(app, ["report", path, "--data", str(tmp_path)])
    assert r.exit_code == 0, r.output
    for f in ("cross.md", "cross.json", "cross.csv"):
        assert (tmp_path / f).read_bytes() == (ROOT / publish / f).read_bytes(), f


def shipped_quad_pilot():
    seed, _, _ = pick_run(sorted((ROOT / "docs/data/quadrotor/pilot").glob("s[0-9]*")))
    return ROOT / QUAD_PILOT.format(seed=seed)


def test_the_shipped_quadrotor_pilot_is_the_recipe_of_its_day_of_the_picked_seed():
    folder = shipped_quad_pilot()
    saved = recorded_run_config(folder / "policy.pt")
    want = resolve_config("dagger_quad", overrides={"run.seed": saved.run.seed,
                                                    **QUAD_1224_RECIPE})
    assert saved.env.drone.model == "quadrotor"
    assert saved.model_dump(exclude={"offpolicy"}) == want.model_dump(exclude={"offpolicy"})
    assert folder.name.endswith(f"_s{saved.run.seed}")
    assert (folder / "README.md").is_file()
    assert DEFAULT_POLICY.parent.name != folder.name  # today's body has its own pilot


# The 2026-12-24 body's pilot is not re-flown against its card (a history pilot since the
# faithful body became the default: one 100-episode quadrotor set cost ~25 s of the 10-minute
# CI, as tests/test_committed_results.py says of the others); the default pilot is, in
# tests/test_default_policy.py.
