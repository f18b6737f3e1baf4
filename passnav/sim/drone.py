"""The drone's settings: the body (``model``, one of :mod:`passnav.sim.bodies`), its speeds
and action period, and the body's own settings.

``DroneConfig.model`` picks the body from the registry (:func:`passnav.sim.bodies.body_names`:
``quadrotor``, AirSim's generic quad under simple_flight, the default since 2026-12-25, and
``sphere``, the flight of every run made before 2026-12-20 and the default until 2026-12-25).
A ``drone:`` without ``model`` is the quadrotor, unless it gives the sphere's flat settings
(every sphere config recorded before 2026-12-25: :func:`drone_model`). All take the same
action: a velocity command at constant forward speed. A body's own settings sit under its
key (``drone.quadrotor.*``) or, for the sphere, flat in ``drone:`` (``radius``, ``mass``,
``response_time``, ...), as they always did; giving one body's settings to another is an
error naming the setting.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import Field, ValidationError, model_serializer, model_validator

from passnav.core.models import StrictModel, format_validation_error
from passnav.sim.bodies import BODIES, Body, body_class
from passnav.sim.bodies.base import DEFAULT_BODY
from passnav.sim.bodies.sphere import GRAVITY, LEGACY_FLIGHT  # noqa: F401 (re-exported)

#: The drone's own fields, shared by every body (the rest of ``drone:`` is the body's).
SHARED_FIELDS = ("model", "forward_speed", "max_lateral_speed", "max_vertical_speed",
                 "action_duration", "speed_scale")


def _owner(key: str) -> type[Body] | None:
    """The body whose own settings ``key`` (of ``drone:``) is, if any."""
    return next((body for body in BODIES.values() if key in body.own_keys()), None)


def body_settings_keys() -> set[str]:
    """Every key of ``drone:`` that is some body's own (flat settings and settings keys)."""
    return {k for body in BODIES.values() for k in body.own_keys()}


def drone_model(drone: dict) -> str:
    """The body a ``drone:`` dict flies: its ``model``; without one, the body whose own
    settings it gives (the sphere's flat ``radius``, ``response_time``, ...: a sphere's
    config recorded before 2026-12-25, which never named its model), else
    :data:`DEFAULT_BODY`."""
    if "model" in drone:
        return drone["model"]
    return next((body.name for body in BODIES.values() if drone.keys() & body.own_keys()),
                DEFAULT_BODY)


def recorded_flight(env: dict) -> dict:
    """A recorded env config (a run's config.yaml or a checkpoint's) with the flight it was
    flown in, its ``drone.model`` named: its body's dated migrations (:meth:`Body.recorded`:
    a sphere's config that predates ``response`` flew :data:`LEGACY_FLIGHT`, a quadrotor's
    that predates ``quadrotor.controller`` the 2026-12-24 body). A recorded config without
    ``drone.model`` (or without ``drone:``) flew the sphere: every config recorded since the
    quadrotor became the default (2026-12-25) names its body."""
    drone = dict(env.get("drone") or {})
    model = drone.get("model", "sphere")
    new = {**body_class(model).recorded(drone), "model": model}
    return env if new == drone else {**env, "drone": new}


def with_model(env: dict, model: str) -> dict:
    """The env config ``env`` (a dict) flown on ``model`` instead: the speeds and the action
    period stay, every body's own settings are dropped (``eval --drone``)."""
    own = body_settings_keys() | {"model"}
    drone = {k: v for k, v in dict(env.get("drone") or {}).items() if k not in own}
    body_class(model)  # a clear error for an unknown body
    return {**env, "drone": {**drone, "model": model}}


