"""The shipped level sets are exactly what their documented commands produce."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from passnav.levels.generator import GeneratorConfig
from passnav.levels.writers import generate_set
from passnav.sim.checks import check_level
from tests.conftest import LEVELS, ROOT

MANIFEST = yaml.safe_load((ROOT / "levels.yaml").read_text())


def config_from_args(args: list[str]) -> tuple[GeneratorConfig, int]:
    opts = dict(zip(args[::2], args[1::2]))
    return GeneratorConfig(shape=opts["--shape"], seed=int(opts["--seed"])), int(opts["--count"])


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_regenerating_gives_the_same_bytes(tmp_path, name):
    cfg, count = config_from_args(MANIFEST[name]["args"])
    out = tmp_path / name
    generate_set(cfg, out, count)
    shipped = LEVELS / name
    files = sorted(p.relative_to(shipped) for p in shipped.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(out) for p in out.rglob("*") if p.is_file())
    for rel in files:
        assert (out / rel).read_bytes() == (shipped / rel).read_bytes(), f"{name}/{rel} differs"


@pytest.mark.parametrize("name", ["main", "gen1", "gen2"])
def test_shipped_levels_validate(name):
    for d in sorted(Path(LEVELS / name).iterdir()):
        report = check_level(d)
        assert report.ok, report.problems


def test_held_out_sets_differ_from_training():
    def layouts(name):
        out = set()
        for d in (LEVELS / name).iterdir():
            data = yaml.safe_load((d / "level.yaml").read_text())
            out.add(tuple((w["passage"]["y"], w["passage"]["z"]) for w in data["walls"]))
        return out

    main = layouts("main")
    assert not main & layouts("gen1") and not main & layouts("gen2")
