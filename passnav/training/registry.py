"""The runner registry: one contract between :func:`passnav.training.train.train` and every
training algorithm (the built-in runners register themselves in
:mod:`passnav.training.runners`; this module imports nothing of passnav, so the config can
check ``algo`` against it).

``train()`` resolves the config, prepares (or reopens) the run directory, writes
``config.yaml``, reads the run state on resume, and calls ``RUNNERS[cfg.algo].train(request)``:
one path for every algorithm. A runner owns its algorithm only and hands every update to the
shared :class:`passnav.training.loop.TrainingLoop`, which writes the rest of the run
directory (metrics.csv, checkpoints/{last,best,final} and last.json, training_curves.png).

Adding an algorithm is one module and one :func:`register_runner` call; ``TrainConfig.algo``
and ``passnav train --algo`` accept every registered name (tests/test_runner_registry.py
trains a dummy algorithm through ``passnav train`` that way).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # nothing of passnav.training: its config imports this module
    from passnav.curriculum.schedulers import Scheduler


@dataclass
class RunRequest:
    """What a runner gets: the resolved config (its ``config.yaml`` is written) and the run.

    ``resume``: continue from the runner's own last checkpoint in ``out_dir/checkpoints``;
    ``state``: then where it stands (a :class:`passnav.training.loop.RunState`: update,
    global step, best evaluation), None for a new run.
    ``make_env``: ``make_env(rank, seed) -> Env`` or None (the runner's default);
    ``scheduler``: a user curriculum scheduler (PPO). ``device``: torch device.
    """

    cfg: Any  # a resolved passnav.training.config.TrainConfig
    out_dir: Path
    resume: bool = False
    make_env: Callable[..., Any] | None = None  # passnav.training.env_factory.EnvFactory
    progress: bool = True
    device: str = "cpu"
    scheduler: Scheduler | None = None
    state: Any = None  # passnav.training.loop.RunState when resuming


@dataclass(frozen=True)
class Runner:
    """One algorithm's entry in :data:`RUNNERS`.

    Args:
        train: ``train(request) -> TrainResult``.
        summary: one line describing the algorithm.
        curricula: the ``curriculum.kind`` values it accepts (others fail in one line).
        last_checkpoint: the file in ``checkpoints/`` that makes a run resumable.
    """

    train: Callable[[RunRequest], Any]  # -> passnav.training.run_dir.TrainResult
    summary: str
    curricula: tuple[str, ...] = ("none",)
    last_checkpoint: str = "last.pt"


RUNNERS: dict[str, Runner] = {}
#: The runners passnav.training.runners registers (in this order).
BUILTIN_ALGOS = ("ppo", "sac", "td3", "ddpg", "dagger")


def register_runner(name: str, runner: Runner) -> None:
    """Add (or replace) the runner of ``algo: name``."""
    if not name.isidentifier():
        raise ValueError(f"runner name {name!r}: expected an identifier")
    RUNNERS[name] = runner


def runner_names() -> tuple[str, ...]:
    """The algorithm names: the built-ins, then any registered by a user."""
    return tuple(dict.fromkeys((*BUILTIN_ALGOS, *RUNNERS)))
