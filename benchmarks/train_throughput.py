"""Trainer throughput: our PPO vs the raw network cost vs Stable-Baselines3, in one run.

Reports
  1. one PPO update (rollout of n_steps, then n_epochs x minibatches): collection env
     steps/s, optimisation seconds, and the ratio to the raw cost of the same number of
     forward + backward + Adam steps of the same network on random minibatches;
  2. raw env steps/s with random actions (the simulator alone);
  3. wall-clock per 10k env steps, ours vs SB3 PPO configured identically (the same
     network through a custom features extractor, the same hyperparameters), and the update
     alone (SB3's ``train()``, timed around each call, against our ``optimize``);
  4. ours once per ``--precision`` (``run.precision``: fp32, bf16), the raw passes and SB3
     in fp32 (as users run them).

    python benchmarks/train_throughput.py --env toy --steps 4096
    python benchmarks/train_throughput.py --env passnav --epochs 10   # quicker
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from functools import partial
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from passnav.algorithms.ppo.learner import PPO, Callback, make_vector_env  # noqa: E402
from passnav.algorithms.ppo.settings import PPOConfig  # noqa: E402
from passnav.rl.networks import ActorCritic, count_parameters  # noqa: E402
from passnav.rl.seeding import seed_everything  # noqa: E402


def env_factory(name: str):
    """``make_env(rank, seed)`` for ``passnav`` (falls back to ``toy``) and its name."""
    if name == "passnav":
        try:
            import passnav  # noqa: F401
            from passnav.training.config import TrainConfig
            from passnav.training.env_factory import default_env_factory

            # Table 1 flies the sphere (the default body is the quadrotor since 2026-12-25)
            return default_env_factory(TrainConfig.model_validate(
                {"env": {"drone": {"model": "sphere"}}})), "passnav"
        except Exception as exc:  # the env may not exist yet or lack its levels
            print(f"passnav env not available ({type(exc).__name__}: {exc}); using --env toy")
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from rl_toy_env import make_toy_env

    return partial(make_toy_env, stack=3), "toy"


class Record(Callback):
    def __init__(self) -> None:
        self.logs: list[dict] = []

    def on_update(self, ppo: PPO, logs: dict) -> bool:
        self.logs.append(logs)
        return True


def warmed_env(make_env, seed: int) -> tuple[gym.Env, float]:
    """A new env stepped with random actions (first loads are slow), and its raw steps/s."""
    env = make_env(0, seed)
    env_steps_per_s(env, 300)
    return env, env_steps_per_s(env, 300)


def env_steps_per_s(env: gym.Env, steps: int) -> float:
    """Steps/s of the env alone, random actions."""
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def raw_update_seconds(stack: int, n_minibatch_steps: int, batch: int, lr: float) -> float:
    """Forward + backward + Adam of the same network, random minibatches, nothing else."""
    model = ActorCritic(stack)
    optimizer = torch.optim.Adam(model.parameters(), lr=lr, eps=1e-5)
    obs = torch.rand(batch, *model.obs_shape) * 2 - 1
    actions = torch.randn(batch, 2)
    start = time.perf_counter()
    for _ in range(n_minibatch_steps):
        _, log_prob, _, value = model.get_action_and_value(obs, actions)
        loss = -log_prob.mean() + value.pow(2).mean()
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
    return time.perf_counter() - start


def run_ours(env: gym.Env, config: PPOConfig) -> tuple[float, list[dict]]:
    seed_everything(config.seed)
    vec_env = make_vector_env([lambda: env])
    record = Record()
    ppo = PPO(vec_env, config)
    start = time.perf_counter()
    ppo.learn(callback=record)
    elapsed = time.perf_counter() - start
    vec_env.close()
    return elapsed, record.logs


def run_sb3(env: gym.Env, config: PPOConfig) -> tuple[float, int, float] | None:
    """SB3's wall-clock for the run, its parameter count, and its mean seconds a ``train()``
    (the update: n_epochs over the rollout)."""
    try:
        from stable_baselines3 import PPO as SB3PPO

        from passnav.rl.sb3_features import PaperFeatures
    except ImportError:
        print("stable-baselines3 not installed; skipping the comparison")
        return None

    start, end = config.clip_start, config.clip_end
    model = SB3PPO(
        "CnnPolicy",
        env,
        learning_rate=config.learning_rate,
        n_steps=config.n_steps,
        batch_size=config.batch_size,
        n_epochs=config.n_epochs,
        gamma=config.gamma,
        gae_lambda=config.gae_lambda,
        clip_range=lambda remaining: end + (start - end) * remaining,
        ent_coef=config.ent_coef,
        vf_coef=config.vf_coef,
        max_grad_norm=config.max_grad_norm,
        normalize_advantage=config.norm_adv,
        seed=config.seed,
        device="cpu",
        policy_kwargs=dict(
            features_extractor_class=PaperFeatures,
            net_arch=dict(pi=[64, 64], vf=[64, 64]),
            activation_fn=torch.nn.Tanh,
            normalize_images=False,
            log_std_init=0.0,
        ),
    )
    n_params = sum(p.numel() for n, p in model.policy.named_parameters() if n != "log_std")
    train, updates = model.train, []

    def timed_train() -> None:
        t = time.perf_counter()
        train()
        updates.append(time.perf_counter() - t)

    model.train = timed_train
    start_time = time.perf_counter()
    model.learn(total_timesteps=config.total_timesteps)
    elapsed = time.perf_counter() - start_time
    env.close()
    return elapsed, n_params, float(np.mean(updates))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", choices=("toy", "passnav"), default="passnav")
    parser.add_argument("--steps", type=int, default=4096, help="env steps per trainer run")
    parser.add_argument("--n-steps", type=int, default=2048, help="rollout per update")
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--batch", type=int, default=128)
    parser.add_argument("--threads", type=int, default=torch.get_num_threads())
    parser.add_argument("--skip-sb3", action="store_true")
    parser.add_argument("--precision", nargs="+", default=["fp32", "bf16"],
                        choices=("fp32", "bf16"), help="our runs' run.precision, in turn")
    parser.add_argument("--json", help="also write the figures to this JSON file")
    args = parser.parse_args()

    torch.set_num_threads(args.threads)
    make_env, env_name = env_factory(args.env)
    config = PPOConfig(
        n_steps=args.n_steps,
        batch_size=args.batch,
        n_epochs=args.epochs,
        total_timesteps=max(args.steps, args.n_steps),
        torch_threads=args.threads,
    )
    probe = make_env(0, 0)
    _, height, width = probe.observation_space.shape
    probe.close()
    stack = width // height
    minibatch_steps = args.epochs * math.ceil(args.n_steps / args.batch)
    print(
        f"env={env_name} obs=(1, {height}, {width}) stack={stack} "
        f"params={count_parameters(ActorCritic(stack, height, height)):,} threads={args.threads}"
    )
    print(
        f"update = {args.n_steps} steps, {args.epochs} epochs x minibatch {args.batch} "
        f"= {minibatch_steps} Adam steps"
    )

    print(f"load average before: {os.getloadavg()[0]:.2f} (timings are noisy on a busy machine)")
    raw_s = raw_update_seconds(stack, minibatch_steps, args.batch, config.learning_rate)
    print(f"raw fwd+bwd+Adam (fp32)     {raw_s:10.2f} s an update")
    result = {"command": "python benchmarks/train_throughput.py " + " ".join(sys.argv[1:]),
              "date": time.strftime("%Y-%m-%d"), "machine": f"{platform.platform()}, "
              f"{os.cpu_count()} cores, torch {torch.__version__}", "env": env_name,
              "load_before": os.getloadavg()[0], "update_s_raw": raw_s, "ours": {}}
    for precision in args.precision:
        env, env_sps = warmed_env(make_env, config.seed)
        ours_s, logs = run_ours(env, config.model_copy(update={"precision": precision}))
        rollout_s = float(np.mean([row["rollout_s"] for row in logs]))
        optimize_s = float(np.mean([row["optimize_s"] for row in logs]))
        steps = logs[-1]["global_step"]
        print(f"\n[{precision}] env alone, random actions {env_sps:8.0f} steps/s")
        print(f"[{precision}] collection (env + policy) {args.n_steps / rollout_s:8.0f} steps/s")
        print(f"[{precision}] optimisation, ours        {optimize_s:8.2f} s/update   ours/raw "
              f"{optimize_s / raw_s:.2f}")
        print(f"[{precision}] ours per 10k steps        {ours_s / steps * 1e4:8.1f} s  ({steps} "
              "steps run)")
        result["ours"][precision] = {
            "steps": steps, "env_steps_per_s": env_sps,
            "collection_steps_per_s": args.n_steps / rollout_s, "update_s_ours": optimize_s,
            "ratio_ours_over_raw": optimize_s / raw_s, "ours_s_per_10k": ours_s / steps * 1e4}
    if not args.skip_sb3:
        sb3 = run_sb3(warmed_env(make_env, config.seed)[0], config)
        if sb3 is not None:
            sb3_s, sb3_params, sb3_update = sb3
            print(f"\nSB3 per 10k steps {sb3_s / steps * 1e4:.1f} s, update {sb3_update:.2f} s "
                  f"(params without log_std {sb3_params:,})")
            result.update(sb3_s_per_10k=sb3_s / steps * 1e4, update_s_sb3=sb3_update)
            for precision, ours in result["ours"].items():
                ours["ratio_update_ours_over_sb3"] = ours["update_s_ours"] / sb3_update
                ours["ratio_ours_over_sb3"] = ours["ours_s_per_10k"] / result["sb3_s_per_10k"]
                print(f"[{precision}] update ours/SB3 {ours['ratio_update_ours_over_sb3']:.2f}, "
                      f"per 10k steps ours/SB3 {ours['ratio_ours_over_sb3']:.2f}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
