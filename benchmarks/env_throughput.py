"""Env throughput: steps/s of PassageNavEnv (3-frame stack) in one process, and the share of
step time spent in physics, rendering and Python.

    python benchmarks/env_throughput.py [--levels levels/main] [--steps 3000] [--repeats 3]

Physics and rendering are timed by wrapping ``World.fly`` and ``World.render``; the rest of the
step (reward, stacking, gymnasium checks, the random policy) is "python". Target: >= 400
steps/s, physics + rendering >= 70 % of the step. Reports medians over repeats.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time

import numpy as np

from passnav.envs.passage_nav import PassageNavEnv


def measure(levels: str, steps: int, seed: int) -> dict:
    env = PassageNavEnv(level=levels, frame_stack=3)
    world = env.world
    spent = {"physics": 0.0, "render": 0.0}

    def timed(fn, key):
        def wrapper(*a, **k):
            t = time.perf_counter()
            out = fn(*a, **k)
            spent[key] += time.perf_counter() - t
            return out
        return wrapper

    world.fly = timed(world.fly, "physics")
    world.render = timed(world.render, "render")
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    for _ in range(50):  # warm-up: load every level once
        env.reset()
    spent.update(physics=0.0, render=0.0)
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-0.3, 0.3, 2))
        if term or trunc:
            env.reset()
    total = time.perf_counter() - t0
    env.close()
    return {"steps_per_s": steps / total, "physics": spent["physics"] / total,
            "render": spent["render"] / total,
            "python": 1 - (spent["physics"] + spent["render"]) / total}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="levels/main")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", help="also write the figures to this JSON file")
    args = ap.parse_args()
    runs = [measure(args.levels, args.steps, seed) for seed in range(args.repeats)]
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    print(f"PassageNavEnv, 3-frame stack, {args.levels}, {args.steps} steps x {args.repeats}")
    print(f"  steps/s (median)        {med['steps_per_s']:8.1f}   (each run: "
          + ", ".join(f"{r['steps_per_s']:.0f}" for r in runs) + ")")
    print(f"  physics share           {med['physics']:8.1%}")
    print(f"  rendering share         {med['render']:8.1%}")
    print(f"  python share            {med['python']:8.1%}")
    print(f"  physics + rendering     {med['physics'] + med['render']:8.1%}   (target >= 70%)")
    print(f"  target >= 400 steps/s:  {'met' if med['steps_per_s'] >= 400 else 'NOT met'}")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as fh:
            machine = f"{platform.platform()}, {os.cpu_count()} cores"
            json.dump({"median": med, "runs": runs, "machine": machine,
                       "date": time.strftime("%Y-%m-%d"),
                       "command": "python benchmarks/env_throughput.py " + " ".join(sys.argv[1:]),
                       "levels": args.levels, "steps": args.steps}, fh, indent=2)


if __name__ == "__main__":
    main()
