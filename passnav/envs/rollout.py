"""The rollout layer: the one way an episode is flown on a single env.

Every single-env episode in the package goes through :func:`fly_episodes`: the evaluation
(``passnav eval`` and the training runs' periodic evaluation,
:func:`passnav.rl.episodes.evaluate_policy`), the teacher's flyability checks
(:func:`passnav.teachers.flyable.fly_scripted`), the video (``passnav eval --video``), the
bench's decisions per second and DAgger's collection. (The vector-env trainers, PPO's
rollout and the curriculum feed, step many envs at once and are not single-env loops.)

* An :class:`Actor` is ``act(obs, generator) -> action (2,)``. A student is one
  (:func:`passnav.rl.networks.policy_actor`), and so is an ONNX session
  (:func:`passnav.evaluation.export.onnx_actor`); a privileged teacher, called as
  ``teacher(env)``, becomes one on its env through :func:`privileged`; :class:`BetaMixture`
  (DAgger's) flies the teacher with probability beta, else the student, and keeps the
  teacher's label of every state.
* A :class:`Start` says how an episode begins: its index, reset seed and reset options.
* :func:`fly_episodes` flies one episode per start (optionally within a budget of steps) and
  returns one :class:`Episode` per episode begun, in order; hooks (:class:`RolloutHook`, e.g.
  :class:`FrameRecorder`) see every reset, every action before it is flown and every step.

This module knows the Gymnasium API and the info keys ``is_success`` (SB3's convention),
``collision``, ``passages_passed`` and ``level``; it imports no simulator.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import gymnasium as gym
import numpy as np


class Actor(Protocol):
    """``act(obs, generator) -> action``: ``obs`` is one observation (C, H, W) as the env gave
    it, the action a (2,) array. ``generator`` is None for deterministic (mean) actions, else
    the episode's random generator (a torch.Generator or a numpy Generator) to sample with."""

    def __call__(self, obs: np.ndarray, generator: Any, /) -> np.ndarray: ...


def privileged(teacher: Callable[[gym.Env], np.ndarray], env: gym.Env) -> Actor:
    """``teacher(env) -> action (2,)`` (a controller that reads ``env.unwrapped``'s true state,
    never the frames) as an :class:`Actor` of ``env``; it ignores ``obs`` and ``generator``."""
    return lambda obs, generator: teacher(env)


class BetaMixture:
    """DAgger's actor: each step the teacher labels the state, then the drone flies the
    label with probability ``beta`` (one ``rng.random()`` a step, drawn after the label),
    else the student's action (drawn only then).

    Args:
        teacher: the labelling :class:`Actor` (e.g. :func:`privileged` of a teacher).
        student: the learner's :class:`Actor`.
        beta: the teacher's share, in [0, 1].
        rng: the numpy Generator of the draws.

    Attributes:
        labels: the teacher's label (2,) of every state acted on, in order.
        student_steps: the steps the student flew.
    """

    def __init__(self, teacher: Actor, student: Actor, beta: float,
                 rng: np.random.Generator) -> None:
        self.teacher, self.student, self.beta, self.rng = teacher, student, beta, rng
        self.labels: list[np.ndarray] = []
        self.student_steps = 0

    def __call__(self, obs: np.ndarray, generator: Any) -> np.ndarray:
        label = self.teacher(obs, generator)
        if self.rng.random() < self.beta:
            action = label
        else:
            action, self.student_steps = self.student(obs, generator), self.student_steps + 1
        self.labels.append(label)
        return action


@dataclass(frozen=True)
class Start:
    """How an episode begins: ``env.reset(seed=seed, options=options)``; ``index`` names it
    (:attr:`Episode.index`). ``seed`` None continues the env's random stream."""

    index: int
    seed: int | None = None
    options: dict | None = None


def seeded(indices: int | Iterable[int], seed: int = 0) -> list[Start]:
    """Episode ``k`` of ``indices`` (or of ``range(n)`` for a count ``n``) reset with seed
    ``seed + k``: the seed alone picks its level and start."""
    ks = range(indices) if isinstance(indices, int) else indices
    return [Start(int(k), seed + k) for k in ks]


