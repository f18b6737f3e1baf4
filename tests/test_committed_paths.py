"""Committed results name files relative to the checkout (issue 46): no JSON under docs/data
or policies holds an absolute path of the machine that made it, and ``passnav eval`` writes
its policy relative to the current directory, a shipped pilot by its place in the package."""

from __future__ import annotations

import json
import re
import subprocess

from helpers import ROOT
from typer.testing import CliRunner

from passnav.cli import app
from passnav.cli.common import shipped_policy
from passnav.core.files import shown_path

#: A JSON string that starts with an absolute path (the check ../shared/checks/results-doc)
ABSOLUTE = re.compile(r'"/(work|root|home|tmp|Users)/')


def test_no_committed_json_holds_an_absolute_path():
    files = subprocess.run(["git", "ls-files", "docs/data", "policies"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split()
    bad = [f for f in files if f.endswith(".json") and (ROOT / f).is_file()
           and ABSOLUTE.search((ROOT / f).read_text(encoding="utf-8"))]
    assert not bad, f"{len(bad)} committed JSON files hold absolute paths, e.g. {bad[:3]}"


def test_shown_path_is_relative_under_the_current_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert shown_path(tmp_path / "runs" / "s1" / "final.pt") == "runs/s1/final.pt"
    assert shown_path("runs/s1/final.pt") == "runs/s1/final.pt"  # as given
    assert shown_path("/elsewhere/final.pt") == "/elsewhere/final.pt"  # outside: as given
    shipped = shipped_policy("dagger_s2025")  # in the installed package, wherever it is
    assert shown_path(shipped) == "passnav/data/policies/dagger_s2025/policy.pt"


def test_eval_writes_the_policy_relative_and_a_shipped_pilot_by_its_package_path(
        tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    out = tmp_path / "e"
    r = CliRunner().invoke(app, ["eval", "--levels", str(ROOT / "levels" / "main"), "--sets",
                                 "1", "--episodes", "1", "--workers", "1", "--drone",
                                 "sphere", "--out", str(out)])
    assert r.exit_code == 0, r.output
    meta = json.loads((tmp_path / "e.json").read_text())["meta"]
    assert meta["policy"] == "passnav/data/policies/dagger_s2025/policy.pt"
    assert not meta["command"].startswith("/")
    pilot = ROOT / "policies" / "dagger_s2025" / "policy.pt"
    r = CliRunner().invoke(app, ["eval", "--policy", str(pilot), "--levels", "levels/main",
                                 "--sets", "1", "--episodes", "1", "--workers", "1", "--out",
                                 str(out), "--force"])
    assert r.exit_code == 0, r.output
    data = json.loads((tmp_path / "e.json").read_text())
    assert data["meta"]["policy"] == data["results"][0]["policy"] == \
        "policies/dagger_s2025/policy.pt"
