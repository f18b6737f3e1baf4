"""The built-in runners of PPO and SAC / TD3 / DDPG, registered in
:data:`passnav.training.registry.RUNNERS`: each with its settings model, its checks and dated
conversions of a run config and its checkpoint format. Each imports its training module only
when it runs, so importing this one stays cheap (no torch, no simulator). DAgger registers
itself from its own subpackage, :mod:`passnav.algorithms.dagger` (``import passnav`` imports
it after this module)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from passnav.rl import baselines, ppo_config
from passnav.rl.baselines import OFF_POLICY, OffPolicyConfig
from passnav.rl.formats import SB3_CHECKPOINT
from passnav.rl.migrations import from_ppo, moved_to_run
from passnav.rl.ppo_config import PPOHyperparameters
from passnav.training.registry import Runner, RunRequest, register_runner

if TYPE_CHECKING:
    from passnav.training.run_dir import TrainResult


def _ppo(request: RunRequest) -> TrainResult:
    from passnav.training.ppo_runner import train_ppo

    return train_ppo(request)


def _offpolicy(request: RunRequest) -> TrainResult:
    from passnav.training.offpolicy_runner import train_offpolicy

    return train_offpolicy(request)


def _check_fp32(cfg) -> None:
    """The Stable-Baselines3 runners train as SB3 does, in float32."""
    if cfg.run.precision != "fp32":
        raise ValueError(f"run.precision {cfg.run.precision!r}: the Stable-Baselines3 runners "
                         "(sac, td3, ddpg) train in fp32 only")


register_runner("ppo", Runner(_ppo, "PPO from pixels and reward (ours, the paper's)",
                              settings=PPOHyperparameters,
                              curricula=("none", "ladder", "plr", "random"),
                              check=ppo_config.check_ppo_run,
                              migrations=(moved_to_run,),
                              update_work=ppo_config.update_work))
for _name, _what in zip(OFF_POLICY, ("SAC", "TD3", "DDPG")):
    register_runner(_name, Runner(_offpolicy, f"{_what} (Stable-Baselines3; Table 2's baseline)",
                                  settings=OffPolicyConfig, section="offpolicy",
                                  checkpoint=SB3_CHECKPOINT, obs_dtype="uint8",
                                  check=_check_fp32, update_work=baselines.update_work,
                                  migrations=(from_ppo(_name, "offpolicy",
                                                       n_steps="steps_per_row"),)))
