"""The sphere: a 0.5 m, 0.5 kg rigid sphere whose velocity follows commands with inertia.

The body of every run made before 2026-12-20, and the default. Its settings sit flat in
``drone:`` (``radius``, ``mass``, ``response_time``, ``max_accel``, ``physics_hz``,
``response``), as they always did, so that recorded configs stay byte for byte.

A velocity controller computes, at every physics sub-step (40 Hz by default, 20 a 0.5 s
action), the acceleration of a first-order response toward the commanded velocity,
``a = (v_cmd - v) * k`` with the exact discrete gain ``k = (1 - exp(-dt / response_time)) /
dt`` (:func:`response_gain`; -> ``1 / response_time`` as ``dt`` -> 0), clipped to
``max_accel`` per axis, and applies it as an external force ``m * (a + g)`` (the ``+ g`` is
the hover thrust that cancels gravity). PyBullet integrates the motion, so the response is
not a teleport: the drone keeps moving toward a wall for a while after the command changes.
A disturbance acceleration is added after the clip, scaled by ``k * response_time``, so the
steady drift under a constant push (``push * response_time``) is exact at any rate too.

Wind as air speed (``disturbances.gust_speed``): the air's share of a sphere's quadratic drag,
``F = -1/2 rho C_d A (|v - w| (v - w) - |v| v)`` with ``C_d = 0.47`` (a smooth sphere between
Reynolds numbers 1e3 and 2e5; F. M. White, *Fluid Mechanics*, Table 7.3) and ``A = pi r^2``.
The controller is taken to cancel the sphere's own still-air drag (it follows its command
with the first-order lag whatever the drag), so calm flight is unchanged and only the air's
motion pushes. A 0.5 kg ball with a 0.2 m^2 cross-section catches far more wind than the
quadrotor: 3 m/s pushes it about 1 m/s^2, 8 m/s more than its 4 m/s^2 controller.

Until 2026-12-15 the physics ran at 240 Hz with the Euler gain ``k = 1 / response_time``
(``physics_hz=240, response="euler"``, :data:`LEGACY_FLIGHT`, still gives exactly that
flight, byte for byte); the 40 Hz exact-gain flight stays within 1 cm of it after every
action (``benchmarks/substeps.py``, ``tests/test_substeps.py``) at 1/6 of the sub-steps.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field

from passnav.core.models import StrictModel
from passnav.levels.model import DRONE_RADIUS
from passnav.sim.bodies.base import Body, register_body

GRAVITY = 9.81
AIR_DENSITY = 1.225  # kg/m^3, sea level
SPHERE_DRAG_COEFFICIENT = 0.47  # smooth sphere, 1e3 < Re < 2e5 (White, Fluid Mechanics)
#: The flight of every run and checkpoint made before 2026-12-15 (their configs have no
#: ``drone.response``): 240 Hz, Euler gain. Such checkpoints are evaluated in it.
LEGACY_FLIGHT = {"physics_hz": 240, "response": "euler"}


class SphereSettings(StrictModel):
    """The sphere's own settings (flat in ``drone:``)."""

    radius: float = Field(DRONE_RADIUS, gt=0, description="Collision sphere radius, m.")
    mass: float = Field(0.5, gt=0, description="Mass, kg.")
    response_time: float = Field(0.15, gt=0, description="First-order velocity lag, s.")
    max_accel: float = Field(4.0, gt=0, description="Per-axis acceleration limit, m/s^2.")
    physics_hz: int = Field(
        40, ge=10, le=2000,
        description="Physics sub-steps per second; contacts are checked at every one.")
    response: Literal["exact", "euler"] = Field(
        "exact", description="Controller gain: exact discrete first-order lag, or Euler "
        "1/response_time (the 240 Hz flight before 2026-12-15).")


def response_gain(settings: SphereSettings, sim_hz: float) -> float:
    """The controller gain k (1/s) of ``a = (v_cmd - v) * k`` at the physics step
    ``1 / sim_hz``.

    ``response="exact"``: ``(1 - exp(-dt / tau)) / dt``; with it an unclipped velocity error
    decays by exactly ``exp(-dt / tau)`` a sub-step, as the continuous first-order lag does,
    whatever the rate.
    """
    if settings.response == "euler":
        return 1.0 / settings.response_time
    dt = 1.0 / sim_hz
    return (1.0 - math.exp(-dt / settings.response_time)) / dt


