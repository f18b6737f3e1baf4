"""Physics sub-step study: how coarse may the physics get before flights change?

The reference is the flight before 2026-12-15: 240 Hz, Euler controller gain 1/tau. Each
variant is a physics rate (sub-steps per 0.5 s action = rate / 2) with the exact discrete
gain (``--rates``) or the Euler gain (``--euler-rates``). In one run, for each variant:
  1. trajectory: the same random action sequences flown open-loop in an empty world; the
     largest distance (m) from the reference trajectory after any action;
  2. outcomes: the privileged scripted pilot and the shipped default camera pilot, closed
     loop, on the same episodes of ``levels/main`` and ``levels/gen1``; how many episodes
     end differently from the reference (success vs not) and their success rates;
  3. env steps/s with random actions (the rates interleaved, median of repeats).

    python benchmarks/substeps.py [--rates 240 120 60 40 30 20] [--episodes 50]
        [--euler-rates 40] [--json docs/data/speed/substeps.json]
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
from passnav.sim.drone import DroneConfig
from passnav.sim.world import open_loop_flight

REFERENCE = (240, "euler")


def drone(variant: tuple[int, str]) -> dict:
    return {"physics_hz": variant[0], "response": variant[1]}


def open_loop_paths(variant: tuple[int, str], sequences: int, actions: int) -> np.ndarray:
    """Positions (sequences, actions + 1, 3) after each action of seeded random sequences
    (:func:`passnav.sim.world.open_loop_flight`, seeds 1000, 1001, ...)."""
    cfg = DroneConfig(**drone(variant))
    return np.stack([open_loop_flight(cfg, 1000 + s, actions) for s in range(sequences)])


def outcomes(variant: tuple[int, str], levels: str, episodes: int, pilot: str
             ) -> list[tuple[bool, int]]:
    """(success, steps) of each episode k (reset seed k) of the scripted or camera pilot."""
    env = PassageNavEnv(level=levels, config={"drone": drone(variant), "obs_dtype": "uint8"})
    if pilot == "scripted":
        from passnav.teachers.scripted import scripted_action

        def step_action(obs):
            return scripted_action(env)
    else:
        from passnav.cli import DEFAULT_POLICY
        from passnav.evaluation.policies import PolicySpec, load_actor

        act = load_actor(PolicySpec(checkpoint=str(DEFAULT_POLICY)))

        def step_action(obs):
            return np.clip(act(obs, None), -1, 1)
    res = []
    for k in range(episodes):
        obs, _ = env.reset(seed=k)
        steps = 0
        while True:
            obs, _, term, trunc, info = env.step(step_action(obs))
            steps += 1
            if term or trunc:
                break
        res.append((bool(info["is_success"]), steps))
    env.close()
    return res


def steps_per_s(variant: tuple[int, str], steps: int, seed: int) -> float:
    env = PassageNavEnv(level="levels/main", config={"drone": drone(variant)})
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    for _ in range(30):
        env.reset()
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-0.3, 0.3, 2))
        if term or trunc:
            env.reset()
    out = steps / (time.perf_counter() - t0)
    env.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rates", type=int, nargs="+", default=[240, 120, 60, 40, 30, 20],
                    help="physics rates (Hz) with the exact gain")
    ap.add_argument("--euler-rates", type=int, nargs="*", default=[40],
                    help="physics rates (Hz) with the Euler gain, beside the 240 Hz reference")
    ap.add_argument("--sequences", type=int, default=20)
    ap.add_argument("--actions", type=int, default=100)
    ap.add_argument("--episodes", type=int, default=50, help="episodes per set and pilot")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json")
    args = ap.parse_args()
    variants = [REFERENCE] + [(hz, "euler") for hz in args.euler_rates if hz != REFERENCE[0]]
    variants += [(hz, "exact") for hz in sorted(args.rates, reverse=True)]
    ref_path = open_loop_paths(REFERENCE, args.sequences, args.actions)
    ref_out = {(s, p): outcomes(REFERENCE, s, args.episodes, p)
               for s in ("levels/main", "levels/gen1") for p in ("scripted", "camera")}
    speed = {v: [] for v in variants}
    for r in range(args.repeats):
        for v in variants:
            speed[v].append(steps_per_s(v, args.steps, r))
    rows = []
    for v in variants:
        path = ref_path if v == REFERENCE else open_loop_paths(v, args.sequences, args.actions)
        dev = np.linalg.norm(path - ref_path, axis=-1)
        row = {"physics_hz": v[0], "response": v[1], "substeps": DroneConfig(**drone(v)).substeps,
               "max_deviation_m": float(dev.max()), "mean_deviation_m": float(dev.mean()),
               "steps_per_s": statistics.median(speed[v]), "steps_per_s_runs": speed[v]}
        for (levels, pilot), ref in ref_out.items():
            got = ref if v == REFERENCE else outcomes(v, levels, args.episodes, pilot)
            tag = f"{pilot}_{levels.split('/')[-1]}"
            row[f"{tag}_success"] = float(np.mean([g[0] for g in got]))
            row[f"{tag}_changed"] = int(sum(g[0] != r[0] for g, r in zip(got, ref)))
            row[f"{tag}_max_length_change"] = int(max(abs(g[1] - r[1]) for g, r in zip(got, ref)))
        rows.append(row)
        print(json.dumps(row))
    base = rows[0]["steps_per_s"]
    print(f"\n{'Hz':>5} {'gain':>6} {'sub':>4} {'max dev m':>10} {'steps/s':>8} {'x ref':>6}  "
          "changed episodes (scripted main/gen1, camera main/gen1)")
    for r in rows:
        r["speedup_vs_reference"] = r["steps_per_s"] / base
        changed = "/".join(str(r[f"{p}_{s}_changed"]) for p in ("scripted", "camera")
                           for s in ("main", "gen1"))
        print(f"{r['physics_hz']:>5} {r['response']:>6} {r['substeps']:>4} "
              f"{r['max_deviation_m']:>10.4f} {r['steps_per_s']:>8.0f} "
              f"{r['speedup_vs_reference']:>6.2f}  {changed}")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as fh:
            json.dump({"rows": rows, "episodes": args.episodes, "sequences": args.sequences,
                       "actions": args.actions, "machine": f"{platform.platform()}, "
                       f"{os.cpu_count()} cores", "date": time.strftime("%Y-%m-%d"),
                       "command": "python benchmarks/substeps.py " + " ".join(sys.argv[1:])},
                      fh, indent=2)


if __name__ == "__main__":
    main()