class DroneConfig(StrictModel):
    """The body, speeds and action period of the drone (defaults: the AirSim project the
    paper used). ``model`` picks the body; the body's own settings are ``settings`` (given
    flat for the sphere, under ``quadrotor:`` for the quadrotor)."""

    model: str = Field(
        DEFAULT_BODY, description="The body, one of passnav.sim.bodies: quadrotor (AirSim's "
        "1 kg QuadX as a 6-DoF rigid body under simple_flight, passnav.sim.bodies.quadrotor; "
        "the default) or sphere (a 0.5 m sphere whose velocity follows the command through a "
        "first-order lag; the default before 2026-12-25, and the body of a drone: that gives "
        "its settings without a model).")
    forward_speed: float = Field(0.4, gt=0, description="Constant forward (x) speed, m/s.")
    max_lateral_speed: float = Field(0.6, gt=0, description="|v_y| at action +-1, m/s.")
    max_vertical_speed: float = Field(0.6, gt=0, description="|v_z| at action +-1, m/s.")
    action_duration: float = Field(0.5, gt=0, description="Seconds each action is held.")
    speed_scale: float = Field(
        1.0, gt=0, le=8, description="K: the speeds (forward, lateral and vertical) times K, "
        "each action held action_duration / K s, and the physics rate times K. Each action "
        "covers the same path and an episode the same steps and frames per metre; only the "
        "dynamics change (the accelerations needed grow as K^2). Recorded when not 1.")
    settings: Any = Field(None, exclude=True, repr=False,
                          description="The body's own settings (its settings model), built "
                          "from the body's keys of drone: by validation.")

    @model_validator(mode="before")
    @classmethod
    def _body_settings(cls, data: Any) -> Any:
        """Split ``drone:`` into the shared fields and the body's own settings."""
        if not isinstance(data, dict):
            return data
        data = dict(data)
        if isinstance(data.get("settings"), StrictModel):  # a copy of a validated config
            return data
        try:
            body = body_class(drone_model(data))
            data["model"] = body.name
        except ValueError as err:
            raise ValueError(f"model: {err}") from None
        if body.settings_key is None:
            own = {k: data.pop(k) for k in list(data) if k in body.settings.model_fields}
        else:
            own = data.pop(body.settings_key, None) or {}
        for key in list(data):
            other = None if key in cls.model_fields else _owner(key)
            if other is not None:
                if other.settings_key is None:
                    raise ValueError(f"{key}: {data[key]!r} is a {other.name} setting; the "
                                     f"{body.name} has none (its own are drone."
                                     f"{body.settings_key}.*)")
                raise ValueError(f"{key}: settings of the {other.name}, but model is "
                                 f"{body.name} (set drone.model: {other.name})")
        try:
            settings = body.settings.model_validate(own)
        except ValidationError as err:  # one line, each field named as drone: spells it
            prefix = f"{body.settings_key}." if body.settings_key else ""
            parts = format_validation_error(err, "").removeprefix(": ").split("; ")
            raise ValueError("; ".join(prefix + part for part in parts)) from None
        body.check(settings)
        data["settings"] = settings
        return data

    @model_serializer(mode="wrap")
    def _dump(self, handler) -> dict[str, Any]:
        """The shared fields and the body's own as ``drone:`` records them
        (:meth:`Body.dump`: a sphere flat, as it always did, with ``model`` since 2026-12-25);
        ``speed_scale`` only when it is not 1 (configs recorded before K existed stay)."""
        data = handler(self)
        if self.speed_scale == 1.0:
            data.pop("speed_scale", None)
        return self.body.dump(self.settings, data)

    def __getattr__(self, name: str) -> Any:
        """The body's own settings read through the config, as ``drone:`` spells them:
        ``drone.radius`` (the sphere's, flat) or ``drone.quadrotor`` (the quadrotor's
        section); any other body's are an AttributeError."""
        settings = self.__dict__.get("settings") if not name.startswith("_") else None
        if settings is not None:
            body = body_class(self.__dict__["model"])
            if name == body.settings_key:
                return settings
            if body.settings_key is None and name in type(settings).model_fields:
                return getattr(settings, name)
        return super().__getattr__(name)

    # -- the body and the flight at speed_scale K: what the env, the world and the teacher read
    @property
    def body(self) -> type[Body]:
        """The body's class (:mod:`passnav.sim.bodies`)."""
        return body_class(self.model)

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
        """Physics steps per second flown: the body's physics rate times K, so that every
        action has the same sub-steps, and contact checks per metre, at any K."""
        return round(self.body.physics_hz(self.settings) * self.speed_scale)

    @property
    def substeps(self) -> int:
        """Physics steps per action (the same at any K)."""
        return max(1, round(self.action_period * self.sim_hz))

    @property
    def half_extent(self) -> tuple[float, float, float]:
        """The body's half size along x, y and z, m (the sphere: its radius each way)."""
        return self.body.half_extent(self.settings)

    @property
    def cross_section_radius(self) -> float:
        """Radius (m) that a passage must clear in the y-z plane (the sphere: its radius;
        the quadrotor: its arms and rotor discs at any roll, 0.277 m)."""
        return self.body.cross_section_radius(self.settings)


class DisturbanceConfig(StrictModel):
    """Optional aerodynamic disturbances, all off by default (the paper's named limitation).

    Wind comes in gusts: at each action a new gust starts with ``gust_probability`` (scaled
    to the action's length at speed scale K) and lasts ``gust_duration``; its direction is
    uniform in the y-z plane and its strength uniform in [0.3, 1] of the peak. The peak is
    ``gust_speed``, an air speed in m/s that each body feels through its own drag on the
    airspeed (:meth:`passnav.sim.bodies.Body.drag_accel`), or, the legacy push,
    ``wind_accel``, an acceleration of the body in m/s^2 whatever its shape (every wind
    figure before 2026-12-25). On the quadrotor, 1 m/s^2 is the push of about 12 m/s of
    wind (docs/environment.md).
    """

    wind_accel: float = Field(
        0.0, ge=0, description="Legacy push: peak gust acceleration in the y-z plane, m/s^2, "
        "on any body (0: none). Kept so that every figure made with it reproduces; "
        "gust_speed is the wind in m/s.")
    gust_speed: float = Field(
        0.0, ge=0, le=40, description="Peak gust air speed in the y-z plane, m/s (0: calm): "
        "the air moves, and the body feels it through its drag. Beaufort: 3.4-5.4 gentle, "
        "5.5-7.9 moderate, 10.8-13.8 strong breeze.")
    gust_probability: float = Field(
        0.2, ge=0, le=1, description="Chance that a new gust starts at each 0.5 s action (at "
        "speed_scale K, at each action of 0.5 / K s with 1 - (1 - p)^(1/K): as often per second)."
    )
    gust_duration: float = Field(1.0, gt=0, description="Length of a gust, s.")
    camera_tilt_gain: float = Field(
        0.0, ge=0, description="Camera roll per lateral acceleration, rad per m/s^2 (0: off)."
    )
    max_tilt: float = Field(0.35, ge=0, description="Largest camera roll, rad.")

    @model_validator(mode="after")
    def _one_wind(self) -> DisturbanceConfig:
        if self.wind_accel > 0 and self.gust_speed > 0:
            raise ValueError(f"gust_speed: {self.gust_speed:g} m/s and wind_accel "
                             f"{self.wind_accel:g} m/s^2 are two wind models; give one")
        return self


def command_velocity(action: np.ndarray, cfg: DroneConfig) -> np.ndarray:
    """Map an action (2,) in [-1, 1] (lateral, vertical) to a world velocity (3,), m/s."""
    lateral, vertical = cfg.speed_limits
    return np.array([cfg.cruise_speed, action[0] * lateral, action[1] * vertical])
