"""The drone: a 0.5 m, 0.5 kg rigid sphere whose velocity follows commands with inertia.

A velocity controller computes, at every 240 Hz physics step, the acceleration of a
first-order response toward the commanded velocity, ``a = (v_cmd - v) / response_time``,
clipped to ``max_accel`` per axis, and applies it as an external force ``m * (a + g)`` (the
``+ g`` is the hover thrust that cancels gravity). PyBullet integrates the motion, so the
response is not a teleport: the drone keeps moving toward a wall for a while after the
command changes.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from passnav.core.models import StrictModel
from passnav.levels.model import DRONE_RADIUS

GRAVITY = 9.81


class DroneConfig(StrictModel):
    """Size, speeds and response of the drone (defaults: the AirSim project the paper used)."""

    radius: float = Field(DRONE_RADIUS, gt=0, description="Collision sphere radius, m.")
    mass: float = Field(0.5, gt=0, description="Mass, kg.")
    forward_speed: float = Field(0.4, gt=0, description="Constant forward (x) speed, m/s.")
    max_lateral_speed: float = Field(0.6, gt=0, description="|v_y| at action +-1, m/s.")
    max_vertical_speed: float = Field(0.6, gt=0, description="|v_z| at action +-1, m/s.")
    response_time: float = Field(0.15, gt=0, description="First-order velocity lag, s.")
    max_accel: float = Field(4.0, gt=0, description="Per-axis acceleration limit, m/s^2.")
    physics_hz: int = Field(240, ge=60, le=2000, description="Physics steps per second.")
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


def command_velocity(action: np.ndarray, cfg: DroneConfig) -> np.ndarray:
    """Map an action (2,) in [-1, 1] (lateral, vertical) to a world velocity (3,)."""
    return np.array(
        [cfg.forward_speed, action[0] * cfg.max_lateral_speed, action[1] * cfg.max_vertical_speed]
    )
