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

Levels are generated on demand by :mod:`passnav.generator` into a cache directory (about
25 ms a level, no map), so generation never stalls collection.

:mod:`passnav.level_feed` connects a scheduler to PPO's vector env
(``passnav train --curriculum ladder|plr|random``).
"""

from __future__ import annotations

import json
from collections import deque
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field, model_validator

from passnav.config import StrictModel, load_yaml_model
from passnav.generator import GeneratorConfig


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
        from passnav.config import atomic_write_bytes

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
class Stage(StrictModel):
    """One rung of the ladder: generator overrides plus domain randomisation."""

    name: str
    generator: dict[str, Any] = Field(default_factory=dict,
                                      description="GeneratorConfig fields for this stage.")
    noise: float = Field(0.0, ge=0, le=1, description="Image-noise strength.")
    wind: float = Field(0.0, ge=0, description="Wind gust acceleration, m/s^2.")


class LadderConfig(StrictModel):
    """Stages and the promotion rule."""

    stages: list[Stage] = Field(min_length=1)
    window: int = Field(30, ge=1, description="Episodes in the rolling success window.")
    promote_above: float = Field(0.7, ge=0, le=1, description="Promote at success >= this.")
    demote_below: float = Field(0.3, ge=0, le=1, description="Demote at success < this.")
    seed: int = Field(0, ge=0, description="Base seed of generated levels.")

    @model_validator(mode="after")
    def _bounds(self) -> LadderConfig:
        if self.demote_below > self.promote_above:
            raise ValueError("demote_below must not exceed promote_above")
        for i, st in enumerate(self.stages):
            GeneratorConfig(**st.generator)  # fail early on a typo in a stage
            if not st.name:
                raise ValueError(f"stages.{i}.name is empty")
        return self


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

    @classmethod
    def from_yaml(cls, path: str | Path) -> LadderScheduler:
        return cls(load_yaml_model(LadderConfig, path))

    def _stage_config(self) -> GeneratorConfig:
        st = self.config.stages[self.stage]
        return GeneratorConfig(**{**st.generator, "seed": self.config.seed})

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
class PLRConfig(StrictModel):
    """Prioritized Level Replay settings."""

    buffer_size: int = Field(64, ge=1, description="Levels kept for replay.")
    replay_probability: float = Field(0.5, ge=0, le=1,
                                      description="Chance to replay (else a new level).")
    temperature: float = Field(0.1, gt=0, description="β of the rank prioritisation.")
    staleness_coef: float = Field(0.1, ge=0, le=1, description="ρ, the staleness mix.")
    score: Literal["abs_gae", "positive_gae"] = Field("abs_gae")
    seed: int = Field(0, ge=0, description="Seed of the scheduler's RNG and levels.")
    generator: dict[str, Any] = Field(default_factory=dict,
                                      description="GeneratorConfig of new levels.")


@dataclass
class _Entry:
    index: int
    score: float
    last_sampled: int


class PLRScheduler(Scheduler):
    """Prioritized Level Replay over generated levels (level id = generator index)."""

    def __init__(self, config: PLRConfig):
        self.config = config
        self.gen = GeneratorConfig(**{**config.generator, "seed": config.seed})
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
