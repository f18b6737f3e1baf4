"""Training: the run config, the run directory, one runner per algorithm family, ``train()``.

:func:`passnav.training.train.train` picks the runner from :data:`.registry.RUNNERS`:
:mod:`.ppo_runner` (ours, the paper's PPO, with or without a curriculum),
:mod:`.offpolicy_runner` (SB3 SAC / TD3 / DDPG) or :mod:`.dagger_runner`. Each hands its
updates to the shared :class:`.loop.TrainingLoop` (metrics, evaluation, checkpoints, resume
state, curves); no runner imports another.

Importing this package registers the built-in runners (:mod:`.runners`), so the registry is
complete for every module of it.
"""

from passnav.training import runners  # noqa: F401  (registers the built-in runners)
