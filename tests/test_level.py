"""The level model: schema, geometry rules and one-line errors on bad input."""

from __future__ import annotations

import shutil

import pytest
import yaml
from helpers import EXAMPLES, LEVELS

from passnav.core.errors import PassnavError
from passnav.levels.model import discover_levels, load_level


def edit_level(src, dst, mutate):
    shutil.copytree(src, dst)
    data = yaml.safe_load((dst / "level.yaml").read_text())
    mutate(data)
    (dst / "level.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    return dst


def error_of(path) -> str:
    with pytest.raises(PassnavError) as exc:
        load_level(path)
    msg = str(exc.value)
    assert "\n" not in msg and "Traceback" not in msg
    return msg


SRC = LEVELS / "main" / "level_000"


def test_shipped_level_loads():
    lvl = load_level(SRC)
    assert lvl.format_version == 1 and len(lvl.walls) == 5
    assert [w.x for w in lvl.walls] == sorted(w.x for w in lvl.walls)


def test_hand_written_example_loads():
    lvl = load_level(EXAMPLES / "hand_written")
    assert lvl.shapes == {"cube", "sphere"}


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda d: d.update(colour="red"), "colour"),  # unknown key
        (lambda d: d["walls"][0]["passage"].update(flavour=1), "walls.0.passage.flavour"),
        (lambda d: d["walls"][1].update(thickness="thick"), "walls.1.thickness"),  # wrong type
        (lambda d: d["walls"][2]["passage"].update(y=2.9), "walls.2.passage.y"),  # outside
        (lambda d: d["walls"][0]["passage"].update(z=3.6), "walls.0.passage.z"),
        (lambda d: d["walls"][0]["passage"].update(size=-1.0), "walls.0.passage.size"),
        (lambda d: d["walls"][0]["passage"].update(size=0.55), "walls.0.passage.size"),  # narrow
        (lambda d: d["corridor"].update(width=-6), "corridor.width"),
        (lambda d: d["walls"][1].update(x=d["walls"][0]["x"] + 0.5), "walls.1.x"),  # spacing
        (lambda d: d["walls"].reverse(), "walls.1.x"),  # order
        (lambda d: d["walls"][0].update(mesh="/etc/passwd"), "walls.0.mesh"),  # absolute
        (lambda d: d["walls"][0].update(mesh="../../x.obj"), "walls.0.mesh"),  # escaping
        (lambda d: d["walls"][0].update(mesh="meshes/missing.obj"), "walls.0.mesh"),  # missing
        (lambda d: d.update(format_version=9), "format_version"),
        (lambda d: d.update(exit_x=100.0), "exit_x"),
    ],
)
def test_bad_level_gives_one_line_error_naming_file_and_field(tmp_path, mutate, field):
    bad = edit_level(SRC, tmp_path / "bad", mutate)
    msg = error_of(bad)
    assert str(bad / "level.yaml") in msg
    assert field in msg


def test_sphere_opening_is_narrower_at_the_faces():
    lvl = load_level(LEVELS / "gen2" / "level_000")
    w = lvl.walls[0]
    assert w.passage.shape == "sphere"
    assert w.passage.opening(w.thickness) < w.passage.size


def test_yaml_is_read_with_safe_load(tmp_path):
    bad = edit_level(SRC, tmp_path / "bad", lambda d: None)
    (bad / "level.yaml").write_text("!!python/object/apply:os.system ['echo pwned']\n")
    assert "invalid YAML" in error_of(bad)


def test_level_set_discovery_and_empty_set(tmp_path):
    assert len(discover_levels(LEVELS / "main")) == 20
    assert discover_levels(SRC) == [SRC]
    (tmp_path / "empty").mkdir()
    with pytest.raises(PassnavError, match="empty level set"):
        discover_levels(tmp_path / "empty")
    with pytest.raises(PassnavError, match="no such level"):
        discover_levels(tmp_path / "nope")
