"""The DAgger runner (``passnav train --algo dagger``): a camera actor taught by a privileged
teacher. Its rounds go through the shared :class:`~passnav.training.loop.TrainingLoop`
(metrics, validation, best / last / final, ``last.json``, curves, the progress bar), as the
PPO and off-policy runners' updates do; this module holds the algorithm.

One run::

    corridors   train_levels + val_levels drawn from curriculum.random's TRAINING seed stream
                (generator seed + run.seed; levels/ is never touched), written to
                RUN/levels/train/ and RUN/levels/val/; with check_teacher, the teacher
                flies each training corridor once (wind_max on; blind: the camera is
                skipped) and the ones it fails are dropped (RUN/teacher_check.json)
    round k     collect steps_per_round env steps: the teacher labels every state, the
                drone flies the teacher's action with probability beta_k, else the
                student's (deterministic); labels join the aggregate (uint8, capped);
                fit the actor on it (passnav.rl.imitation); fly the student once on every
                validation corridor (the loop's evaluation, every dagger.val_every rounds)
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
  ^ cli/training.py        the TrainConfig comes back; train(cfg, out)
    training/train.py      the run folder prepared (run_dir.py writes config.yaml through
                           storage/run_folder.py as a dict), RunRequest built
    training/runners.py    RUNNERS["dagger"].train(request)
    training/dagger_runner.py   train_dagger(request)
    training/corridors.py  prepare_corridors(cfg, folder, teacher)
    training/loop.py       TrainingLoop(request, ...): metrics, checkpoints, last.json
    training/periodic_eval.py   evaluate_during_training(..., cfg, ...)
  ^ cli/training.py        TrainResult

Ten files, two climbs (four counting the raw dicts that go down to ``rl`` and back).
Below ``training`` only parts of the config travel (an env dict, a generator config, a
seed), never the request. ``tests/test_request_path.py`` measures the call tree at run time
(every passnav module entered below :func:`train_dagger`, and how often) and holds the
numbers as a ceiling.
"""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path

import numpy as np
import torch

from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.rollout import BetaMixture, Start, fly_episodes, privileged
from passnav.levels.model import load_level
from passnav.rl.checkpoint import (
    load_checkpoint,
    set_rng_state,
    training_checkpoint,
    write_checkpoint,
)
from passnav.rl.formats import PASSNAV_CHECKPOINT
from passnav.rl.imitation import (
    AggregateDataset,
    actor_parameters,
    fit_actor,
    reload_aggregate,
    save_round,
)
from passnav.rl.networks import ActorCritic, actor_critic_for, policy_actor
from passnav.rl.precision import check_precision
from passnav.storage.run_folder import LAST
from passnav.teachers.scripted import ScriptedTeacher
from passnav.training.config import TrainConfig
from passnav.training.corridors import CorridorPool, prepare_corridors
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
``student_share`` the fraction of steps flown by the student, ``loss`` the last epoch's."""

def beta_at(cfg: TrainConfig, round_index: int) -> float:
    """The teacher's share of round ``round_index`` (0-based)."""
    return cfg.dagger.beta_start * cfg.dagger.beta_decay ** round_index


def collect_round(env: PassageNavEnv, policy: ActorCritic, teacher: ScriptedTeacher,
                  train_dirs: list[Path] | CorridorPool, cfg: TrainConfig, round_index: int,
                  weights: np.ndarray | None = None
                  ) -> tuple[dict[str, float], np.ndarray, np.ndarray]:
    """One round of collection (steps_per_round steps): its stats, the observations
    (steps, C, H, W) and the teacher's labels (steps, 2) of every state, whoever flew it.
    ``train_dirs``: the corridors, or a :class:`CorridorPool` that prepares them when drawn;
    ``weights``: their draw probabilities (:func:`corridor_weights`; None: uniform).
    Flown by :func:`passnav.envs.rollout.fly_episodes` with a
    :class:`~passnav.envs.rollout.BetaMixture` of the teacher and the (deterministic)
    student; the episode under way when the steps run out is cut, and not counted in the
    stats."""
    d = cfg.dagger
    rng = np.random.default_rng([cfg.run.seed, round_index, 0xDA66E4])
    beta = beta_at(cfg, round_index)
    mix = BetaMixture(privileged(teacher, env),
                      policy_actor(policy, next(policy.parameters()).device), beta, rng)

    def starts():
        """Each episode's corridor, noise, wind, tilt and gust, then its reset seed, drawn
        from ``rng`` when the episode begins (then its steps draw beta's)."""
        for k in itertools.count():
            if isinstance(train_dirs, CorridorPool):
                path = train_dirs.draw(rng, weights)
            else:
                path = train_dirs[int(rng.integers(len(train_dirs)) if weights is None
                                      else rng.choice(len(train_dirs), p=weights))]
            env.pending_level = {
                "id": path.name, "path": str(path),
                "noise": float(rng.uniform(0, d.noise_max)) if d.noise_max > 0 else None,
                "wind": float(rng.uniform(d.wind_min, d.wind_max)) if d.wind_max > 0 else None,
                "tilt": float(rng.uniform(0, d.tilt_max)) if d.tilt_max > 0 else None}
            if d.gust_max > 0:  # drawn last: a run without gusts draws as it always did
                env.pending_level["gust"] = float(rng.uniform(d.gust_min, d.gust_max))
            yield Start(k, seed=int(rng.integers(2**31)))

    flown = fly_episodes(mix, env, starts(), step_budget=d.steps_per_round,
                         record_observations=True)
    finished = [e for e in flown if e.finished]
    n = len(finished)
    stats = {"beta": beta, "episodes": n,
             "success_rate": sum(e.success for e in finished) / n if n else math.nan,
             "collision_rate": sum(e.collision for e in finished) / n if n else math.nan,
             "student_share": mix.student_steps / sum(e.length for e in flown)}
    return stats, np.concatenate([e.observations for e in flown]), np.stack(mix.labels)


