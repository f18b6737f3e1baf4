"""The algorithms, one subpackage each, which owns its settings, presets, learner, runner,
checkpoint format and migrations and registers itself in
:data:`passnav.training.registry.RUNNERS` with one call: :mod:`passnav.algorithms.ppo`,
:mod:`passnav.algorithms.sb3` (SAC, TD3, DDPG) and :mod:`passnav.algorithms.dagger`.

Layer: ``algorithms``, above ``training`` and ``evaluation`` (a runner uses the training
loop) and below ``studies`` and ``analysis``. ``import passnav`` imports this package, so the
registry is complete wherever passnav is used.
"""

# each registers its runner(s), in this order: PPO, SAC, TD3, DDPG, DAgger
# isort: off
from passnav.algorithms import ppo  # noqa: F401
from passnav.algorithms import sb3  # noqa: F401
from passnav.algorithms import dagger  # noqa: F401
# isort: on
from passnav.training.registry import RUNNERS

#: The built-in runners (in the order they register): PPO, SAC, TD3, DDPG, DAgger.
BUILTIN_ALGOS = tuple(RUNNERS)
