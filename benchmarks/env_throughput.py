"""Env throughput: steps/s of PassageNavEnv (3-frame stack) in one process, and the share of
step time spent in physics, rendering and Python.

    python benchmarks/env_throughput.py [--levels levels/main] [--steps 3000] [--repeats 3]
    git worktree add /tmp/passnav-ref <commit>     # then, against that commit's env:
    python benchmarks/env_throughput.py --baseline-tree /tmp/passnav-ref --repeats 5

Physics and rendering are timed by wrapping ``World.fly`` and ``World.render``; the rest of the
step (reward, stacking, gymnasium checks, the random policy) is "python". Target: >= 400
steps/s, physics + rendering >= 70 % of the step. Reports medians over repeats.

With ``--baseline-tree`` every repeat runs twice, alternating, each in a fresh process: this
checkout's env and the baseline checkout's (the same level files, seeds and actions), so the
ratio this/baseline is measured in one run on the same machine load.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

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


def measure_in(tree: Path, levels: str, steps: int, seed: int) -> dict:
    """:func:`measure` (this file's) of the checkout ``tree``'s env, in a fresh process."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.json"
        script = Path(__file__).resolve()
        env = {**os.environ, "PYTHONPATH": str(tree)}
        subprocess.run([sys.executable, str(script), "--levels", levels, "--steps", str(steps),
                        "--repeats", "1", "--seed", str(seed), "--json", str(out)],
                       check=True, env=env, stdout=subprocess.DEVNULL, cwd=tree)
        data = json.loads(out.read_text())
    if data.get("passnav") != "passnav":  # relative to its cwd, the tree
        raise SystemExit(f"{tree}: its run imported passnav from {data.get('passnav')}")
    return data["runs"][0]


def git_commit(tree: Path) -> str:
    res = subprocess.run(["git", "-C", str(tree), "rev-parse", "HEAD"], capture_output=True,
                         text=True)
    return res.stdout.strip() or "unknown"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="levels/main")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0, help="seed of the first repeat")
    ap.add_argument("--baseline-tree", type=Path,
                    help="a checkout of the reference commit to measure against, alternating")
    ap.add_argument("--json", help="also write the figures to this JSON file")
    args = ap.parse_args()
    seeds = range(args.seed, args.seed + args.repeats)
    baseline = None
    if args.baseline_tree is None:
        runs = [measure(args.levels, args.steps, seed) for seed in seeds]
    else:
        here = Path(__file__).resolve().parents[1]
        levels = str(Path(args.levels).resolve())
        runs, base_runs = [], []
        for seed in seeds:
            runs.append(measure_in(here, levels, args.steps, seed))
            base_runs.append(measure_in(args.baseline_tree.resolve(), levels, args.steps, seed))
        base_med = {k: statistics.median(r[k] for r in base_runs) for k in base_runs[0]}
        ratios = [a["steps_per_s"] / b["steps_per_s"] for a, b in zip(runs, base_runs)]
        baseline = {"tree": "a checkout of the commit below (--baseline-tree)",
                    "commit": git_commit(args.baseline_tree),
                    "median": base_med, "runs": base_runs, "ratios": ratios,
                    "median_ratio": statistics.median(ratios)}
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    print(f"PassageNavEnv, 3-frame stack, {args.levels}, {args.steps} steps x {args.repeats}")
    print(f"  steps/s (median)        {med['steps_per_s']:8.1f}   (each run: "
          + ", ".join(f"{r['steps_per_s']:.0f}" for r in runs) + ")")
    print(f"  physics share           {med['physics']:8.1%}")
    print(f"  rendering share         {med['render']:8.1%}")
    print(f"  python share            {med['python']:8.1%}")
    print(f"  physics + rendering     {med['physics'] + med['render']:8.1%}   (target >= 70%)")
    print(f"  target >= 400 steps/s:  {'met' if med['steps_per_s'] >= 400 else 'NOT met'}")
    if baseline is not None:
        b = baseline["median"]
        print(f"baseline {baseline['commit'][:10]} ({args.baseline_tree}), the same runs:")
        print(f"  steps/s (median)        {b['steps_per_s']:8.1f}   (each run: "
              + ", ".join(f"{r['steps_per_s']:.0f}" for r in baseline["runs"]) + ")")
        print(f"  physics / rendering     {b['physics']:8.1%} / {b['render']:.1%}")
        print(f"  ratio this / baseline   {baseline['median_ratio']:8.2f}   (median of paired runs: "
              + ", ".join(f"{x:.2f}" for x in baseline["ratios"]) + ")")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as fh:
            import passnav

            machine = f"{platform.platform()}, {os.cpu_count()} cores"
            json.dump({"median": med, "runs": runs, "machine": machine,
                       "date": time.strftime("%Y-%m-%d"),
                       "commit": git_commit(Path(__file__).resolve().parents[1]),
                       # relative to the working directory (a baseline run's is its tree):
                       # "passnav" when the checkout's own package was imported
                       "passnav": os.path.relpath(Path(passnav.__file__).resolve().parent),
                       "baseline": baseline,
                       "command": "python benchmarks/env_throughput.py " + " ".join(sys.argv[1:]),
                       "levels": args.levels, "steps": args.steps}, fh, indent=2)


if __name__ == "__main__":
    main()
