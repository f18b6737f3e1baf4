"""Level files: trimesh wall meshes, the URDF, and atomic writers for levels and level sets.

:func:`write_level` and :func:`generate_set` put levels on disk through a temporary directory
and a rename; :func:`build_level_files` completes a hand-written ``level.yaml``.
"""

from __future__ import annotations

import io
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.map_image import level_map_png
from passnav.levels.model import (
    LEVEL_FILE,
    MAP_FILE,
    URDF_FILE,
    Corridor,
    Level,
    level_file,
    load_level,
)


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


#: Decimals of a vertex coordinate in the OBJ (``%.6f``): canonical order sorts on them.
OBJ_DECIMALS = 6


def canonical_order(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same mesh in an order that does not depend on the boolean library's output order.

    ``vertices`` (V, 3) float and ``faces`` (F, 3) int index into them. Vertices are sorted by
    their coordinates as written (rounded to :data:`OBJ_DECIMALS`; x, then y, then z), each
    face is rotated to start at its smallest index (its winding, so its normal, is kept), and
    the faces are sorted. A release of manifold3d that only reorders vertices or faces
    therefore writes the same bytes; one that triangulates a face differently does not
    (manifold3d 4.0 does: docs/levels.md, "Reproducible bytes").

    Returns ``(vertices (V, 3), faces (F, 3))``.
    """
    key = np.round(np.asarray(vertices, dtype=np.float64), OBJ_DECIMALS)
    order = np.lexsort((key[:, 2], key[:, 1], key[:, 0]))
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    f = rank[np.asarray(faces)]
    shift = np.argmin(f, axis=1)
    rows = np.arange(len(f))[:, None]
    f = f[rows, (shift[:, None] + np.arange(3)) % 3]
    f = f[np.lexsort((f[:, 2], f[:, 1], f[:, 0]))]
    return np.asarray(vertices)[order], f


def obj_text(mesh: trimesh.Trimesh, corridor: Corridor) -> str:
    """A minimal deterministic OBJ: vertices, planar (y, z) texture coordinates, faces, in
    :func:`canonical_order`."""
    v, faces = canonical_order(mesh.vertices, mesh.faces)
    uv = np.stack([(v[:, 1] + corridor.width / 2) / corridor.width, v[:, 2] / corridor.height], 1)
    out = io.StringIO()
    out.write("# passnav wall mesh\n")
    np.savetxt(out, v, fmt="v %.6f %.6f %.6f")
    np.savetxt(out, uv, fmt="vt %.6f %.6f")
    f = faces + 1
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


#: x of the corridor shell's back wall face (the shell runs from here to the corridor length).
SHELL_BACK_X = -1.0


def urdf_text(level: Level) -> str:
    """URDF: base link = corridor shell (boxes), one fixed link per wall with CONCAVE collision.

    PyBullet uses a mesh's convex hull unless the ``<collision>`` element says
    ``concave="yes"``; the hull would fill the passage.
    """
    c = level.corridor
    t = 0.1
    x0, x1 = SHELL_BACK_X, c.length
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
                (tmp / MAP_FILE).write_bytes(level_map_png(level))
        _commit_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    level._root = out.resolve()
    return level


def generate_set(cfg: GeneratorConfig, out: str | Path, count: int, *, force: bool = False,
                 with_map: bool = True, drone_radius: float | None = None) -> list[Level]:
    """Generate a level set: ``out/level_000 .. level_{count-1}``, written atomically as a whole.
    ``drone_radius`` (a quadrotor's cross-section radius) also checks that body fits.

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
            lvl = layout(cfg, i, name=name,
                         **({} if drone_radius is None else {"drone_radius": drone_radius}))
            sub = tmp / name
            _write_tree(sub, level_files(lvl, cfg.sphere_subdivisions))
            if with_map:
                (sub / MAP_FILE).write_bytes(level_map_png(lvl))
            levels.append(lvl)
        _commit_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    for lvl in levels:
        lvl._root = (out / lvl.name).resolve()
    return levels


def write_sampled(cfg: GeneratorConfig, out: str | Path, count: int,
                  training: bool = False) -> list[Level]:
    """``count`` levels drawn from ``cfg`` as a curriculum draws them (``training``: the
    training seed stream) into ``out/level_0000 ..`` (no maps), each loaded back from its
    files: what ``passnav levels check --generator`` flies."""
    if count < 1:
        raise PassnavError(f"--count must be at least 1, got {count}")
    levels = []
    for i in range(count):
        level = layout(cfg, i, name=f"level_{i:04d}", training=training)
        write_level(level, Path(out) / level.name, with_map=False,
                    sphere_subdivisions=cfg.sphere_subdivisions)
        levels.append(load_level(Path(out) / level.name))
    return levels


def build_level_files(path: str | Path, with_map: bool = True) -> Level:
    """Write the URDF, meshes and map of a hand-written ``level.yaml`` into its directory.

    ``level.yaml`` itself is left untouched; each generated file is written atomically.
    """
    yaml_path = level_file(path)
    level = load_level(yaml_path, check_files=False)
    root = yaml_path.parent
    for rel, data in level_files(level).items():
        if rel != LEVEL_FILE:
            atomic_write_bytes(root / rel, data)
    if with_map:
        atomic_write_bytes(root / MAP_FILE, level_map_png(level))
    return load_level(yaml_path)
