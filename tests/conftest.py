"""Fixtures and hooks only; shared helper functions and constants are in tests/helpers.py."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

# Make ``from helpers import ...`` (and rl_toy_env) work however pytest is started,
# also under --import-mode=importlib, which does not put test directories on sys.path.
TESTS = str(Path(__file__).resolve().parent)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)


@pytest.fixture(scope="session")
def sphere_set(tmp_path_factory) -> Path:
    """Three generated sphere levels (seed 7), shared by the tests of a session."""
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.writers import generate_set

    out = tmp_path_factory.mktemp("levels") / "spheres"
    generate_set(GeneratorConfig(shape="sphere", seed=7), out, 3)
    return out