class _ValEnv(PassageNavEnv):
    """The validation env: episode k flies validation corridor k mod n (not a random one)."""

    def _choose_level(self, options):
        if (options or {}).get("level") is None:
            self._next = getattr(self, "_next", -1) + 1
            return self.levels[self._next % len(self.levels)]
        return super()._choose_level(options)


def train_dagger(request: RunRequest) -> TrainResult:
    """Train a DAgger student into ``request.out_dir`` (prepared by
    :func:`passnav.training.train.train`; ``request.state``: resume from ``last.pt``)."""
    cfg, folder = request.cfg, request.folder
    d, last_pt = cfg.dagger, folder.checkpoint(LAST, PASSNAV_CHECKPOINT.suffix)
    teacher = ScriptedTeacher(d.teacher)
    train, val_dirs, weights = prepare_corridors(cfg, folder, teacher)
    pool = train if isinstance(train, CorridorPool) else None
    env_cfg = cfg.env.model_dump(mode="json")
    first = train[:1] if pool is None and train else val_dirs[:1]  # any corridor: reset draws
    env = PassageNavEnv(level=[load_level(p) for p in first], config=env_cfg)
    device = torch.device(cfg.run.device)
    check_precision(cfg.run.precision, device)
    policy = actor_critic_for(env.observation_space.shape, d.log_std_init).to(device)
    optimizer = torch.optim.Adam(actor_parameters(policy, d.loss == "nll"), lr=d.learning_rate)
    dataset = AggregateDataset(env.observation_space.shape, d.max_dataset_mb)
    fit_gen = torch.Generator().manual_seed(cfg.run.seed)
    rounds = math.ceil(cfg.run.total_timesteps / d.steps_per_round)
    done, state = 0, None
    if request.state is not None:
        checkpoint = load_checkpoint(last_pt)  # on the cpu (rng states); load_state_dict moves it
        policy.load_state_dict(checkpoint["model"])
        optimizer.load_state_dict(checkpoint["optimizer"])
        done = int(checkpoint["update"])
        fit_gen.set_state(checkpoint["extra"]["fit_generator"])
        reload_aggregate(dataset, folder, done, d.steps_per_round)
        set_rng_state(checkpoint["rng"])
        state = request.state.at(done, done * d.steps_per_round, last_pt)
    config = cfg.model_dump(mode="json")

    def save(name: str, path: Path) -> None:
        extra = {"best_eval": loop.best.best, "fit_generator": fit_gen.get_state(),
                 "dataset_size": dataset.size}
        write_checkpoint(training_checkpoint(policy, optimizer, k * d.steps_per_round, k,
                                             config, extra), path)

    k = done
    try:
        loop = TrainingLoop(request, save, columns=DAGGER_COLUMNS,
                            total=rounds * d.steps_per_round,
                            eval_env=lambda: _ValEnv(level=[load_level(p) for p in val_dirs],
                                                     config=env_cfg),
                            eval_episodes=len(val_dirs), eval_every=d.val_every, label="dagger",
                            state=state)
        with loop:
            for k in range(done + 1, rounds + 1):  # k: rounds done once this one is
                t0 = time.perf_counter()
                stats, obs, labels = collect_round(env, policy, teacher, train, cfg, k - 1,
                                                   weights)
                if pool is not None:
                    pool.save()
                dataset.add(obs, labels)
                save_round(folder.rounds, k, obs, labels)  # before its last.pt
                del obs, labels
                t1 = time.perf_counter()
                fit = fit_actor(policy, optimizer, dataset, d.epochs, d.batch_size, fit_gen,
                                d.loss, d.max_updates_per_round, device, tuple(d.augment),
                                cfg.run.precision)
                t2 = time.perf_counter()
                val = (loop.evaluate(policy_actor(policy, device))
                       if loop.eval_due(k, k == rounds) else {})
                sps = d.steps_per_round / max(t1 - t0, 1e-9)
                loop.end_update({"update": k, "global_step": k * d.steps_per_round, **stats,
                                 "dataset_size": dataset.size, **fit, "steps_per_s": sps,
                                 "collect_s": t1 - t0, "fit_s": t2 - t1}, val, last_due=True)
                loop.show(k * d.steps_per_round, sps=f"{sps:.0f}",
                          success=val.get("eval_success_rate", math.nan),
                          reward=f"loss {fit['loss']:.3f}",
                          cur=f"round {k}/{rounds} beta {stats['beta']:.2f}")
            k = rounds
            return loop.finish(rounds, rounds * d.steps_per_round)
    finally:
        env.close()
        if pool is not None:
            pool.close()
