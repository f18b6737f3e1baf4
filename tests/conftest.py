from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LEVELS = ROOT / "levels"
EXAMPLES = ROOT / "examples" / "levels"


@pytest.fixture(scope="session")
def sphere_set(tmp_path_factory) -> Path:
    """Three generated sphere levels (seed 7), shared by the tests of a session."""
    from passnav.levels.generator import GeneratorConfig
    from passnav.levels.writers import generate_set

    out = tmp_path_factory.mktemp("levels") / "spheres"
    generate_set(GeneratorConfig(shape="sphere", seed=7), out, 3)
    return out
