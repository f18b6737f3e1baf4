"""PPO (``passnav train --algo ppo``, the default): ours, the paper's Algorithm 1, from pixels
and reward, on fixed levels or a curriculum, in one place:

==================  ===================================================================
module              holds
==================  ===================================================================
``settings``        ``TrainConfig.ppo`` (:class:`PPOHyperparameters`), :class:`PPOConfig`
                    (what the learner reads) and the run checks
``presets``         its hyperparameters' presets (``paper``, ``fast``) and the run presets
                    ``paper``, ``fast``, ``ppo_plr`` and ``finetune``
``learner``         :class:`~passnav.algorithms.ppo.learner.PPO`: rollouts on a vector env,
                    GAE, the clipped update
``checkpoint``      its checkpoint format: save, resume, fine-tuning from a policy file
``migrations``      its dated conversions of older configs (and ``from_ppo``, the other
                    runners' conversion of the ``ppo:`` keys they read before)
``runner``          :func:`~passnav.algorithms.ppo.runner.train_ppo`, on the shared
                    :class:`~passnav.training.loop.TrainingLoop`
==================  ===================================================================

Importing this package registers the runner with one call (it imports neither torch nor the
simulator: the runner's modules load when a run starts).
"""

from __future__ import annotations

from passnav.algorithms.ppo.migrations import moved_to_run
from passnav.algorithms.ppo.presets import PRESETS
from passnav.algorithms.ppo.settings import PPOHyperparameters, check_ppo_run, update_work
from passnav.training.registry import Runner, RunRequest, register_runner


def _train(request: RunRequest):
    from passnav.algorithms.ppo.runner import train_ppo  # imports torch and the simulator

    return train_ppo(request)


register_runner("ppo", Runner(
    _train, "PPO from pixels and reward (ours, the paper's)",
    settings=PPOHyperparameters, curricula=("none", "ladder", "plr", "random"),
    check=check_ppo_run, migrations=(moved_to_run,), update_work=update_work, presets=PRESETS))
