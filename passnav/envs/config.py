"""EnvConfig: everything configurable about the environment (imports no simulator)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from passnav.core.models import StrictModel
from passnav.envs.noise import NoiseConfig
from passnav.envs.reward import RewardConfig
from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DisturbanceConfig, DroneConfig


class EnvConfig(StrictModel):
    """Everything configurable about the environment; defaults follow the paper."""

    frame_stack: int = Field(3, ge=1, le=5, description="Frames concatenated along the width.")
    obs_mode: Literal["gray", "rgb", "depth"] = Field("gray", description="Observation kind.")
    obs_dtype: Literal["float32", "uint8"] = Field(
        "float32",
        description="Observation encoding. float32 (the paper's): values 2 * img - 1 in [-1, 1] "
        "of the image img in [0, 1]. uint8 (the Stable-Baselines3 / Atari image convention, "
        "Box(0, 255)): round(255 * img) of the same image, so float = uint8 / 127.5 - 1 up to "
        "the quantisation (|error| <= 1/255); the networks of passnav.rl map uint8 input that "
        "way themselves. The uint8 stack starts filled with 128 (the float stack's 0).")
    max_steps: int | None = Field(
        None, ge=1,
        description="Time limit in actions (truncation). None: it follows the corridor's length, "
        "1.5 x the actions of a straight flight from the start to the exit line (152 for the "
        "default 5 walls 4 m apart, 294 for 8 walls 5 m apart); see auto_step_limit.")
    randomize_start: bool = Field(True, description="Draw (y, z) from the level's start region.")
    max_cached_levels: int = Field(
        1, ge=1,
        description="Level bodies kept loaded in PyBullet (least recently used removed beyond "
        "it). A parked level is transparent (no render time) but costs the physics ~3.5 us a "
        "sub-step, ~70 us an action at 40 Hz; reloading costs 3-170 ms once per episode.")
    drone: DroneConfig = DroneConfig()
    camera: CameraConfig = CameraConfig()
    reward: RewardConfig = RewardConfig()
    noise: NoiseConfig = NoiseConfig()
    disturbances: DisturbanceConfig = DisturbanceConfig()

    @model_validator(mode="after")
    def _tilt_is_the_spheres(self) -> EnvConfig:
        if not self.drone.body.tilt_stand_in and self.disturbances.camera_tilt_gain > 0:
            raise ValueError(
                f"disturbances.camera_tilt_gain: {self.disturbances.camera_tilt_gain:g} is the "
                f"sphere's stand-in for a body's tilt; the {self.drone.model}'s camera is fixed "
                "to its body, which tilts itself (set it to 0)")
        return self


#: The automatic step limit allows this many times the actions of a straight flight.
STEP_LIMIT_FACTOR = 1.5


def auto_step_limit(exit_distance: float, forward_speed: float, action_duration: float) -> int:
    """The automatic time limit in actions for a corridor whose exit line is ``exit_distance``
    metres ahead of the start: ``ceil(1.5 * exit_distance / (forward_speed * action_duration))``.

    The forward speed is constant, so a flight that neither crashes nor succeeds within this
    limit is stuck; the limit grows with the corridor (3 to 8 walls, 3 to 5 m apart).
    """
    return math.ceil(STEP_LIMIT_FACTOR * exit_distance / (forward_speed * action_duration))
