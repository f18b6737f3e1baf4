"""Level generation during curriculum training: is it fast enough never to stall collection?

    python benchmarks/level_generation.py [--levels 20] [--episode-steps 60] [--json OUT]

Measures, in one run, (a) the time to generate one level directory as the curriculum's
:class:`passnav.curriculum.level_cache.LevelCache` does (layout + trimesh/manifold3d meshes + URDF, no
map image), per shape, and (b) the time of one env step (physics + render) on such a level,
then prints the ratio of one level's generation to one episode of ``--episode-steps`` steps.
The feed generates the level of an env's episode k+2 on a background thread while episode
k+1 runs, so collection waits only if a generation takes longer than a whole episode
(ratio >= 1); training logs the real waits as ``cur_wait_ms`` in metrics.csv.
Reports medians.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from passnav.curriculum.level_cache import LevelCache
from passnav.curriculum.schedulers import LevelChoice
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig


def generation_ms(shape: str, n: int, root: Path) -> list[float]:
    cache = LevelCache(root / shape, capacity=n + 1)
    cfg = GeneratorConfig(shape=shape, seed=11)
    times = []
    for i in range(n):
        t = time.perf_counter()
        cache.submit(LevelChoice(f"b{i}", cfg, i)).result()
        times.append(1000 * (time.perf_counter() - t))
    cache.close()
    return times


def step_ms(level_dir: Path, steps: int) -> list[float]:
    env = PassageNavEnv(level=level_dir, frame_stack=3)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    times = []
    for _ in range(steps):
        t = time.perf_counter()
        _, _, term, trunc, _ = env.step(rng.uniform(-0.3, 0.3, 2))
        times.append(1000 * (time.perf_counter() - t))
        if term or trunc:
            env.reset()
    env.close()
    return times


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=int, default=20, help="Levels generated per shape.")
    ap.add_argument("--episode-steps", type=int, default=60,
                    help="Episode length for the ratio (training episodes: 40-100 steps).")
    ap.add_argument("--json", type=Path, help="Also write the figures to this JSON file.")
    args = ap.parse_args()
    out: dict = {"machine": f"{platform.platform()}, {os.cpu_count()} cores",
                 "python": sys.version.split()[0], "date": time.strftime("%Y-%m-%d")}
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        for shape in ("cube", "sphere", "mixed"):
            out[f"gen_ms_{shape}"] = statistics.median(generation_ms(shape, args.levels, root))
        level = next((root / "mixed").iterdir())
        out["step_ms"] = statistics.median(step_ms(level, 300))
    out["episode_ms"] = out["step_ms"] * args.episode_steps
    worst = max(out[f"gen_ms_{s}"] for s in ("cube", "sphere", "mixed"))
    out["gen_over_episode"] = worst / out["episode_ms"]
    for key in ("gen_ms_cube", "gen_ms_sphere", "gen_ms_mixed", "step_ms", "episode_ms"):
        print(f"{key:16s} {out[key]:8.2f}")
    print(f"slowest generation / one {args.episode_steps}-step episode: "
          f"{out['gen_over_episode']:.3f} (collection waits only above 1)")
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
