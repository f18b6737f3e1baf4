"""`passnav train` and `passnav eval` refuse bad input with one line and a non-zero exit."""

from __future__ import annotations

import json

import pytest
import torch
from helpers import ROOT, passnav
from typer.testing import CliRunner

from passnav.cli import app


def one_line_error(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = [ln for ln in r.stderr.strip().splitlines() if "pybullet build time" not in ln]
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    for n in needles:
        assert n in lines[0], (n, lines[0])


@pytest.mark.slow
def test_train_config_errors(tmp_path):
    bad = tmp_path / "run.yaml"
    bad.write_text("ppo:\n  learning_rat: 0.001\n")
    one_line_error(passnav("train", "--config", bad, "--out", tmp_path / "r"), "run.yaml",
                   "learning_rat")
    bad.write_text("ppo:\n  learning_rate: -0.1\n")
    one_line_error(passnav("train", "--config", bad, "--out", tmp_path / "r"), "learning_rate",
                   "-0.1")
    bad.write_text("ppo:\n  batch_size: 4096\n")
    one_line_error(passnav("train", "--config", bad, "--out", tmp_path / "r"), "batch_size")
    one_line_error(passnav("train", "--stack", 7, "--out", tmp_path / "r"), "frame_stack")
    assert not (tmp_path / "r").exists()


@pytest.mark.slow
def test_train_refuses_an_existing_run(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "metrics.csv").write_text("update\n1\n")
    one_line_error(passnav("train", "--out", run), "--resume")
    assert (run / "metrics.csv").read_text() == "update\n1\n"
    one_line_error(passnav("train", "--out", tmp_path / "none", "--resume"), "nothing to resume")
    one_line_error(passnav("train", "--out", tmp_path / "none", "--resume", "--steps", 10),
                   "nothing to resume")


def test_eval_refuses_corrupt_foreign_and_mismatched_checkpoints(tmp_path):
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes(b"\x00garbage" * 10)
    one_line_error(passnav("eval", "--policy", corrupt, "--levels", "levels/main"), "corrupt.pt")
    foreign = tmp_path / "foreign.pt"
    torch.save({"state_dict": {}}, foreign)
    one_line_error(passnav("eval", "--policy", foreign), "not a passnav checkpoint")
    one_line_error(passnav("eval", "--policy", tmp_path / "missing.pt"), "no such checkpoint")


def test_eval_refuses_bad_noise_and_empty_levels(tmp_path):
    one_line_error(passnav("eval", "--noise", 1.5), "--noise")
    (tmp_path / "empty").mkdir()
    r = passnav("eval", "--levels", tmp_path / "empty", "--sets", 1, "--episodes", 1)
    assert r.returncode == 2


def test_eval_step_limit_option(tmp_path, monkeypatch):
    one_line_error(passnav("eval", "--max-steps", "soon", "--sets", "1", "--episodes", "1"),
                   "--max-steps", "soon")
    monkeypatch.chdir(ROOT)  # in this process (the error above: a user's)
    r = CliRunner().invoke(app, ["eval", "--max-steps", "auto", "--levels", "levels/heldout",
                                 "--sets", "1", "--episodes", "1", "--workers", "1",
                                 "--out", str(tmp_path / "e")])
    assert r.exit_code == 0, r.output
    result = json.loads((tmp_path / "e.json").read_text())["results"][0]
    assert result["levels"] == "levels/heldout" and result["timeout"]["mean"] == 0.0


def test_eval_flight_option(tmp_path, monkeypatch):
    """The sphere's shipped pilot (trained in the 240 Hz Euler flight) flies it by default;
    --flight current flies today's 40 Hz exact-gain physics instead, recorded in the report."""
    one_line_error(passnav("eval", "--flight", "fast", "--sets", "1", "--episodes", "1"),
                   "--flight", "fast")
    drones = {}
    monkeypatch.chdir(ROOT)
    for flight in ("trained", "current"):  # in this process (the error above: a user's)
        r = CliRunner().invoke(app, ["eval", "--flight", flight, "--drone", "sphere",
                                     "--levels", "levels/main",
                                     "--sets", "1", "--episodes", "1", "--workers", "1",
                                     "--out", str(tmp_path / flight)])
        assert r.exit_code == 0, r.output
        data = json.loads((tmp_path / f"{flight}.json").read_text())
        assert data["meta"]["flight"] == flight
        assert data["results"][0]["success"]["mean"] == 1.0
        drones[flight] = data["meta"]["drone"]
    assert (drones["trained"]["physics_hz"], drones["trained"]["response"]) == (240, "euler")
    assert (drones["current"]["physics_hz"], drones["current"]["response"]) == (40, "exact")
