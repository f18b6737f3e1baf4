"""The training loop every runner shares: metrics rows, periodic evaluation, the best / last /
final checkpoints, the curves, the progress bar and the run state that resume reads.

An algorithm's runner (:mod:`passnav.algorithms.ppo.runner`,
:mod:`passnav.algorithms.sb3.runner`, :mod:`passnav.algorithms.dagger.runner`,
or one of yours registered in :data:`passnav.training.registry.RUNNERS`) drives its own
updates and hands each one to a :class:`TrainingLoop`::

    loop = TrainingLoop(request, save, columns=..., total=...)   # save(name, path)
    with loop:
        for update in ...:
            evaluation = loop.evaluate(act) if loop.eval_due(update, last) else {}
            loop.end_update(row, evaluation, last_due=...)         # row: update, global_step
    return loop.finish()

or, for a runner whose every update ends with a ``last`` checkpoint (DAgger's rounds), in
two calls: ``TrainingLoop(...)`` and :meth:`TrainingLoop.run`, which drives those same steps
around ``one_update(update) -> (row, progress fields)``.

The loop owns the rules, so they are the same for every algorithm:

- **evaluation**: every ``eval_every_updates`` updates and after the last one,
  :func:`passnav.training.periodic_eval.evaluate_during_training` (episode ``k`` seeded
  ``run.seed + 1000000 + k``), the ``eval_*`` columns;
- **best**: ``checkpoints/best.*`` whenever an evaluation beats the best so far
  (:class:`~passnav.training.periodic_eval.BestEvaluation`: success, then mean reward);
- **last**: ``checkpoints/last.*`` whenever the runner says it is due, then
  ``checkpoints/last.json``, the run state (:class:`~passnav.storage.run_folder.RunState`) that
  resume reads;
- **final**: ``checkpoints/final.*`` and ``training_curves.png`` at the end;
- **snapshots**: ``checkpoints/update_NNNN.*`` after each update of ``run.snapshots``;
- **metrics**: a ``metrics.csv`` row per update (and TensorBoard when installed), written
  before that update's checkpoint, so that resume drops rows past ``last`` and none repeats.

The algorithm writes its own weights: ``save(name, path)`` writes ``path``
(``checkpoints/{name}{suffix}``) atomically, whatever its format (a passnav ``.pt``, an SB3
``.zip`` and replay buffer); :attr:`TrainingLoop.update` is then the update that checkpoint
counts.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from passnav.rl.formats import PASSNAV_CHECKPOINT
from passnav.storage.run_folder import BEST, FINAL, LAST, RunFolder, RunState, snapshot_name
from passnav.training.curves import plot_training_curves
from passnav.training.periodic_eval import BestEvaluation, evaluate_during_training
from passnav.training.run_dir import (
    METRICS_COLUMNS,
    MetricsCSV,
    TrainResult,
    fmt,
    progress_bar,
    tensorboard_writer,
)

#: ``save(name, path)``: write the algorithm's checkpoint ``name`` (last | best | final) at
#: ``path`` (``checkpoints/{name}{suffix}``), atomically.
Saver = Callable[[str, Path], None]


class TrainingLoop:
    """What every runner does around its updates (see the module docstring).

    Args:
        request: the run (:class:`passnav.training.registry.RunRequest`): config, directory,
            resume state, progress.
        save: the algorithm's checkpoint writer, ``save(name, path)``.
        columns: metrics.csv's header (default the PPO / off-policy columns).
        total: the progress bar's total (env steps).
        suffix: the checkpoint files' suffix (``.pt``; ``.zip`` for SB3).
        eval_env: builds the evaluation env the first time it is needed (None: no periodic
            evaluation); closed by the loop.
        eval_episodes: episodes per evaluation (default ``cfg.eval_episodes``).
        eval_every: evaluate every this many updates (default ``cfg.eval_every_updates``;
            0: only after the last).
        label: the progress bar's last column at the start.
        state: where the restored checkpoint stands (:meth:`RunState.at`); None: a new run.
        closing: what else the loop closes when it closes (objects with ``close()``, e.g. the
            runner's collection envs).

    Attributes:
        update: the update of the checkpoint being written (what ``save`` records).
    """

    def __init__(self, request: Any, save: Saver, *, total: int,
                 columns: tuple[str, ...] = METRICS_COLUMNS,
                 suffix: str = PASSNAV_CHECKPOINT.suffix,
                 eval_env: Callable[[], Any] | None = None, eval_episodes: int | None = None,
                 eval_every: int | None = None, label: str = "",
                 state: RunState | None = None, closing: Iterable[Any] = ()) -> None:
        self.cfg, self.out_dir, self.save = request.cfg, Path(request.out_dir), save
        self.folder, self.suffix = RunFolder(self.out_dir), suffix
        self.state = state or RunState()
        self.update, self._closing = self.state.update, tuple(closing)
        self.best = BestEvaluation(self.state.best_eval)
        self._eval_env_fn, self._eval_env = eval_env, None
        self.eval_episodes = eval_episodes
        self.eval_every = self.cfg.eval_every_updates if eval_every is None else eval_every
        self.metrics = MetricsCSV(self.folder.metrics,
                                  self.state.update if state is not None else None, columns)
        self.tb = tensorboard_writer(self.folder.tensorboard)
        self._bar = progress_bar(request.progress)
        self._task = self._bar.add_task("train", total=total, completed=self.state.global_step,
                                        sps="-", success="-", reward="-", cur=label)

    def __enter__(self) -> TrainingLoop:
        self._bar.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        self._bar.__exit__(*exc)
        self.close()

    def close(self) -> None:
        """Close the metrics file, TensorBoard and the evaluation env (idempotent)."""
        self.metrics.close()
        if self.tb is not None:
            self.tb.close()
            self.tb = None
        if self._eval_env is not None:
            self._eval_env.close()
            self._eval_env = None
        for resource in self._closing:
            resource.close()

    # -- evaluation --------------------------------------------------------------------
    def eval_due(self, update: int, last: bool = False) -> bool:
        """Whether update ``update`` is evaluated: every ``eval_every`` updates, and the
        last one (``eval_every`` 0: never)."""
        every = self.eval_every
        return self._eval_env_fn is not None and bool(every) and (update % every == 0 or last)

    def evaluate(self, act: Any) -> dict[str, float]:
        """The ``eval_*`` columns of ``act`` (``act(obs, generator) -> action``)."""
        if self._eval_env is None:
            self._eval_env = self._eval_env_fn()
        return evaluate_during_training(act, self._eval_env, self.cfg, self.eval_episodes)

    # -- one update --------------------------------------------------------------------
    def end_update(self, row: Mapping[str, Any], evaluation: Mapping[str, float] | None = None,
                   last_due: bool = False) -> None:
        """Log ``row`` (with ``update`` and ``global_step``) and ``evaluation``; write best if
        the evaluation is the best so far, then last if ``last_due``."""
        update, step = int(row["update"]), int(row["global_step"])
        evaluation = dict(evaluation or {})
        self.log({**row, **evaluation})
        if self.best.offer(evaluation, update):
            self._save(BEST, self.path(BEST), update)
        if last_due:
            self.save_last(update, step)
        if update in self.cfg.run.snapshots:
            self._save("snapshot", self.path(snapshot_name(update)), update)

    def log(self, row: Mapping[str, Any]) -> None:
        """One metrics.csv row (and its TensorBoard scalars at ``row["global_step"]``)."""
        self.metrics.append(row)
        if self.tb is not None:
            for key, value in row.items():
                if isinstance(value, (int, float)):
                    self.tb.add_scalar(key, value, int(row["global_step"]))

    def save_last(self, update: int, global_step: int) -> Path:
        """Write ``last`` and then the run state ``last.json`` that points at it."""
        path = self.path(LAST)
        self._save(LAST, path, update)
        self.state = RunState(update, global_step, self.best.best)
        self.folder.write_run_state(self.state, self.cfg.algo, path)
        return path

    def show(self, completed: int | None = None, **fields: Any) -> None:
        """Move the progress bar (``completed`` env steps) and set its fields (``sps``,
        ``success``, ``reward``, ``cur``); floats are shown with two decimals."""
        shown = {k: fmt(v) if isinstance(v, float) else v for k, v in fields.items()}
        self._bar.update(self._task, completed=completed, **shown)

    def _save(self, name: str, path: Path, update: int) -> None:
        self.update = update
        self.save(name, path)

    def path(self, name: str) -> Path:
        return self.folder.checkpoint(name, self.suffix)

    def finish(self, update: int, global_step: int) -> TrainResult:
        """Write ``last`` (if the last update did not) and ``final``, close, and plot the
        curves; the run's :class:`TrainResult`."""
        if (self.state.update, self.state.global_step) != (update, global_step):
            self.save_last(update, global_step)
        final = self.path(FINAL)
        self._save(FINAL, final, update)
        self.close()
        plot_training_curves(self.folder.metrics, self.folder.curves)
        return TrainResult(self.out_dir, global_step, update, final, self.best.best)

    # -- the whole run -------------------------------------------------------------------
    def run(self, updates: Iterable[int],
            one_update: Callable[[int], tuple[Mapping[str, Any], Mapping[str, Any]]],
            act: Any, final: tuple[int, int]) -> TrainResult:
        """Drive ``updates`` and finish: for each update ``k``, ``one_update(k)`` does the
        algorithm's work and returns its metrics row (``update``, ``global_step``, ...) and
        its progress-bar fields (``sps``, ``reward``, ``cur``); then ``act`` is evaluated if
        it is due (every ``eval_every`` updates and the last, ``final[0]``), the row and the
        evaluation are logged, ``best`` and ``last`` written (:meth:`end_update` with
        ``last_due``), and the bar moves. At the end :meth:`finish` at ``final`` (update,
        global step)."""
        with self:
            for k in updates:
                row, fields = one_update(k)
                evaluation = self.evaluate(act) if self.eval_due(k, k == final[0]) else {}
                self.end_update(row, evaluation, last_due=True)
                self.show(int(row["global_step"]),
                          success=evaluation.get("eval_success_rate", math.nan), **fields)
            return self.finish(*final)
