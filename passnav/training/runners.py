"""The built-in runners (PPO, SAC / TD3 / DDPG, DAgger), registered in
:data:`passnav.training.registry.RUNNERS`. Each imports its module only when it runs, so
importing this one stays cheap."""

from __future__ import annotations

from typing import TYPE_CHECKING

from passnav.training.registry import Runner, RunRequest, register_runner

if TYPE_CHECKING:
    from passnav.training.run_dir import TrainResult


def _ppo(request: RunRequest) -> TrainResult:
    from passnav.training.ppo_runner import train_ppo

    return train_ppo(request)


def _offpolicy(request: RunRequest) -> TrainResult:
    from passnav.training.offpolicy_runner import train_offpolicy

    return train_offpolicy(request)


def _dagger(request: RunRequest) -> TrainResult:
    from passnav.training.dagger_runner import train_dagger  # imports the simulator

    return train_dagger(request)


register_runner("ppo", Runner(_ppo, "PPO from pixels and reward (ours, the paper's)",
                              curricula=("none", "ladder", "plr", "random")))
for _name, _what in (("sac", "SAC"), ("td3", "TD3"), ("ddpg", "DDPG")):
    register_runner(_name, Runner(_offpolicy, f"{_what} (Stable-Baselines3; Table 2's baseline)",
                                  last_checkpoint="last.zip"))
register_runner("dagger", Runner(_dagger, "DAgger from the privileged scripted teacher (the "
                                 "pilot recipe)", curricula=("none", "random")))
