"""Feeding curriculum levels to vector-env workers while PPO collects.

The scheduler (:mod:`passnav.curriculum.schedulers`) lives in the main process. Results
flow from the workers to it, and levels flow back to the workers at their resets:

* :class:`~passnav.curriculum.level_cache.LevelCache` turns a
  :class:`~passnav.curriculum.schedulers.LevelChoice` (generator config + index) into a
  level directory under ``root`` (a run's ``level_cache/``). Generation runs on a background
  thread (about 25 ms a level, no map image); at most ``capacity`` level
  directories are kept on disk (least recently used go first; a miss simply regenerates the
  same bytes, since a level is a pure function of config and index).
* :class:`CurriculumVecEnv` wraps a SAME_STEP-autoreset vector env. Each worker holds one
  *pending* level (``PassageNavEnv.pending_level``) that its next autoreset uses. When worker
  i ends an episode it has just reset into its pending level; the wrapper then hands it the
  level sampled one episode earlier (already generated in the background) and samples the
  next one. So the level of reset k was sampled at the end of episode k-2: generation never
  blocks collection unless it takes longer than a whole episode (``wait_ms`` in the logs),
  and the order of ``sample()`` calls, hence training, is deterministic for a seed.
* :meth:`CurriculumVecEnv.flush` reports the finished episodes of a rollout to the
  scheduler after PPO has computed its GAE advantages, so PLR can score each episode by the
  mean |advantage| of its steps in that rollout.
"""

from __future__ import annotations

import time
from concurrent.futures import Future
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium.vector import VectorEnv, VectorWrapper

from passnav.curriculum.level_cache import GeneratedLevel, LevelCache
from passnav.curriculum.schedulers import (
    EpisodeResult,
    LadderScheduler,
    LevelChoice,
    PLRScheduler,
    Scheduler,
    episode_score,
)
from passnav.rl.episodes import final_flag

#: Columns that a curriculum run adds to metrics.csv (empty for fixed-level runs).
CURRICULUM_KEYS = (
    "cur_stage",        # ladder: stage index after this update
    "cur_episodes",     # episodes reported to the scheduler in this update
    "cur_new_frac",     # fraction of those episodes played on a level seen for the first time
    "cur_sphere_frac",  # fraction of sphere passages over the walls of those episodes' levels
    "cur_buffer",       # PLR: levels in the replay buffer
    "cur_score_mean",   # mean PLR score (|GAE advantage|) of those episodes
    "cur_levels",       # distinct levels generated so far
    "cur_gen_ms",       # mean generation time of a level in this update, ms (background thread)
    "cur_wait_ms",      # time collection waited for a level in this update, ms
)


# ------------------------------------------------------------------- vector wrapper


@dataclass
class _Slot:
    choice: LevelChoice
    generated: GeneratedLevel


@dataclass
class _Finished:
    env: int
    choice: LevelChoice
    start: int  # vector step count at the episode's reset
    end: int  # vector step count after its last step
    episode_return: float
    success: bool
    sphere_frac: float
    new: bool


