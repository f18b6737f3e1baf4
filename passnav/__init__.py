"""passnav: train and test a vision-only drone pilot that flies narrow passages."""

from passnav.envs.registration import register as _register

__version__ = "0.1.0"

_register()
