"""The built-in runners (PPO, SAC / TD3 / DDPG, DAgger), registered in
:data:`passnav.training.registry.RUNNERS`. Each imports its module only when it runs, so
importing this one stays cheap."""

from __future__ import annotations

from typing import TYPE_CHECKING

from passnav.training.registry import Runner, RunRequest, register_runner

if TYPE_CHECKING:
    from passnav.training.run_dir import TrainResult


def _load_last(request: RunRequest) -> dict | None:
    """The runner's ``last.pt`` as a dict on resume (stale temp files removed), else None."""
    if not request.resume:
        return None
    from passnav.rl.checkpoint import load_checkpoint, remove_stale_temp_files

    ckpt_dir = request.out_dir / "checkpoints"
    remove_stale_temp_files(ckpt_dir)
    return load_checkpoint(ckpt_dir / "last.pt")


def _ppo(request: RunRequest) -> TrainResult:
    from passnav.training.env_factory import default_env_factory
    from passnav.training.ppo_runner import train_ppo

    cfg = request.cfg
    return train_ppo(cfg, request.out_dir, request.make_env or default_env_factory(cfg),
                     _load_last(request), request.progress, request.device, request.scheduler)


def _offpolicy(request: RunRequest) -> TrainResult:
    from passnav.training.env_factory import default_env_factory
    from passnav.training.offpolicy_runner import train_offpolicy

    cfg = request.cfg
    return train_offpolicy(cfg, request.out_dir, request.resume,
                           request.make_env or default_env_factory(cfg), request.progress)


def _dagger(request: RunRequest) -> TrainResult:
    from passnav.training.dagger_runner import train_dagger  # imports the simulator

    return train_dagger(request.cfg, request.out_dir, _load_last(request), request.progress)


register_runner("ppo", Runner(_ppo, "PPO from pixels and reward (ours, the paper's)",
                              curricula=("none", "ladder", "plr", "random")))
for _name, _what in (("sac", "SAC"), ("td3", "TD3"), ("ddpg", "DDPG")):
    register_runner(_name, Runner(_offpolicy, f"{_what} (Stable-Baselines3; Table 2's baseline)",
                                  last_checkpoint="last.zip"))
register_runner("dagger", Runner(_dagger, "DAgger from the privileged scripted teacher (the "
                                 "pilot recipe)", curricula=("none", "random")))
