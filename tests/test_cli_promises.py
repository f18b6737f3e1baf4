"""The CLI the design promises: `train --curriculum` alone, `noise-test`, literal error hints."""

from __future__ import annotations

import os
import subprocess
import sys
from types import SimpleNamespace

import pytest
from helpers import LEVELS, ROOT
from typer.main import get_command
from typer.testing import CliRunner

from passnav.cli import RECOMMENDED_CURRICULUM, app

runner = CliRunner()


def passnav(*args, code: str | None = None, cwd=ROOT) -> subprocess.CompletedProcess:
    """``python -m passnav ARGS`` (or ``code`` run before the CLI's main), as a user runs it."""
    prelude = code or ""
    script = f"import sys\n{prelude}\nsys.argv = ['passnav', *sys.argv[1:]]\n" \
             "from passnav.cli import main\nmain()\n"
    return subprocess.run([sys.executable, "-c", script, *map(str, args)], capture_output=True,
                          text=True, env={**os.environ, "COLUMNS": "200"}, cwd=cwd,
                          timeout=300)


@pytest.fixture
def trained(monkeypatch):
    """Run `passnav train ...` in process with training replaced; returns the configs seen."""
    seen = []

    def fake_train(cfg, out, resume=False, progress=True):
        seen.append(cfg)
        return SimpleNamespace(global_step=0, updates=0, final_checkpoint=out / "final.pt")

    monkeypatch.setattr("passnav.training.train.train", fake_train)

    def train(*args):
        result = runner.invoke(app, ["train", "--levels", str(LEVELS / "main"), *map(str, args)])
        assert result.exit_code == 0, result.output
        return seen.pop().curriculum.kind

    return train


def test_curriculum_alone_trains_the_recommended_one(trained, tmp_path):
    assert RECOMMENDED_CURRICULUM == "random"
    assert trained("--curriculum", "--out", tmp_path / "a") == "random"  # followed by an option
    assert trained("--out", tmp_path / "b", "--curriculum") == "random"  # last on the line
    assert trained("--curriculum", "--steps", 64, "--out", tmp_path / "c") == "random"


@pytest.mark.parametrize("kind", ["ladder", "plr", "random"])
def test_curriculum_with_a_value_still_chooses(trained, tmp_path, kind):
    assert trained("--curriculum", kind, "--out", tmp_path / "a") == kind
    assert trained(f"--curriculum={kind}", "--out", tmp_path / "b") == kind


def test_curriculum_alone_is_the_pilot_recipe_and_no_flag_is_the_paper(monkeypatch, tmp_path):
    from passnav.training.config import resolve_config

    seen = []
    monkeypatch.setattr("passnav.training.train.train", lambda cfg, out, **_: seen.append(cfg)
                        or SimpleNamespace(global_step=0, updates=0, final_checkpoint=out))
    for args in (["--curriculum"], []):
        result = runner.invoke(app, ["train", *args, "--out", str(tmp_path / "r")])
        assert result.exit_code == 0, result.output
    assert seen[0] == resolve_config("dagger_quad")  # the shipped pilot's recipe, whole
    assert seen[0].env.drone.model == "quadrotor"  # on the default body
    assert seen[0].algo == "dagger" and seen[0].curriculum.kind == "random"
    assert seen[0].run.total_timesteps == 80_000
    assert seen[1] == resolve_config("paper")  # Table 1 stays the plain default


def test_no_curriculum_trains_on_the_levels(trained, tmp_path):
    assert trained("--out", tmp_path / "a") == "none"


def test_a_bad_curriculum_is_one_line_naming_the_choices(tmp_path):
    r = passnav("train", "--curriculum", "ladderr", "--out", tmp_path / "x")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    line, = r.stderr.strip().splitlines()
    assert "ladderr" in line and "ladder, plr, random" in line and "plr" in line


def test_noise_test_is_robustness_under_the_design_name():
    registered = {c.name or c.callback.__name__: c.callback for c in app.registered_commands}
    assert registered["noise-test"] is registered["robustness"]  # one implementation, two names
    commands = get_command(app).commands
    noise_test, robustness = commands["noise-test"], commands["robustness"]
    assert [p.name for p in noise_test.params] == [p.name for p in robustness.params]
    r = passnav("noise-test", "--noise", 2)
    assert r.returncode == 2 and "--noise must be within [0, 1], got 2" in r.stderr


def test_help_and_readme_show_the_promised_commands():
    top = runner.invoke(app, ["--help"], env={"COLUMNS": "200"}).output
    assert "noise-test" in top and "robustness" in top
    train = runner.invoke(app, ["train", "--help"], env={"COLUMNS": "200"}).output
    assert "--curriculum alone is the shipped pilot's recipe: DAgger" in " ".join(train.split())
    noise = runner.invoke(app, ["noise-test", "--help"], env={"COLUMNS": "200"}).output
    assert "--noise" in noise and "--levels" in noise and "--out" in noise
    readme = (ROOT / "README.md").read_text()
    table = readme[readme.index("## Commands"):readme.index("Every command has `--help`")]
    assert "`passnav train --curriculum`" in table and "`passnav noise-test`" in table


def test_error_hints_print_literally(tmp_path):
    # rich read `[export]` as markup and printed `pip install "passnav"`
    r = passnav("export", "--onnx", tmp_path / "a.onnx", code="sys.modules['onnx'] = None")
    assert r.returncode == 2, r.stderr
    assert r.stderr.strip() == 'error: onnx is not installed: pip install "passnav[export]"'


def test_paths_with_brackets_print_literally(tmp_path):
    odd = tmp_path / "[bold]runs[/bold]" / "[/]x"
    r = passnav("levels", "show", odd)  # a PassnavError, printed by main()
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"{odd}: no such level or level set" in r.stderr
    r = passnav("plot", odd)  # fail() in a command
    assert r.returncode == 2 and f"{odd / 'metrics.csv'}: file not found" in r.stderr
    r = passnav("generate", "--walls", 1, "--no-map", "--out", "[green]set[/]", cwd=tmp_path)
    assert r.returncode == 0, r.stderr  # the path is a table title, and a level set on disk
    assert "written to [green]set[/]" in r.stdout and (tmp_path / "[green]set[/]").is_dir()


def test_report_names_keep_their_dots_and_eval_never_replaces_a_report_silently(tmp_path):
    from passnav.core.files import report_path

    assert report_path(tmp_path / "eval_v1.5", ".json") == tmp_path / "eval_v1.5.json"
    assert report_path(tmp_path / "eval.json", ".csv") == tmp_path / "eval.csv"
    assert report_path("runs/cmp", ".md") == report_path("runs/cmp.md", ".md")
    (tmp_path / "eval_v1.5.csv").write_text("mine\n")
    for command in ("eval", "bench"):  # refused before any work, the file untouched
        r = passnav(command, "--out", tmp_path / "eval_v1.5")
        assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
        assert r.stderr.strip() == (f"error: --out {tmp_path / 'eval_v1.5'}: "
                                    f"{tmp_path / 'eval_v1.5.csv'} exists; pass --force to "
                                    "replace it")
    assert (tmp_path / "eval_v1.5.csv").read_text() == "mine\n"
