"""The forward camera's settings (no pybullet import: configs load without the simulator)."""

from __future__ import annotations

from pydantic import Field

from passnav.core.models import StrictModel


class CameraConfig(StrictModel):
    """The forward monocular camera at the drone's nose (paper: 90 deg FOV, 50x50)."""

    width: int = Field(50, ge=8, le=512, description="Image width, px.")
    height: int = Field(50, ge=8, le=512, description="Image height, px.")
    fov: float = Field(90.0, gt=10, lt=170, description="Vertical field of view, degrees.")
    near: float = Field(0.05, gt=0, description="Near clip plane, m.")
    far: float = Field(30.0, gt=0, description="Far clip plane, m.")
    depth_range: float = Field(
        10.0, gt=0, description="Depth mapped to +1 in depth observations, m."
    )
