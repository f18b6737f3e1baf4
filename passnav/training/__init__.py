"""Training: the run config, the run directory, one runner per algorithm family, ``train()``.

:func:`passnav.training.train.train` picks the runner from :data:`.registry.RUNNERS`:
:mod:`.ppo_runner` (ours, the paper's PPO, with or without a curriculum),
:mod:`.offpolicy_runner` (SB3 SAC / TD3 / DDPG) or DAgger's
(:mod:`passnav.algorithms.dagger.runner`, registered from its own subpackage). Each hands its
updates to the shared :class:`.loop.TrainingLoop` (metrics, evaluation, checkpoints, resume
state, curves); no runner imports another.

Importing this package registers the PPO and SB3 runners (:mod:`.runners`); ``import passnav``
registers DAgger's after them (:mod:`passnav.algorithms`), so the registry is complete
wherever passnav is imported.
"""

from passnav.training import runners  # noqa: F401  (registers the built-in runners)
