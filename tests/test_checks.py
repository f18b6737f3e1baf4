"""``check_level`` (passnav/sim/checks.py) says "ok" to a good level and names each broken one.

Every broken level starts as a real written level (``passnav.levels.writers.write_level``)
whose files are then edited the way a hand-made or half-exported level goes wrong.
"""

from __future__ import annotations

import re

import pytest
import trimesh

from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.writers import write_level
from passnav.sim.checks import check_level


@pytest.fixture()
def level_dir(tmp_path):
    """A fresh two-wall cube level in ``tmp_path/level``."""
    out = tmp_path / "level"
    write_level(layout(GeneratorConfig(walls=2, seed=11)), out, with_map=False)
    return out


def test_written_level_is_ok(level_dir):
    report = check_level(level_dir)
    assert report.ok, report.problems
    assert report.problems == [] and report.checks >= 2 + 1 + 2 * 4


def test_wall_link_without_concave_is_reported(level_dir):
    """Without ``concave="yes"`` PyBullet fills the wall's convex hull: the passage is solid."""
    urdf = level_dir / "level.urdf"
    text = urdf.read_text()
    assert text.count('concave="yes"') == 4  # link + collision tag, two walls
    urdf.write_text(text.replace(' concave="yes"', "", 2))  # wall_00 only
    report = check_level(level_dir)
    assert not report.ok
    assert any("wall 0" in p and "passage centre" in p and "collides" in p for p in report.problems), \
        report.problems
    assert not any("wall 1" in p for p in report.problems), report.problems


def test_leaky_mesh_is_reported(level_dir):
    path = level_dir / "meshes" / "wall_01.obj"
    mesh = trimesh.load(path, force="mesh", process=True)
    assert mesh.is_watertight
    mesh.update_faces(list(range(2, len(mesh.faces))))  # punch a hole: drop two faces
    mesh.export(path)
    assert not trimesh.load(path, force="mesh", process=True).is_watertight
    report = check_level(level_dir)
    assert not report.ok
    assert any("wall_01.obj" in p and "not watertight" in p for p in report.problems), \
        report.problems


@pytest.mark.parametrize("edit", ["drop_link", "extra_link"])
def test_wall_link_count_mismatch_is_reported(level_dir, edit):
    urdf = level_dir / "level.urdf"
    text = urdf.read_text()
    wall_1 = re.search(r'<link name="wall_01".*?</joint>', text, flags=re.S).group(0)
    if edit == "drop_link":
        text = text.replace(wall_1, "")
    else:
        text = text.replace(wall_1, wall_1 + "\n" + wall_1.replace("wall_01", "wall_02")
                            .replace("fix_01", "fix_02").replace("meshes/wall_02", "meshes/wall_01"))
    urdf.write_text(text)
    report = check_level(level_dir)
    assert not report.ok
    links = 1 if edit == "drop_link" else 3
    assert any(f"{links} wall links for 2 walls" in p for p in report.problems), report.problems
