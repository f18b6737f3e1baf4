"""Train Stable-Baselines3's PPO (CnnPolicy) on PassageNav for a short budget, then evaluate.

    pip install "passnav[baselines]"      # or: bash scripts/setup.sh --all
    python examples/sb3_ppo.py --steps 4096 --levels examples/levels/one_wall

The env is used unchanged through Gymnasium: any Gymnasium agent can plug in the same way.
The observation is (1, 50, 50*N) float32 in [-1, 1], so normalize_images is off.
"""

from __future__ import annotations

import argparse

import gymnasium as gym
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import SubprocVecEnv

import passnav  # noqa: F401  (registers passnav/PassageNav-v0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="examples/levels/one_wall")
    ap.add_argument("--steps", type=int, default=4096)
    ap.add_argument("--envs", type=int, default=2)
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    venv = make_vec_env("passnav/PassageNav-v0", n_envs=args.envs, seed=args.seed,
                        vec_env_cls=SubprocVecEnv, env_kwargs={"level": args.levels})
    model = PPO("CnnPolicy", venv, n_steps=512, batch_size=128, n_epochs=4, learning_rate=3e-4,
                policy_kwargs={"normalize_images": False}, seed=args.seed, verbose=0)
    model.learn(args.steps, progress_bar=False)
    venv.close()
    env = Monitor(gym.make("passnav/PassageNav-v0", level=args.levels))
    successes = []

    def on_step(locals_, globals_):
        if locals_["done"]:
            successes.append(locals_["info"].get("is_success", False))

    mean_r, std_r = evaluate_policy(model, env, n_eval_episodes=args.episodes,
                                    deterministic=True, callback=on_step)
    env.close()
    print(f"SB3 PPO after {args.steps} steps on {args.levels}: reward {mean_r:.1f} ± {std_r:.1f},"
          f" success {sum(successes)}/{len(successes)}")


if __name__ == "__main__":
    main()
