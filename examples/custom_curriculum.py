"""A custom curriculum: your own Scheduler plugged into passnav's PPO trainer.

    .venv/bin/python examples/custom_curriculum.py --out runs/custom --steps 20480

The scheduler below alternates cube and sphere corridors and widens the passage offsets
linearly with the number of episodes played (no feedback), to show the interface:
``sample() -> LevelChoice`` picks the next level (a generator config and an index),
``update(level_id, EpisodeResult)`` receives each finished episode, and ``state()`` /
``load_state()`` make ``--resume`` continue where it stopped.
"""

from __future__ import annotations

import argparse
from typing import Any

from passnav.curriculum.schedulers import EpisodeResult, LevelChoice, Scheduler
from passnav.levels.generator import GeneratorConfig
from passnav.training.config import resolve_config
from passnav.training.train import train


class WideningShapes(Scheduler):
    """Cube, sphere, cube, ...; offsets grow from 20 % to 100 % of the full range."""

    def __init__(self, ramp_episodes: int = 400, seed: int = 7):
        self.ramp, self.seed, self.count, self.successes = ramp_episodes, seed, 0, 0

    def sample(self) -> LevelChoice:
        frac = min(1.0, 0.2 + 0.8 * self.count / self.ramp)
        cfg = GeneratorConfig(shape="cube" if self.count % 2 == 0 else "sphere", seed=self.seed,
                              lateral_offset=(-1.5 * frac, 1.5 * frac),
                              vertical_offset=(-0.8 * frac, 0.8 * frac))
        self.count += 1
        return LevelChoice(f"w{self.count - 1}", cfg, self.count - 1)

    def update(self, level_id: str, result: EpisodeResult) -> None:
        self.successes += int(result.success)

    def state(self) -> dict[str, Any]:
        return {"count": self.count, "successes": self.successes}

    def load_state(self, state: dict[str, Any]) -> None:
        self.count, self.successes = int(state["count"]), int(state["successes"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="runs/custom_curriculum")
    ap.add_argument("--steps", type=int, default=20480)
    ap.add_argument("--resume", action="store_true")
    args = ap.parse_args()
    cfg = resolve_config("fast", "examples/configs/tuned.yaml",
                         {"run.total_timesteps": args.steps, "run.n_envs": 2})
    sched = WideningShapes()
    result = train(cfg, args.out, resume=args.resume, scheduler=sched)
    print(f"{result.global_step} steps; {sched.count} levels played, {sched.successes} passed; "
          f"best eval {result.best_eval}")


if __name__ == "__main__":
    main()