class CurriculumVecEnv(VectorWrapper):
    """Plays the levels a scheduler chooses on a SAME_STEP vector env of PassageNavEnvs.

    Args:
        env: vector env whose sub-envs have ``pending_level`` (PassageNavEnv).
        scheduler: chooses levels; updated by :meth:`flush`.
        cache: makes level directories.
        score: PLR score kind for :func:`passnav.curriculum.schedulers.episode_score`.
    """

    def __init__(self, env: VectorEnv, scheduler: Scheduler, cache: LevelCache,
                 score: str = "abs_gae") -> None:
        super().__init__(env)
        self.scheduler, self.cache, self.score_kind = scheduler, cache, score
        n = env.num_envs
        self.steps = 0
        self.current: list[_Slot | None] = [None] * n  # being played
        self.sent: list[_Slot | None] = [None] * n  # the worker's pending level
        self.next: list[tuple[LevelChoice, Future] | None] = [None] * n
        self.ep_start = np.zeros(n, dtype=np.int64)
        self.ep_return = np.zeros(n)
        self.finished: list[_Finished] = []
        self.seen: set[str] = set()
        self.wait_s = 0.0
        self.gen_times: list[float] = []

    # -- levels -------------------------------------------------------------------------
    def _protected(self) -> set[str]:
        keys = {s.generated.path.name for s in self.current + self.sent if s is not None}
        keys |= {self.cache.key(n[0]) for n in self.next if n is not None}
        return keys

    def _resolve(self, choice: LevelChoice, future: Future) -> _Slot:
        t0 = time.perf_counter()
        generated = future.result()
        self.wait_s += time.perf_counter() - t0
        if generated.seconds > 0:
            self.gen_times.append(generated.seconds)
        self.cache.register(generated, self._protected() | {generated.path.name})
        return _Slot(choice, generated)

    def _sample(self) -> tuple[LevelChoice, Future]:
        choice = self.scheduler.sample()
        return choice, self.cache.submit(choice)

    @staticmethod
    def _spec(slot: _Slot) -> dict[str, Any]:
        c = slot.choice
        return {"id": c.level_id, "path": str(slot.generated.path), "noise": c.noise,
                "wind": c.wind}

    def _send(self) -> None:
        self.env.set_attr("pending_level", [self._spec(s) for s in self.sent])

    # -- gymnasium ----------------------------------------------------------------------
    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        """Reset every worker onto a freshly sampled level (unfinished episodes are dropped)."""
        n = self.num_envs
        self.sent = [self._resolve(*self._sample()) for _ in range(n)]
        self._send()
        obs, infos = self.env.reset(seed=seed, options=options)
        self.current = list(self.sent)
        self.sent = [self._resolve(*self._sample()) for _ in range(n)]
        self._send()
        self.next = [self._sample() for _ in range(n)]
        self.ep_start[:] = self.steps
        self.ep_return[:] = 0
        return obs, infos

    def step(self, actions):
        obs, rewards, terminated, truncated, infos = self.env.step(actions)
        self.steps += 1
        self.ep_return += rewards
        ended = np.flatnonzero(np.logical_or(terminated, truncated))
        if len(ended):
            final_info = infos.get("final_info", {})
            for i in ended:
                slot = self.current[i]
                played = final_info.get("level_id", [None] * self.num_envs)[i]
                if played is not None and played != slot.choice.level_id:
                    raise RuntimeError(f"curriculum feed out of sync: env {i} played {played!r}, "
                                       f"expected {slot.choice.level_id!r}")
                key = slot.generated.path.name
                self.finished.append(_Finished(
                    int(i), slot.choice, int(self.ep_start[i]), self.steps,
                    float(self.ep_return[i]), final_flag(final_info, "is_success", i),
                    slot.generated.sphere_frac, key not in self.seen))
                self.seen.add(key)
                self.current[i] = self.sent[i]  # the worker has just reset into it
                self.sent[i] = self._resolve(*self.next[i])
                self.next[i] = self._sample()
                self.ep_start[i], self.ep_return[i] = self.steps, 0.0
            self._send()
        return obs, rewards, terminated, truncated, infos

    def flush(self, advantages: np.ndarray | None = None) -> dict[str, float]:
        """Report the episodes finished since the last flush to the scheduler.

        Args:
            advantages: (T, N) GAE advantages of the rollout that ended at the current step
                (PLR scores); None scores every episode 0.

        Returns:
            The :data:`CURRICULUM_KEYS` statistics of these episodes.
        """
        t = 0 if advantages is None else advantages.shape[0]
        first = self.steps - t
        scores = []
        for ep in self.finished:
            score = 0.0
            if advantages is not None:
                rows = advantages[max(ep.start, first) - first: ep.end - first, ep.env]
                score = episode_score(rows, self.score_kind) if len(rows) else 0.0
            scores.append(score)
            self.scheduler.update(ep.choice.level_id, EpisodeResult(
                ep.success, ep.episode_return, ep.end - ep.start, score))
        eps, self.finished = self.finished, []
        stats: dict[str, float] = {
            "cur_episodes": len(eps),
            "cur_new_frac": float(np.mean([e.new for e in eps])) if eps else float("nan"),
            "cur_sphere_frac": float(np.mean([e.sphere_frac for e in eps])) if eps else float("nan"),
            "cur_score_mean": float(np.mean(scores)) if scores else float("nan"),
            "cur_levels": self.cache.generated,
            "cur_gen_ms": 1000 * float(np.mean(self.gen_times)) if self.gen_times else float("nan"),
            "cur_wait_ms": 1000 * self.wait_s,
        }
        if isinstance(self.scheduler, LadderScheduler):
            stats["cur_stage"] = self.scheduler.stage
        if isinstance(self.scheduler, PLRScheduler):
            stats["cur_buffer"] = len(self.scheduler.buffer)
        self.gen_times, self.wait_s = [], 0.0
        return stats

    def close(self, **kwargs: Any) -> None:
        self.cache.close()
        super().close(**kwargs)