@dataclass
class Episode:
    """One flown episode (a trajectory).

    ``actions`` (with ``record_actions``) holds every action flown, clipped to the action
    space and rounded to 5 decimals, ``length`` lists of 2; ``observations`` (with
    ``record_observations``) the observation each action was chosen from,
    (length, C, H, W) in the env's dtype. ``finished`` is False for an episode cut by
    :func:`fly_episodes`' step budget before it ended (then neither success, collision nor
    timeout).
    """

    index: int
    level: str
    reward: float
    length: int
    success: bool
    collision: bool
    timeout: bool  # truncated by the time limit
    passages: int = 0
    actions: list[list[float]] = field(default_factory=list)
    finished: bool = True
    observations: np.ndarray | None = None


class RolloutHook:
    """Sees a rollout as it goes; subclass it and override what you need (each does nothing
    here). ``env`` is the env flown; hooks run in the order given."""

    def on_reset(self, env: gym.Env, obs: np.ndarray, info: dict) -> None:
        """After each reset: the episode's first observation and the reset's info."""

    def on_action(self, env: gym.Env, obs: np.ndarray, action: np.ndarray) -> None:
        """Before each step: the observation and the action (2,) about to be flown (clipped);
        ``env`` is still in the state the action was chosen in (a teacher may label it)."""

    def on_step(self, env: gym.Env, obs: np.ndarray, reward: float, info: dict) -> None:
        """After each step: the new observation, the step's reward and info."""


class FrameRecorder(RolloutHook):
    """Every ``env.render()`` of a rollout: one at each reset and one after each step, so an
    episode of ``length`` steps gives ``length + 1`` frames (each (H, W, 3) uint8 for an env
    in ``rgb_array`` mode)."""

    def __init__(self) -> None:
        self.frames: list[np.ndarray] = []

    def on_reset(self, env, obs, info) -> None:
        self.frames.append(env.render())

    def on_step(self, env, obs, reward, info) -> None:
        self.frames.append(env.render())


def fly_episodes(actor: Actor, env: gym.Env, starts: Iterable[Start], *,
                 generator: Callable[[int | None], Any] | None = None,
                 step_budget: int | None = None, record_actions: bool = False,
                 record_observations: bool = False,
                 hooks: Sequence[RolloutHook] = ()) -> list[Episode]:
    """Fly one episode per start on ``env``, in order, until ``starts`` or the budget runs out.

    Each step the action ``actor(obs, generator)`` is clipped to the action space (as float64)
    and flown; the episode ends when the env terminates or truncates it.

    Args:
        actor: an :class:`Actor`.
        env: a Gymnasium env (its info has ``is_success``; ``collision``, ``level`` and
            ``passages_passed`` are read when present).
        starts: the episodes' :class:`Start`\\ s (e.g. :func:`seeded`); read lazily, one
            before each reset, so an iterator may draw each start (and set up the env) only
            when its episode begins.
        generator: ``generator(start.seed)`` gives the random generator handed to ``actor``
            for that episode (stochastic actions); None hands it None (deterministic).
        step_budget: the most steps in all; the episode under way when it is spent is
            returned with ``finished`` False, and no further start is read. None: no limit.
        record_actions: keep :attr:`Episode.actions`.
        record_observations: keep :attr:`Episode.observations`.
        hooks: :class:`RolloutHook`\\ s called at every reset, action and step.

    Returns:
        One :class:`Episode` per episode begun, in order.
    """
    low, high = env.action_space.low, env.action_space.high
    starts = iter(starts)
    out: list[Episode] = []
    spent = 0
    while step_budget is None or spent < step_budget:
        start = next(starts, None)
        if start is None:
            break
        obs, info = env.reset(seed=start.seed, options=start.options)
        gen = generator(start.seed) if generator is not None else None
        for h in hooks:
            h.on_reset(env, obs, info)
        total, steps, actions, observations = 0.0, 0, [], []
        term = trunc = False
        while step_budget is None or spent < step_budget:
            a = np.clip(np.asarray(actor(obs, gen), dtype=np.float64), low, high)
            if record_actions:
                actions.append([round(float(a[0]), 5), round(float(a[1]), 5)])
            if record_observations:
                observations.append(obs)
            for h in hooks:
                h.on_action(env, obs, a)
            obs, r, term, trunc, info = env.step(a)
            total += float(r)
            steps += 1
            spent += 1
            for h in hooks:
                h.on_step(env, obs, float(r), info)
            if term or trunc:
                break
        out.append(Episode(start.index, str(info.get("level", "")), total, steps,
                           bool(info.get("is_success", False)),
                           bool(info.get("collision", False)), bool(trunc and not term),
                           int(info.get("passages_passed", 0)), actions,
                           finished=bool(term or trunc),
                           observations=np.stack(observations) if record_observations
                           else None))
    return out
