"""The Stable-Baselines3 family (``passnav train --algo sac|td3|ddpg``; Table 2's baselines),
in one place:

==================  ===================================================================
module              holds
==================  ===================================================================
``settings``        ``TrainConfig.offpolicy`` (:class:`OffPolicyConfig`, one section for
                    the three), the heads, what a run's updates cost
``presets``         the preset ``offpolicy_shared_cnn``
``learner``         a fresh SB3 model of the settings: the paper's CNN, the policy class,
                    the replay buffer, the exploration noise
``runner``          :func:`~passnav.algorithms.sb3.runner.train_offpolicy`, on the shared
                    :class:`~passnav.training.loop.TrainingLoop`
==================  ===================================================================

Their checkpoint format is an SB3 ``.zip`` (:data:`passnav.rl.formats.SB3_CHECKPOINT`, read
by :func:`passnav.rl.formats.load_sb3_model`); the classes its pickles name stay where runs
saved them, :mod:`passnav.rl.sb3_features` and :mod:`passnav.rl.sb3_offpolicy`, so every run
and evaluation reads its zips. Their dated conversion of the ``ppo:`` keys they read before
2026-12-24 is :func:`passnav.algorithms.ppo.migrations.from_ppo`.

Importing this package registers the three runners with one call (it imports neither torch,
SB3 nor the simulator: the runner's modules load when a run starts).
"""

from __future__ import annotations

from passnav.algorithms.ppo.migrations import from_ppo
from passnav.algorithms.sb3.presets import PRESETS
from passnav.algorithms.sb3.settings import OFF_POLICY, OffPolicyConfig, update_work
from passnav.rl.formats import SB3_CHECKPOINT
from passnav.training.registry import Runner, RunRequest, register_runner


def _train(request: RunRequest):
    from passnav.algorithms.sb3.runner import train_offpolicy  # imports torch and SB3

    return train_offpolicy(request)


def _check_fp32(cfg) -> None:
    """The Stable-Baselines3 runners train as SB3 does, in float32."""
    if cfg.run.precision != "fp32":
        raise ValueError(f"run.precision {cfg.run.precision!r}: the Stable-Baselines3 runners "
                         "(sac, td3, ddpg) train in fp32 only")


for _name, _what in zip(OFF_POLICY, ("SAC", "TD3", "DDPG")):
    register_runner(_name, Runner(
        _train, f"{_what} (Stable-Baselines3; Table 2's baseline)",
        settings=OffPolicyConfig, section="offpolicy", checkpoint=SB3_CHECKPOINT,
        obs_dtype="uint8", check=_check_fp32, update_work=update_work, presets=PRESETS,
        migrations=(from_ppo(_name, "offpolicy", n_steps="steps_per_row"),)))
