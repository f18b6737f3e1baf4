"""Training: the run config, the run directory, one runner per algorithm family, ``train()``.

:func:`passnav.training.train.train` picks the runner: :mod:`.ppo_runner` (ours, the paper's
PPO, with or without a curriculum) or :mod:`.offpolicy_runner` (SB3 SAC / TD3 / DDPG). The
runners share :mod:`.run_dir`, :mod:`.env_factory` and :mod:`.periodic_eval`; neither imports
the other.
"""
