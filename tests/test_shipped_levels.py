"""The shipped level sets are exactly what their documented commands produce.

The spec is package data (``passnav/data/level_sets.yaml``; the root ``levels.yaml`` links to
it) and is parsed by :mod:`passnav.levels.shipped`, the code an installed package uses to
generate a set into the user cache on first use.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import yaml
from helpers import LEVELS, ROOT

from passnav.levels import shipped as spec
from passnav.levels.model import discover_all, discover_levels
from passnav.levels.writers import generate_set
from passnav.sim.checks import check_level

MANIFEST = spec.shipped_sets()


def test_the_spec_is_package_data_and_the_root_file_links_to_it():
    assert spec.spec_path() == ROOT / "passnav" / "data" / "level_sets.yaml"
    root = ROOT / "levels.yaml"
    assert root.is_symlink() and os.readlink(root) == "passnav/data/level_sets.yaml"
    assert sorted(yaml.safe_load(root.read_text())) == sorted(MANIFEST) == [
        "gen1", "gen2", "heldout", "heldout_wide", "main"]


#: Sets regenerated in part in CI (every STRIDE-th level; each level depends only on (seed,
#: index), so a level regenerates alone): heldout_wide's 200 corridors of up to 15 walls take
#: ~50 s whole. `python scripts/make_levels.py && git status levels/` checks every level.
STRIDE = {"heldout_wide": 4}


@pytest.mark.parametrize("name", sorted(MANIFEST))
@pytest.mark.slow
def test_regenerating_gives_the_same_bytes(tmp_path, name):
    cfg, count, with_map = spec.generator_options(MANIFEST[name])
    shipped = LEVELS / name
    assert sorted(d.name for d in shipped.iterdir()) == [f"level_{i:03d}" for i in range(count)]
    if name not in STRIDE:
        out = tmp_path / name
        generate_set(cfg, out, count, with_map=with_map)
        files = sorted(p.relative_to(shipped) for p in shipped.rglob("*") if p.is_file())
        assert files == sorted(p.relative_to(out) for p in out.rglob("*") if p.is_file())
        for rel in files:
            assert (out / rel).read_bytes() == (shipped / rel).read_bytes(), f"{name}/{rel} differs"
        return
    from passnav.levels.generator import layout
    from passnav.levels.writers import level_files

    assert not with_map
    for i in range(0, count, STRIDE[name]):
        level_dir = shipped / f"level_{i:03d}"
        files = level_files(layout(cfg, i, name=level_dir.name), cfg.sphere_subdivisions)
        assert sorted(files) == sorted(str(p.relative_to(level_dir)) for p in
                                       level_dir.rglob("*") if p.is_file())
        for rel, data in files.items():
            assert (level_dir / rel).read_bytes() == data, f"{name}/{level_dir.name}/{rel} differs"


@pytest.mark.parametrize("name", ["main", "gen1", "gen2", pytest.param("heldout", marks=pytest.mark.slow),
                                  pytest.param("heldout_wide", marks=pytest.mark.slow)])
def test_shipped_levels_validate(name):
    for d in sorted(Path(LEVELS / name).iterdir())[::STRIDE.get(name, 1)]:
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
    assert not main & layouts("heldout")
    assert not layouts("heldout_wide") & (main | layouts("heldout"))


def test_the_held_out_suite_spans_the_generator_space():
    walls, shapes, shades = set(), set(), set()
    for d in (LEVELS / "heldout").iterdir():
        data = yaml.safe_load((d / "level.yaml").read_text())
        walls.add(len(data["walls"]))
        shapes |= {w["passage"]["shape"] for w in data["walls"]}
        shades.add(data["walls"][0]["appearance"]["shade"] > 0.5)  # light-first or dark-first
    assert len(list((LEVELS / "heldout").iterdir())) >= 100
    assert walls == set(range(3, 9)) and shapes == {"cube", "sphere"} and shades == {True, False}


def test_the_wide_suite_spans_the_wide_space():
    """levels/heldout_wide: 200 corridors of 1-15 walls, 3-6 m apart, openings >= 1.0 m,
    cube and sphere, with consecutive shifts beyond the whole space's 1.2 m bound."""
    from passnav.evaluation.difficulty import measures
    from passnav.levels.model import load_level

    dirs = sorted((LEVELS / "heldout_wide").iterdir())
    assert len(dirs) == 200
    levels = [load_level(d) for d in dirs]
    walls = {len(lvl.walls) for lvl in levels}
    shapes = {w.passage.shape for lvl in levels for w in lvl.walls}
    m = [measures(lvl) for lvl in levels]
    assert walls == set(range(1, 16)) and shapes == {"cube", "sphere"}
    assert min(x["passage"] for x in m) >= 1.0
    assert 3.0 <= min(x["spacing"] for x in m if x["walls"] > 1)
    assert max(x["spacing"] for x in m if x["walls"] > 1) <= 6.0
    assert max(abs(a.passage.y - b.passage.y) for lvl in levels
               for a, b in zip(lvl.walls, lvl.walls[1:])) > 1.2