@register_body
class Sphere(Body):
    """A rigid sphere that PyBullet integrates under the velocity controller's force; its
    camera looks along +x from just in front of it, rolled by the tilt stand-in."""

    name = "sphere"
    rank = 0
    dagger_preset = "dagger_pilot"
    settings = SphereSettings
    settings_key = None
    tilt_stand_in = True
    checks_fit = False
    shipped_pilot = "dagger_s2025"
    #: the order of ``drone:`` as sphere configs have always recorded it (``model`` first,
    #: since 2026-12-25: a sphere's config without it is read as the sphere's all the same)
    LAYOUT = ("model", "radius", "mass", "forward_speed", "max_lateral_speed", "max_vertical_speed",
              "response_time", "max_accel", "physics_hz", "response", "action_duration",
              "speed_scale")

    @classmethod
    def dump(cls, settings: SphereSettings, shared: dict) -> dict:
        """Flat, in :data:`LAYOUT`'s order: the settings as sphere configs always recorded
        them, with ``model: sphere`` first (the default body is the quadrotor now)."""
        data = super().dump(settings, shared)
        return {k: data[k] for k in sorted(data, key=lambda k: (
            cls.LAYOUT.index(k) if k in cls.LAYOUT else len(cls.LAYOUT)))}

    @classmethod
    def physics_hz(cls, settings: SphereSettings) -> int:
        return settings.physics_hz

    @classmethod
    def half_extent(cls, settings: SphereSettings) -> tuple[float, float, float]:
        return (settings.radius,) * 3

    @classmethod
    def cross_section_radius(cls, settings: SphereSettings) -> float:
        return settings.radius

    @classmethod
    def recorded(cls, drone: dict) -> dict:
        """A sphere's config that predates the ``response`` field (2026-12-15) flew
        :data:`LEGACY_FLIGHT`."""
        return drone if "response" in drone else {**LEGACY_FLIGHT, **drone}

    @classmethod
    def drag_accel(cls, settings: SphereSettings, velocity, air) -> np.ndarray:
        """The air's share of the sphere's drag (module docstring), m/s^2 (3,)."""
        v, w = np.asarray(velocity, float), np.asarray(air, float)
        k = 0.5 * AIR_DENSITY * SPHERE_DRAG_COEFFICIENT * math.pi * settings.radius ** 2
        rel = v - w
        return -k * (np.linalg.norm(rel) * rel - np.linalg.norm(v) * v) / settings.mass

    def __init__(self, drone, client: int):
        super().__init__(drone, client)
        self.gain = response_gain(drone.settings, drone.sim_hz)  # fixed with the config

    def shapes(self) -> tuple[int, int, float]:
        import pybullet as pb  # here: importing it prints a banner
        s = self.drone.settings
        shape = pb.createCollisionShape(pb.GEOM_SPHERE, radius=s.radius, **self.cid)
        visual = pb.createVisualShape(pb.GEOM_SPHERE, radius=s.radius,
                                      rgbaColor=[0.9, 0.3, 0.1, 1], **self.cid)
        return shape, visual, s.mass

    def fly(self, v_cmd, substeps: int, level: int | None, push=None,
            air=None) -> tuple[bool, int]:
        """PyBullet steps the sphere under the controller's force; contacts are checked at
        every sub-step. ``air`` (a gust) is felt as the air's share of the drag, evaluated
        at every sub-step on the velocity then."""
        import pybullet as pb  # here: importing it prints a banner
        s, drone = self.drone.settings, self.drone
        dt = 1.0 / drone.sim_hz
        m, amax, gain = s.mass, s.max_accel, self.gain
        # Plain floats: this loop runs every sub-step, numpy would triple its cost.
        vx, vy, vz = (float(c) for c in self.velocity)
        cx, cy, cz = (float(c) for c in v_cmd)
        # The disturbance enters scaled by gain * tau (1 for the Euler gain): so the drone's
        # steady drift under a constant push, push * tau, is exact at every rate, as the
        # exact gain makes the response to a command exact.
        w = gain * s.response_time
        wx, wy, wz = (0.0, 0.0, 0.0) if push is None else (w * float(c) for c in push)
        ux, uy, uz = (0.0, 0.0, 0.0) if air is None else (float(c) for c in air)
        windy = air is not None and (ux or uy or uz)
        kd = w * 0.5 * AIR_DENSITY * SPHERE_DRAG_COEFFICIENT * math.pi * s.radius ** 2 / m
        sqrt = math.sqrt
        apply, step, contacts = pb.applyExternalForce, pb.stepSimulation, pb.getContactPoints
        body, frame, origin, cid = self.body_id, pb.LINK_FRAME, (0.0, 0.0, 0.0), self.cid
        collided = False
        k = 0
        for k in range(1, substeps + 1):  # noqa: B007 (k is returned)
            ax = min(max((cx - vx) * gain, -amax), amax) + wx
            ay = min(max((cy - vy) * gain, -amax), amax) + wy
            az = min(max((cz - vz) * gain, -amax), amax) + wz
            if windy:  # the air's share of the drag, on the velocity at this sub-step
                rx, ry, rz = vx - ux, vy - uy, vz - uz
                rel, own = sqrt(rx * rx + ry * ry + rz * rz), sqrt(vx * vx + vy * vy + vz * vz)
                ax -= kd * (rel * rx - own * vx)
                ay -= kd * (rel * ry - own * vy)
                az -= kd * (rel * rz - own * vz)
            apply(body, -1, (m * ax, m * ay, m * (az + GRAVITY)), origin, frame, **cid)
            step(**cid)
            vx, vy, vz = vx + ax * dt, vy + ay * dt, vz + az * dt
            if contacts(bodyA=body, **cid):
                collided = True
                break
        pos, _ = pb.getBasePositionAndOrientation(body, **self.cid)
        lin, _ = pb.getBaseVelocity(body, **self.cid)
        self.position = np.array(pos)
        self.velocity = np.array(lin)
        return collided, k

    @property
    def attitude(self) -> np.ndarray:
        return np.zeros(3)

    def camera(self, roll: float):
        pos = self.position
        eye = [pos[0] + self.drone.settings.radius * 1.05, pos[1], pos[2]]
        return eye, (1.0, 0.0, 0.0), [0.0, -math.sin(roll), math.cos(roll)]
