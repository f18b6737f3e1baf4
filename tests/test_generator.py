"""The procedural generator: valid levels, watertight meshes, determinism, atomic output."""

from __future__ import annotations

from pathlib import Path

import pybullet as pb
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from passnav.core.errors import PassnavError
from passnav.core.models import load_model
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.model import DRONE_RADIUS, load_level
from passnav.levels.writers import generate_set, level_files, wall_mesh
from passnav.sim.checks import check_level, solid_point


def tree_bytes(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_same_seed_gives_identical_bytes(tmp_path, sphere_set):
    again = tmp_path / "again"
    generate_set(GeneratorConfig(shape="sphere", seed=7), again, 3)
    a, b = tree_bytes(sphere_set), tree_bytes(again)
    assert a.keys() == b.keys() and len(a) == 3 * 8  # yaml, urdf, map, 5 meshes per level
    assert a == b
    other = tmp_path / "other"
    generate_set(GeneratorConfig(shape="sphere", seed=8), other, 1, with_map=False)
    assert tree_bytes(other)["level_000/level.yaml"] != a["level_000/level.yaml"]


def test_generated_set_validates_end_to_end(sphere_set):
    for d in sorted(sphere_set.iterdir()):
        report = check_level(d)
        assert report.ok, report.problems
        assert report.checks >= 20


def test_wall_meshes_are_watertight_with_a_hole(sphere_set):
    lvl = load_level(sphere_set / "level_000")
    for i, w in enumerate(lvl.walls):
        mesh = trimesh.load(lvl.mesh_path(i), force="mesh")
        assert mesh.is_watertight
        slab = w.thickness * lvl.corridor.width * lvl.corridor.height
        hole = 4 / 3 * 3.14159 * (w.passage.size / 2) ** 3
        assert mesh.volume < slab - 0.5 * hole * w.thickness  # something was cut out


def test_raycast_passes_through_passages_and_hits_solid_wall(sphere_set):
    lvl = load_level(sphere_set / "level_001")
    c = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(lvl.urdf_path), useFixedBase=True, physicsClientId=c)
        for i, w in enumerate(lvl.walls):
            p = w.passage
            hit = pb.rayTest([w.x - 1, p.y, p.z], [w.x + 1, p.y, p.z], physicsClientId=c)[0]
            assert hit[0] == -1, f"wall {i}: ray through passage centre hit {hit}"
            sy, sz = solid_point(lvl, i)
            hit = pb.rayTest([w.x - 1, sy, sz], [w.x + 1, sy, sz], physicsClientId=c)[0]
            assert hit[0] == body and hit[1] == i, f"wall {i}: ray through solid wall missed"
    finally:
        pb.disconnect(c)


def test_collision_is_concave_not_convex_hull(sphere_set):
    """A drone-sized sphere in the hole touches nothing; a convex hull would fill the hole."""
    lvl = load_level(sphere_set / "level_002")
    c = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(lvl.urdf_path), useFixedBase=True, physicsClientId=c)
        shape = pb.createCollisionShape(pb.GEOM_SPHERE, radius=DRONE_RADIUS, physicsClientId=c)
        for w in lvl.walls:
            probe = pb.createMultiBody(0, shape, basePosition=[w.x, w.passage.y, w.passage.z],
                                       physicsClientId=c)
            assert not pb.getClosestPoints(probe, body, 0.0, physicsClientId=c)
            pb.resetBasePositionAndOrientation(probe, [w.x, w.passage.y + w.passage.size / 2,
                                                       w.passage.z], [0, 0, 0, 1],
                                               physicsClientId=c)
            assert pb.getClosestPoints(probe, body, 0.0, physicsClientId=c)  # on the rim
            pb.removeBody(probe, physicsClientId=c)
    finally:
        pb.disconnect(c)


def test_default_layout_takes_about_98_actions():
    lvl = layout(GeneratorConfig())
    actions = (lvl.exit_x - lvl.start.x) / (0.4 * 0.5)
    assert 95 <= actions <= 105


def test_consecutive_walls_have_distinct_shades():
    lvl = layout(GeneratorConfig(seed=3))
    shades = [w.appearance.shade for w in lvl.walls]
    assert all(abs(a - b) > 0.2 for a, b in zip(shades, shades[1:]))


