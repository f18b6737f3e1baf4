"""Off-policy trainer throughput: env steps/s of SB3 SAC, TD3 and DDPG on PassageNavEnv, with
the settings of ``passnav.rl.baselines.OffPolicyConfig`` and variants, in one run.

Each variant trains from scratch for ``--steps`` env steps after ``learning_starts`` random
steps (timed separately, they make no gradient steps), 3-frame gray stack, one env, one torch
thread (as a Table 2 run has it). The figure is env steps/s while learning, the rate a 100k
run sustains. Target: >= 100 steps/s, i.e. a 100k run in <= 17 min.

    python benchmarks/offpolicy_throughput.py [--steps 3000] [--algos sac td3 ddpg]
        [--variants default float32 separate] [--json docs/data/speed/offpolicy.json]

Variants: ``default`` = OffPolicyConfig() with the env's uint8 observations; ``float32`` =
the same with float32 observations (the replay before); ``separate`` = actor and critic with
their own CNNs (SB3's default for SAC and TD3); ``freq4`` / ``freq8`` = a gradient step every
4 / 8 env steps instead of 16.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

import torch

from passnav.rl.baselines import OffPolicyConfig, build_model
from passnav.training.config import TrainConfig
from passnav.training.env_factory import default_env_factory

VARIANTS = {
    "default": ({}, "uint8"),
    "float32": ({}, "float32"),
    "separate": ({"share_features_extractor": False}, "uint8"),
    "freq4": ({"train_freq": 4}, "uint8"),
    "freq8": ({"train_freq": 8}, "uint8"),
}


def measure(algo: str, variant: str, steps: int, seed: int = 0) -> dict:
    from stable_baselines3.common.vec_env import DummyVecEnv

    overrides, obs_dtype = VARIANTS[variant]
    cfg = OffPolicyConfig(**{"buffer_size": steps + 2_000, **overrides})
    make_env = default_env_factory(TrainConfig(env={"obs_dtype": obs_dtype}))
    env = DummyVecEnv([lambda: make_env(0, seed)])
    model = build_model(algo, env, cfg, seed)
    t0 = time.perf_counter()
    model.learn(cfg.learning_starts)
    t1 = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    t2 = time.perf_counter()
    env.close()
    return {"algo": algo, "variant": variant, "obs_dtype": obs_dtype, **overrides,
            "random_steps_per_s": cfg.learning_starts / (t1 - t0),
            "learning_steps_per_s": steps / (t2 - t1),
            "minutes_per_100k": (1e5 - cfg.learning_starts) / (steps / (t2 - t1)) / 60
            + cfg.learning_starts / (cfg.learning_starts / (t1 - t0)) / 60}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=3000, help="learning env steps per variant")
    ap.add_argument("--algos", nargs="+", default=["sac", "td3", "ddpg"])
    ap.add_argument("--variants", nargs="+", default=["default", "separate"],
                    choices=sorted(VARIANTS))
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    rows = []
    for algo in args.algos:
        for variant in args.variants:
            row = measure(algo, variant, args.steps)
            rows.append(row)
            print(f"{algo:5s} {variant:9s} {row['learning_steps_per_s']:7.1f} steps/s learning, "
                  f"{row['random_steps_per_s']:6.1f} random; 100k in "
                  f"{row['minutes_per_100k']:5.1f} min", flush=True)
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as fh:
            json.dump({"rows": rows, "steps": args.steps, "torch_threads": 1,
                       "machine": f"{platform.platform()}, {os.cpu_count()} cores",
                       "load_average_start": os.getloadavg()[0],
                       "date": time.strftime("%Y-%m-%d"),
                       "command": "python benchmarks/offpolicy_throughput.py "
                       + " ".join(sys.argv[1:])}, fh, indent=2)


if __name__ == "__main__":
    main()
