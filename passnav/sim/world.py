"""One PyBullet DIRECT client holding the drone and a cache of built levels.

Every PyBullet call passes ``physicsClientId``, so several worlds live in one process. Levels
are loaded on first use and, while the cache has room, *parked* when another level is active:
moved far below the scene and made fully transparent, which TinyRenderer skips (drawn, 20
parked levels took a frame from 1.1 to 2.3 ms; hidden, 1.2 ms). A parked level still costs
the physics about 3.5 us a sub-step (a fixed-base multibody is stepped), so the default
cache is one level. Least-recently-used levels are removed when the cache is full. Switching
levels never reconnects and never keeps more than ``max_cached_levels`` level bodies.

The drone's own body is transparent too, except in :meth:`World.render_view` (chase
cameras): the nose camera sits in front of it looking forward, so it never sees it, and
TinyRenderer would still rasterise it (about 4 % of a frame).

The drone is a body of :mod:`passnav.sim.bodies` (``drone.model``): the body builds its
PyBullet shape, flies each action and says where its camera is; the world holds the client,
the levels and the renderer.
"""

from __future__ import annotations

import tempfile
from collections import OrderedDict
from pathlib import Path

import numpy as np
import pybullet as pb

from passnav.core.errors import PassnavError
from passnav.levels.model import Level
from passnav.levels.writers import SHELL_BACK_X
from passnav.sim.bodies import Body
from passnav.sim.camera import CameraConfig
from passnav.sim.drone import GRAVITY, DroneConfig, command_velocity

PARK_DEPTH = -1000.0  # z of parked levels, far outside the camera's far plane
#: TinyRenderer never returns from getCameraImage when the eye lies exactly in the plane of a
#: wall face with the camera rolled (found in DAgger training: eye x = 6.8625 on a face at
#: 6.8625, roll -0.0086). An eye within FACE_EPS of a face plane is moved FACE_NUDGE back.
FACE_EPS = 1e-6
FACE_NUDGE = 1e-4
LEVEL_GROUP, DRONE_GROUP = 1, 2  # collision filter groups
#: What :func:`clearance` adds to a body's bounding radius, m: more than PyBullet's collision
#: margins (0.04 m at most), so a position it calls clear has no contact to report.
CLEARANCE_MARGIN = 0.1


def clearance(level: Level, radius: float):
    """``clear(x, y, z) -> bool`` for ``level``: True where a ball of ``radius`` about the
    point is inside the corridor shell (floor z = 0, ceiling z = height, sides y = +-width / 2,
    the back wall's face x = SHELL_BACK_X, writers.urdf_text) and outside every wall's slab
    ``x +- thickness / 2`` (a wall's mesh, its passage included, lies within its slab)."""
    c = level.corridor
    back, top, side = SHELL_BACK_X + radius, c.height - radius, c.width / 2 - radius
    slabs = [(w.x - w.thickness / 2 - radius, w.x + w.thickness / 2 + radius)
             for w in level.walls]

    def clear(x: float, y: float, z: float) -> bool:
        if x <= back or z <= radius or z >= top or y >= side or y <= -side:
            return False
        for lo, hi in slabs:
            if lo < x < hi:
                return False
        return True

    return clear
#: TinyRenderer lighting: mostly ambient, a little diffuse from behind-above the camera, no
#: specular, so a surface's gray level stays close to its shade and walls of the two shade
#: bands, the corridor shell and what shows through a passage stay distinguishable.
LIGHTING = {"lightDirection": [-1.0, 0.3, 0.6], "lightAmbientCoeff": 0.8,
            "lightDiffuseCoeff": 0.2, "lightSpecularCoeff": 0.0}


def texture_image(shade: float, seed: int, size: int = 64) -> np.ndarray:
    """A soft stripe texture (size, size, 3) uint8 around ``shade``, from ``seed``.

    Low contrast (+-0.07) so the wall keeps its shade band; it gives the frame stack motion
    cues as the drone moves.
    """
    rng = np.random.default_rng(seed)
    u = np.linspace(0, 2 * np.pi, size, endpoint=False)
    fu, fv = rng.integers(2, 7, size=2)
    pu, pv = rng.uniform(0, 2 * np.pi, size=2)
    pattern = 0.5 * np.sin(fu * u + pu)[None, :] + 0.5 * np.sin(fv * u + pv)[:, None]
    gray = np.clip(shade + 0.07 * pattern, 0, 1)
    return np.repeat((gray * 255).astype(np.uint8)[..., None], 3, axis=2)


