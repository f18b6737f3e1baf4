"""Procedural corridor levels: layouts from seeds, trimesh wall meshes, URDF and map image.

:func:`generate_level` is a pure function from a :class:`GeneratorConfig` (and an index in a
set) to a :class:`~passnav.level.Level` plus its wall meshes; :func:`write_level` and
:func:`write_level_set` put them on disk atomically. The same seed and config give
byte-identical files.

Default layout (documented choice, see ``docs/levels.md``): 5 walls 4 m apart, first wall 3.6 m
ahead of the start, exit line 0.4 m past the last wall, so a successful episode at the env's
0.4 m/s forward speed and 0.5 s actions takes about 98 actions, as in the paper. Passages are
2 m cubes (the learnable geometry of DESIGN.md's second probe); each passage centre lies within
±1.5 m laterally and ±0.8 m vertically of the corridor axis, and within ±1.2 m / ±0.8 m of the
previous passage, which keeps the shift between walls reachable.
"""

from __future__ import annotations

import io
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Literal

import numpy as np
import trimesh
from pydantic import Field, model_validator

from passnav.config import PassnavError, StrictModel, atomic_write_bytes
from passnav.level import (
    LEVEL_FILE,
    MAP_FILE,
    URDF_FILE,
    Appearance,
    Corridor,
    Level,
    Passage,
    StartRegion,
    Wall,
)

Range = tuple[float, float]


class GeneratorConfig(StrictModel):
    """Everything that shapes a generated corridor. Ranges are ``(lo, hi)``, drawn uniformly."""

    shape: Literal["cube", "sphere", "mixed"] = Field(
        "cube", description="Passage shape; mixed draws cube or sphere per wall."
    )
    walls: int = Field(5, ge=1, le=50, description="Number of walls (passages).")
    first_wall: float = Field(3.6, gt=0, description="Distance from the start to wall 1, m.")
    spacing: Range = Field((4.0, 4.0), description="Centre-to-centre wall distance, m.")
    exit_gap: float = Field(0.4, gt=0, description="Exit line distance past the last wall, m.")
    passage_size: Range = Field((2.0, 2.0), description="Passage edge / diameter, m.")
    lateral_offset: Range = Field(
        (-1.5, 1.5), description="Passage centre y relative to the corridor axis, m."
    )
    vertical_offset: Range = Field(
        (-0.8, 0.8), description="Passage centre z relative to mid-height, m."
    )
    max_lateral_shift: float | None = Field(
        1.2, gt=0, description="Max |Δy| between consecutive passages, m; None: unbounded."
    )
    max_vertical_shift: float | None = Field(
        0.8, gt=0, description="Max |Δz| between consecutive passages, m; None: unbounded."
    )
    wall_thickness: float = Field(0.3, gt=0, description="Wall slab thickness, m.")
    corridor_width: float = Field(6.0, gt=0, description="Corridor width, m.")
    corridor_height: float = Field(4.0, gt=0, description="Corridor height, m.")
    start_y: Range = Field((-0.5, 0.5), description="Start region, lateral, m.")
    start_z: Range = Field((1.5, 2.5), description="Start region, height, m.")
    randomize_appearance: bool = Field(
        True, description="Draw wall shades and texture seeds; False: fixed alternating shades."
    )
    textures: bool = Field(True, description="Give walls a procedural stripe texture.")
    sphere_subdivisions: int = Field(2, ge=1, le=4, description="Icosphere detail of round holes.")
    seed: int = Field(0, ge=0, description="Seed of the layout and appearance.")

    @model_validator(mode="after")
    def _ranges_ordered(self) -> GeneratorConfig:
        for name in ("spacing", "passage_size", "lateral_offset", "vertical_offset", "start_y",
                     "start_z"):
            lo, hi = getattr(self, name)
            if lo > hi:
                raise ValueError(f"{name}: range ({lo:g}, {hi:g}) has lo > hi")
        if self.spacing[0] <= 0 or self.passage_size[0] <= 0:
            raise ValueError("spacing and passage_size must be positive")
        return self