# -- the shipped sets outside a checkout: generated into the user cache on first use ---------
TINY = {"tiny": ("--walls", "1", "--seed", "4", "--no-map")}


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty cache and a working directory without levels/; the spec gains a tiny set."""
    monkeypatch.setenv(spec.CACHE_ENV, str(tmp_path / "cache"))
    monkeypatch.setattr(spec, "shipped_sets", lambda: {**MANIFEST, **TINY})
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    return tmp_path / "cache"


def test_in_a_checkout_levels_main_is_the_checkout_set(monkeypatch, tmp_path):
    monkeypatch.setenv(spec.CACHE_ENV, str(tmp_path / "cache"))
    monkeypatch.chdir(ROOT)
    assert discover_levels("levels/main")[0] == Path("levels/main/level_000")
    assert spec.missing_shipped_set("levels/main") is None
    assert not (tmp_path / "cache").exists()


def test_a_missing_shipped_set_is_generated_once_into_the_cache(cache):
    assert spec.missing_shipped_set("levels/tiny") == "tiny"
    (found,) = discover_levels("levels/tiny")
    where = spec.cached_set_path("tiny")
    assert found == where / "level_000" and where.parent == cache / "levels"
    assert where.name.startswith("tiny-") and len(where.name) == len("tiny-") + 12
    assert spec.missing_shipped_set("tiny") is None
    assert discover_all(["tiny", "levels/tiny"]) == [found, found]  # reused, not regenerated
    assert [p.name for p in (cache / "levels").iterdir()] == [where.name]  # no temp dirs left
    cfg, count, with_map = spec.generator_options(TINY["tiny"])
    (ref,) = generate_set(cfg, Path("ref"), count, with_map=with_map)
    for f in ("level.yaml", "level.urdf", "meshes/wall_00.obj"):
        assert (found / f).read_bytes() == (ref.root / f).read_bytes()


def test_two_processes_racing_both_get_a_complete_set(cache, monkeypatch):
    import passnav.levels.writers as writers

    real = writers.generate_set

    def slow_loser(cfg, out, count, **kw):  # another process renames its copy in first
        real(cfg, spec.cached_set_path("tiny"), count, **kw)
        return real(cfg, out, count, **kw)

    monkeypatch.setattr(writers, "generate_set", slow_loser)
    (found,) = discover_levels("levels/tiny")
    assert (found / "level.urdf").is_file()
    assert [p.name for p in (cache / "levels").iterdir()] == [spec.cached_set_path("tiny").name]


def test_other_missing_paths_still_fail_and_nothing_is_printed(cache, capsys):
    for path in ("levels/nope", "elsewhere/main", "/levels/main", "levels/main/level_000"):
        with pytest.raises(Exception, match="no such level or level set"):
            discover_levels(path)
    assert not cache.exists()
    discover_levels("tiny")
    assert capsys.readouterr() == ("", "")
