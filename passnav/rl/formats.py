"""Checkpoint formats: how a runner's checkpoint files are read back for evaluation.

A :class:`CheckpointFormat` is named by its file suffix; :func:`checkpoint_format` picks a
file's. The built-in ones are a passnav ``.pt`` (PPO, DAgger, any runner by default) and an
SB3 ``.zip`` (SAC, TD3, DDPG); a runner registered in :mod:`passnav.training.registry`
registers its format here, so ``passnav eval`` reads what it writes. Nothing heavy is
imported until a checkpoint is read.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.storage.run_folder import CHECKPOINTS, CONFIG, RecordedConfig, RunFolder


@dataclass(frozen=True)
class CheckpointFormat:
    """A runner's checkpoint files and how evaluation reads them back.

    Args:
        suffix: of ``checkpoints/{last,best,final}{suffix}``; it names the format.
        actor: ``actor(path, precision) -> act(obs, generator) -> action``, what ``passnav
            eval`` flies (``precision``: float32 | float64).
        recorded: ``recorded(path) -> (run config as a dict, frame stack of the network)``.
    """

    suffix: str
    actor: Callable[[str, str], Callable[..., Any]]
    recorded: Callable[[str], tuple[dict, int]]


def _passnav_actor(path: str, precision: str):
    import torch

    from passnav.rl.checkpoint import load_policy
    from passnav.rl.networks import policy_actor

    return policy_actor(load_policy(path), dtype=getattr(torch, precision))


def _passnav_recorded(path: str) -> tuple[dict, int]:
    from passnav.rl.checkpoint import FORMAT, POLICY_FORMAT, load_checkpoint

    ckpt = load_checkpoint(path, formats=(FORMAT, POLICY_FORMAT))
    return ckpt["config"], int(ckpt["meta"]["stack"])


def sb3_run_config(checkpoint: str | Path) -> RecordedConfig:
    """The recorded config of the run an SB3 ``.zip`` checkpoint belongs to (its run folder's,
    :meth:`passnav.storage.run_folder.RunFolder.of_checkpoint`)."""
    folder = RunFolder.of_checkpoint(checkpoint)
    if not Path(checkpoint).exists():
        raise PassnavError(f"{checkpoint}: no such checkpoint")
    if not folder.config.exists():
        raise PassnavError(f"{checkpoint}: an SB3 checkpoint must sit in its run directory "
                           f"(RUN/{CHECKPOINTS}/*.zip beside RUN/{CONFIG}); {folder.config} is "
                           "missing")
    return folder.recorded_config()


def stable_baselines3():
    """The ``stable_baselines3`` module, or a one-line error that says how to install it."""
    try:
        import stable_baselines3 as sb3
    except ImportError:
        raise PassnavError(
            "the SAC/TD3/DDPG baselines need Stable-Baselines3: pip install 'passnav[baselines]'"
        ) from None
    return sb3


def load_sb3_model(algo: str, path, env=None, device: str = "cpu"):
    """Load an SB3 SAC / TD3 / DDPG model zip (SB3's loader unpickles parts of it: load only
    trusted files; the classes it names are :mod:`passnav.rl.sb3_features`' and
    :mod:`passnav.rl.sb3_offpolicy`'s)."""
    sb3 = stable_baselines3()
    classes = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
    return classes[algo].load(path, env=env, device=device)


def _sb3_actor(path: str, precision: str):
    """Deterministic ``act`` of an SB3 SAC/TD3/DDPG checkpoint (stochastic: SB3's sampling)."""
    if precision != "float32":
        raise PassnavError(f"{path}: an SB3 checkpoint is evaluated in float32 only "
                           "(--precision float64 is for passnav policies)")
    model = load_sb3_model(sb3_run_config(path).algo or "sac", path)

    def act(obs, gen):
        return model.predict(obs, deterministic=gen is None)[0]

    return act


def _sb3_recorded(path: str) -> tuple[dict, int]:
    config = sb3_run_config(path)
    return config.data, config.frame_stack


#: A passnav checkpoint or policy file (:mod:`passnav.rl.checkpoint`): an ActorCritic with the
#: run's config inside.
PASSNAV_CHECKPOINT = CheckpointFormat(".pt", _passnav_actor, _passnav_recorded)
#: An SB3 model zip; its config is the run's ``config.yaml``, one folder up.
SB3_CHECKPOINT = CheckpointFormat(".zip", _sb3_actor, _sb3_recorded)
FORMATS: dict[str, CheckpointFormat] = {f.suffix: f for f in (PASSNAV_CHECKPOINT, SB3_CHECKPOINT)}


def register_format(fmt: CheckpointFormat) -> None:
    """Add ``fmt``; another format of the same suffix is an error."""
    if FORMATS.setdefault(fmt.suffix, fmt) != fmt:
        raise ValueError(f"checkpoint suffix {fmt.suffix!r}: another format reads it")


def checkpoint_format(path: str | Path) -> CheckpointFormat:
    """The format of the checkpoint ``path``, by its suffix (a passnav ``.pt`` otherwise)."""
    return FORMATS.get(Path(path).suffix, PASSNAV_CHECKPOINT)
