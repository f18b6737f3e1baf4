"""The DAgger runner (``passnav train --algo dagger``): a camera actor taught by a privileged
teacher. Its rounds go through the shared :class:`~passnav.training.loop.TrainingLoop`
(metrics, validation, best / last / final, ``last.json``, curves, the progress bar), as the
PPO and off-policy runners' updates do; this module holds the algorithm, one call a part:
the collection (:class:`~passnav.algorithms.dagger.collect.Collector`, which owns the
corridors, :mod:`passnav.algorithms.dagger.corridors`), the fit
(:class:`~passnav.algorithms.dagger.learner.Student`), the checkpoint
(:mod:`passnav.algorithms.dagger.checkpoint`) and the loop (:meth:`TrainingLoop.run`, which
validates when it is due).

One run::

    corridors   train_levels + val_levels drawn from curriculum.random's TRAINING seed stream
                (generator seed + run.seed; levels/ is never touched), written to
                RUN/levels/train/ and RUN/levels/val/; with check_teacher, the teacher
                flies each training corridor once (wind_max on; blind: the camera is
                skipped) and the ones it fails are dropped (RUN/teacher_check.json)
    round k     collect steps_per_round env steps: the teacher labels every state, the
                drone flies the teacher's action with probability beta_k, else the
                student's (deterministic); labels join the aggregate (uint8, capped);
                fit the actor on it (passnav.algorithms.dagger.learner); fly the student
                once on every validation corridor (the loop's evaluation, every
                dagger.val_every rounds)
    files       metrics.csv (a row per round, DAGGER_COLUMNS), training_curves.png,
                checkpoints/{last,best,final}.pt (ordinary ActorCritic checkpoints, so
                eval, noise-test, export and demo take them), checkpoints/dataset/
                round_NNNN.npz (each round's samples, written once)

Every round's episodes are seeded from (run.seed, round), and each round starts fresh
episodes, so a resumed run gives the same dataset and weights as an uninterrupted one. A
round's samples are written before its last.pt; on resume the aggregate is the replay of the
rounds last.pt counts, and a round written after it (a kill between the two) is discarded.

The request's path, from ``passnav train --algo dagger`` to here and back (the files that
hold the whole run config or the :class:`~passnav.training.registry.RunRequest`; ``^``: a
climb back up a layer)::

    cli/training.py        options -> dotted overrides
    training/config.py     resolve_run: preset < YAML < overrides -> TrainConfig (each layer
                           through rl/migrations.py and registry.migrate_config as raw dicts)
    training/registry.py   the chosen runner's section validated by its settings model
                           (algorithms/dagger/settings.py)
  ^ cli/training.py        the TrainConfig comes back; train(cfg, out)
    training/train.py      the run folder prepared (run_dir.py writes config.yaml through
                           storage/run_folder.py as a dict), RunRequest built;
                           RUNNERS["dagger"].train(request)
  ^ algorithms/dagger/runner.py   train_dagger(request): Collector(cfg, folder),
                           Student(cfg, ...), restore(student, request)
    training/loop.py       TrainingLoop(request, ...), loop.run(...): metrics, validation
                           (periodic_eval.py), checkpoints, last.json
  ^ cli/training.py        TrainResult

Below the runner only parts of the config travel (an env dict, a generator config, a
seed), never the request. ``tests/test_request_path.py`` measures the call tree at run time
(every passnav module entered below :func:`train_dagger`, and how often) and checks the
bar of issue 46: the runner enters at most 10 modules, none with more than 2 functions.
"""

from __future__ import annotations

import math
import time

import passnav.algorithms.dagger.checkpoint as checkpoint
from passnav.algorithms.dagger.collect import Collector
from passnav.algorithms.dagger.learner import Student
from passnav.training.loop import TrainingLoop
from passnav.training.periodic_eval import EVAL_KEYS
from passnav.training.registry import RunRequest
from passnav.training.run_dir import TrainResult

DAGGER_COLUMNS = (
    "update", "global_step", "beta", "episodes", "success_rate", "collision_rate",
    "student_share", "dataset_size", "loss_first_epoch", "loss", "gradient_steps",
    *EVAL_KEYS, "steps_per_s",
    "collect_s", "fit_s",
)
"""metrics.csv of a DAgger run: ``update`` is the round (1-based, rounds done),
``success_rate`` / ``collision_rate`` those of the round's (mixed) rollouts,
``student_share`` the fraction of steps flown by the student, ``loss`` the last epoch's; a
run with ``dagger.focus_updates`` adds ``focus_steps`` (the round's steps on its large-bearing
states)."""


def train_dagger(request: RunRequest) -> TrainResult:
    """Train a DAgger student into ``request.out_dir`` (prepared by
    :func:`passnav.training.train.train`; ``request.state``: resume from ``last.pt``)."""
    cfg = request.cfg
    d = cfg.dagger
    rounds = math.ceil(cfg.run.total_timesteps / d.steps_per_round)
    collector = Collector(cfg, request.folder)
    try:
        student = Student(cfg, collector.obs_shape, request.folder)
        done, state = checkpoint.restore(student, request)
        loop = TrainingLoop(request, lambda _, path: checkpoint.save(
                                student, path, loop.update, loop.best.best),
                            columns=DAGGER_COLUMNS + (("focus_steps",) if d.focus_updates
                                                      else ()),
                            total=rounds * d.steps_per_round,
                            eval_env=collector.validation_env, eval_episodes=len(collector.val_dirs),
                            eval_every=d.val_every, label="dagger", state=state,
                            closing=(collector,))
    except BaseException:
        collector.close()
        raise

    def one_round(k: int) -> tuple[dict, dict]:
        """Round ``k`` (1-based; k rounds done once it is): collect, then fit."""
        t0 = time.perf_counter()
        stats, obs, labels, bearings = collector.round(k, student.act)
        # the samples written before the round's last.pt
        fit = student.learn(k, obs, labels, bearings)
        collect_s = time.perf_counter() - t0 - fit["fit_s"]
        sps = d.steps_per_round / max(collect_s, 1e-9)
        row = {"update": k, "global_step": k * d.steps_per_round, **stats,
               "dataset_size": fit["dataset_size"], "loss_first_epoch": fit["loss_first_epoch"],
               "loss": fit["loss"], "gradient_steps": fit["gradient_steps"],
               "steps_per_s": sps, "collect_s": collect_s, "fit_s": fit["fit_s"],
               **({"focus_steps": fit["focus_steps"]} if d.focus_updates else {})}
        return row, {"sps": f"{sps:.0f}", "reward": f"loss {fit['loss']:.3f}",
                     "cur": f"round {k}/{rounds} beta {stats['beta']:.2f}"}

    return loop.run(range(done + 1, rounds + 1), one_round, student.act,
                    final=(rounds, rounds * d.steps_per_round))
