"""Off-policy trainer throughput at a stated update-to-data ratio, in one run.

For each recipe (SAC, TD3, DDPG with ``passnav.algorithms.sb3.settings.OffPolicyConfig`` settings, and
SB3's stock SAC ``CnnPolicy`` with separate CNNs at the same ratio and batch for reference),
on PassageNavEnv (3-frame gray stack, uint8 obs, one env, one torch thread, as a Table 2 run):

* ``grad_step_ms``: the median cost of one gradient step (``model.train(1, batch)`` on a
  replay of ``learning_starts`` random steps, repeated ``--grad-steps`` times);
* ``env_steps_per_s``: env steps/s while learning, over ``--steps`` env steps (the rate a
  100k run sustains) and ``minutes_per_100k`` from it;
* the update-to-data ratio (``gradient_steps / train_freq``) and batch each figure holds at.

A speed is only a figure at a ratio: a setting that learns less per env step is not faster.

    python benchmarks/offpolicy_throughput.py [--steps 2000] [--grad-steps 30]
        [--recipes sac td3 ddpg sac_sb3] [--json docs/data/speed/offpolicy_recipe.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time

import torch

from passnav.algorithms.sb3.learner import build_model, policy_kwargs
from passnav.algorithms.sb3.settings import OffPolicyConfig
from passnav.training.config import TrainConfig
from passnav.training.env_factory import default_env_factory

#: recipe -> (algo, OffPolicyConfig overrides, SB3 stock?) ; the default settings are the recipe.
RECIPES = {
    "sac": ("sac", {}, False),
    "td3": ("td3", {}, False),
    "ddpg": ("ddpg", {}, False),
    "sac_shift": ("sac", {"augment": "shift"}, False),
    "sac_b128": ("sac", {"batch_size": 128}, False),
    "sac_sb3": ("sac", {"encoder": "separate"}, True),
    "sac_shared_cnn": ("sac", {"encoder": "actor", "batch_size": 64, "train_freq": 16,
                               "ent_coef": "auto"}, False),
}


def make_model(recipe: str, seed: int, buffer: int):
    from stable_baselines3 import SAC
    from stable_baselines3.common.vec_env import DummyVecEnv

    algo, overrides, stock = RECIPES[recipe]
    cfg = OffPolicyConfig(**{"buffer_size": buffer, **overrides})
    make_env = default_env_factory(TrainConfig(env={"obs_dtype": "uint8"}))
    env = DummyVecEnv([lambda: make_env(0, seed)])
    if stock:  # SB3's own SAC: CnnPolicy, separate CNNs, its default temperature
        model = SAC("CnnPolicy", env, learning_rate=cfg.learning_rate, buffer_size=buffer,
                    learning_starts=cfg.learning_starts, batch_size=cfg.batch_size,
                    train_freq=cfg.train_freq, gradient_steps=cfg.gradient_steps,
                    policy_kwargs=policy_kwargs("separate"), seed=seed, device="cpu")
    else:
        model = build_model(algo, env, cfg, seed)
    return model, cfg, env


def measure(recipe: str, steps: int, grad_steps: int, seed: int = 0) -> dict:
    model, cfg, env = make_model(recipe, seed, steps + 2_000)
    t0 = time.perf_counter()
    model.learn(cfg.learning_starts)  # random actions, no gradient step
    t1 = time.perf_counter()
    times = []
    for _ in range(grad_steps):
        s = time.perf_counter()
        model.train(gradient_steps=1, batch_size=cfg.batch_size)
        times.append(time.perf_counter() - s)
    t2 = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    t3 = time.perf_counter()
    env.close()
    rate = steps / (t3 - t2)
    random_rate = cfg.learning_starts / (t1 - t0)
    return {"recipe": recipe, "algo": RECIPES[recipe][0], "stock_sb3": RECIPES[recipe][2],
            "encoder": cfg.encoder, "augment": cfg.augment, "batch_size": cfg.batch_size,
            "train_freq": cfg.train_freq, "gradient_steps": cfg.gradient_steps,
            "update_to_data": cfg.gradient_steps / cfg.train_freq,
            "grad_step_ms": 1e3 * statistics.median(times),
            "grad_step_ms_min": 1e3 * min(times), "grad_step_ms_max": 1e3 * max(times),
            "random_steps_per_s": random_rate, "env_steps_per_s": rate,
            "minutes_per_100k": ((1e5 - cfg.learning_starts) / rate
                                 + cfg.learning_starts / random_rate) / 60}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=2000, help="learning env steps per recipe")
    ap.add_argument("--grad-steps", type=int, default=30, help="timed single gradient steps")
    ap.add_argument("--recipes", nargs="+", default=["sac", "sac_sb3", "td3", "ddpg"],
                    choices=sorted(RECIPES))
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    load0 = os.getloadavg()[0]
    rows = []
    for recipe in args.recipes:
        row = measure(recipe, args.steps, args.grad_steps)
        rows.append(row)
        print(f"{recipe:15s} ratio 1/{row['train_freq']} batch {row['batch_size']}: "
              f"{row['grad_step_ms']:6.1f} ms/gradient step, {row['env_steps_per_s']:6.1f} env "
              f"steps/s learning; 100k in {row['minutes_per_100k']:5.1f} min", flush=True)
    by = {r["recipe"]: r for r in rows}
    ratios = {}
    if "sac" in by and "sac_sb3" in by:
        ratios["sac_over_sb3_grad_step"] = by["sac"]["grad_step_ms"] / by["sac_sb3"]["grad_step_ms"]
        ratios["sac_over_sb3_env_steps_per_s"] = (by["sac"]["env_steps_per_s"]
                                                   / by["sac_sb3"]["env_steps_per_s"])
        print(f"ours / SB3 stock SAC at the same ratio and batch: gradient step "
              f"{ratios['sac_over_sb3_grad_step']:.2f}x the time, env steps/s "
              f"{ratios['sac_over_sb3_env_steps_per_s']:.2f}x")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as fh:
            json.dump({"rows": rows, "ratios": ratios, "steps": args.steps,
                       "grad_steps": args.grad_steps, "torch_threads": 1,
                       "machine": f"{platform.platform()}, {os.cpu_count()} cores",
                       "load_average_start": load0, "date": time.strftime("%Y-%m-%d"),
                       "command": "python benchmarks/offpolicy_throughput.py "
                       + " ".join(sys.argv[1:])}, fh, indent=2)


if __name__ == "__main__":
    main()
