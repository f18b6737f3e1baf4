"""DAgger (``passnav train --algo dagger``): a camera student taught by the privileged
scripted teacher, in one place:

==================  ===================================================================
module              holds
==================  ===================================================================
``settings``        ``TrainConfig.dagger`` (:class:`DaggerConfig`) and the run checks
``presets``         the recipes ``dagger_pilot`` and ``dagger_quad``
``corridors``       the run's corridors: written, checked by the teacher, weighted, pooled
``collect``         a round's collection (the beta-mixture of teacher and student)
``learner``         the student, its aggregate and the supervised fit
``checkpoint``      its checkpoint format: save, resume, the per-round sample files
``migrations``      its dated conversions of older configs and files
``runner``          :func:`~passnav.algorithms.dagger.runner.train_dagger`, on the shared
                    :class:`~passnav.training.loop.TrainingLoop`
==================  ===================================================================

Importing this package registers the runner with one call (it imports neither torch nor the
simulator: the runner's modules load when a run starts).
"""

from __future__ import annotations

from passnav.algorithms.dagger.migrations import moved_generator
from passnav.algorithms.dagger.presets import PRESETS
from passnav.algorithms.dagger.settings import DaggerConfig, check_dagger_run
from passnav.algorithms.ppo.migrations import from_ppo
from passnav.training.registry import Runner, RunRequest, register_runner


def _train(request: RunRequest):
    from passnav.algorithms.dagger.runner import train_dagger  # imports the simulator

    return train_dagger(request)


register_runner("dagger", Runner(
    _train, "DAgger from the privileged scripted teacher (the pilot recipe)",
    settings=DaggerConfig, curricula=("none", "random"), obs_dtype="uint8",
    check=check_dagger_run, presets=PRESETS,
    migrations=(moved_generator, from_ppo("dagger", "dagger", log_std_init="log_std_init"))))
