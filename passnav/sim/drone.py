"""The drone's settings, and the sphere: a 0.5 m, 0.5 kg rigid sphere whose velocity follows
commands with inertia.

``DroneConfig.model`` picks the body: ``sphere`` (below, the flight of every run made before
2026-12-20) or ``quadrotor`` (:mod:`passnav.sim.quadrotor`: a rigid body with four rotors and
a cascaded controller). Both take the same action: a velocity command at constant forward
speed.

A velocity controller computes, at every physics sub-step (40 Hz by default, 20 a 0.5 s
action), the acceleration of a first-order response toward the commanded velocity,
``a = (v_cmd - v) * k`` with the exact discrete gain ``k = (1 - exp(-dt / response_time)) /
dt`` (:func:`response_gain`; -> ``1 / response_time`` as ``dt`` -> 0), clipped to
``max_accel`` per axis, and applies it as an external force ``m * (a + g)`` (the ``+ g`` is
the hover thrust that cancels gravity). PyBullet integrates the motion, so the response is
not a teleport: the drone keeps moving toward a wall for a while after the command changes.
A disturbance (wind) acceleration is added after the clip, scaled by ``k * response_time``, so
the steady drift under a constant gust (``gust * response_time``) is exact at any rate too.

Until 2026-12-15 the physics ran at 240 Hz with the Euler gain ``k = 1 / response_time``
(``physics_hz=240, response="euler"``, :data:`LEGACY_FLIGHT`, still gives exactly that flight,
byte for byte); the 40 Hz exact-gain
flight stays within 1 cm of it after every action (``benchmarks/substeps.py``,
``tests/test_substeps.py``) at 1/6 of the sub-steps.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
from pydantic import Field, PrivateAttr, model_serializer, model_validator

from passnav.core.models import StrictModel
from passnav.levels.model import DRONE_RADIUS
from passnav.sim.quadrotor import Airframe, QuadrotorConfig

GRAVITY = 9.81
#: The flight of every run and checkpoint made before 2026-12-15 (their configs have no
#: ``drone.response``): 240 Hz, Euler gain. Such checkpoints are evaluated in it.
LEGACY_FLIGHT = {"physics_hz": 240, "response": "euler"}


DroneModel = Literal["sphere", "quadrotor"]
#: The fields only the sphere has; the quadrotor's own settings are ``DroneConfig.quadrotor``.
SPHERE_FIELDS = ("radius", "mass", "response_time", "max_accel", "physics_hz", "response")


def recorded_flight(env: dict) -> dict:
    """A recorded env config (a run's config.yaml or a checkpoint's) with the flight it was
    flown in: a sphere's config that predates the ``response`` field (2026-12-15) flew
    :data:`LEGACY_FLIGHT`; a config without ``drone.model`` flew the sphere (a sphere's
    config never records its model: its files stay as they were); a newer one is returned
    as it is."""
    drone = dict(env.get("drone") or {})
    if drone.get("model", "sphere") != "sphere" or "response" in drone:
        return env
    return {**env, "drone": {**LEGACY_FLIGHT, **drone}}


def with_model(env: dict, model: DroneModel) -> dict:
    """The env config ``env`` (a dict) flown on ``model`` instead: the speeds and the action
    period stay, the other body's own settings are dropped (``eval --drone``)."""
    drone = {k: v for k, v in dict(env.get("drone") or {}).items()
             if k not in (*SPHERE_FIELDS, "model", "quadrotor")}
    if model == "quadrotor":
        drone["model"] = "quadrotor"
    return {**env, "drone": drone}


