"""``passnav analyze failures | corridors | bearings | student | speed | envelope`` through the CLI: each
flies a few episodes (a shipped pilot or the teacher, on short corridors) and writes its
files; bad input is one line and exit 2."""

from __future__ import annotations

import json
import shutil
import sys
from unittest import mock

import pytest
from helpers import EXAMPLES, LEVELS, ROOT, mirrored_set
from typer.testing import CliRunner

from passnav.cli import app, main

SPHERE_PILOT = ROOT / "passnav/data/policies/dagger_s2025/policy.pt"  # a DAgger pilot
PPO_PILOT = ROOT / "passnav/data/policies/paper_s2024/policy.pt"


def invoke(*args):
    """The output of ``passnav analyze ARGS`` run in-process (sys.argv as the shell sets it:
    a report records its command from it)."""
    argv = ["analyze", *map(str, args)]
    with mock.patch.object(sys, "argv", ["passnav", *argv]):
        r = CliRunner().invoke(app, argv, env={"COLUMNS": "200"})
    assert r.exit_code == 0, (r.output, r.exception)
    return r.output


def one_line_error(monkeypatch, capsys, args, *needles):
    """``passnav analyze ARGS`` as the entry point runs it: exit 2, one line naming needles."""
    monkeypatch.setattr(sys, "argv", ["passnav", "analyze", *map(str, args)])
    with pytest.raises(SystemExit) as exc:
        main()
    err = capsys.readouterr().err
    lines = [ln for ln in err.strip().splitlines() if "pybullet build time" not in ln]
    assert exc.value.code == 2, err
    assert len(lines) == 1 and "Traceback" not in err, err
    for n in needles:
        assert n in lines[0], (n, lines[0])