class World:
    """The PyBullet scene: drone + active level (+ parked cached levels).

    Args:
        drone: drone size and dynamics.
        camera: camera intrinsics.
        max_cached_levels: levels kept loaded; the least recently used is removed beyond it.
    """

    def __init__(self, drone: DroneConfig, camera: CameraConfig, max_cached_levels: int = 1):
        self.drone_cfg = drone
        self.camera = camera
        self.max_cached = max_cached_levels
        self.client = pb.connect(pb.DIRECT)
        self._cid = {"physicsClientId": self.client}
        pb.setGravity(0, 0, -GRAVITY, **self._cid)
        pb.setTimeStep(1.0 / drone.sim_hz, **self._cid)
        self._levels: OrderedDict[str, int] = OrderedDict()
        #: each loaded body's visual shapes: (link, shape index, rgba), to hide and show it
        self._shapes: dict[int, list[tuple[int, int, tuple[float, ...]]]] = {}
        self._textures: dict[tuple[float, int], int] = {}
        self._scratch: tempfile.TemporaryDirectory | None = None  # texture files, see _texture
        self.active_key: str | None = None
        self._faces = np.zeros(0)  # x of the active level's wall faces
        self.active_body: int | None = None
        #: the drone's body (:mod:`passnav.sim.bodies`): its flight, state and camera
        self.body: Body = drone.body(drone, self.client)
        shape, visual, mass = self.body.shapes()
        self.drone = pb.createMultiBody(mass, shape, visual, basePosition=[0, 0, 2],
                                        **self._cid)
        self.body.body_id = self.drone
        pb.changeDynamics(self.drone, -1, linearDamping=0.0, angularDamping=0.0, **self._cid)
        pb.setCollisionFilterGroupMask(self.drone, -1, DRONE_GROUP, LEVEL_GROUP, **self._cid)
        self._shapes[self.drone] = self._visual_shapes(self.drone)
        self._show(self.drone, False)
        self._proj = pb.computeProjectionMatrixFOV(camera.fov, camera.width / camera.height,
                                                   camera.near, camera.far)

    @property
    def position(self) -> np.ndarray:
        """The body's position (3,), m, world frame."""
        return self.body.position

    @property
    def velocity(self) -> np.ndarray:
        """The body's velocity (3,), m/s, world frame."""
        return self.body.velocity

    @property
    def attitude(self) -> np.ndarray:
        """(roll, pitch, yaw) of the body, rad (3,); the sphere's is zero."""
        return self.body.attitude

    # -- levels ----------------------------------------------------------------------------
    @staticmethod
    def level_key(level: Level) -> str:
        return str(level.urdf_path)

    def use_level(self, level: Level) -> None:
        """Make ``level`` the active scene; load it on first use, park the previous one."""
        key = self.level_key(level)
        if key == self.active_key:
            return
        previous = self.active_body
        body = self._levels.get(key)
        if body is None:
            body = self._load(level)
            self._levels[key] = body
            self._shapes[body] = self._visual_shapes(body)
            while len(self._levels) > self.max_cached:
                _, old = self._levels.popitem(last=False)
                pb.removeBody(old, **self._cid)
                del self._shapes[old]
        else:
            self._levels.move_to_end(key)
            pb.resetBasePositionAndOrientation(body, [0, 0, 0], [0, 0, 0, 1], **self._cid)
            self._show(body, True)
        if previous not in (None, body) and previous in self._shapes:  # still cached: park it
            pb.resetBasePositionAndOrientation(previous, [0, 0, PARK_DEPTH], [0, 0, 0, 1],
                                               **self._cid)
            self._show(previous, False)
        self.active_key, self.active_body = key, body
        self._faces = np.array([w.x + s * w.thickness / 2 for w in level.walls for s in (-1, 1)])
        self.body.clear = clearance(level, float(np.linalg.norm(
            self.body.half_extent(self.drone_cfg.settings))) + CLEARANCE_MARGIN)

    def _load(self, level: Level) -> int:
        try:
            body = pb.loadURDF(str(level.urdf_path), useFixedBase=True, **self._cid)
        except pb.error:
            raise PassnavError(f"{level.urdf_path}: PyBullet cannot load this URDF") from None
        n = pb.getNumJoints(body, **self._cid)
        if n != len(level.walls):
            pb.removeBody(body, **self._cid)
            raise PassnavError(
                f"{level.urdf_path}: has {n} wall links, level.yaml lists {len(level.walls)} walls"
            )
        # Level bodies collide with the drone only: parked levels overlap each other, and
        # static concave meshes tested against each other would cost ~50 ms a step.
        for link in range(-1, n):
            pb.setCollisionFilterGroupMask(body, link, LEVEL_GROUP, DRONE_GROUP, **self._cid)
        for i, wall in enumerate(level.walls):
            if wall.appearance.texture_seed is not None:
                tex = self._texture(wall.appearance.shade, wall.appearance.texture_seed)
                pb.changeVisualShape(body, i, textureUniqueId=tex, rgbaColor=[1, 1, 1, 1],
                                     **self._cid)
        return body

    def _visual_shapes(self, body: int) -> list[tuple[int, int, tuple[float, ...]]]:
        """(link, shape index within the link, rgba) of every visual shape of ``body``."""
        out, seen = [], {}
        for data in pb.getVisualShapeData(body, **self._cid):
            link = data[1]
            seen[link] = seen.get(link, -1) + 1
            out.append((link, seen[link], tuple(data[7])))
        return out

    def _show(self, body: int, visible: bool) -> None:
        """Give ``body``'s shapes their colours back, or make them fully transparent (skipped
        by TinyRenderer; textures stay)."""
        for link, index, rgba in self._shapes[body]:
            pb.changeVisualShape(body, link, shapeIndex=index,
                                 rgbaColor=[*rgba[:3], rgba[3] if visible else 0.0], **self._cid)

    def _texture(self, shade: float, seed: int) -> int:
        key = (shade, seed)
        if key not in self._textures:
            from PIL import Image

            # PyBullet loads textures from files only: each is written to this world's
            # scratch directory (a PNG, compression level 1), read at once and removed; the
            # directory goes with the world.
            if self._scratch is None:
                self._scratch = tempfile.TemporaryDirectory(prefix="passnav-tex-")
            # a new name each time: PyBullet reuses an earlier texture of the same file name
            path = Path(self._scratch.name) / f"texture_{len(self._textures)}.png"
            rgb = texture_image(shade, seed)
            rgba = np.concatenate([rgb, np.full(rgb.shape[:2] + (1,), 255, np.uint8)], axis=2)
            Image.fromarray(rgba).save(path, compress_level=1)  # RGBA, as the textures were
            self._textures[key] = pb.loadTexture(str(path), **self._cid)
            path.unlink()
        return self._textures[key]

    @property
    def num_bodies(self) -> int:
        return pb.getNumBodies(**self._cid)

    # -- drone -----------------------------------------------------------------------------
    def reset_drone(self, position: np.ndarray, velocity: np.ndarray) -> None:
        self.body.reset(position, velocity)

    def fly(self, v_cmd: np.ndarray, extra_accel: np.ndarray | None = None,
            air: np.ndarray | None = None) -> tuple[bool, int]:
        """Hold velocity command ``v_cmd`` (3,) for one action; the body checks contacts
        with the active level as its model says (the sphere every sub-step).

        ``extra_accel`` (3,) m/s^2 is the legacy wind push during the action; ``air`` (3,)
        m/s the air's velocity (a gust), felt through the body's drag.
        Returns ``(collided, substeps_run)``; flight stops at the first contact.
        """
        return self.body.fly(v_cmd, self.drone_cfg.substeps, self.active_body, extra_accel, air)

    # -- camera ----------------------------------------------------------------------------
    def render(self, roll: float = 0.0, depth: bool = False,
               position: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """Render the nose camera. Returns rgb (H, W, 3) uint8 and, if asked, depth (H, W) m.

        The body says where the camera is (:meth:`Body.camera`): the sphere's looks along +x,
        rolled by ``roll``; the quadrotor's is fixed to the body at the front of its body
        box (``roll`` must be 0: the body's own attitude turns it). ``position`` renders
        from the body as if it stood there."""
        cam = self.camera
        if position is None:
            eye, forward, up = self.body.camera(roll)
        else:  # the body's camera as if the body stood at ``position``
            saved = self.body.position
            self.body.position = np.asarray(position, dtype=float)
            try:
                eye, forward, up = self.body.camera(roll)
            finally:
                self.body.position = saved
        eye = list(eye)
        if self._faces.size and np.min(np.abs(self._faces - eye[0])) < FACE_EPS:
            eye[0] -= FACE_NUDGE  # see FACE_EPS
        target = [eye[i] + forward[i] for i in range(3)]
        view = pb.computeViewMatrix(eye, target, up)
        flags = pb.ER_NO_SEGMENTATION_MASK
        _, _, rgba, zbuf, _ = pb.getCameraImage(
            cam.width, cam.height, view, self._proj, shadow=0, renderer=pb.ER_TINY_RENDERER,
            flags=flags, **LIGHTING, **self._cid,
        )
        rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (cam.height, cam.width, 4))[..., :3]
        dist = None
        if depth:
            z = np.reshape(np.asarray(zbuf, dtype=np.float32), (cam.height, cam.width))
            n, f = cam.near, cam.far
            dist = f * n / (f - (f - n) * z)
        return rgb, dist

    def render_view(self, eye, target, width: int, height: int, fov: float = 60.0) -> np.ndarray:
        """Render an arbitrary view (e.g. a chase camera). Returns rgb (H, W, 3) uint8."""
        view = pb.computeViewMatrix(list(eye), list(target), [0, 0, 1])
        proj = pb.computeProjectionMatrixFOV(fov, width / height, 0.05, 60.0)
        self._show(self.drone, True)
        try:
            _, _, rgba, _, _ = pb.getCameraImage(width, height, view, proj, shadow=0,
                                                 renderer=pb.ER_TINY_RENDERER,
                                                 flags=pb.ER_NO_SEGMENTATION_MASK, **LIGHTING,
                                                 **self._cid)
        finally:
            self._show(self.drone, False)
        return np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[..., :3]

    def close(self) -> None:
        if self.client is not None and self.client >= 0:
            try:
                pb.disconnect(**self._cid)
            except pb.error:
                pass
            self.client = -1
        if self._scratch is not None:
            self._scratch.cleanup()
            self._scratch = None

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:
            pass


def open_loop_flight(drone: DroneConfig, seed: int, actions: int,
                     extra_accel: np.ndarray | None = None,
                     air: np.ndarray | None = None) -> np.ndarray:
    """Positions (actions + 1, 3) of the drone flying seeded random actions in an empty world.

    Each action is uniform in [-1, 1]^2 and held for 1-4 actions (drawn from
    ``default_rng(seed)``), so the flight has both full-swing steps, the hardest case for the
    response lag, and settled stretches; ``extra_accel`` (3,) m/s^2, e.g. a gust, acts on
    every sub-step, and ``air`` (3,) m/s is a steady wind. Compares physics settings
    (``benchmarks/substeps.py``, the tests).
    """
    world = World(drone, CameraConfig())
    rng = np.random.default_rng(seed)
    world.reset_drone(np.array([0.0, 0.0, 2.0]), np.array([drone.cruise_speed, 0.0, 0.0]))
    out, action, hold = [world.position], np.zeros(2), 0
    for _ in range(actions):
        if hold == 0:
            action, hold = rng.uniform(-1, 1, 2), int(rng.integers(1, 5))
        hold -= 1
        world.fly(command_velocity(action, drone), extra_accel, air)
        out.append(world.position)
    world.close()
    return np.array(out)
