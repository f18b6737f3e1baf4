"""``train()``: prepare or reopen the run directory, then hand over to the algorithm's runner
(:data:`passnav.training.registry.RUNNERS`), one path for every algorithm."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.curriculum.schedulers import Scheduler
from passnav.rl.checkpoint import CheckpointError, remove_stale_temp_files
from passnav.rl.migrations import legacy_run_state
from passnav.storage.run_folder import LAST, RunFolder
from passnav.training.config import RunSettings, TrainConfig, resume_config
from passnav.training.env_factory import EnvFactory
from passnav.training.registry import RUNNERS, RunRequest
from passnav.training.run_dir import TrainResult, prepare_new_run, write_config


def train(
    cfg: TrainConfig | None,
    out_dir: str | Path,
    resume: bool = False,
    make_env: EnvFactory | None = None,
    progress: bool = True,
    device: str | None = None,
    scheduler: Scheduler | None = None,
) -> TrainResult:
    """Train ``cfg.algo`` into ``out_dir``; see :mod:`passnav.storage.run_folder` for its layout.

    Args:
        cfg: the resolved config. With ``resume`` it may be None (use the run's own
            config); if given it must equal the run's except ``run.total_timesteps``.
        out_dir: run directory; must be absent or empty unless ``resume``.
        resume: continue from the run's last checkpoint (``checkpoints/last.pt``, ``last.zip``
            for SB3 runs), with the run's own ``config.yaml``.
        make_env: ``make_env(rank, seed) -> Env``; default ``default_env_factory(cfg)``.
            Rank ``n_envs`` builds the evaluation env.
        progress: show a rich progress bar.
        device: torch device; None: the config's ``run.device``.
        scheduler: your own :class:`passnav.curriculum.schedulers.Scheduler` (see
            examples/custom_curriculum.py) instead of ``cfg.curriculum``'s; its ``state()``
            is checkpointed and restored on resume like a built-in one's.

    Raises:
        RunExistsError, CheckpointError, ConfigError, passnav.algorithms.ppo.learner.TrainingDiverged
        (the last good checkpoint stays as it was).
    """
    out_dir = Path(out_dir)
    if resume:
        folder = RunFolder(out_dir)
        if not folder.config.exists():
            raise CheckpointError(f"{folder.config}: nothing to resume (no run here; start one "
                                  "without --resume)")
        cfg = resume_config(TrainConfig.model_validate(folder.recorded_config().data), cfg)
        runner = RUNNERS[cfg.algo]
        last = folder.checkpoint(LAST, runner.checkpoint.suffix)
        if not last.exists():
            raise CheckpointError(
                f"{last}: nothing to resume (the run stopped before its first checkpoint; "
                "delete the directory and start again)")
        remove_stale_temp_files(folder.checkpoints)
        state = folder.read_run_state(runner.checkpoint.suffix, legacy_run_state)
    elif cfg is None:
        raise ValueError("train() needs a TrainConfig unless resuming")
    else:
        runner, state = RUNNERS[cfg.algo], None
        prepare_new_run(out_dir)
    if device is not None and device != cfg.run.device:
        cfg = TrainConfig.model_validate({**cfg.model_dump(), "run": {**cfg.run.model_dump(),
                                                                       "device": device}})
    write_config(cfg, out_dir)
    apply_run_settings(cfg.run)
    return runner.train(RunRequest(cfg, out_dir, resume, make_env, progress, cfg.run.device,
                                   scheduler, state))


def train_to_budget(cfg: TrainConfig, out_dir: str | Path) -> None:
    """Train ``cfg`` into ``out_dir`` up to its ``run.total_timesteps``, without a progress
    bar, its cost added to ``train_time.json``: nothing when the final policy has the steps
    already, a resume from the last checkpoint where there is one (also when the budget
    grew), else a fresh start (a folder that never checkpointed is removed first)."""
    from passnav.training.curves import read_metrics

    folder = RunFolder(out_dir)
    suffix = RUNNERS[cfg.algo].checkpoint.suffix
    if folder.final_policy(suffix).exists() \
            and read_metrics(folder.metrics)[-1]["global_step"] >= cfg.run.total_timesteps:
        return
    resumable = folder.checkpoint(LAST, suffix).exists()
    if folder.root.exists() and not resumable:
        import shutil

        shutil.rmtree(folder.root)  # started but never checkpointed: nothing to keep
    with folder.timing():
        train(cfg, folder.root, resume=resumable, progress=False)


def continued_config(source: Path, out: Path, overrides: dict[str, Any]) -> TrainConfig:
    """The config of a run that continues ``source`` (a study's ``continues`` row): the
    source run copied into ``out`` on the first start (its evaluations and result left
    behind), with ``overrides`` (e.g. a larger step budget) on top."""
    from passnav.training.config import resolve_resume_config

    if not RunFolder(out).config.exists():
        src = RunFolder(source)
        if not src.checkpoints.is_dir():
            raise PassnavError(f"rows continues: {src.root} holds no run to continue (run its "
                               "study first)")
        src.copy_run(out)
    return resolve_resume_config(out, overrides=overrides)


def apply_run_settings(run: RunSettings) -> None:
    """What every runner starts from: Python, numpy and torch seeded with ``run.seed`` and
    torch's thread count set (a resumed run then restores its checkpoint's RNG states)."""
    import torch

    from passnav.rl.seeding import seed_everything

    seed_everything(run.seed)
    if run.torch_threads is not None:
        torch.set_num_threads(run.torch_threads)

