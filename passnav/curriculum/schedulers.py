"""Schedulers that choose the next training level from past results.

One small interface, :class:`Scheduler`: ``sample() -> LevelChoice`` and
``update(level_id, EpisodeResult)``. Built in:

* :class:`UniformScheduler`: a fresh random level from one generator config every episode
  (the domain-randomisation baseline).
* :class:`LadderScheduler`: difficulty stages (from YAML); promotion when rolling success is
  at least ``promote_above`` over a full window, demotion when it falls below
  ``demote_below``.
* :class:`PLRScheduler`: Prioritized Level Replay: a buffer of generated levels scored by the
  mean |GAE advantage| of their last episode (or the positive-advantage variant), sampled with
  rank prioritisation ``h_i = 1/rank_i``, ``P_S ∝ h_i^(1/β)``, mixed with staleness
  ``P_C ∝ c - C_i`` by ``ρ``; a new level enters a full buffer only by replacing the
  lowest-weight level, and only if it scores higher.

Levels are generated on demand by :mod:`passnav.levels.generator` into a cache directory (about
25 ms a level, no map), so generation never stalls collection.

:mod:`passnav.curriculum.vec_feed` connects a scheduler to PPO's vector env
(``passnav train --curriculum ladder|plr|random``).
"""

from __future__ import annotations

import json
from collections import deque
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.curriculum.config import CurriculumSettings, LadderConfig, PLRConfig
from passnav.levels.generator import GeneratorConfig


@dataclass
class EpisodeResult:
    """What a worker reports about one finished episode on a level."""

    success: bool
    episode_return: float
    length: int
    score: float = 0.0  # PLR: mean |GAE advantage| (or positive advantage) of the episode


@dataclass
class LevelChoice:
    """A level to play next: its id (for ``update``), generator config and in-set index."""

    level_id: str
    config: GeneratorConfig
    index: int
    noise: float | None = None  # image-noise strength for this episode (None: the env's own)
    wind: float | None = None  # wind gust acceleration, m/s^2 (None: the env's own)


class Scheduler:
    """``sample()`` a level, play it, ``update()`` with the result."""

    def sample(self) -> LevelChoice:
        raise NotImplementedError

    def update(self, level_id: str, result: EpisodeResult) -> None:
        raise NotImplementedError

    def state(self) -> dict[str, Any]:
        """JSON-serialisable state, so a resumed run continues the curriculum."""
        raise NotImplementedError

    def load_state(self, state: dict[str, Any]) -> None:
        raise NotImplementedError

    def save(self, path: str | Path) -> None:
        atomic_write_bytes(path, json.dumps(self.state(), indent=1).encode())

    def load(self, path: str | Path) -> None:
        self.load_state(json.loads(Path(path).read_text()))


class UniformScheduler(Scheduler):
    """A fresh level from ``config`` every episode (level index = episode counter)."""

    def __init__(self, config: GeneratorConfig):
        self.config = config
        self.count = 0

    def sample(self) -> LevelChoice:
        self.count += 1
        return LevelChoice(f"u{self.count - 1}", self.config, self.count - 1)

    def update(self, level_id: str, result: EpisodeResult) -> None:
        pass

    def state(self) -> dict[str, Any]:
        return {"count": self.count}

    def load_state(self, state: dict[str, Any]) -> None:
        self.count = int(state["count"])


# -- ladder ---------------------------------------------------------------------------------
class LadderScheduler(Scheduler):
    """Threshold ladder: move up on sustained success, down on sustained failure.

    The window is cleared on every stage change, so a decision always rests on a full
    window of episodes at the current stage.
    """

    def __init__(self, config: LadderConfig):
        self.config = config
        self.stage = 0
        self.count = 0
        self.window: deque[bool] = deque(maxlen=config.window)
        self.history: list[tuple[int, int]] = []  # (episode, new stage)
        self.episodes = 0

    def _stage_config(self) -> GeneratorConfig:
        st = self.config.stages[self.stage]
        return st.generator.model_copy(update={"seed": self.config.seed})

    def sample(self) -> LevelChoice:
        st = self.config.stages[self.stage]
        self.count += 1
        return LevelChoice(f"s{self.stage}-{self.count - 1}", self._stage_config(),
                           self.count - 1, st.noise, st.wind)

    def update(self, level_id: str, result: EpisodeResult) -> None:
        self.episodes += 1
        if not level_id.startswith(f"s{self.stage}-"):
            return  # a level drawn before the last stage change: not evidence for this stage
        self.window.append(bool(result.success))
        if len(self.window) < self.window.maxlen:
            return
        rate = sum(self.window) / len(self.window)
        new = self.stage
        if rate >= self.config.promote_above and self.stage < len(self.config.stages) - 1:
            new = self.stage + 1
        elif rate < self.config.demote_below and self.stage > 0:
            new = self.stage - 1
        if new != self.stage:
            self.stage = new
            self.window.clear()
            self.history.append((self.episodes, new))

    def state(self) -> dict[str, Any]:
        return {"stage": self.stage, "count": self.count, "window": list(self.window),
                "history": self.history, "episodes": self.episodes}

    def load_state(self, state: dict[str, Any]) -> None:
        self.stage, self.count = int(state["stage"]), int(state["count"])
        self.window = deque((bool(x) for x in state["window"]), maxlen=self.config.window)
        self.history = [tuple(h) for h in state["history"]]
        self.episodes = int(state["episodes"])