def test_failures_writes_each_failure_and_the_summary(tmp_path):
    out = tmp_path / "f.json"
    text = invoke("failures", SPHERE_PILOT, LEVELS / "main", "--episodes", 2, "--max-steps", 30,
                  "--out", out)
    data = json.loads(out.read_text())
    assert data["command"].startswith("passnav analyze failures ")
    assert data["episodes"] == 2 and data["max_steps"] == "30" and not data["teacher"]
    s = data["summary"]
    assert s["episodes"] == 2 and s["failed"] == len(data["failures"]) == 2  # 30 steps: too few
    f = data["failures"][0]
    assert f["episode"] == 0 and not f["collision"] and f["where"] == "before the wall"
    assert {"wall", "bearing_deg", "off_centre_m", "margin_m", "tail_max_tilt_deg"} <= set(f)
    assert "ep   0 level_" in text and f"wrote {out}" in text
    csv_rows = (tmp_path / "f.csv").read_text().splitlines()
    assert len(csv_rows) == 3 and "bearing_deg_lateral" in csv_rows[0]
    assert "tilt_deg_roll" in csv_rows[0] and (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"
    teacher = invoke("failures", SPHERE_PILOT, LEVELS / "main", "--episodes", 1, "--teacher")
    assert '"failed": 0' in teacher  # the teacher flies main


def test_bearings_writes_the_table_and_every_transition(tmp_path):
    out = tmp_path / "b" / "t"
    invoke("bearings", SPHERE_PILOT, "--set", f"one={EXAMPLES / 'one_wall'}",
           "--set", f"two={mirrored_set(tmp_path / 'mirrored')}", "--out", out)
    data = json.loads((tmp_path / "b" / "t.json").read_text())
    assert list(data["sets"]) == ["one", "two"] and data["max_steps"] == "auto"
    flown = {s: sum(r["flown"] for r in data["table"] if r["set"] == s) for s in data["sets"]}
    assert flown == {"one": 1, "two": 2}  # one wall a corridor, one episode a corridor
    assert {p.name for p in out.parent.iterdir()} == {"t.json", "t.csv", "t.md", "t.png",
                                                       "t_transitions.csv"}


def test_student_compares_the_student_with_its_teacher_on_own_and_fresh(tmp_path):
    run = tmp_path / "run"
    (run / "checkpoints").mkdir(parents=True)
    shutil.copy(SPHERE_PILOT, run / "checkpoints" / "final.pt")
    mirrored_set(run / "levels" / "train")
    out = tmp_path / "s.json"
    text = invoke("student", run, EXAMPLES / "one_wall", "--episodes", 2, "--out", out)
    data = json.loads(out.read_text())
    assert data["episodes"] == 2 and set(data) >= {"own", "fresh", "command"}
    for phases in (data["own"], data["fresh"]):
        assert set(phases) <= {"approach", "near", "in next slab", "passed slab", "blend"}
        assert abs(sum(p["share"] for p in phases.values()) - 1) < 0.01
    assert "approach" in text and "gain" in text
    header, *rows = (tmp_path / "s.csv").read_text().splitlines()
    assert header.startswith("set,phase,states,") and len(rows) == sum(map(len, (
        data["own"], data["fresh"])))
    assert (tmp_path / "s.png").read_bytes()[:4] == b"\x89PNG"


def test_corridors_counts_each_corridor_and_the_wall_it_fails_at(tmp_path):
    """Per corridor: its episodes and success as passnav eval counts them, and the wall each
    failure ended at (10 steps, 2 m, end every episode of levels/main before its first wall,
    3.6 m ahead)."""
    out = tmp_path / "c.json"
    text = invoke("corridors", SPHERE_PILOT, LEVELS / "main", "--episodes", 3, "--max-steps",
                  10, "--out", out)
    data = json.loads(out.read_text())
    rows = data["levels"]
    assert sum(r["episodes"] for r in rows) == 3 and all(r["success"] == 0 for r in rows)
    assert all(r["failed_at_wall"] == {"1": r["episodes"]} for r in rows)
    assert all(len(r["bearing_deg"]) == r["walls"] - 1 for r in rows)
    assert data["meta"]["command"].startswith("passnav analyze corridors ")
    assert (tmp_path / "c.csv").read_text().startswith("level,walls,episodes,success,")
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG" and "failed at wall" in text
    invoke("corridors", SPHERE_PILOT, EXAMPLES / "one_wall", "--episodes", 1, "--out", out)
    [row] = json.loads(out.read_text())["levels"]
    assert row["success"] == 1.0 and row["failed_at_wall"] == {} and row["bearing_deg"] == []


def test_speed_writes_the_causes_and_the_figure(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)  # its level sets: levels/main and levels/heldout
    invoke("speed", "--body", "sphere", "--k", 2, "--episodes", 1, "--sets", 1,
           "--out", tmp_path)
    rows = json.loads((tmp_path / "causes.json").read_text())["rows"]
    assert [(r["body"], r["k"], r["wind"], r["levels"]) for r in rows] == [
        ("sphere", 2.0, w, lv) for w in (0.0, 1.0) for lv in ("levels/main", "levels/heldout")]
    assert (tmp_path / "causes.csv").read_text().startswith("body,k,wind,levels,episodes,")
    assert (tmp_path / "flyability.png").read_bytes()[:4] == b"\x89PNG"
    # a second run does not replace them silently
    r = CliRunner().invoke(app, ["analyze", "speed", "--body", "sphere", "--k", "2",
                                 "--episodes", "1", "--sets", "1", "--out", str(tmp_path)])
    assert r.exit_code != 0 and "--force" in r.output


def test_envelope_writes_every_cell_and_the_grid(tmp_path):
    out, png = tmp_path / "e.json", tmp_path / "e.png"
    text = invoke("envelope", "--size", 1.6, "--spacing", 4, "--corridors", 2, "--walls", 1, 2,
                  "--out", out, "--figure", png)
    data = json.loads(out.read_text())
    assert data["drone"] == "sphere" and data["tilt"] == 0.1 and data["walls"] == [1, 2]
    [cell] = data["cells"]  # one cell: a 1 x 1 grid draws no contour
    assert (cell["size"], cell["spacing"], cell["corridors"]) == (1.6, 4.0, 2)
    assert 0 <= cell["calm"] <= 1 and 0 <= cell["disturbed"] <= 1
    assert "size 1.6 spacing 4.0: calm" in text and png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("args, needles", [
    (["failures", PPO_PILOT, LEVELS / "main", "--teacher"], ["paper_s2024", "dagger.teacher"]),
    (["failures", SPHERE_PILOT, "levels/nowhere"], ["levels/nowhere"]),
    (["failures", SPHERE_PILOT, LEVELS / "main", "--drone", "kite"], ["--drone", "kite"]),
    (["bearings", SPHERE_PILOT, "--set", "levels/main"], ["--set", "NAME=LEVELS"]),
    (["student", EXAMPLES, LEVELS / "main"], ["no checkpoints/final.pt"]),
    (["speed", "--k", 9], ["--k", "9"]),
    (["speed", "--body", "kite"], ["--body", "kite"]),
    (["speed", "--episodes", 2, "--sets", 3], ["--sets 3"]),
    (["envelope", "--size", 0.5], ["--size 0.5", "minimum"]),
    (["envelope", "--walls", 3, 2], ["--walls 3 2"]),
    (["envelope", "--lookahead", "far"], ["lookahead", "far"]),
])
def test_bad_input_is_one_line(monkeypatch, capsys, args, needles):
    one_line_error(monkeypatch, capsys, args, *needles)
