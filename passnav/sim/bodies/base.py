"""The body's interface and the registry of bodies.

A body is one class (as PyFlyt keeps one class per drone behind ``BaseDrone``) that owns
everything that differs between airframes: its settings (a pydantic model), its collision
and visual shapes, where its camera sits and how it turns, its flight through one action,
its state in ``info``, and how it feels a gust of wind. The world (:mod:`passnav.sim.world`)
holds the PyBullet client, the levels and the renderer and asks the body for the rest; no
code outside ``passnav/sim/bodies/`` branches on a body's name.

A new body is a module with a :class:`Body` subclass decorated by :func:`register_body`;
``drone.model: NAME`` then flies it everywhere (``passnav eval --drone NAME``, the env, the
studies), and every list of bodies (CLI choices, conditions) reads :func:`body_names`.

Frames: world x forward along the corridor, y left, z up (docs/environment.md).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from passnav.core.models import StrictModel

#: The bodies by name, listed by ``rank`` then registration (the sphere first: the oldest).
BODIES: dict[str, type[Body]] = {}
#: The body of a ``drone:`` that names none (since 2026-12-25; the sphere before, and a
#: ``drone:`` that gives the sphere's flat settings without ``model`` is still the sphere:
#: :func:`passnav.sim.drone.drone_model`).
DEFAULT_BODY = "quadrotor"


def register_body(cls: type[Body]) -> type[Body]:
    """Class decorator: make ``cls`` flyable as ``drone.model: cls.name``."""
    if not cls.name or cls.name in BODIES and BODIES[cls.name] is not cls:
        raise ValueError(f"register_body: a body named {cls.name!r} is already registered")
    BODIES[cls.name] = cls
    ranked = sorted(BODIES.items(), key=lambda item: item[1].rank)  # stable: then by arrival
    BODIES.clear()
    BODIES.update(ranked)
    return cls


def body_names() -> list[str]:
    """The registered bodies' names (CLI choices, ``drone.model``'s values)."""
    return list(BODIES)


def body_class(name: str) -> type[Body]:
    """The body registered as ``name``; a clear error naming the choices otherwise."""
    try:
        return BODIES[name]
    except (KeyError, TypeError):
        raise ValueError(f"expected one of {', '.join(BODIES)}, got {name!r}") from None


class Body(ABC):
    """One airframe in one world: its flight, its state, its camera.

    Class attributes say what the config needs without a world: ``name`` (the value of
    ``drone.model``), ``settings`` (its pydantic settings model), ``settings_key`` (the key of
    ``drone:`` its settings sit under; None: they sit flat in ``drone:``, the sphere's layout
    since the first release) and ``tilt_stand_in`` (whether the sphere's camera-tilt stand-in
    ``disturbances.camera_tilt_gain`` applies: False for a body whose camera turns with it).

    An instance lives in one PyBullet client (``client``); the world calls :meth:`shapes`
    once, then :meth:`reset`, :meth:`fly` and :meth:`camera` every episode.
    ``position`` (3,) m and ``velocity`` (3,) m/s are the body's state in the world frame.
    """

    name: ClassVar[str] = ""
    #: where the body is listed (CLI help, errors): the built-in ones first
    rank: ClassVar[int] = 100
    settings: ClassVar[type[StrictModel]]
    settings_key: ClassVar[str | None] = None
    tilt_stand_in: ClassVar[bool] = False
    #: the training preset of the DAgger recipe on this body (``passnav train --curriculum
    #: --drone NAME``); None: the sphere's
    dagger_preset: ClassVar[str | None] = None
    #: the shipped pilot that flies this body when no ``--policy`` is given (a folder of
    #: ``passnav/data/policies/``); None: the default body's
    shipped_pilot: ClassVar[str | None] = None
    #: whether the env asks a level whether this body fits (the levels' own validation is the
    #: sphere's: a level that loads fits it)
    checks_fit: ClassVar[bool] = True

    # -- what the config needs, without a world ------------------------------------------
    @classmethod  # noqa: B027 (an optional hook: most settings fly)
    def check(cls, settings: StrictModel) -> None:
        """Raise ``ValueError`` (its message starting with the field) if ``settings`` cannot
        fly (e.g. a mass the rotors cannot lift)."""

    @classmethod
    @abstractmethod
    def physics_hz(cls, settings: StrictModel) -> int:
        """Physics steps per second at speed scale 1."""

    @classmethod
    @abstractmethod
    def half_extent(cls, settings: StrictModel) -> tuple[float, float, float]:
        """Half size (m) along x, y and z of the body in level flight."""

    @classmethod
    @abstractmethod
    def cross_section_radius(cls, settings: StrictModel) -> float:
        """Radius (m) that a passage must clear in the y-z plane, at any attitude."""

    @classmethod
    def own_keys(cls) -> set[str]:
        """The keys of ``drone:`` that are this body's own settings: its ``settings_key``, or
        its settings' fields where they sit flat."""
        return {cls.settings_key} if cls.settings_key else set(cls.settings.model_fields)

    @classmethod
    def recorded(cls, drone: dict) -> dict:
        """A recorded ``drone:`` dict (a run's or a checkpoint's) as the flight it was flown
        in: a body whose model changed since fills in the setting that gives its old flight
        (the dated migrations, :mod:`passnav.rl.migrations`). Default: as it is."""
        return drone

    @classmethod
    def label(cls, settings: StrictModel) -> str:
        """The body's name as ``passnav eval`` prints it (a body with older models names
        the one flown)."""
        return cls.name

    @classmethod
    def dump(cls, settings: StrictModel, shared: dict[str, Any]) -> dict[str, Any]:
        """The ``drone:`` dict recorded: the ``shared`` fields (``model`` among them) and
        ``settings`` under ``settings_key`` (flat after them if None)."""
        own = settings.model_dump()
        return {**shared, **own} if cls.settings_key is None else {**shared,
                                                                   cls.settings_key: own}

    # -- in a world ------------------------------------------------------------------------
    def __init__(self, drone: Any, client: int):
        #: the DroneConfig flown (its ``settings`` are this body's)
        self.drone = drone
        self.client = client
        self.cid = {"physicsClientId": client}
        self.position = np.zeros(3)
        self.velocity = np.zeros(3)
        #: the PyBullet body, set by the world after :meth:`shapes`
        self.body_id = -1
        #: ``clear(x, y, z) -> bool``: True where the body, centred there, cannot touch the
        #: active level (its bounding sphere and a margin away from every surface), so that a
        #: contact query there can be skipped; set by the world per level (None: always ask)
        self.clear = None

    @abstractmethod
    def shapes(self) -> tuple[int, int, float]:
        """(collision shape, visual shape, mass kg) of the PyBullet body."""

    def reset(self, position: np.ndarray, velocity: np.ndarray) -> None:
        """Put the body at ``position`` (3,) with ``velocity`` (3,), level and at rest
        otherwise (its PyBullet body too); a body with state of its own extends it."""
        import pybullet as pb  # here: importing it prints a banner

        self.position = np.asarray(position, dtype=float).copy()
        self.velocity = np.asarray(velocity, dtype=float).copy()
        pb.resetBasePositionAndOrientation(self.body_id, self.position.tolist(), [0, 0, 0, 1],
                                           **self.cid)
        pb.resetBaseVelocity(self.body_id, self.velocity.tolist(), [0, 0, 0], **self.cid)

    @abstractmethod
    def fly(self, v_cmd: np.ndarray, substeps: int, level: int | None,
            push: np.ndarray | None = None, air: np.ndarray | None = None) -> tuple[bool, int]:
        """Hold the velocity command ``v_cmd`` (3,) m/s for ``substeps`` physics steps.

        ``level`` is the active level's PyBullet body (None: an empty world); the body asks
        PyBullet for contacts with it as often as its model says and stops at the first.
        ``push`` (3,) m/s^2 is the legacy wind (an acceleration on the body);
        ``air`` (3,) m/s the air's velocity (a gust), felt through the body's own drag.
        Returns ``(collided, substeps_run)``.
        """

    @property
    @abstractmethod
    def attitude(self) -> np.ndarray:
        """(roll, pitch, yaw) of the body, rad (3,)."""

    @abstractmethod
    def camera(self, roll: float) -> tuple[list[float], tuple[float, float, float], list[float]]:
        """(eye (3,), forward unit vector (3,), up vector (3,)) of the nose camera, world
        frame; ``roll`` is the camera-tilt stand-in's roll (0 unless ``tilt_stand_in``)."""

    def info(self) -> dict[str, np.ndarray]:
        """The body's own entries of ``info`` beyond position, velocity and attitude."""
        return {}

    def caption(self) -> str | None:
        """A caption for the chase view (e.g. the body's tilt), or None."""
        return None

    @classmethod
    def drag_accel(cls, settings: StrictModel, velocity: np.ndarray,
                   air: np.ndarray) -> np.ndarray:
        """The acceleration (3,) m/s^2 that the air moving at ``air`` (3,) m/s adds to the body
        flying level at ``velocity`` (3,) m/s, through the body's drag law: for conversions
        (m/s of wind to a push) and tests."""
        raise NotImplementedError
