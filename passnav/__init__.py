"""passnav: train and test a vision-only drone pilot that flies narrow passages."""

from passnav.envs.registration import register as _register
from passnav.levels.shipped import install as _install_shipped_levels

__version__ = "0.1.0"

_register()
_install_shipped_levels()  # levels/main etc. outside a checkout: generated into the user cache

import passnav.algorithms  # noqa: E402, F401  (registers the algorithms: passnav.training.registry)
