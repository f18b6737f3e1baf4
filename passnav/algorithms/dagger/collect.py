"""DAgger's collection: a round of env steps flown by a beta-mixture of the teacher and the
student, every state labelled by the teacher.

:class:`Collector` owns what collection needs across rounds: the scripted teacher, the run's
corridors (:func:`passnav.algorithms.dagger.corridors.prepare_corridors`), the collection env
and the validation env it builds for the loop. :meth:`Collector.round` is one round
(:func:`collect_round`), flown by :func:`passnav.envs.rollout.fly_episodes`.

Every round's episodes are seeded from (run.seed, round), and each round starts fresh
episodes, so a resumed run collects the same samples as an uninterrupted one.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from passnav.algorithms.dagger.corridors import CorridorPool, prepare_corridors
from passnav.envs.passage_nav import PassageNavEnv
from passnav.envs.rollout import (
    Actor,
    BetaMixture,
    RolloutHook,
    Start,
    fly_episodes,
    privileged,
)
from passnav.levels.model import bearing_from, load_level, transition_starts
from passnav.rl.networks import ActorCritic, policy_actor
from passnav.storage.run_folder import RunFolder
from passnav.teachers.scripted import ScriptedTeacher


def beta_at(cfg: Any, round_index: int) -> float:
    """The teacher's share of round ``round_index`` (0-based)."""
    return cfg.dagger.beta_start * cfg.dagger.beta_decay ** round_index


class BearingTrack(RolloutHook):
    """Each episode's corridor walls and the drone's positions (reset, then after every
    action), for :func:`state_bearings`."""

    def __init__(self) -> None:
        self.episodes: list[tuple[list, list]] = []

    def on_reset(self, env, obs, info) -> None:
        self.episodes.append((env.level.walls, [info["position"]]))

    def on_step(self, env, obs, reward, info) -> None:
        self.episodes[-1][1].append(info["position"])


def state_bearings(positions: np.ndarray, walls: list, states: int) -> np.ndarray:
    """The bearing (deg) of the transition each of an episode's first ``states`` states is
    in (:func:`passnav.levels.model.transition_starts`; read at the transition's start,
    :func:`~passnav.levels.model.bearing_from`), NaN once past the last wall's exit face.
    ``positions``: (T + 1, 3), the drone's centre at reset and after every action."""
    positions = np.asarray(positions, float)
    starts = transition_starts(positions[:, 0], walls)
    angles = [bearing_from(positions[t], walls[i])[1] for i, t in enumerate(starts)]
    last_exit = walls[-1].x + walls[-1].thickness / 2
    beyond = np.nonzero(positions[:states, 0] >= last_exit)[0]
    end = int(beyond[0]) if len(starts) == len(walls) and len(beyond) else states
    out = np.full(states, np.nan)
    n = min(states, end)
    out[:n] = np.asarray(angles)[np.searchsorted(starts, np.arange(n), side="right") - 1]
    return out


class Round(NamedTuple):
    """One round's collection: its stats, the observations (steps, C, H, W) and the teacher's
    labels (steps, 2) of every state, and (``bearings``, with ``dagger.focus_updates``) each
    state's transition bearing, deg (steps,), else None."""

    stats: dict[str, float]
    obs: np.ndarray
    labels: np.ndarray
    bearings: np.ndarray | None


def collect_round(env: PassageNavEnv, policy: ActorCritic | Actor, teacher: ScriptedTeacher,
                  train_dirs: list[Path] | CorridorPool, cfg: Any, round_index: int,
                  weights: np.ndarray | None = None) -> Round:
    """One round of collection (steps_per_round steps): its stats, the observations
    (steps, C, H, W) and the teacher's labels (steps, 2) of every state, whoever flew it,
    and with ``dagger.focus_updates`` each state's bearing (:func:`state_bearings`).
    ``policy``: the student (an ActorCritic, or its deterministic actor already made);
    ``train_dirs``: the corridors, or a :class:`CorridorPool` that prepares them when drawn;
    ``weights``: their draw probabilities (:func:`corridor_weights`; None: uniform).
    Flown by :func:`passnav.envs.rollout.fly_episodes` with a
    :class:`~passnav.envs.rollout.BetaMixture` of the teacher and the (deterministic)
    student; the episode under way when the steps run out is cut, and not counted in the
    stats."""
    d = cfg.dagger
    rng = np.random.default_rng([cfg.run.seed, round_index, 0xDA66E4])
    beta = beta_at(cfg, round_index)
    student = (policy_actor(policy, next(policy.parameters()).device)
               if isinstance(policy, ActorCritic) else policy)
    mix = BetaMixture(privileged(teacher, env), student, beta, rng)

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

    track = BearingTrack() if d.focus_updates else None
    flown = fly_episodes(mix, env, starts(), step_budget=d.steps_per_round,
                         record_observations=True, hooks=[track] if track else ())
    finished = [e for e in flown if e.finished]
    n = len(finished)
    stats = {"beta": beta, "episodes": n,
             "success_rate": sum(e.success for e in finished) / n if n else math.nan,
             "collision_rate": sum(e.collision for e in finished) / n if n else math.nan,
             "student_share": mix.student_steps / sum(e.length for e in flown)}
    bearings = None
    if track is not None:
        bearings = np.concatenate([state_bearings(np.array(positions), walls, e.length)
                                   for e, (walls, positions) in zip(flown, track.episodes,
                                                                    strict=True)])
    return Round(stats, np.concatenate([e.observations for e in flown]), np.stack(mix.labels),
                 bearings)


class _ValEnv(PassageNavEnv):
    """The validation env: episode k flies validation corridor k mod n (not a random one)."""

    def _choose_level(self, options):
        if (options or {}).get("level") is None:
            self._next = getattr(self, "_next", -1) + 1
            return self.levels[self._next % len(self.levels)]
        return super()._choose_level(options)


class Collector:
    """A DAgger run's collection: its teacher, corridors and env (see the module docstring).

    Args:
        cfg: the run config.
        folder: the run directory (the corridors are written under ``levels/``).

    Attributes:
        obs_shape: the collection env's observation shape (the student's input).
        val_dirs: the validation corridors.
    """

    def __init__(self, cfg: Any, folder: RunFolder) -> None:
        self.cfg = cfg
        self.teacher = ScriptedTeacher(cfg.dagger.teacher)
        self.train, self.val_dirs, self.weights = prepare_corridors(cfg, folder, self.teacher)
        self.pool = self.train if isinstance(self.train, CorridorPool) else None
        self.env_cfg = cfg.env.model_dump(mode="json")
        first = (self.train[:1] if self.pool is None and self.train
                 else self.val_dirs[:1])  # any corridor: reset draws
        self.env = PassageNavEnv(level=[load_level(p) for p in first], config=self.env_cfg)
        self.obs_shape = self.env.observation_space.shape

    def round(self, round_number: int, student: Actor) -> Round:
        """Round ``round_number`` (1-based) flown with the deterministic ``student``:
        :func:`collect_round`'s stats, observations, labels (and bearings)."""
        return collect_round(self.env, student, self.teacher, self.train, self.cfg,
                             round_number - 1, self.weights)

    def validation_env(self) -> PassageNavEnv:
        """The env of the loop's validations: episode k flies validation corridor k mod n."""
        return _ValEnv(level=[load_level(p) for p in self.val_dirs], config=self.env_cfg)

    def close(self) -> None:
        """Close the collection env and the corridor pool (idempotent)."""
        if self.env is not None:
            self.env.close()
            self.env = None
        if self.pool is not None:
            self.pool.close()