def test_level_files_hold_every_wall_mesh_for_both_shapes():
    # Speed is measured by benchmarks/level_generation.py, not asserted here.
    for shape in ("cube", "sphere"):
        lvl = layout(GeneratorConfig(shape=shape, seed=1), 0)
        files = level_files(lvl)
        meshes = [w.mesh for w in lvl.walls]
        assert set(meshes) <= set(files) and len(files) == len(meshes) + 2
        assert all(files[m].startswith(b"v ") or b"\nv " in files[m] for m in meshes)


def test_refuses_non_empty_output_and_leaves_nothing_partial(tmp_path, monkeypatch):
    out = tmp_path / "set"
    out.mkdir()
    (out / "keep.txt").write_text("user data")
    with pytest.raises(PassnavError, match="--force"):
        generate_set(GeneratorConfig(), out, 2)
    assert (out / "keep.txt").read_text() == "user data"

    import passnav.levels.writers as gen

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(gen, "wall_mesh", boom)
    fresh = tmp_path / "fresh"
    with pytest.raises(RuntimeError):
        generate_set(GeneratorConfig(), fresh, 2, with_map=False)
    assert not fresh.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["set"]  # no temp directory left behind


offsets = st.tuples(st.floats(-3, 3), st.floats(-3, 3)).map(lambda t: (min(t), max(t)))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    shape=st.sampled_from(["cube", "sphere", "mixed"]),
    walls=st.integers(1, 8),
    size=st.tuples(st.floats(0.3, 4.5), st.floats(0.3, 4.5)).map(lambda t: (min(t), max(t))),
    lat=offsets,
    vert=offsets,
    spacing=st.tuples(st.floats(0.5, 6), st.floats(0.5, 6)).map(lambda t: (min(t), max(t))),
    thickness=st.floats(0.05, 1.0),
    seed=st.integers(0, 2**16),
)
def test_any_config_gives_a_valid_level_or_a_clear_refusal(shape, walls, size, lat, vert,
                                                           spacing, thickness, seed):
    try:
        cfg = GeneratorConfig(shape=shape, walls=walls, passage_size=size, lateral_offset=lat,
                              vertical_offset=vert, spacing=spacing, wall_thickness=thickness,
                              seed=seed)
        lvl = layout(cfg)
    except (PassnavError, ValueError) as exc:
        msg = str(exc).strip().splitlines()[-1]
        assert msg and "Traceback" not in msg
        return
    assert not lvl.geometry_problems()
    for i in range(len(lvl.walls)):
        assert wall_mesh(lvl, i).is_watertight


def test_wall_count_ranges_shade_order_and_corridor_shade():
    cfg = GeneratorConfig(walls="3-8", first_shade="random", corridor_shade=(0.4, 0.7),
                          dark_band=(0.05, 0.3), light_band=(0.6, 0.95), seed=11)
    levels = [layout(cfg, i) for i in range(60)]
    assert {len(lv.walls) for lv in levels} == set(range(3, 9))
    firsts = {lv.walls[0].appearance.shade > 0.5 for lv in levels}
    assert firsts == {True, False}  # both shade orders occur
    for lv in levels:  # consecutive walls always alternate bands
        shades = [w.appearance.shade for w in lv.walls]
        assert all((a > 0.5) != (b > 0.5) for a, b in zip(shades, shades[1:]))
        assert all(0.05 <= s <= 0.3 or 0.6 <= s <= 0.95 for s in shades)
        assert 0.4 <= lv.corridor.shade <= 0.7
    light = layout(GeneratorConfig(first_shade="light"), 0)
    dark = layout(GeneratorConfig(), 0)
    assert light.walls[0].appearance.shade > 0.5 > dark.walls[0].appearance.shade
    # only the appearance changed: the same passages
    assert [w.passage for w in light.walls] == [w.passage for w in dark.walls]
    assert GeneratorConfig(walls=(4, 4)).wall_range == (4, 4) == GeneratorConfig(walls=4).wall_range


@pytest.mark.parametrize("fields, message", [
    ({"walls": "3-x"}, "walls"),
    ({"walls": (6, 3)}, "walls"),
    ({"walls": 0}, "walls"),
    ({"dark_band": (0.2, 0.55), "light_band": (0.6, 0.9)}, "apart"),
    ({"corridor_shade": (0.5, 1.2)}, "corridor_shade"),
    ({"first_shade": "grey"}, "first_shade"),
])
def test_bad_generator_ranges_name_the_field(fields, message):
    with pytest.raises(PassnavError, match=message):
        load_model(GeneratorConfig, fields, "gen.yaml")
