"""Training: the run config, the run directory, the runner registry, the shared training loop,
``train()``.

:func:`passnav.training.train.train` picks the runner from :data:`.registry.RUNNERS`: each
algorithm registers its own from its subpackage of :mod:`passnav.algorithms` (PPO, the
Stable-Baselines3 family, DAgger), which ``import passnav`` imports, so the registry is
complete wherever passnav is imported. Each runner hands its updates to the shared
:class:`.loop.TrainingLoop` (metrics, evaluation, checkpoints, resume state, curves); no
runner imports another.
"""
