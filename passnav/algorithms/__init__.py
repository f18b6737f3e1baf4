"""The algorithms, one subpackage each, which owns its settings, presets, learner, runner,
checkpoint format and migrations and registers itself in
:data:`passnav.training.registry.RUNNERS` with one call: :mod:`passnav.algorithms.dagger`.
PPO and the Stable-Baselines3 family still register in :mod:`passnav.training.runners`.

Layer: ``algorithms``, above ``training`` and ``evaluation`` (a runner uses the training
loop) and below ``studies`` and ``analysis``. ``import passnav`` imports this package, so the
registry is complete wherever passnav is used.
"""

from passnav.algorithms import dagger  # noqa: F401  (registers the DAgger runner)
from passnav.training.registry import RUNNERS

#: The built-in runners (in the order they register): PPO, SAC, TD3, DDPG, DAgger.
BUILTIN_ALGOS = tuple(RUNNERS)