#: Two shade bands; consecutive walls alternate so a passage always reads against the wall
#: behind it in grayscale (TinyRenderer shades parallel faces identically).
DARK_BAND = (0.12, 0.32)
LIGHT_BAND = (0.62, 0.85)


def _round(x: float) -> float:
    return float(round(float(x), 4))


def _draw_centre(rng: np.random.Generator, lo: float, hi: float, prev: float | None,
                 shift: float | None) -> float:
    if prev is not None and shift is not None:
        lo, hi = max(lo, prev - shift), min(hi, prev + shift)
    return float(rng.uniform(lo, hi)) if hi > lo else lo


def layout(cfg: GeneratorConfig, index: int = 0, name: str | None = None) -> Level:
    """Draw one level's layout (no files). Level ``index`` of a set uses seed ``[seed, index]``.

    Passages that would not fit are clamped into the wall, so any valid config gives a valid
    level or a clear :class:`PassnavError` (e.g. a passage larger than the corridor).
    """
    rng = np.random.default_rng([cfg.seed, index])
    mid = cfg.corridor_height / 2
    walls: list[Wall] = []
    x = cfg.first_wall
    prev_y = prev_z = None
    for i in range(cfg.walls):
        if i > 0:
            x += float(rng.uniform(*cfg.spacing))
        size = float(rng.uniform(*cfg.passage_size))
        half = size / 2
        y_lim = cfg.corridor_width / 2 - 0.2 - half
        z_lo, z_hi = 0.2 + half, cfg.corridor_height - 0.2 - half
        if y_lim < 0 or z_hi < z_lo:
            raise PassnavError(
                f"passage_size: a {size:.2f} m passage does not fit a {cfg.corridor_width:g} x "
                f"{cfg.corridor_height:g} m corridor with 0.2 m of wall around it"
            )
        y_lo, y_hi = max(cfg.lateral_offset[0], -y_lim), min(cfg.lateral_offset[1], y_lim)
        zl, zh = max(mid + cfg.vertical_offset[0], z_lo), min(mid + cfg.vertical_offset[1], z_hi)
        y_hi, zh = max(y_hi, y_lo), max(zh, zl)
        y = _draw_centre(rng, y_lo, y_hi, prev_y, cfg.max_lateral_shift)
        z = _draw_centre(rng, zl, zh, prev_z, cfg.max_vertical_shift)
        prev_y, prev_z = y, z
        shape = cfg.shape if cfg.shape != "mixed" else ("cube", "sphere")[int(rng.integers(2))]
        if cfg.randomize_appearance:
            band = DARK_BAND if i % 2 == 0 else LIGHT_BAND
            shade = float(rng.uniform(*band))
        else:
            shade = (DARK_BAND if i % 2 == 0 else LIGHT_BAND)[0] + 0.05
        tex = int(rng.integers(0, 2**31 - 1)) if cfg.textures else None
        walls.append(
            Wall(
                x=_round(x),
                thickness=_round(cfg.wall_thickness),
                appearance=Appearance(shade=_round(shade), texture_seed=tex),
                passage=Passage(shape=shape, y=_round(y), z=_round(z), size=_round(size)),
                mesh=f"meshes/wall_{i:02d}.obj",
            )
        )
    exit_x = x + cfg.wall_thickness / 2 + cfg.exit_gap
    try:
        return Level(
            name=name or f"level_{index:03d}",
            seed=cfg.seed,
            corridor=Corridor(
                length=_round(exit_x + 2.0), width=_round(cfg.corridor_width),
                height=_round(cfg.corridor_height),
            ),
            start=StartRegion(x=0.0, y=cfg.start_y, z=cfg.start_z),
            exit_x=_round(exit_x),
            walls=walls,
        )
    except ValueError as exc:  # pydantic ValidationError is a ValueError
        msg = str(exc).splitlines()
        raise PassnavError(f"generator config (seed {cfg.seed}): {msg[-1].strip()}") from None


