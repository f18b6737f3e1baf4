"""``train()``: prepare or reopen the run directory, then hand over to the algorithm's runner."""

from __future__ import annotations

from pathlib import Path

from passnav.core.files import read_yaml
from passnav.curriculum.schedulers import Scheduler
from passnav.rl.checkpoint import CheckpointError, load_checkpoint, remove_stale_temp_files
from passnav.rl.ppo import seed_everything
from passnav.training.config import ConfigError, TrainConfig, resume_config
from passnav.training.env_factory import EnvFactory, default_env_factory
from passnav.training.offpolicy_runner import train_offpolicy
from passnav.training.ppo_runner import train_ppo
from passnav.training.run_dir import TrainResult, prepare_new_run, write_config


def train(
    cfg: TrainConfig | None,
    out_dir: str | Path,
    resume: bool = False,
    make_env: EnvFactory | None = None,
    progress: bool = True,
    device: str = "cpu",
    scheduler: Scheduler | None = None,
) -> TrainResult:
    """Train ``cfg.algo`` into ``out_dir``; see :mod:`passnav.training.run_dir` for its layout.

    Args:
        cfg: the resolved config. With ``resume`` it may be None (use the run's own
            config); if given it must equal the run's except ``ppo.total_timesteps``.
        out_dir: run directory; must be absent or empty unless ``resume``.
        resume: continue from ``out_dir/checkpoints/last.pt`` (``last.zip`` for SB3 runs).
        make_env: ``make_env(rank, seed) -> Env``; default ``default_env_factory(cfg)``.
            Rank ``n_envs`` builds the evaluation env.
        progress: show a rich progress bar.
        device: torch device (PPO).
        scheduler: your own :class:`passnav.curriculum.schedulers.Scheduler` (see
            examples/custom_curriculum.py) instead of ``cfg.curriculum``'s; its ``state()``
            is checkpointed and restored on resume like a built-in one's.

    Raises:
        RunExistsError, CheckpointError, ConfigError, passnav.rl.ppo.TrainingDiverged
        (the last good checkpoint stays as it was).
    """
    out_dir = Path(out_dir)
    ckpt_dir = out_dir / "checkpoints"
    if resume and (ckpt_dir / "last.zip").exists() and not (ckpt_dir / "last.pt").exists():
        saved = TrainConfig.model_validate(read_yaml(out_dir / "config.yaml"))
        return _offpolicy(resume_config(saved, cfg), out_dir, True, make_env, progress)
    from passnav.training.dagger_runner import train_dagger  # imports the simulator

    if not resume and cfg is not None and cfg.algo == "dagger":
        prepare_new_run(out_dir)
        write_config(cfg, out_dir)
        return train_dagger(cfg, out_dir, None, progress)
    if not resume and cfg is not None and cfg.algo != "ppo":
        prepare_new_run(out_dir)
        return _offpolicy(cfg, out_dir, False, make_env, progress)
    checkpoint = None
    if resume:
        last = ckpt_dir / "last.pt"
        if not last.exists():
            raise CheckpointError(
                f"{last}: nothing to resume (the run stopped before its first checkpoint; "
                "delete the directory and start again)"
            )
        checkpoint = load_checkpoint(last)
        cfg = resume_config(TrainConfig.model_validate(checkpoint["config"]), cfg)
        remove_stale_temp_files(ckpt_dir)
    elif cfg is None:
        raise ValueError("train() needs a TrainConfig unless resuming")
    else:
        prepare_new_run(out_dir)
    write_config(cfg, out_dir)
    if cfg.algo == "dagger":
        return train_dagger(cfg, out_dir, checkpoint, progress)
    return train_ppo(cfg, out_dir, make_env or default_env_factory(cfg), checkpoint, progress,
                     device, scheduler)


def _offpolicy(cfg: TrainConfig, out_dir: Path, resume: bool, make_env: EnvFactory | None,
               progress: bool) -> TrainResult:
    if cfg.curriculum.kind != "none":
        raise ConfigError(f"curriculum.kind = {cfg.curriculum.kind!r}: curricula drive PPO only "
                          f"(algo = {cfg.algo!r})")
    write_config(cfg, out_dir)
    seed_everything(cfg.ppo.seed)
    return train_offpolicy(cfg, out_dir, resume, make_env or default_env_factory(cfg), progress)
