"""End-to-end checks of a level directory: schema, meshes, URDF in PyBullet, probes.

Used by ``passnav levels validate`` and by the tests.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pybullet as pb
import trimesh

from passnav.core.errors import PassnavError
from passnav.levels.model import DRONE_RADIUS, Level, load_level


@dataclass
class LevelReport:
    """The outcome of :func:`check_level` for one level directory."""

    path: Path
    level: Level | None = None
    problems: list[str] = field(default_factory=list)
    checks: int = 0

    @property
    def ok(self) -> bool:
        return not self.problems


def solid_point(level: Level, index: int, radius: float = DRONE_RADIUS) -> tuple[float, float]:
    """A (y, z) point of wall ``index`` that is solid and far from its passage."""
    c, p = level.corridor, level.walls[index].passage
    y = (c.width / 2 - radius - 0.05) * (-1.0 if p.y >= 0 else 1.0)
    return y, p.z


def check_level(path: str | Path, drone_radius: float = DRONE_RADIUS) -> LevelReport:
    """Validate one level directory end to end, for a body of ``drone_radius`` in the
    passage plane (the sphere's by default; a quadrotor's cross-section radius, 0.277 m, for
    ``passnav levels validate --drone quadrotor``).

    1. ``level.yaml`` against the schema and geometry rules; mesh and URDF files exist.
    2. Every wall mesh loads and is watertight.
    3. ``level.urdf`` loads in PyBullet with one link per wall.
    4. Per wall: a drone-sized sphere at the passage centre touches nothing, one in the solid
       wall does (this also proves the collision shape is concave, not a filled hull); a ray
       along x through the passage centre passes and one through the solid wall hits.
    """
    report = LevelReport(Path(path))
    try:
        level = load_level(path)
    except PassnavError as exc:
        report.problems.append(str(exc))
        return report
    report.level = level
    if drone_radius != DRONE_RADIUS:
        report.problems.extend(f"{path}: {p}" for p in level.geometry_problems(drone_radius))
    for i, _ in enumerate(level.walls):
        mesh = trimesh.load(level.mesh_path(i), force="mesh", process=True)
        report.checks += 1
        if not mesh.is_watertight:
            report.problems.append(f"{level.mesh_path(i)}: mesh is not watertight")
    client = pb.connect(pb.DIRECT)
    cid = {"physicsClientId": client}
    try:
        try:
            body = pb.loadURDF(str(level.urdf_path), useFixedBase=True, **cid)
        except pb.error:
            report.problems.append(f"{level.urdf_path}: PyBullet cannot load this URDF")
            return report
        report.checks += 1
        if pb.getNumJoints(body, **cid) != len(level.walls):
            report.problems.append(
                f"{level.urdf_path}: {pb.getNumJoints(body, **cid)} wall links for "
                f"{len(level.walls)} walls in level.yaml"
            )
            return report
        shape = pb.createCollisionShape(pb.GEOM_SPHERE, radius=drone_radius, **cid)
        probe = pb.createMultiBody(0, shape, basePosition=[0, 0, -50], **cid)
        for i, w in enumerate(level.walls):
            p = w.passage
            sy, sz = solid_point(level, i, drone_radius)
            for (y, z), want_hit, what in (((p.y, p.z), False, "passage centre"),
                                          ((sy, sz), True, "solid wall")):
                hit = pb.rayTest([w.x - 1.0, y, z], [w.x + 1.0, y, z], **cid)[0][0] == body
                pb.resetBasePositionAndOrientation(probe, [w.x, y, z], [0, 0, 0, 1], **cid)
                touching = bool(pb.getClosestPoints(probe, body, 0.0, **cid))
                pb.resetBasePositionAndOrientation(probe, [0, 0, -50], [0, 0, 0, 1], **cid)
                report.checks += 2
                if touching != want_hit:
                    report.problems.append(
                        f"{level.urdf_path}: wall {i}: a drone-sized sphere at the {what} "
                        f"(y={y:.2f}, z={z:.2f}) {'touches nothing' if want_hit else 'collides'}"
                    )
                if hit != want_hit:
                    report.problems.append(
                        f"{level.urdf_path}: wall {i}: a ray through the {what} "
                        f"{'passes' if want_hit else 'hits'}"
                    )
    finally:
        pb.disconnect(**cid)
    return report