# -- meshes --------------------------------------------------------------------------------------
def wall_mesh(level: Level, index: int, sphere_subdivisions: int = 2) -> trimesh.Trimesh:
    """The wall slab minus its passage, in world coordinates. Watertight.

    Returns a mesh with ``vertices`` (V, 3) float64 and ``faces`` (F, 3) int64.
    """
    c, w = level.corridor, level.walls[index]
    p = w.passage
    slab = trimesh.creation.box(extents=[w.thickness, c.width, c.height])
    slab.apply_translation([w.x, 0.0, c.height / 2])
    if p.shape == "cube":
        # Cut deeper than the slab along x so the hole's faces are clean.
        cutter = trimesh.creation.box(extents=[w.thickness * 2, p.size, p.size])
    else:
        cutter = trimesh.creation.icosphere(subdivisions=sphere_subdivisions, radius=p.size / 2)
    cutter.apply_translation([w.x, p.y, p.z])
    mesh = trimesh.boolean.difference([slab, cutter], engine="manifold")
    if not mesh.is_watertight:  # pragma: no cover - manifold guarantees this
        raise PassnavError(f"wall {index}: boolean result is not watertight")
    return mesh


def obj_text(mesh: trimesh.Trimesh, corridor: Corridor) -> str:
    """A minimal deterministic OBJ: vertices, planar (y, z) texture coordinates, faces."""
    v = mesh.vertices
    uv = np.stack([(v[:, 1] + corridor.width / 2) / corridor.width, v[:, 2] / corridor.height], 1)
    out = io.StringIO()
    out.write("# passnav wall mesh\n")
    np.savetxt(out, v, fmt="v %.6f %.6f %.6f")
    np.savetxt(out, uv, fmt="vt %.6f %.6f")
    f = mesh.faces + 1
    np.savetxt(out, np.repeat(f, 2, axis=1), fmt="f %d/%d %d/%d %d/%d")
    return out.getvalue()


_INERTIAL = (
    '<inertial><mass value="0"/>'
    '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>'
)


def _box(name: str, size: tuple[float, float, float], xyz: tuple[float, float, float],
         shade: float) -> str:
    s = " ".join(f"{v:.4f}" for v in size)
    o = " ".join(f"{v:.4f}" for v in xyz)
    return (
        f'<visual name="{name}"><origin xyz="{o}"/><geometry><box size="{s}"/></geometry>'
        f'<material name="{name}"><color rgba="{shade:.3f} {shade:.3f} {shade:.3f} 1"/></material>'
        f'</visual><collision name="{name}"><origin xyz="{o}"/><geometry><box size="{s}"/>'
        f"</geometry></collision>"
    )


def urdf_text(level: Level) -> str:
    """URDF: base link = corridor shell (boxes), one fixed link per wall with CONCAVE collision.

    PyBullet uses a mesh's convex hull unless the ``<collision>`` element says
    ``concave="yes"``; the hull would fill the passage.
    """
    c = level.corridor
    t = 0.1
    x0, x1 = -1.0, c.length
    lx, cx = x1 - x0, (x0 + x1) / 2
    shell = c.shade
    parts = [
        f'<?xml version="1.0"?>\n<robot name="{level.name}">',
        f'<link name="shell">{_INERTIAL}',
        _box("floor", (lx, c.width + 2 * t, t), (cx, 0, -t / 2), shell * 0.8),
        _box("ceiling", (lx, c.width + 2 * t, t), (cx, 0, c.height + t / 2), min(shell * 1.4, 1)),
        _box("left", (lx, t, c.height), (cx, c.width / 2 + t / 2, c.height / 2), shell),
        _box("right", (lx, t, c.height), (cx, -c.width / 2 - t / 2, c.height / 2), shell),
        _box("back", (t, c.width, c.height), (x0 - t / 2, 0, c.height / 2), shell),
        "</link>",
    ]
    for i, w in enumerate(level.walls):
        s = w.appearance.shade
        geo = f'<geometry><mesh filename="{w.mesh}"/></geometry>'
        parts.append(
            f'<link name="wall_{i:02d}" concave="yes">{_INERTIAL}'
            f'<visual>{geo}<material name="wall_{i:02d}"><color rgba="{s:.3f} {s:.3f} {s:.3f} 1"/>'
            f'</material></visual><collision concave="yes">{geo}</collision></link>'
            f'<joint name="fix_{i:02d}" type="fixed"><parent link="shell"/>'
            f'<child link="wall_{i:02d}"/></joint>'
        )
    parts.append("</robot>\n")
    return "\n".join(parts)


