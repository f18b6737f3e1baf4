"""`passnav generate` and `passnav levels ...` from the command line, as a user runs them."""

from __future__ import annotations

from pathlib import Path

from helpers import EXAMPLES, LEVELS, passnav
from typer.testing import CliRunner

from passnav.cli import app


def in_process(*args):
    """A command that succeeds, run in this process (the user's subprocess path is tested by
    the error cases beside it)."""
    r = CliRunner().invoke(app, [str(a) for a in args])
    assert r.exit_code == 0, r.output
    return r


def tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_generate_twice_gives_identical_bytes_and_valid_levels(tmp_path):
    out = tmp_path / "x"
    r = in_process("generate", "--shape", "sphere", "--count", 3, "--seed", 7, "--out", out)
    assert "level_002" in r.output
    first = tree(out)
    r = passnav("generate", "--shape", "sphere", "--count", 3, "--seed", 7, "--out", out)
    assert r.returncode == 2 and "--force" in r.stderr and "Traceback" not in r.stderr
    in_process("generate", "--shape", "sphere", "--count", 3, "--seed", 7, "--out", out,
               "--force")
    assert tree(out) == first
    r = passnav("levels", "validate", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count(" ok ") == 3


def test_generate_from_config_file_with_flag_override(tmp_path):
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("shape: mixed\nwalls: 3\nseed: 4\n")
    r = passnav("generate", "--config", cfg, "--walls", 2, "--out", tmp_path / "o")
    assert r.returncode == 0, r.stderr
    assert len(list((tmp_path / "o" / "level_000" / "meshes").iterdir())) == 2


def test_generate_shift_bounds_take_metres_or_none(tmp_path):
    """--max-lateral-shift none lifts the bound: consecutive passages then shift further
    than the default 1.2 m allows (the wide space's corridors)."""
    import yaml

    def shifts(*flags):
        out = tmp_path / "_".join(flags or ("default",))
        in_process("generate", "--walls", 8, "--seed", 6, "--count", 3, "--no-map", *flags,
                   "--out", out)
        ys = [[w["passage"]["y"] for w in yaml.safe_load((d / "level.yaml").read_text())["walls"]]
              for d in sorted(out.iterdir())]
        return max(abs(a - b) for y in ys for a, b in zip(y, y[1:]))

    assert shifts() <= 1.2 + 1e-9 < shifts("--max-lateral-shift", "none")
    assert shifts("--max-lateral-shift", "0.5") <= 0.5 + 1e-9
    r = passnav("generate", "--max-lateral-shift", "far", "--out", tmp_path / "bad")
    assert r.returncode == 2 and "--max-lateral-shift" in r.stderr and "far" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_bad_generator_input_is_one_line_error(tmp_path):
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("shape: cube\nwals: 3\n")
    r = passnav("generate", "--config", cfg, "--out", tmp_path / "o")
    assert r.returncode == 2
    assert "gen.yaml" in r.stderr and "wals" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    r = passnav("generate", "--shape", "hexagon", "--out", tmp_path / "o")
    assert r.returncode == 2 and "shape" in r.stderr and "hexagon" in r.stderr
    assert not (tmp_path / "o").exists()


def test_validate_reports_a_broken_level(tmp_path):
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(LEVELS / "main" / "level_003", bad)
    (bad / "meshes" / "wall_02.obj").unlink()
    r = passnav("levels", "validate", bad)
    assert r.returncode == 1
    assert "walls.2.mesh" in r.stdout.replace("\n", "")
    r = passnav("levels", "validate", tmp_path / "missing")
    assert r.returncode == 2 and "no such level" in r.stderr


def test_show_prints_summary_and_map_path():
    r = passnav("levels", "show", EXAMPLES / "hand_written")
    assert r.returncode == 0, r.stderr
    assert "hand_written" in r.stdout and "map.png" in r.stdout


def test_build_hand_written_level(tmp_path):
    import shutil

    d = tmp_path / "hw"
    d.mkdir()
    shutil.copy(EXAMPLES / "hand_written" / "level.yaml", d / "level.yaml")
    r = passnav("levels", "build", d)
    assert r.returncode == 0, r.stderr
    assert tree(d) == tree(EXAMPLES / "hand_written")


def test_levels_check_flies_the_teacher_and_fails_on_a_failed_flight(tmp_path):
    """`passnav levels check --teacher`: every level flown from --starts random starts, each
    flight in the JSON; exit 1 and a FAILED line per flight it fails (a step limit too
    short to reach the wall here)."""
    import json

    from passnav.core.files import shown_path

    out = tmp_path / "flights.json"
    r = in_process("levels", "check", "--teacher", EXAMPLES / "mixed", "--starts", 2,
                   "--closing-time", 1.5, "--lookahead", "blend", "--out", out)
    assert "4/4 scripted flights succeeded on 2 levels" in r.output
    data = json.loads(out.read_text())
    assert data["source"] == [shown_path(EXAMPLES / "mixed")] and data["drone"] == "sphere"
    assert data["teacher"]["lookahead"] == "blend" and len(data["flights"]) == 4
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("walls: 2\n")
    r = CliRunner().invoke(app, ["levels", "check", "--teacher", "--generator", str(cfg),
                                 "--count", "2", "--starts", "1", "--max-steps", "3"])
    assert r.exit_code == 1, r.output
    assert r.output.count("FAILED level_") == 2 and "time limit after 3 steps" in r.output
    r = passnav("levels", "check", LEVELS / "main")
    assert r.returncode == 2 and "--teacher" in r.stderr and "Traceback" not in r.stderr


def test_levels_check_flies_gusts_as_air_speed_on_the_quadrotor(tmp_path):
    """--gust M/S sets disturbances.gust_speed (recorded in the JSON); with the legacy push
    (--wind) too it is a one-line error, exit 2."""
    import json

    out = tmp_path / "flights.json"
    r = in_process("levels", "check", "--teacher", EXAMPLES / "mixed", "--starts", 1,
                   "--closing-time", 1.5, "--lookahead", "blend", "--drone", "quadrotor",
                   "--gust", 5, "--out", out)
    assert "2/2 scripted flights succeeded on 2 levels" in r.output, r.output
    data = json.loads(out.read_text())
    assert data["gust"] == 5.0 and data["wind"] == 0.0 and data["drone"] == "quadrotor"
    r = passnav("levels", "check", "--teacher", EXAMPLES / "mixed", "--gust", "5",
                "--wind", "1")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "two wind models" in r.stderr.strip().splitlines()[-1]
