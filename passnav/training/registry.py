"""The runner registry: one contract between :func:`passnav.training.train.train` and every
training algorithm. Each registers from its own subpackage of :mod:`passnav.algorithms` (PPO,
the SB3 family, DAgger), which ``import passnav`` imports. This module imports
nothing else of passnav.training, so the config can check ``algo`` against it.

A :class:`Runner` declares what its algorithm owns: its settings model (the run config's
section of that name, e.g. ``ppo:``), the checks and dated conversions of a config that
trains it, the curricula it takes, its whole-run presets, and its checkpoint format
(:class:`passnav.rl.formats.CheckpointFormat`: the files it writes and how ``passnav eval``
reads them back). ``TrainConfig`` is ``run:`` and the keys every algorithm
shares, plus the chosen runner's section (:func:`runner_sections`).

``train()`` resolves the config, prepares (or reopens) the run directory, writes
``config.yaml``, reads the run state on resume, and calls ``RUNNERS[cfg.algo].train(request)``:
one path for every algorithm. A runner owns its algorithm only and hands every update to the
shared :class:`passnav.training.loop.TrainingLoop`, which writes the rest of the run
directory (metrics.csv, checkpoints/{last,best,final} and last.json, training_curves.png).

Adding an algorithm is one subpackage (as :mod:`passnav.algorithms.dagger`) or one module,
and one :func:`register_runner` call; ``TrainConfig.algo``,
``passnav train --algo``, sweeps and ``passnav eval`` accept every registered name
(tests/test_runner_registry.py trains a dummy algorithm with its own settings through
``passnav train`` that way).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ValidationError

from passnav.rl.formats import PASSNAV_CHECKPOINT, CheckpointFormat, register_format
from passnav.storage.run_folder import LAST, RunFolder

if TYPE_CHECKING:  # nothing of passnav.training: its config imports this module
    from passnav.curriculum.schedulers import Scheduler

#: A dated conversion of a raw run config (or of one layer of it): ``migrate(data, source)``
#: returns the data in today's layout (``source`` names the file in an error).
Migration = Callable[[dict, str], dict]


@dataclass
class RunRequest:
    """What a runner gets: the resolved config (its ``config.yaml`` is written) and the run.

    ``resume``: continue from the runner's own last checkpoint in ``out_dir/checkpoints``;
    ``state``: then where it stands (a :class:`passnav.storage.run_folder.RunState`: update,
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
    state: Any = None  # passnav.storage.run_folder.RunState when resuming

    @property
    def folder(self) -> RunFolder:
        """The run directory's files (:mod:`passnav.storage.run_folder`)."""
        return RunFolder(self.out_dir)


@dataclass(frozen=True)
class Runner:
    """One algorithm's entry in :data:`RUNNERS`.

    Args:
        train: ``train(request) -> TrainResult``.
        summary: one line describing the algorithm.
        settings: the pydantic model of its own section of the run config (None: it has no
            settings of its own); the section's defaults when a config gives none.
        section: that section's key (None: the runner's name); runners may share one (SAC,
            TD3 and DDPG read ``offpolicy:``).
        curricula: the ``curriculum.kind`` values it accepts (others fail in one line).
        checkpoint: its checkpoint files and their reader (registered with
            :func:`passnav.rl.formats.register_format`).
        obs_dtype: the env's observation dtype it needs ("uint8": a runner that stores frames),
            or None (the config's).
        check: ``check(cfg)``: its checks of a whole config (raise ValueError), which may also
            set fields (``cfg.env = ...``).
        migrations: dated conversions of raw configs in an older layout; every registered
            runner's are applied to every config, so each one decides when it applies.
        update_work: ``update_work(config.yaml as a dict)``: samples updated per env step, for
            the reports (None: not counted).
        presets: whole-run presets it brings (name -> a raw run config), added to
            :data:`TRAIN_PRESETS` (``passnav train --preset NAME``).
    """

    train: Callable[[RunRequest], Any]  # -> passnav.training.run_dir.TrainResult
    summary: str
    settings: type[BaseModel] | None = None
    section: str | None = None
    curricula: tuple[str, ...] = ("none",)
    checkpoint: CheckpointFormat = PASSNAV_CHECKPOINT
    obs_dtype: str | None = None
    check: Callable[[Any], None] | None = None
    migrations: tuple[Migration, ...] = ()
    update_work: Callable[[dict], float | None] | None = None
    presets: Mapping[str, dict] = dataclasses.field(default_factory=dict)

    @property
    def last_checkpoint(self) -> str:
        """The file in ``checkpoints/`` that makes a run resumable."""
        return f"{LAST}{self.checkpoint.suffix}"


RUNNERS: dict[str, Runner] = {}
#: Every whole-run preset (name -> raw run config): the registered runners' own
#: (:attr:`Runner.presets`), in the order they register.
TRAIN_PRESETS: dict[str, dict[str, Any]] = {}


def register_runner(name: str, runner: Runner) -> None:
    """Add (or replace) the runner of ``algo: name``, with its checkpoint format and presets:
    the one call that makes an algorithm known to ``passnav train``, sweeps and ``eval``."""
    if not name.isidentifier():
        raise ValueError(f"runner name {name!r}: expected an identifier")
    register_format(runner.checkpoint)
    RUNNERS[name] = dataclasses.replace(runner, section=runner.section or name)
    TRAIN_PRESETS.update(runner.presets)


def runner_names() -> tuple[str, ...]:
    """The algorithm names: the built-ins, then any registered by a user."""
    return tuple(RUNNERS)


def migrate_config(data: Any, source: str = "config") -> Any:
    """``data`` after every registered runner's dated conversions (:attr:`Runner.migrations`)."""
    if not isinstance(data, dict):
        return data
    done: list[Migration] = []
    for runner in RUNNERS.values():
        for migration in runner.migrations:
            if migration not in done:
                data = migration(data, source)
                done.append(migration)
    return data


def runner_sections(data: Mapping[str, Any], fields: set[str], default_algo: str) -> dict:
    """``data`` with the runners' sections validated: the chosen runner's (``algo``) by its
    settings model (its defaults when absent); any other runner's section that is given by its
    own, then dropped (a sweep's base keys for one runner reach its rows of another). A key
    that is neither one of ``fields`` nor a runner's section is an error.

    Raises:
        ValidationError: located at ``section.field`` (or the unknown key).
    """
    chosen = RUNNERS.get(data.get("algo", default_algo))
    models = {r.section: r.settings for r in RUNNERS.values() if r.settings is not None}
    errors: list[dict[str, Any]] = [{"type": "extra_forbidden", "loc": (key,), "input": value}
                                    for key, value in data.items()
                                    if key not in fields and key not in models]
    out = {k: v for k, v in data.items() if k not in models}
    for section, model in models.items():
        mine = chosen is not None and section == chosen.section
        if section not in data and not mine:
            continue
        try:
            value = model.model_validate(data.get(section, {}))
        except ValidationError as exc:
            errors += [{**e, "loc": (section, *e["loc"])} for e in exc.errors()]
            continue
        if mine:
            out[section] = value
    if errors:
        raise ValidationError.from_exception_data("TrainConfig", errors)
    return out
