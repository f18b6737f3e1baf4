"""Train Stable-Baselines3's PPO CnnPolicy on uint8 observations (the SB3 / Atari convention).

    pip install "passnav[baselines]"      # or: bash scripts/setup.sh --all
    python examples/sb3_cnnpolicy_uint8.py --steps 2048

``obs_dtype="uint8"`` makes the observation (1, 50, 50*N) uint8 in [0, 255], a
``Box(0, 255)`` image space, so SB3's CnnPolicy works with its defaults: NatureCNN, and
``normalize_images=True`` (SB3 divides by 255). Compare ``examples/sb3_ppo.py``, which
keeps the paper's float [-1, 1] observation and turns the image scaling off.
"""

from __future__ import annotations

import argparse

import gymnasium as gym
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor

import passnav  # noqa: F401  (registers passnav/PassageNav-v0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="levels/main")
    ap.add_argument("--steps", type=int, default=2048)
    ap.add_argument("--episodes", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    env_kwargs = {"level": args.levels, "obs_dtype": "uint8"}
    venv = make_vec_env("passnav/PassageNav-v0", n_envs=1, seed=args.seed, env_kwargs=env_kwargs)
    print("observation space:", venv.observation_space)
    model = PPO("CnnPolicy", venv, n_steps=512, batch_size=128, n_epochs=4, learning_rate=3e-4,
                seed=args.seed, device="cpu", verbose=0)
    model.learn(args.steps, progress_bar=False)
    venv.close()
    env = Monitor(gym.make("passnav/PassageNav-v0", **env_kwargs))
    env.reset(seed=args.seed + 1000)  # seeds the episodes evaluate_policy plays (reproducible)
    successes = []

    def on_step(locals_, globals_):
        if locals_["done"]:
            successes.append(locals_["info"].get("is_success", False))

    mean_r, std_r = evaluate_policy(model, env, n_eval_episodes=args.episodes,
                                    deterministic=True, callback=on_step)
    env.close()
    print(f"SB3 PPO CnnPolicy (uint8 obs) after {args.steps} steps on {args.levels}: "
          f"reward {mean_r:.1f} ± {std_r:.1f}, success {sum(successes)}/{len(successes)} "
          "(deterministic)")


if __name__ == "__main__":
    main()