class DroneConfig(StrictModel):
    """The body, speeds and response of the drone (defaults: the AirSim project the paper
    used). ``model`` picks the body; ``radius`` ... ``response`` are the sphere's own
    settings and ``quadrotor`` the quadrotor's: giving one to the other body is an error."""

    model: DroneModel = Field(
        "sphere", description="The body: sphere (a 0.5 m sphere whose velocity follows the "
        "command through a first-order lag) or quadrotor (AirSim's 1 kg QuadX as a 6-DoF "
        "rigid body under a cascaded velocity controller, passnav.sim.quadrotor).")
    radius: float = Field(DRONE_RADIUS, gt=0, description="Collision sphere radius, m.")
    mass: float = Field(0.5, gt=0, description="Mass, kg.")
    forward_speed: float = Field(0.4, gt=0, description="Constant forward (x) speed, m/s.")
    max_lateral_speed: float = Field(0.6, gt=0, description="|v_y| at action +-1, m/s.")
    max_vertical_speed: float = Field(0.6, gt=0, description="|v_z| at action +-1, m/s.")
    response_time: float = Field(0.15, gt=0, description="First-order velocity lag, s.")
    max_accel: float = Field(4.0, gt=0, description="Per-axis acceleration limit, m/s^2.")
    physics_hz: int = Field(
        40, ge=10, le=2000,
        description="Physics sub-steps per second; contacts are checked at every one.")
    response: Literal["exact", "euler"] = Field(
        "exact", description="Controller gain: exact discrete first-order lag, or Euler "
        "1/response_time (the 240 Hz flight before 2026-12-15).")
    action_duration: float = Field(0.5, gt=0, description="Seconds each action is held.")
    speed_scale: float = Field(
        1.0, gt=0, le=8, description="K: the speeds (forward, lateral and vertical) times K, "
        "each action held action_duration / K s, and the physics rate times K. Each action "
        "covers the same path and an episode the same steps and frames per metre; only the "
        "dynamics change (the accelerations needed grow as K^2). Recorded when not 1.")
    quadrotor: QuadrotorConfig = Field(
        default_factory=QuadrotorConfig,
        description="The quadrotor's airframe, rotors and controller (model quadrotor only).")

    #: the quadrotor's derived constants, built once by validation (None: the sphere)
    _airframe: Airframe | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _one_body(self) -> DroneConfig:
        given = self.model_fields_set
        if self.model == "quadrotor":
            wrong = [k for k in SPHERE_FIELDS if k in given]
            if wrong:
                raise ValueError(f"{wrong[0]}: {getattr(self, wrong[0])!r} is a sphere setting; "
                                 "the quadrotor has none (its own are drone.quadrotor.*)")
        elif "quadrotor" in given:
            raise ValueError("quadrotor: settings of the quadrotor, but model is sphere "
                             "(set drone.model: quadrotor)")
        if self.model == "quadrotor":
            # a mass the rotors cannot lift fails here; the teacher reads the sizes every step
            self._airframe = Airframe.from_config(self.quadrotor)
        return self

    @model_serializer(mode="wrap")
    def _dump(self, handler) -> dict[str, Any]:
        """A sphere dumps as it always did (no ``model``, no ``quadrotor``: recorded configs
        stay byte for byte); a quadrotor dumps its model, the shared fields and its own."""
        data = handler(self)
        if self.speed_scale == 1.0:
            data.pop("speed_scale", None)  # configs recorded before K existed stay as they were
        if self.model == "sphere":
            data.pop("model", None)
            data.pop("quadrotor", None)
        else:
            for key in SPHERE_FIELDS:
                data.pop(key, None)
        return data

    # -- the flight at speed_scale K: what the env, the world and the teacher read ----------
    @property
    def cruise_speed(self) -> float:
        """The forward (x) speed flown, m/s: ``forward_speed * K``."""
        return self.forward_speed * self.speed_scale

    @property
    def speed_limits(self) -> tuple[float, float]:
        """(|v_y|, |v_z|) at action +-1, m/s: the lateral and vertical limits times K."""
        return (self.max_lateral_speed * self.speed_scale,
                self.max_vertical_speed * self.speed_scale)

    @property
    def action_period(self) -> float:
        """Seconds each action is held: ``action_duration / K``."""
        return self.action_duration / self.speed_scale

    @property
    def sim_hz(self) -> int:
        """Physics steps per second flown: the body's ``physics_hz`` times K, so that every
        action has the same sub-steps, and contact checks per metre, at any K."""
        hz = self.quadrotor.physics_hz if self.model == "quadrotor" else self.physics_hz
        return round(hz * self.speed_scale)

    @property
    def substeps(self) -> int:
        """Physics steps per action (the same at any K)."""
        return max(1, round(self.action_period * self.sim_hz))

    @property
    def half_extent(self) -> tuple[float, float, float]:
        """The body's half size along x, y and z, m (the sphere: its radius each way)."""
        if self.model == "quadrotor":
            return self._airframe.half_extent
        return (self.radius,) * 3

    @property
    def cross_section_radius(self) -> float:
        """Radius (m) that a passage must clear in the y-z plane (the sphere: its radius;
        the quadrotor: its arms and rotor discs at any roll, 0.277 m)."""
        if self.model == "quadrotor":
            return self._airframe.cross_section_radius
        return self.radius


class DisturbanceConfig(StrictModel):
    """Optional aerodynamic disturbances, all off by default (the paper's named limitation)."""

    wind_accel: float = Field(
        0.0, ge=0, description="Peak gust acceleration in the y-z plane, m/s^2 (0: no wind)."
    )
    gust_probability: float = Field(
        0.2, ge=0, le=1, description="Chance that a new gust starts at each 0.5 s action (at "
        "speed_scale K, at each action of 0.5 / K s with 1 - (1 - p)^(1/K): as often per second)."
    )
    gust_duration: float = Field(1.0, gt=0, description="Length of a gust, s.")
    camera_tilt_gain: float = Field(
        0.0, ge=0, description="Camera roll per lateral acceleration, rad per m/s^2 (0: off)."
    )
    max_tilt: float = Field(0.35, ge=0, description="Largest camera roll, rad.")


def response_gain(cfg: DroneConfig) -> float:
    """The controller gain k (1/s) of ``a = (v_cmd - v) * k`` at the physics step ``dt``.

    ``response="exact"``: ``(1 - exp(-dt / tau)) / dt``; with it an unclipped velocity error decays by exactly
    ``exp(-dt / tau)`` a sub-step, as the continuous first-order lag does, whatever the rate.
    """
    if cfg.response == "euler":
        return 1.0 / cfg.response_time
    dt = 1.0 / cfg.sim_hz
    return (1.0 - math.exp(-dt / cfg.response_time)) / dt


def command_velocity(action: np.ndarray, cfg: DroneConfig) -> np.ndarray:
    """Map an action (2,) in [-1, 1] (lateral, vertical) to a world velocity (3,), m/s."""
    lateral, vertical = cfg.speed_limits
    return np.array([cfg.cruise_speed, action[0] * lateral, action[1] * vertical])
