"""``--help`` reads well in an 80-column terminal, for every command (issue 25): one line per
option where it fits, descriptions at least 30 characters wide, nothing cut with an
ellipsis, no ``<bool>`` on plain flags, no rich markup eaten, and ``passnav train --help``
short enough to read (<= 70 lines)."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from helpers import ROOT

COMMANDS = [[], ["generate"], ["levels"], ["levels", "validate"], ["levels", "build"],
            ["levels", "show"], ["train"], ["sweep"], ["compare"], ["plot"], ["eval"],
            ["robustness"], ["noise-test"], ["bench"], ["export"], ["demo"], ["analyze"],
            ["analyze", "failures"], ["analyze", "bearings"], ["analyze", "student"],
            ["analyze", "speed"], ["analyze", "envelope"], ["levels", "check"], ["ship"]]


def help_text(args: list[str]) -> str:
    """What ``COLUMNS=80 passnav ARGS --help`` prints."""
    from typer.testing import CliRunner

    from passnav.cli import app

    r = CliRunner().invoke(app, [*args, "--help"], env={"COLUMNS": "80"}, prog_name="passnav")
    assert r.exit_code == 0, r.output
    return r.output


@pytest.fixture(scope="module")
def helps() -> dict[str, str]:
    return {" ".join(c) or "passnav": help_text(c) for c in COMMANDS}


def test_every_help_fits_80_columns_uncut(helps):
    for name, text in helps.items():
        for line in text.splitlines():
            assert len(line) <= 80, f"{name}: {line!r} is wider than 80 columns"
            assert "…" not in line, f"{name}: {line!r} is cut"
            if not line.startswith("Usage:"):
                assert not line.rstrip().endswith("..."), f"{name}: {line!r} is cut"
        assert "<bool>" not in text, name
        assert "[/" not in text and "[bold" not in text, f"{name}: rich markup in the help"


def test_option_descriptions_are_at_least_30_characters_wide(helps):
    for name, text in helps.items():
        for line in text.splitlines():
            m = re.match(r"^(  -\S.*?\s{2,})(\S.*)$", line)  # "  --option META   description"
            if m:
                assert 80 - len(m[1]) >= 30, f"{name}: {line!r} leaves the text too narrow"


def test_train_help_is_short_and_names_its_choices(helps):
    text = helps["train"]
    assert len(text.splitlines()) <= 70
    assert "<ppo|sac|td3|ddpg|dagger>" in text and "<gray|depth|rgb>" in text


def test_the_preset_choices_are_the_presets():
    from passnav.cli.training import PRESETS
    from passnav.training.config import TRAIN_PRESETS

    assert PRESETS == tuple(TRAIN_PRESETS)


def test_the_real_command_in_an_80_column_terminal():
    """The same checks on what a terminal shows (Click wraps 2 columns short of COLUMNS)."""
    env = {**os.environ, "COLUMNS": "80"}
    r = subprocess.run([sys.executable, "-m", "passnav", "train", "--help"], cwd=ROOT,
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0
    lines = r.stdout.splitlines()
    assert len(lines) <= 70 and max(map(len, lines)) <= 80