# -- prioritized level replay ---------------------------------------------------------------
@dataclass
class _Entry:
    index: int
    score: float
    last_sampled: int


class PLRScheduler(Scheduler):
    """Prioritized Level Replay over generated levels (level id = generator index)."""

    def __init__(self, config: PLRConfig):
        self.config = config
        self.gen = config.generator.model_copy(update={"seed": config.seed})
        self.rng = np.random.default_rng(config.seed)
        self.buffer: dict[str, _Entry] = {}
        self.pending: dict[str, int] = {}  # new levels played but not yet scored
        self.next_index = 0
        self.sampled = 0  # c: total samples so far

    def probabilities(self) -> tuple[list[str], np.ndarray]:
        """Replay distribution over the buffer: (1-ρ) P_S + ρ P_C."""
        ids = list(self.buffer)
        scores = np.array([self.buffer[i].score for i in ids])
        ranks = np.empty(len(ids))
        ranks[np.argsort(-scores, kind="stable")] = np.arange(1, len(ids) + 1)
        h = (1.0 / ranks) ** (1.0 / self.config.temperature)
        p_score = h / h.sum()
        stale = np.array([self.sampled - self.buffer[i].last_sampled for i in ids], float)
        p_stale = stale / stale.sum() if stale.sum() > 0 else np.full(len(ids), 1 / len(ids))
        rho = self.config.staleness_coef
        return ids, (1 - rho) * p_score + rho * p_stale

    def sample(self) -> LevelChoice:
        self.sampled += 1
        replay = (len(self.buffer) > 0
                  and self.rng.random() < self.config.replay_probability)
        if replay:
            ids, p = self.probabilities()
            level_id = ids[int(self.rng.choice(len(ids), p=p))]
            self.buffer[level_id].last_sampled = self.sampled
            return LevelChoice(level_id, self.gen, self.buffer[level_id].index)
        index = self.next_index
        self.next_index += 1
        level_id = f"p{index}"
        self.pending[level_id] = index
        return LevelChoice(level_id, self.gen, index)

    def update(self, level_id: str, result: EpisodeResult) -> None:
        if level_id in self.buffer:
            self.buffer[level_id].score = result.score
            return
        index = self.pending.pop(level_id, None)
        if index is None:
            return
        entry = _Entry(index, result.score, self.sampled)
        if len(self.buffer) < self.config.buffer_size:
            self.buffer[level_id] = entry
            return
        ids, p = self.probabilities()
        worst = ids[int(np.argmin(p))]
        if result.score > self.buffer[worst].score:
            del self.buffer[worst]
            self.buffer[level_id] = entry

    def state(self) -> dict[str, Any]:
        return {"buffer": {k: asdict(v) for k, v in self.buffer.items()},
                "pending": self.pending, "next_index": self.next_index,
                "sampled": self.sampled, "rng": self.rng.bit_generator.state}

    def load_state(self, state: dict[str, Any]) -> None:
        self.buffer = {k: _Entry(**v) for k, v in state["buffer"].items()}
        self.pending = {k: int(v) for k, v in state["pending"].items()}
        self.next_index, self.sampled = int(state["next_index"]), int(state["sampled"])
        self.rng.bit_generator.state = state["rng"]


def episode_score(advantages: np.ndarray, kind: str = "abs_gae") -> float:
    """PLR score of one episode from its GAE advantages (T,)."""
    a = np.asarray(advantages, dtype=float)
    return float(np.abs(a).mean() if kind == "abs_gae" else np.maximum(a, 0).mean())


def make_scheduler(settings: CurriculumSettings, seed: int) -> Scheduler:
    """The scheduler of ``settings``, its level seed offset by the run's ``seed``."""
    if settings.kind == "ladder":
        cfg = settings.ladder
        return LadderScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))
    if settings.kind == "plr":
        cfg = settings.plr
        return PLRScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))
    if settings.kind == "random":
        cfg = settings.random
        return UniformScheduler(cfg.model_copy(update={"seed": cfg.seed + seed}))
    raise ValueError(f"no scheduler for curriculum kind {settings.kind!r}")


def describe(scheduler: Scheduler) -> str:
    """A short status for the progress bar: the stage, or the buffer statistics."""
    if isinstance(scheduler, LadderScheduler):
        stages = scheduler.config.stages
        return f"stage {scheduler.stage + 1}/{len(stages)} {stages[scheduler.stage].name}"
    if isinstance(scheduler, PLRScheduler):
        scores = [e.score for e in scheduler.buffer.values()]
        mean = f"{np.mean(scores):.3f}" if scores else "-"
        return f"buffer {len(scores)}/{scheduler.config.buffer_size} score {mean}"
    if isinstance(scheduler, UniformScheduler):
        return f"random {scheduler.count} levels"
    return "-"
