"""The bodies a drone can have, one module each behind :class:`Body` and one registry.

    from passnav.sim.bodies import body_class, body_names
    body_names()          # ['sphere', 'quadrotor']
    body_class("quadrotor").settings   # its pydantic settings model

Importing this package registers the built-in bodies (listed by ``Body.rank``: the sphere,
the default, first); a new
body registers itself with :func:`register_body` in its own module.
"""

from passnav.sim.bodies.base import BODIES, Body, body_class, body_names, register_body
from passnav.sim.bodies.quadrotor import Quadrotor, QuadrotorConfig
from passnav.sim.bodies.sphere import Sphere, SphereSettings

__all__ = ["BODIES", "Body", "Quadrotor", "QuadrotorConfig", "Sphere", "SphereSettings",
           "body_class", "body_names", "register_body"]