def level_files(level: Level, sphere_subdivisions: int = 2) -> dict[str, bytes]:
    """All files of a level directory except the map: {relative path: bytes}."""
    files = {LEVEL_FILE: level.to_yaml().encode(), URDF_FILE: urdf_text(level).encode()}
    for i, w in enumerate(level.walls):
        files[w.mesh] = obj_text(wall_mesh(level, i, sphere_subdivisions), level.corridor).encode()
    return files


def _write_tree(root: Path, files: dict[str, bytes]) -> None:
    for rel, data in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)


def _prepare_out(out: Path, force: bool) -> None:
    if out.exists() and (not out.is_dir() or any(out.iterdir())) and not force:
        raise PassnavError(f"{out}: exists and is not empty; pass --force to replace it")


def _commit_dir(tmp: Path, out: Path) -> None:
    """Move the finished temp directory into place; an old ``out`` is removed only after."""
    os.chmod(tmp, 0o755)
    old = None
    if out.exists():
        old = out.with_name(f".{out.name}.old-{os.getpid()}-{time.monotonic_ns()}")
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True) if old.is_dir() else old.unlink()


def write_level(level: Level, out: str | Path, *, force: bool = False, with_map: bool = True,
                sphere_subdivisions: int = 2) -> Level:
    """Write ``level`` into directory ``out`` atomically (temp directory, then rename)."""
    out = Path(out)
    _prepare_out(out, force)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        _write_tree(tmp, level_files(level, sphere_subdivisions))
        if with_map:
            from passnav.plots import level_map_png

            (tmp / MAP_FILE).write_bytes(level_map_png(level))
        _commit_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    level._root = out.resolve()
    return level


def generate_level(cfg: GeneratorConfig, out: str | Path, *, index: int = 0, force: bool = False,
                   with_map: bool = True) -> Level:
    """Generate level ``index`` of ``cfg`` into directory ``out``."""
    lvl = layout(cfg, index, name=Path(out).name)
    return write_level(lvl, out, force=force, with_map=with_map,
                       sphere_subdivisions=cfg.sphere_subdivisions)


def generate_set(cfg: GeneratorConfig, out: str | Path, count: int, *, force: bool = False,
                 with_map: bool = True) -> list[Level]:
    """Generate a level set: ``out/level_000 .. level_{count-1}``, written atomically as a whole.

    ``count == 1`` still writes a set with one level directory, so a set path is stable.
    """
    if count < 1:
        raise PassnavError(f"--count must be at least 1, got {count}")
    out = Path(out)
    _prepare_out(out, force)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    levels = []
    try:
        for i in range(count):
            name = f"level_{i:03d}"
            lvl = layout(cfg, i, name=name)
            sub = tmp / name
            _write_tree(sub, level_files(lvl, cfg.sphere_subdivisions))
            if with_map:
                from passnav.plots import level_map_png

                (sub / MAP_FILE).write_bytes(level_map_png(lvl))
            levels.append(lvl)
        _commit_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    for lvl in levels:
        lvl._root = (out / lvl.name).resolve()
    return levels


def build_level_files(path: str | Path, with_map: bool = True) -> Level:
    """Write the URDF, meshes and map of a hand-written ``level.yaml`` into its directory.

    ``level.yaml`` itself is left untouched; each generated file is written atomically.
    """
    from passnav.level import level_file, load_level

    yaml_path = level_file(path)
    level = load_level(yaml_path, check_files=False)
    root = yaml_path.parent
    for rel, data in level_files(level).items():
        if rel != LEVEL_FILE:
            atomic_write_bytes(root / rel, data)
    if with_map:
        from passnav.plots import level_map_png

        atomic_write_bytes(root / MAP_FILE, level_map_png(level))
    return load_level(yaml_path)
