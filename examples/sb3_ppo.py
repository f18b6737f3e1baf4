"""Train Stable-Baselines3's PPO (CnnPolicy) on PassageNav for a short budget, then evaluate.

    pip install "passnav[baselines]"      # or: bash scripts/setup.sh --all
    python examples/sb3_ppo.py --steps 4096 --levels examples/levels/one_wall
    python examples/sb3_ppo.py --uint8 --steps 2048 --levels levels/main   # SB3's defaults

The env is used unchanged through Gymnasium: any Gymnasium agent can plug in the same way.
By default the observation is the paper's (1, 50, 50*N) float32 in [-1, 1], so
normalize_images is off. With ``--uint8`` the env gives the SB3 / Atari convention
(``obs_dtype="uint8"``: uint8 gray in 0-255) and CnnPolicy runs with SB3's defaults.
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
    ap.add_argument("--uint8", action="store_true",
                    help="uint8 observations (SB3 / Atari convention) and SB3's CnnPolicy defaults")
    args = ap.parse_args()
    env_kwargs = {"level": args.levels, **({"obs_dtype": "uint8"} if args.uint8 else {})}
    venv = make_vec_env("passnav/PassageNav-v0", n_envs=args.envs, seed=args.seed,
                        vec_env_cls=SubprocVecEnv, env_kwargs=env_kwargs)
    policy_kwargs = {} if args.uint8 else {"normalize_images": False}
    model = PPO("CnnPolicy", venv, n_steps=512, batch_size=128, n_epochs=4, learning_rate=3e-4,
                policy_kwargs=policy_kwargs, seed=args.seed, device="cpu", verbose=0)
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
    obs = "uint8" if args.uint8 else "float32"
    print(f"SB3 PPO ({obs} obs) after {args.steps} steps on {args.levels}: "
          f"reward {mean_r:.1f} ± {std_r:.1f}, success {sum(successes)}/{len(successes)}")


if __name__ == "__main__":
    main()
