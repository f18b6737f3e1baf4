"""The drone: a 0.5 m, 0.5 kg rigid sphere whose velocity follows commands with inertia.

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
from typing import Literal

import numpy as np
from pydantic import Field

from passnav.core.models import StrictModel
from passnav.levels.model import DRONE_RADIUS

GRAVITY = 9.81
#: The flight of every run and checkpoint made before 2026-12-15 (their configs have no
#: ``drone.response``): 240 Hz, Euler gain. Such checkpoints are evaluated in it.
LEGACY_FLIGHT = {"physics_hz": 240, "response": "euler"}


def recorded_flight(env: dict) -> dict:
    """A recorded env config (a run's config.yaml or a checkpoint's) with the flight it was
    flown in: one that predates the ``response`` field (2026-12-15) flew
    :data:`LEGACY_FLIGHT`; a newer one is returned as it is."""
    drone = dict(env.get("drone") or {})
    if "response" in drone:
        return env
    return {**env, "drone": {**LEGACY_FLIGHT, **drone}}


class DroneConfig(StrictModel):
    """Size, speeds and response of the drone (defaults: the AirSim project the paper used)."""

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

    @property
    def substeps(self) -> int:
        """Physics steps per action."""
        return max(1, round(self.action_duration * self.physics_hz))


class DisturbanceConfig(StrictModel):
    """Optional aerodynamic disturbances, all off by default (the paper's named limitation)."""

    wind_accel: float = Field(
        0.0, ge=0, description="Peak gust acceleration in the y-z plane, m/s^2 (0: no wind)."
    )
    gust_probability: float = Field(
        0.2, ge=0, le=1, description="Chance that a new gust starts at each action."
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
    dt = 1.0 / cfg.physics_hz
    return (1.0 - math.exp(-dt / cfg.response_time)) / dt


def command_velocity(action: np.ndarray, cfg: DroneConfig) -> np.ndarray:
    """Map an action (2,) in [-1, 1] (lateral, vertical) to a world velocity (3,)."""
    return np.array(
        [cfg.forward_speed, action[0] * cfg.max_lateral_speed, action[1] * cfg.max_vertical_speed]
    )
