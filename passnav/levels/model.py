"""The level model: a corridor of walls, one passage per wall; load, save and validate.

Coordinates (metres, right-handed, z up): the drone flies along +x from the start region
towards the exit line. The corridor spans ``y`` in ``[-width/2, width/2]`` and ``z`` in
``[0, height]`` (floor at 0, ceiling at ``height``) and ``x`` in ``[0, length]``. A wall is a
slab of ``thickness`` centred on its ``x``, covering the whole cross-section, pierced by one
passage: a square hole (``cube`` of edge ``size``) or a round hole cut by a sphere of diameter
``size``, centred at ``(y, z)``.

A level directory holds ``level.yaml`` (this model), ``level.urdf`` and ``meshes/*.obj``
(written by :mod:`passnav.levels.generator`, or by hand) and usually ``map.png``. A *level set* is a
directory of level directories.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path, PurePosixPath
from typing import Literal

from pydantic import Field, PrivateAttr, field_validator, model_validator

from passnav.core.errors import PassnavError
from passnav.core.files import dump_yaml, read_yaml
from passnav.core.models import StrictModel, load_model

FORMAT_VERSION = 1
LEVEL_FILE = "level.yaml"
URDF_FILE = "level.urdf"
MAP_FILE = "map.png"

#: Radius (m) of the drone's collision sphere: the drone is 0.5 m across.
DRONE_RADIUS = 0.25
#: A passage's opening must exceed the drone's diameter by at least this much (m).
MIN_CLEARANCE = 0.1
#: Solid wall left between a passage's edge and the corridor's floor, ceiling or sides (m).
WALL_MARGIN = 0.2
#: Minimum free gap between the faces of consecutive walls (m).
MIN_WALL_GAP = 1.0

Shape = Literal["cube", "sphere"]


class Corridor(StrictModel):
    """The corridor shell: floor at z=0, ceiling at z=height, side walls at y=±width/2."""

    length: float = Field(gt=0, description="Extent along x from the start (x=0), m.")
    width: float = Field(gt=0, description="Extent along y, m (side walls at ±width/2).")
    height: float = Field(gt=0, description="Floor-to-ceiling height, m.")
    shade: float = Field(0.55, ge=0, le=1, description="Gray level of the shell, 0..1.")


class Appearance(StrictModel):
    """How a wall looks. Consecutive walls get clearly different shades (see generator)."""

    shade: float = Field(ge=0, le=1, description="Gray level of the wall, 0 black .. 1 white.")
    texture_seed: int | None = Field(
        None, description="Seed of the wall's procedural texture (stripes); None: plain."
    )


class Passage(StrictModel):
    """The one opening in a wall."""

    shape: Shape = Field(description="cube: square hole; sphere: round hole cut by a sphere.")
    y: float = Field(description="Lateral centre, m.")
    z: float = Field(description="Vertical centre, m above the floor.")
    size: float = Field(gt=0, description="Edge of the cube or diameter of the sphere, m.")

    def opening(self, thickness: float) -> float:
        """Smallest free width (m) of the hole through a wall of ``thickness``.

        A sphere of diameter ``size`` centred in the wall cuts a hole whose radius is smallest
        at the wall's faces: ``2*sqrt(r^2 - (thickness/2)^2)``.
        """
        if self.shape == "cube":
            return self.size
        r = self.size / 2
        half = thickness / 2
        return 2 * math.sqrt(max(r * r - half * half, 0.0))


class Wall(StrictModel):
    """A wall slab with its passage, appearance and mesh file."""

    x: float = Field(description="Centre of the slab along the corridor, m.")
    thickness: float = Field(gt=0, description="Slab thickness along x, m.")
    appearance: Appearance
    passage: Passage
    mesh: str = Field(description="Wall mesh (OBJ), relative to the level directory.")

    @field_validator("mesh")
    @classmethod
    def _mesh_inside_level(cls, value: str) -> str:
        p = PurePosixPath(value.replace("\\", "/"))
        if p.is_absolute() or value.startswith(("/", "\\")) or (len(value) > 1 and value[1] == ":"):
            raise ValueError(f"mesh path must be relative to the level directory, got {value!r}")
        if ".." in p.parts:
            raise ValueError(f"mesh path must stay inside the level directory, got {value!r}")
        if not p.parts:
            raise ValueError("mesh path is empty")
        return value


class StartRegion(StrictModel):
    """Where an episode starts: x fixed, (y, z) drawn uniformly from the ranges."""

    x: float = Field(0.0, description="Start position along the corridor, m.")
    y: tuple[float, float] = Field((-0.5, 0.5), description="Lateral range (lo, hi), m.")
    z: tuple[float, float] = Field((1.5, 2.5), description="Height range (lo, hi), m.")


class Level(StrictModel):
    """A corridor of walls, validated on construction."""

    format_version: Literal[1] = FORMAT_VERSION
    name: str = Field(min_length=1)
    seed: int | None = Field(None, description="Generator seed, if generated.")
    corridor: Corridor
    start: StartRegion = StartRegion()
    exit_x: float = Field(description="Crossing x = exit_x after the last wall is success.")
    walls: list[Wall] = Field(min_length=1)

    _root: Path | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _check_geometry(self) -> Level:
        problems = self.geometry_problems()
        if problems:
            raise ValueError(problems[0])
        return self

    def geometry_problems(self, drone_radius: float = DRONE_RADIUS) -> list[str]:
        """Every geometric rule this level breaks, each as ``field.path: message``.

        ``drone_radius`` (m) is the body's size in the passage plane: the sphere's radius (a
        level's own validity), or a quadrotor's cross-section radius (``DroneConfig.
        cross_section_radius``) to ask whether that body fits."""
        c = self.corridor
        out: list[str] = []
        min_open = 2 * drone_radius + MIN_CLEARANCE
        for i, w in enumerate(self.walls):
            p = w.passage
            where = f"walls.{i}.passage"
            half = p.size / 2
            if abs(p.y) + half > c.width / 2 - WALL_MARGIN + 1e-9:
                out.append(
                    f"{where}.y: passage (y={p.y:g}, size={p.size:g}) does not fit inside the "
                    f"wall: |y|+size/2={abs(p.y) + half:g} > width/2-margin="
                    f"{c.width / 2 - WALL_MARGIN:g}"
                )
            if p.z - half < WALL_MARGIN - 1e-9 or p.z + half > c.height - WALL_MARGIN + 1e-9:
                out.append(
                    f"{where}.z: passage (z={p.z:g}, size={p.size:g}) does not fit inside the "
                    f"wall: it must lie within [{WALL_MARGIN:g}, {c.height - WALL_MARGIN:g}] m"
                )
            if p.opening(w.thickness) < min_open - 1e-9:
                out.append(
                    f"{where}.size: opening {p.opening(w.thickness):.3f} m is too narrow for the "
                    f"drone: needs at least {min_open:g} m (diameter {2 * drone_radius:g} + "
                    f"clearance {MIN_CLEARANCE:g})"
                )
            if w.x - w.thickness / 2 <= self.start.x:
                out.append(f"walls.{i}.x: wall at x={w.x:g} is not ahead of the start x={self.start.x:g}")
            if w.x + w.thickness / 2 >= self.exit_x:
                out.append(f"walls.{i}.x: wall at x={w.x:g} is not before the exit x={self.exit_x:g}")
        for i in range(1, len(self.walls)):
            a, b = self.walls[i - 1], self.walls[i]
            gap = (b.x - b.thickness / 2) - (a.x + a.thickness / 2)
            if b.x <= a.x:
                out.append(f"walls.{i}.x: walls must be ordered by x: {b.x:g} <= {a.x:g}")
            elif gap < MIN_WALL_GAP - 1e-9:
                out.append(
                    f"walls.{i}.x: gap to the previous wall is {gap:g} m; walls must not overlap "
                    f"and keep at least {MIN_WALL_GAP:g} m apart"
                )
        if self.exit_x > c.length + 1e-9:
            out.append(f"exit_x: exit x={self.exit_x:g} lies beyond the corridor length {c.length:g}")
        for axis, (lo, hi), (bound_lo, bound_hi) in (
            ("y", self.start.y, (-c.width / 2 + drone_radius, c.width / 2 - drone_radius)),
            ("z", self.start.z, (drone_radius, c.height - drone_radius)),
        ):
            if lo > hi:
                out.append(f"start.{axis}: range ({lo:g}, {hi:g}) has lo > hi")
            elif lo < bound_lo - 1e-9 or hi > bound_hi + 1e-9:
                out.append(
                    f"start.{axis}: range ({lo:g}, {hi:g}) puts the drone outside the corridor "
                    f"[{bound_lo:g}, {bound_hi:g}]"
                )
        return out

    # -- files -------------------------------------------------------------------------------
    @property
    def root(self) -> Path:
        """The level directory this level was loaded from or saved to."""
        if self._root is None:
            raise PassnavError(f"level {self.name!r} has no directory (not loaded or saved)")
        return self._root

    @property
    def urdf_path(self) -> Path:
        return self.root / URDF_FILE

    def mesh_path(self, index: int) -> Path:
        return self.root / self.walls[index].mesh

    @property
    def shapes(self) -> set[str]:
        return {w.passage.shape for w in self.walls}

    def difficulty(self) -> dict[str, float]:
        """The corridor's difficulty measures: ``passage`` (its narrowest opening, m),
        ``spacing`` (the closest centre-to-centre distance of consecutive walls, m; NaN for
        one wall), ``walls`` (their number) and ``offset`` (the largest (y, z) distance of
        consecutive passage centres, m; 0 for one wall)."""
        xs = [w.x for w in self.walls]
        centres = [(w.passage.y, w.passage.z) for w in self.walls]
        gaps = [b - a for a, b in zip(xs, xs[1:])]
        shifts = [math.dist(a, b) for a, b in zip(centres, centres[1:])]
        return {"passage": min(w.passage.opening(w.thickness) for w in self.walls),
                "spacing": min(gaps) if gaps else math.nan,
                "walls": float(len(self.walls)),
                "offset": max(shifts, default=0.0)}

    def bearings(self) -> list[float]:
        """The passage-to-passage bearings, degrees, one per wall after the first: the angle
        between the flight axis (+x) and the line from the centre of wall i's exit face (its
        passage centre, at ``x + thickness / 2``) to wall i + 1's passage centre,
        ``atan(hypot(dy, dz) / dx)``. What a pilot centred in one passage must turn through
        for the next; a one-wall corridor has none. (``passnav analyze bearings`` reads its
        transition's bearing from the drone's actual position at the exit, to the next
        wall's entry face, so its angles run a little larger.)"""
        out = []
        for a, b in zip(self.walls, self.walls[1:]):
            dx = b.x - (a.x + a.thickness / 2)
            d = math.hypot(b.passage.y - a.passage.y, b.passage.z - a.passage.z)
            out.append(math.degrees(math.atan2(d, dx)))
        return out

    def to_yaml(self) -> str:
        return dump_yaml(self.model_dump(mode="json"))


def transition_starts(xs: Sequence[float], walls: Sequence[Wall]) -> list[int]:
    """Where each passage transition of a flight begins. ``xs``: the drone's x at reset and
    after every action, (T,). A transition is the flight from one slab's exit (the start, for
    the first wall) through the next wall's passage; one index into ``xs`` per transition
    reached, in wall order: 0 for the first wall, and for wall i > 0 the first position at
    or beyond wall i - 1's exit face (``x + thickness / 2``). It stops at the first wall whose
    previous exit the flight never reached."""
    xs = list(xs)
    out = [0] if walls and xs else []
    for prev in walls[:-1]:
        exit_x = prev.x + prev.thickness / 2
        beyond = next((t for t, x in enumerate(xs) if x >= exit_x), None)
        if beyond is None:
            break
        out.append(beyond)
    return out


def bearing_from(position: Sequence[float], wall: Wall) -> tuple[float, float, float, float]:
    """From ``position`` (x, y, z) to ``wall``'s passage: the distance along x to its entry
    face (m, at least 1e-6) and the bearings (deg) between the flight axis (+x) and the line
    to the passage centre, ``atan(hypot(dy, dz) / dx)``, then its lateral and vertical parts:
    ``(dx, bearing, lateral, vertical)``."""
    dx = max(wall.x - wall.thickness / 2 - position[0], 1e-6)
    dy, dz = wall.passage.y - position[1], wall.passage.z - position[2]
    return (dx, math.degrees(math.atan2(math.hypot(dy, dz), dx)),
            math.degrees(math.atan2(dy, dx)), math.degrees(math.atan2(dz, dx)))


def level_file(path: str | Path) -> Path:
    """``path/level.yaml`` for a level directory, or ``path`` itself if it is the YAML file."""
    path = Path(path)
    return path if path.suffix in (".yaml", ".yml") else path / LEVEL_FILE


def load_level(path: str | Path, check_files: bool = True) -> Level:
    """Load and validate one level (a level directory or its ``level.yaml``).

    Raises :class:`PassnavError` with a one-line message naming the file and the field on an
    unknown key, a wrong type, broken geometry, an escaping or missing mesh path.
    """
    yaml_path = level_file(path)
    if not yaml_path.parent.is_dir():
        raise PassnavError(f"{yaml_path.parent}: level directory not found")
    if not yaml_path.is_file():
        raise PassnavError(f"{yaml_path}: file not found (not a level directory)")
    level = load_model(Level, read_yaml(yaml_path), str(yaml_path))
    root = yaml_path.parent.resolve()
    level._root = root
    if check_files:
        for i, wall in enumerate(level.walls):
            mesh = (root / wall.mesh).resolve()
            if root not in mesh.parents:
                raise PassnavError(f"{yaml_path}: walls.{i}.mesh: path escapes the level directory")
            if not mesh.is_file():
                raise PassnavError(f"{yaml_path}: walls.{i}.mesh: file not found: {wall.mesh}")
        if not (root / URDF_FILE).is_file():
            raise PassnavError(f"{root / URDF_FILE}: file not found")
    return level


def is_level_dir(path: str | Path) -> bool:
    return (Path(path) / LEVEL_FILE).is_file()


#: Resolves a level path that does not exist, or returns it unchanged: set to
#: :func:`passnav.levels.shipped.resolve_level_path` (the shipped sets, generated into the user
#: cache on first use) by :func:`passnav.levels.shipped.install`, which the root package calls;
#: a hook rather than an import, because generating a set needs the writers, which need this
#: module.
missing_path_resolver: Callable[[Path], Path] | None = None


def discover_levels(path: str | Path) -> list[Path]:
    """The level directories under ``path``: itself if it is a level, else its sub-levels.

    A level set is a directory whose subdirectories are level directories; they are returned
    sorted by name so that indexing a set is deterministic. A missing ``levels/NAME`` (or
    ``NAME``) that names a shipped set is that set in the user cache, generated on first use
    (:mod:`passnav.levels.shipped`).
    """
    path = Path(path)
    if path.is_file() and path.name == LEVEL_FILE:
        return [path.parent]
    if not path.exists() and missing_path_resolver is not None:
        path = missing_path_resolver(path)  # `levels/main` outside a checkout: from the cache
    if not path.exists():
        raise PassnavError(f"{path}: no such level or level set")
    if not path.is_dir():
        raise PassnavError(f"{path}: not a level directory")
    if is_level_dir(path):
        return [path]
    found = sorted(p for p in path.iterdir() if p.is_dir() and is_level_dir(p))
    if not found:
        raise PassnavError(f"{path}: no {LEVEL_FILE} here or in its subdirectories (empty level set)")
    return found


def discover_all(paths: list[str | Path] | str | Path) -> list[Path]:
    """:func:`discover_levels` over one or several paths, in the order given."""
    if isinstance(paths, str | Path):
        paths = [paths]
    out: list[Path] = []
    for p in paths:
        out.extend(discover_levels(p))
    return out
